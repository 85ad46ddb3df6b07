#pragma once
// Starting the editor: the application attributes OSG needs (shared GL contexts, HiDPI, a GL 2.1
// compatibility format) set before QApplication exists, the translation for the chosen language,
// the main window, files from the command line, and recovery of an autosave.

namespace nss::gui {

void setEditorAttributes();           // before QApplication
void installTranslations();           // after QApplication: the preference, else the system locale
int runEditor(int argc, char** argv); // files in argv[1..] are opened

} // namespace nss::gui
