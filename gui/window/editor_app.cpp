#include "window/editor_app.h"

#include "window/main_window.h"

#include <QApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTranslator>

// The editor's resources live in a static library: register them explicitly.
static void initResources()
{
    Q_INIT_RESOURCE(editor);
    Q_INIT_RESOURCE(i18n);
}

namespace nss::gui {

void setEditorAttributes()
{
    initResources();
    QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
    QCoreApplication::setAttribute(Qt::AA_EnableHighDpiScaling);
    QCoreApplication::setAttribute(Qt::AA_UseHighDpiPixmaps);
    QCoreApplication::setOrganizationName(QStringLiteral("Nullspace Studio"));
    QCoreApplication::setOrganizationDomain(QStringLiteral("nullspace-studio.org"));
    QCoreApplication::setApplicationName(QStringLiteral("nullspace-studio"));
    QSurfaceFormat format;
    format.setVersion(2, 1);
    format.setProfile(QSurfaceFormat::CompatibilityProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    format.setSamples(4);
    QSurfaceFormat::setDefaultFormat(format);
}

std::vector<QTranslator*> installTranslations(const QLocale& locale)
{
    std::vector<QTranslator*> installed;
    auto* ours = new QTranslator(qApp);
    // A language we have no catalogue for (or the C locale) gets the English plural forms ("1 marker").
    if (ours->load(locale, QStringLiteral("nullspace-studio"), QStringLiteral("_"), QStringLiteral(":/i18n")) ||
        ours->load(QStringLiteral("nullspace-studio_en"), QStringLiteral(":/i18n")))
        QCoreApplication::installTranslator(ours), installed.push_back(ours);
    auto* qt = new QTranslator(qApp);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::location(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt), installed.push_back(qt);
    return installed;
}

void installTranslations()
{
    const QString chosen = QSettings().value(QStringLiteral("language")).toString();
    installTranslations(chosen.isEmpty() ? QLocale::system() : QLocale(chosen));
}

int runEditor(int argc, char** argv)
{
    setEditorAttributes();
    QApplication app(argc, argv);
    QApplication::setApplicationDisplayName(QStringLiteral("Nullspace Studio"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/nullspace-studio.svg")));
    installTranslations();
    MainWindow window;
    window.show();
    window.offerRecovery();
    for (int i = 1; i < argc; ++i) window.openFile(QString::fromLocal8Bit(argv[i]));
    return app.exec();
}

} // namespace nss::gui
