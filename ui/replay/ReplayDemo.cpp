// m3-replay-demo: the replay page alone on a recorded run, until the console takes it in.
//   m3-replay-demo [RECORD] [--at S] [--screenshot FILE.png] [--scene-screenshot FILE.png]
//                  [--after S]
// RECORD is a run.sqlite (e.g. from `m3ctl simulate --out DIR`); without it, Open… asks.
// --at scrubs to S seconds after the record's start; the screenshots save the page and the
// 3D view's frame after --after seconds and exit.
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <cstdio>

#include "ui/replay/ReplayPage.hpp"
#include "ui/scene/SceneView.hpp"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("m3-replay-demo"));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Replay a recorded run of the feed support."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("record"), QStringLiteral("run.sqlite to open."));
    QCommandLineOption atOption(QStringLiteral("at"),
                                QStringLiteral("Seconds after the record's start to show."),
                                QStringLiteral("S"), QStringLiteral("0"));
    QCommandLineOption shotOption(QStringLiteral("screenshot"),
                                  QStringLiteral("Save the page and exit."),
                                  QStringLiteral("FILE.png"));
    QCommandLineOption sceneShotOption(QStringLiteral("scene-screenshot"),
                                       QStringLiteral("Save the 3D view's frame and exit."),
                                       QStringLiteral("FILE.png"));
    QCommandLineOption afterOption(QStringLiteral("after"),
                                   QStringLiteral("Seconds before the screenshots."),
                                   QStringLiteral("S"), QStringLiteral("2"));
    parser.addOptions({atOption, shotOption, sceneShotOption, afterOption});
    parser.process(app);

    m3::ui::ReplayPage page;
    page.setWindowTitle(QStringLiteral("M3 feed support — replay"));
    page.resize(1400, 950);
    const QStringList records = parser.positionalArguments();
    if (!records.isEmpty()) {
        if (!page.openRun(records.front())) {
            std::fprintf(stderr, "m3-replay-demo: %s\n", qPrintable(page.lastError()));
            if (parser.isSet(shotOption) || parser.isSet(sceneShotOption)) return 4;
        } else {
            page.setTimeS(page.run()->startS() + parser.value(atOption).toDouble());
        }
    }
    page.show();

    const QString pageShot = parser.value(shotOption);
    const QString sceneShot = parser.value(sceneShotOption);
    if (!pageShot.isEmpty() || !sceneShot.isEmpty()) {
        const int ms = static_cast<int>(parser.value(afterOption).toDouble() * 1000);
        QTimer::singleShot(ms, &app, [&]() {
            if (!pageShot.isEmpty() && !page.grab().save(pageShot)) {
                std::fprintf(stderr, "m3-replay-demo: could not save %s\n", qPrintable(pageShot));
                app.exit(1);
                return;
            }
            if (sceneShot.isEmpty()) {
                app.exit(0);
                return;
            }
            page.sceneView()->grabFrame([&](const QImage& image) {
                const bool saved = !image.isNull() && image.save(sceneShot);
                if (!saved)
                    std::fprintf(stderr, "m3-replay-demo: could not save %s\n",
                                 qPrintable(sceneShot));
                app.exit(saved ? 0 : 1);
            });
        });
    }
    return app.exec();
}
