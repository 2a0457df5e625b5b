// The whole console in a real window under Xvfb with Mesa's software OpenGL (DESIGN §5, §7):
// the window's screenshot includes the 3D view (composited from its last frame: a plain grab
// leaves a native OpenGL surface blank), saved as a test artefact for people to look at.
#include <gtest/gtest.h>

#include <QImage>
#include <QWidget>
#include <set>

#include "tests/ui/ConsoleTestSupport.hpp"
#include "ui/console/OperatePage.hpp"

namespace m3::ui {
namespace {

int countNear(const QImage& image, const QRect& area, QColor colour, int tolerance) {
    int n = 0;
    for (int y = area.top(); y <= area.bottom(); ++y)
        for (int x = area.left(); x <= area.right(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - colour.red()) <= tolerance &&
                std::abs(c.green() - colour.green()) <= tolerance &&
                std::abs(c.blue() - colour.blue()) <= tolerance)
                ++n;
        }
    return n;
}

TEST(ConsoleScreenshot, TheWholeWindowWithThe3DViewDrawn) {
    auto console = test::makeConsole("screenshot");
    MainWindow& w = console->window();
    ASSERT_TRUE(w.operatePage().sceneView().rendersScene())
        << w.operatePage().sceneView().unavailableReason().toStdString();
    ASSERT_TRUE(test::waitUntil([&] { return console->client().haveSnapshot(); }, 5.0));
    QTest::qWait(2500);  // a few scene builds and frames
    QImage shot;
    w.grabWindow([&](const QImage& image) { shot = image; });
    ASSERT_TRUE(test::waitUntil([&] { return !shot.isNull(); }, 10.0));
    ASSERT_TRUE(shot.save(QStringLiteral(M3_ARTEFACT_DIR "/console-operate.png")));
    EXPECT_EQ(shot.size(), w.size());

    // STOP is drawn in its red; the SIMULATION banner in its amber.
    auto* stop = test::find(w, "stopButton");
    const QRect stopRect(stop->mapTo(&w, QPoint(0, 0)), stop->size());
    EXPECT_GT(countNear(shot, stopRect, QColor(0xc8, 0x14, 0x14), 24),
              stopRect.width() * stopRect.height() / 3);
    auto* banner = test::find<QWidget>(w, "simulationBanner");
    const QRect bannerRect(banner->mapTo(&w, QPoint(0, 0)), banner->size());
    EXPECT_GT(countNear(shot, bannerRect, QColor(0xe0, 0xa0, 0x00), 16),
              bannerRect.width() * bannerRect.height() / 2);

    // The 3D view's area holds the scene, not a blank surface: against its background colour
    // (taken at the top-left corner, sky), a good share of the pixels is something drawn.
    QWidget* scene = w.operatePage().sceneWidget();
    const QRect sceneRect(scene->mapTo(&w, QPoint(0, 0)), scene->size());
    const QColor background = shot.pixelColor(sceneRect.topLeft() + QPoint(2, 2));
    const int area = sceneRect.width() * sceneRect.height();
    const int backgroundPixels = countNear(shot, sceneRect, background, 6);
    EXPECT_LT(backgroundPixels, area * 85 / 100) << "the 3D view looks blank";
    std::set<QRgb> colours;
    for (int y = sceneRect.top(); y < sceneRect.bottom(); y += 3)
        for (int x = sceneRect.left(); x < sceneRect.right(); x += 3)
            colours.insert(shot.pixel(x, y));
    EXPECT_GT(colours.size(), 200u) << "too few colours for towers, cables, dish and cabin";
}

}  // namespace
}  // namespace m3::ui
