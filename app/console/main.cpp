// m3-console: the operator console on the simulated machine (the embedded default).
//   m3-console [--config FILE] [--utc ISO8601] [--seed N] [--data DIR] [--theme dark|light]
//              [--language system|en|zh_CN]
//              [--screenshot FILE.png --after SECONDS [--page NAME]]
// Exit codes: 0, 2 bad arguments, 3 configuration refused, 5 no display, 6 screenshot failed.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QGuiApplication>
#include <QImage>
#include <QLibraryInfo>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>
#include <QTranslator>
#include <cstdio>
#include <exception>

#include "app/console/Console.hpp"
#include "core/sky/UtcTime.hpp"
#include "ui/console/Theme.hpp"

namespace {

/// The console's own translation for the settings' language (or the locale's).
void installTranslation(QApplication& app, const QString& language) {
    const QString name = language.isEmpty() || language == QLatin1String("system")
                             ? QLocale::system().name()
                             : language;
    auto* translator = new QTranslator(&app);
    if (translator->load(QStringLiteral("m3_console_") + name, QStringLiteral(":/i18n")))
        QApplication::installTranslator(translator);
    QLocale::setDefault(QLocale(name));
}

}  // namespace

int main(int argc, char** argv) {
    const bool haveDisplay = !qEnvironmentVariableIsEmpty("DISPLAY") ||
                             !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") ||
                             !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
    if (!haveDisplay) {
        std::fprintf(stderr, "m3-console: no display (DISPLAY and WAYLAND_DISPLAY unset)\n");
        return 5;
    }
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("m3"));
    QApplication::setApplicationName(QStringLiteral("m3-console"));
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("The M3 feed support's operator console (simulated devices)."));
    parser.addHelpOption();
    const QCommandLineOption config(QStringLiteral("config"),
                                    QStringLiteral("Configuration file (default: the 50 m model)."),
                                    QStringLiteral("FILE"));
    const QCommandLineOption utc(QStringLiteral("utc"),
                                 QStringLiteral("Simulated UTC at start (ISO 8601 with zone)."),
                                 QStringLiteral("ISO8601"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Simulated plant seed."),
                                  QStringLiteral("N"), QStringLiteral("1"));
    const QCommandLineOption data(QStringLiteral("data"),
                                  QStringLiteral("Folder for the queue and the event log."),
                                  QStringLiteral("DIR"));
    const QCommandLineOption theme(QStringLiteral("theme"), QStringLiteral("dark or light."),
                                   QStringLiteral("NAME"));
    const QCommandLineOption language(
        QStringLiteral("language"), QStringLiteral("system, en or zh_CN."), QStringLiteral("NAME"));
    const QCommandLineOption shot(QStringLiteral("screenshot"),
                                  QStringLiteral("Save a screenshot of the window and exit."),
                                  QStringLiteral("FILE.png"));
    const QCommandLineOption after(QStringLiteral("after"),
                                   QStringLiteral("Seconds to run before the screenshot."),
                                   QStringLiteral("SECONDS"), QStringLiteral("5"));
    const QCommandLineOption page(QStringLiteral("page"), QStringLiteral("Page to show."),
                                  QStringLiteral("NAME"));
    parser.addOptions({config, utc, seed, data, theme, language, shot, after, page});
    parser.process(app);

    QSettings settings;
    const QString languageName = parser.isSet(language)
                                     ? parser.value(language)
                                     : settings.value(QStringLiteral("language")).toString();
    installTranslation(app, languageName);
    const QString themeText =
        parser.isSet(theme)
            ? parser.value(theme)
            : settings.value(QStringLiteral("theme"), QStringLiteral("dark")).toString();
    m3::ui::applyTheme(app, m3::ui::parseTheme(themeText));

    m3::app::ConsoleOptions options;
    options.configPath = parser.value(config).toStdString();
    if (parser.isSet(utc)) {
        double t = 0.0;
        std::string error;
        if (!m3::sky::parseIso8601(parser.value(utc).toStdString(), t, error)) {
            std::fprintf(stderr, "m3-console: --utc: %s\n", error.c_str());
            return 2;
        }
        options.utcUnixS = t;
    }
    bool seedOk = false;
    options.seed = parser.value(seed).toULongLong(&seedOk);
    if (!seedOk) {
        std::fprintf(stderr, "m3-console: --seed: not a whole number: %s\n",
                     qPrintable(parser.value(seed)));
        return 2;
    }
    options.dataDir =
        (parser.isSet(data) ? parser.value(data)
                            : QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
            .toStdString();
    bool afterOk = false;
    const double afterS = parser.value(after).toDouble(&afterOk);
    if (parser.isSet(shot) && (!afterOk || !(afterS >= 0.0) || afterS > 3600.0)) {
        std::fprintf(stderr, "m3-console: --after: seconds in [0, 3600], got %s\n",
                     qPrintable(parser.value(after)));
        return 2;
    }

    std::unique_ptr<m3::app::Console> console;
    try {
        console = std::make_unique<m3::app::Console>(options);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "m3-console: %s\n", e.what());
        return 3;
    }
    m3::ui::MainWindow& window = console->window();
    const QString pageName = parser.isSet(page)
                                 ? parser.value(page)
                                 : settings.value(QStringLiteral("window/page")).toString();
    if (!pageName.isEmpty() && !window.showPage(pageName) && parser.isSet(page)) {
        std::fprintf(stderr, "m3-console: --page: no page %s (pages: %s)\n", qPrintable(pageName),
                     qPrintable(window.pageKeys().join(QStringLiteral(", "))));
        return 2;
    }
    window.show();

    int exitCode = 0;
    if (parser.isSet(shot)) {
        const QString file = parser.value(shot);
        QTimer::singleShot(static_cast<int>(afterS * 1000.0), &window, [&] {
            window.grabWindow([&](const QImage& image) {
                if (image.isNull() || !image.save(file)) {
                    std::fprintf(stderr, "m3-console: could not save the screenshot to %s\n",
                                 qPrintable(file));
                    exitCode = 6;
                } else {
                    std::printf("%s\n", qPrintable(file));
                }
                QApplication::quit();
            });
        });
    }
    const int rc = QApplication::exec();
    console.reset();
    return exitCode != 0 ? exitCode : rc;
}
