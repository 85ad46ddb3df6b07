#pragma once

#include <QLocale>
#include <QTranslator>

#include <vector>
// Starting the editor: the application attributes OSG needs (shared GL contexts, HiDPI, a GL 2.1
// compatibility format) set before QApplication exists, the translation for the chosen language,
// the main window, files from the command line, and recovery of an autosave.

namespace nss::gui {

void setEditorAttributes();           // before QApplication
void installTranslations();           // after QApplication: the preference, else the system locale
// Ours and Qt's own catalogues (qtbase, from Debian's qttranslations5-l10n: standard buttons, file
// dialogs) for a locale; returns those installed (owned by the application).
std::vector<QTranslator*> installTranslations(const QLocale& locale);
int runEditor(int argc, char** argv); // files in argv[1..] are opened

} // namespace nss::gui
