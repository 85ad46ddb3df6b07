// The editor's monkey test: seeded random operator actions (menu actions, table edits, drags in the view
// and the timeline, thresholds, fits and detections, undo and redo, good and bad files, robot loads and
// solves), with the invariants checked as it goes: no crash (and, in the sanitizer pass, no memory or
// undefined-behaviour error); undoing all the way gives the document as its history began and redoing
// gives it back; a saved project reopens as the same document.
//   monkey_editor [--seed S] [--actions N]      (ctest runs a bounded seeded run; monkey_long 10^4)
#include "cut_text.h"
#include "same_json.h"

#include "document/fit_runner.h"
#include "document/project_file.h"
#include "panels/constraint_panel.h"
#include "panels/constraint_table_model.h"
#include "panels/demonstrations_panel.h"
#include "panels/fit_panel.h"
#include "panels/timeline_widget.h"
#include "robot/robot_panel.h"
#include "robot/robot_preview.h"
#include "viewport/scene_view.h"
#include "window/editor_app.h"
#include "window/main_window.h"

#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QFile>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QMouseEvent>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QWheelEvent>

#include <cstdio>
#include <fstream>
#include <functional>
#include <random>

using namespace nss;
using namespace nss::gui;

namespace {

bool sameJson(const Json& a, const Json& b) { return testing::sameJson(a, b, 1e-9); }

// The part of the document the undo history covers (takes and the object library are loads, not edits).
Json undoable(const ProjectDocument& doc)
{
    Json j = projectJson(doc, ViewState{}, QString());
    return {{"fixed", j["fixed"]}, {"constrained", j["constrained"]}, {"segments", j["segments"]},
            {"left_out", j["left_out"]}, {"thresholds", j["thresholds"]}, {"skill", j["skill"]}};
}

class Monkey
{
public:
    // Works on copies of the demo project, its takes and the object library (Save writes where a file
    // came from: never into the source tree).
    Monkey(unsigned seed, const QString& demos, const QString& objects, QString dir)
        : mRng(seed), mSeed(seed), mDemos(dir + "/demos"), mObjects(dir + "/objects/objects.json"), mDir(std::move(dir))
    {
        for (auto [from, to] : {std::pair{demos, mDemos}, std::pair{objects, mDir + "/objects"}}) {
            QDir().mkpath(to);
            for (const QString& f : QDir(from).entryList(QDir::Files)) QFile::copy(from + "/" + f, to + "/" + f);
        }
        // Any dialog an action opens (a file dialog, a question, an error) is answered at once.
        mCloser.setInterval(20);
        QObject::connect(&mCloser, &QTimer::timeout, [] {
            QWidget* modal = QApplication::activeModalWidget();
            if (auto* box = qobject_cast<QMessageBox*>(modal)) {
                if (QAbstractButton* b = box->escapeButton()) b->click();
                else box->reject();
            } else if (auto* dialog = qobject_cast<QDialog*>(modal)) {
                dialog->reject();
            }
        });
        mCloser.start();
        std::ofstream(QString(mDir + "/empty.csv").toStdString());
        std::ofstream(QString(mDir + "/bad.json").toStdString()) << "{\"objects\": [";
        std::ofstream(QString(mDir + "/bad.csv").toStdString()) << "Format Version,1.23\nnot,a,take\n";
        std::ofstream png(QString(mDir + "/picture.csv").toStdString(), std::ios::binary);
        png.write("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
    }

    // Runs `n` actions; returns "" or what broke (with the seed and the last actions).
    QString run(int n)
    {
        mWindow.resize(1024, 700);
        mWindow.show();
        mWindow.setSecondTakeChoice(MainWindow::SecondTake::Add);
        mBase = undoable(mWindow.document());
        for (int i = 0; i < n; ++i) {
            const QString what = act();
            mLog << QStringLiteral("%1: %2").arg(i).arg(what);
            if (qEnvironmentVariableIsSet("NSS_MONKEY_VERBOSE"))
                std::printf("%s (undo %d/%d, %zu demonstrations, skill %s)\n", qPrintable(mLog.back()),
                            mWindow.document().undoStack()->index(), mWindow.document().undoStack()->count(),
                            mWindow.document().segments().size(), mWindow.document().skill() ? "yes" : "no");
            if (mLog.size() > 12) mLog.removeFirst();
            settle();
            if (mWindow.document().undoStack()->count() == 0) mBase = undoable(mWindow.document());
            if ((i + 1) % 25 == 0 || i + 1 == n)
                if (QString broke = check(); !broke.isEmpty())
                    return QStringLiteral("seed %1, after action %2: %3\nlast actions:\n  %4")
                        .arg(mSeed).arg(i).arg(broke, mLog.join(QStringLiteral("\n  ")));
        }
        return {};
    }

private:
    MainWindow mWindow;
    std::mt19937 mRng;
    unsigned mSeed;
    QString mDemos, mObjects, mDir;
    QTimer mCloser;
    Json mBase;
    QStringList mLog;

    int pick(int n) { return n <= 0 ? 0 : int(std::uniform_int_distribution<int>(0, n - 1)(mRng)); }
    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(mRng); }

