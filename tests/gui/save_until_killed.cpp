// Test helper: opens a project and saves it, and its autosave, over and over with a changing threshold
// until it is killed. test_gui_document kills it (SIGKILL) at random moments and checks what is left.
//   save_until_killed PROJECT_IN PROJECT_OUT AUTOSAVE_OUT
#include "document/project_document.h"
#include "document/project_file.h"

#include "nullspace_studio/error.h"

#include <QCoreApplication>
#include <cstdio>

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    if (argc != 4) {
        std::fprintf(stderr, "usage: save_until_killed PROJECT_IN PROJECT_OUT AUTOSAVE_OUT\n");
        return 2;
    }
    using namespace nss::gui;
    try {
        ProjectDocument doc;
        const ViewState view = openProject(doc, QString::fromLocal8Bit(argv[1]));
        ViewState autosave = view;  // the autosave says whose unsaved work it is
        autosave.autosaveOf = QString::fromLocal8Bit(argv[2]);
        for (long i = 0;; ++i) {
            Thresholds t = doc.thresholds();
            t.translationMm = 5 + double(i % 50) / 10;  // every version differs
            doc.setThresholds(t);
            saveProject(doc, view, QString::fromLocal8Bit(argv[2]));
            saveProject(doc, autosave, QString::fromLocal8Bit(argv[3]));
            if (i == 0) {
                std::printf("saving\n");
                std::fflush(stdout);
            }
        }
    } catch (const nss::InputError& e) {
        std::fprintf(stderr, "%s\n", e.message().c_str());
        return 3;
    }
}
