#pragma once
// main() for the editor's QtTest suites: the application attributes the editor sets before
// QApplication exists (shared GL contexts, GL 2.1 format), and settings kept out of the user's own.
#include "window/editor_app.h"

#include <QApplication>
#include <QStandardPaths>
#include <QtTest>

#define NSS_GUI_TEST_MAIN(TestClass)                                                                                  \
    int main(int argc, char** argv)                                                                                   \
    {                                                                                                                 \
        QStandardPaths::setTestModeEnabled(true);                                                                     \
        nss::gui::setEditorAttributes();                                                                              \
        QApplication app(argc, argv);                                                                                 \
        TestClass test;                                                                                               \
        return QTest::qExec(&test, argc, argv);                                                                       \
    }