    // Until fits, solves and loads have landed (their results are events).
    void settle()
    {
        for (int k = 0; k < 3000; ++k) {
            QTest::qWait(k == 0 ? 1 : 5);
            if (!mWindow.fitRunner().isRunning() && !mWindow.robotPreview().isRunning() && !mWindow.isLoading() && k > 2) break;
        }
        QCoreApplication::processEvents();
    }

    QString check()
    {
        ProjectDocument& doc = mWindow.document();
        QUndoStack* stack = doc.undoStack();
        const Json now = undoable(doc);
        const int index = stack->index();
        stack->setIndex(0);
        settle();
        if (!sameJson(undoable(doc), mBase))
            return QStringLiteral("undoing all %1 steps did not give the document its history began with:\n%2\nvs\n%3")
                .arg(index).arg(QString::fromStdString(undoable(doc).dump()).left(600), QString::fromStdString(mBase.dump()).left(600));
        stack->setIndex(index);
        settle();
        if (!sameJson(undoable(doc), now)) return QStringLiteral("redoing to step %1 did not give the document back").arg(index);
        if (doc.takes().empty()) return {};
        const QString path = mDir + "/monkey.nssproj";
        try {
            saveProject(doc, ViewState{}, path);
            ProjectDocument reopened;
            openProject(reopened, path);
            if (!sameJson(projectJson(reopened, ViewState{}, path), projectJson(doc, ViewState{}, path)))
                return QStringLiteral("the saved project reopened as another document");
        } catch (const InputError& e) {
            return QStringLiteral("saving and reopening: %1").arg(QString::fromStdString(e.message()));
        }
        return {};
    }

