#include "ui/gui_main.h"

#include "ui/app_settings.h"
#include "ui/main_window.h"

#include "core/util/file_io.h"

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QPixmap>
#include <QTimer>
#include <QTranslator>

#include <cstdio>
#include <cstdlib>

static void initResources() { Q_INIT_RESOURCE(splinepost_translations); }

namespace sp::ui {

void initUiResources() { initResources(); }

void installTranslators(const char* code)
{
    initResources();
    const QLocale locale = (code == nullptr || *code == '\0') ? QLocale::system() : QLocale(QString::fromLatin1(code));
    auto* qt = new QTranslator(qApp);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::location(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt);
    // The installed .qm files first (a translation updated without a rebuild), else the ones
    // compiled in.
    auto* own = new QTranslator(qApp);
    const QString installed = QCoreApplication::applicationDirPath() + QStringLiteral("/../share/splinepost/translations");
    if (own->load(locale, QStringLiteral("splinepost"), QStringLiteral("_"), installed) ||
        own->load(locale, QStringLiteral("splinepost"), QStringLiteral("_"), QStringLiteral(":/translations")))
        QCoreApplication::installTranslator(own);
}

int runGui(int& argc, char** argv)
{
    const bool display = std::getenv("DISPLAY") != nullptr || std::getenv("WAYLAND_DISPLAY") != nullptr ||
                         std::getenv("QT_QPA_PLATFORM") != nullptr;
    if (!display) {
        std::fprintf(stderr, "splinepost: no display (DISPLAY and WAYLAND_DISPLAY are not set), so the window "
                             "cannot open; run 'splinepost --cli INPUT -o OUTPUT' for the batch command, or "
                             "start the window under xvfb-run\n");
        return 64;
    }
    QApplication::setAttribute(Qt::AA_EnableHighDpiScaling);
    QApplication::setAttribute(Qt::AA_UseHighDpiPixmaps);
    QApplication app(argc, argv);
    util::removeTemporariesOnSignals();
    QApplication::setApplicationName(QStringLiteral("splinepost"));
    QApplication::setApplicationDisplayName(QStringLiteral("SplinePost"));
    QApplication::setOrganizationName(QStringLiteral("SplinePost"));
    QApplication::setApplicationVersion(QStringLiteral(SPLINEPOST_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("splinepost"));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("SplinePost desktop application (splinepost --cli --help for the batch command)"));
    parser.addHelpOption();
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QStringLiteral("Open FILE (or the sample), fit and plan it, save a picture of the window to OUT.png and exit."),
                                        QStringLiteral("OUT.png"));
    const QCommandLineOption lang(QStringLiteral("lang"), QStringLiteral("Interface language: en, de, zh_CN."),
                                  QStringLiteral("CODE"));
    const QCommandLineOption selectLine(QStringLiteral("select-line"),
                                        QStringLiteral("With --screenshot: select program line N first (the plots centre on it)."),
                                        QStringLiteral("N"));
    const QCommandLineOption colour(QStringLiteral("colour"),
                                    QStringLiteral("With --screenshot: colour the fitted path by speed, element or deviation."),
                                    QStringLiteral("MODE"));
    parser.addOption(screenshot);
    parser.addOption(selectLine);
    parser.addOption(colour);
    parser.addOption(lang);
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Program or mesh to open."));
    parser.process(app);

    const AppSettings settings;
    const QString code = parser.isSet(lang) ? parser.value(lang) : settings.language();
    if (code != QLatin1String("en"))
        installTranslators(code.toLatin1().constData());

    const bool firstStart = settings.firstStart();
    MainWindow window;
    window.show();
    const QStringList files = parser.positionalArguments();
    QString file = files.isEmpty() ? QString() : files.front();
    if (file.isEmpty() && (firstStart || parser.isSet(screenshot)))
        file = MainWindow::samplePath();

    if (parser.isSet(screenshot)) {
        const QString out = parser.value(screenshot);
        int code = 0;
        if (parser.isSet(colour)) {
            const QString mode = parser.value(colour);
            const char* name = mode == QLatin1String("element") ? "colourByElement"
                               : mode == QLatin1String("deviation") ? "colourByDeviation" : "colourBySpeed";
            if (auto* a = window.findChild<QAction*>(QLatin1String(name)))
                a->trigger();
        }
        QObject::connect(&window, &MainWindow::runFinished, &app, [&]() {
            if (parser.isSet(selectLine))
                window.selectLine(parser.value(selectLine).toInt());
        });
        // The picture once the original program is planned too (its numbers and speed shown).
        QObject::connect(&window, &MainWindow::originalPlanned, &app, [&]() {
            QTimer::singleShot(500, &app, [&]() {
                const QPixmap shot = window.grab();
                if (shot.isNull() || !shot.save(out, "PNG")) {
                    std::fprintf(stderr, "splinepost: cannot write %s\n", qPrintable(out));
                    code = 73;
                }
                app.quit();
            });
        });
        QObject::connect(&window, &MainWindow::runFailed, &app, [&](const QString& reason) {
            std::fprintf(stderr, "%ssplinepost: %s could not be processed\n", qPrintable(reason), qPrintable(file));
            code = 65;
            app.quit();
        });
        window.resize(1400, 900);
        window.openFile(file);
        const int rc = app.exec();
        return code != 0 ? code : rc;
    }
    if (!file.isEmpty())
        window.openFile(file);
    return app.exec();
}

} // namespace sp::ui