    QString act()
    {
        MainWindow& w = mWindow;
        ProjectDocument& doc = w.document();
        w.setLostEditsChoice(pick(2) ? MainWindow::LostEdits::Replace : MainWindow::LostEdits::Keep);
        const int kind = pick(20);
        switch (kind) {
        case 0: {
            const QString files[] = {mDemos + "/grasp.nssproj", mDemos + "/grasp.csv", mObjects, mDir + "/empty.csv",
                                     mDir + "/bad.json", mDir + "/bad.csv", mDir + "/picture.csv", mDemos + "/pour.csv"};
            const QString f = files[pick(8)];
            w.setSecondTakeChoice(pick(3) ? MainWindow::SecondTake::Add : MainWindow::SecondTake::Alone);
            w.openFile(f, true);
            return QStringLiteral("open %1").arg(f.section('/', -1));
        }
        case 1: {
            QComboBox* box = pick(2) ? w.fitPanel()->fixedBox() : w.fitPanel()->constrainedBox();
            if (box->count() == 0) return QStringLiteral("frames: none to choose");
            const int i = pick(box->count());
            box->setCurrentIndex(i);
            emit box->activated(i);
            return QStringLiteral("choose frame %1").arg(box->currentText());
        }
        case 2:
        case 3: {
            const auto boxes = w.fitPanel()->findChildren<QDoubleSpinBox*>() + QList<QDoubleSpinBox*>{w.demonstrationsPanel()->minHold()};
            QDoubleSpinBox* box = boxes[pick(int(boxes.size()))];
            const double v = uniform(box->minimum(), std::min(box->maximum(), box->minimum() + 30));
            box->setValue(v);
            QTest::qWait(300);  // the re-fit waits for spin-box steps to end
            return QStringLiteral("threshold %1 = %2").arg(box->suffix()).arg(v);
        }
        case 4: w.startFit(); return QStringLiteral("fit");
        case 5: w.detectDemonstrations(); return QStringLiteral("detect");
        case 6:
        case 7:
        case 8: {
            auto skill = doc.skill();
            if (!skill || skill->constraints.empty()) return QStringLiteral("edit: no constraints");
            const int row = pick(int(skill->constraints.size()));
            const Constraint& c = skill->constraints[size_t(row)];
            const double k = c.type == ConstraintType::Angle ? 180 / M_PI : 1000;
            const double lo = c.min * k + uniform(-20, 20), hi = pick(4) ? c.max * k + uniform(-20, 20) : lo - 5;
            w.constraintPanel()->model()->setRange(row, lo, hi, pick(3) == 0);
            return QStringLiteral("edit constraint %1: %2..%3").arg(row).arg(lo).arg(hi);
        }
        case 9: {
            if (doc.takes().empty()) return QStringLiteral("timeline: no take");
            const size_t row = size_t(pick(int(doc.takes().front().recording->frameCount())));
            if (pick(2)) w.timeline()->addSegmentAt(row);
            else w.timeline()->removeSegmentAt(row);
            return QStringLiteral("timeline add/remove at %1").arg(row);
        }
        case 10: {
            TimelineWidget* t = w.timeline();
            if (doc.takes().empty() || doc.segments().empty() || t->width() < 50) return QStringLiteral("drag: nothing");
            const Recording& rec = *doc.takes().front().recording;
            const FrameRange& s = doc.segments()[size_t(pick(int(doc.segments().size())))];
            const auto r = rec.indexOfFrame(pick(2) ? s.first : s.last);
            if (!r) return QStringLiteral("drag: another take's");
            const QPoint at(int(t->xOfRow(*r)), 20);
            const int dx = pick(200) - 100;
            QTest::mousePress(t, Qt::LeftButton, {}, at);
            for (int step = 1; step <= 5; ++step) {
                QMouseEvent move(QEvent::MouseMove, at + QPoint(dx * step / 5, 0), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
                QApplication::sendEvent(t, &move);
            }
            QTest::mouseRelease(t, Qt::LeftButton, {}, at + QPoint(dx, 0));
            return QStringLiteral("drag a timeline edge by %1 px").arg(dx);
        }
        case 11: {
            DemonstrationsPanel* p = w.demonstrationsPanel();
            const int which = pick(3);
            if (which == 0 && p->table()->rowCount() > 0) {
                p->table()->selectRow(pick(p->table()->rowCount()));
                p->removeSelected();
                return QStringLiteral("remove a demonstration");
            }
            if (which == 1 && p->leftOutTable()->rowCount() > 0) {
                p->leftOutTable()->selectRow(pick(p->leftOutTable()->rowCount()));
                p->takeInSelected();
                return QStringLiteral("take in a hold");
            }
            const long a = pick(5000), b = a + pick(400) - 50;
            p->applyRanges(QStringLiteral("%1-%2").arg(a).arg(b));
            return QStringLiteral("type frames %1-%2").arg(a).arg(b);
        }
        case 12:
        case 13: {
            const int k = 1 + pick(4);
            for (int i = 0; i < k; ++i) doc.undoStack()->undo();
            return QStringLiteral("undo %1").arg(k);
        }
        case 14: {
            const int k = 1 + pick(3);
            for (int i = 0; i < k; ++i) doc.undoStack()->redo();
            return QStringLiteral("redo %1").arg(k);
        }
        case 15: {
            SceneView* v = w.sceneView();
            const QPoint a(pick(std::max(1, v->width())), pick(std::max(1, v->height())));
            const QPoint b = a + QPoint(pick(120) - 60, pick(120) - 60);
            const Qt::KeyboardModifiers mods = pick(4) == 0 ? Qt::ControlModifier : Qt::NoModifier;
            QTest::mousePress(v, Qt::LeftButton, mods, a);
            QMouseEvent move(QEvent::MouseMove, b, Qt::NoButton, Qt::LeftButton, mods);
            QApplication::sendEvent(v, &move);
            QTest::mouseRelease(v, Qt::LeftButton, mods, b);
            return QStringLiteral("drag in the view");
        }
        case 16: {
            RobotPanel* r = w.robotPanel();
            const int which = pick(6);
            if (which == 4) {
                w.suggestPlacement();  // runs on while the monkey goes on
                return QStringLiteral("suggest placement");
            }
            if (which == 5) {
                const int i = pick(r->compareBox()->count());
                w.compareWith(i);
                return QStringLiteral("compare with %1").arg(i);
            }
            if (which == 0) {
                const int i = 1 + pick(std::max(1, r->robotBox()->count() - 2));  // not "No robot" nor "Load URDF…"
                r->chooseRobot(i);
                return QStringLiteral("robot %1").arg(i);
            }
            if (which == 1) {
                r->solve();
                return QStringLiteral("solve");
            }
            if (which == 2) {
                r->addObstacle();
                return QStringLiteral("obstacle");
            }
            const auto boxes = r->findChildren<QDoubleSpinBox*>();
            if (!boxes.isEmpty() && boxes.front()->isEnabled()) boxes[pick(int(boxes.size()))]->setValue(uniform(-90, 90));
            return QStringLiteral("tool");
        }
        case 17:
        case 18: {
            // A menu action (Quit aside): its dialogs are answered by the closer.
            QList<QAction*> actions;
            for (QAction* a : w.menuBar()->actions())
                if (a->menu())
                    for (QAction* b : a->menu()->actions())
                        if (!b->menu() && !b->isSeparator() && b->isEnabled() && b->shortcut() != QKeySequence::Quit) actions << b;
            if (actions.isEmpty()) return QStringLiteral("menu: none");
            QAction* a = actions[pick(int(actions.size()))];
            a->trigger();
            return QStringLiteral("menu %1").arg(a->text());
        }
        default: {
            // The wheel over a spin box that has no focus changes nothing.
            const auto boxes = w.findChildren<QAbstractSpinBox*>();
            if (boxes.isEmpty()) return QStringLiteral("wheel: no spin box");
            QAbstractSpinBox* box = boxes[pick(int(boxes.size()))];
            const QPoint at = box->rect().center();
            QWheelEvent e(at, box->mapToGlobal(at), QPoint(), QPoint(0, pick(2) ? 120 : -120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
            QApplication::sendEvent(box, &e);
            return QStringLiteral("wheel over a spin box");
        }
        }
    }
};

} // namespace

int main(int argc, char** argv)
{
    QStandardPaths::setTestModeEnabled(true);
    setEditorAttributes();
    QApplication app(argc, argv);
    // Settings and autosave of its own: what the monkey toggles (View > Show, the layout) and autosaves
    // must not reach the suites running beside it.
    QCoreApplication::setApplicationName(QStringLiteral("nullspace-studio-monkey"));
    unsigned seed = 1;
    int actions = 200;
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::string(argv[i]) == "--seed") seed = unsigned(std::stoul(argv[i + 1]));
        if (std::string(argv[i]) == "--actions") actions = std::stoi(argv[i + 1]);
    }
    QTemporaryDir dir;
    Monkey monkey(seed, QStringLiteral(NSS_DEMOS), QStringLiteral(NSS_OBJECTS), dir.path());
    const QString broke = monkey.run(actions);
    if (!broke.isEmpty()) {
        std::fprintf(stderr, "monkey: %s\n", qPrintable(broke));
        return 1;
    }
    std::printf("monkey: seed %u, %d actions, invariants held\n", seed, actions);
    return 0;
}
