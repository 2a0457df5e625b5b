// The Qt3D view in a real window (run under Xvfb with Mesa's software OpenGL): the frame it
// draws holds the towers, the cables in their tension colour and the cabin where the camera's
// matrices project them, sky where there is nothing; a new state moves the cabin without
// rebuilding the scene. The captures are kept in the build tree (test-artefacts/).
#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QWidget>
#include <cmath>

#include "SceneTestSupport.hpp"
#include "ui/scene/Qt3DSceneView.hpp"

namespace m3::ui {
namespace {

int colourDistance(QRgb a, const QColor& b) {
    return std::abs(qRed(a) - b.red()) + std::abs(qGreen(a) - b.green()) +
           std::abs(qBlue(a) - b.blue());
}

struct Hit {
    bool inFrame = false;
    int best = 1 << 30;  ///< smallest distance to the wanted colour in the neighbourhood
    int farthestFromSky = 0;
};

Hit look(const QImage& image, const std::optional<QPointF>& at, const QColor& wanted,
         int radius = 3) {
    Hit hit;
    if (!at) return hit;
    const int cx = static_cast<int>(std::lround(at->x() * image.width()));
    const int cy = static_cast<int>(std::lround(at->y() * image.height()));
    if (cx < 0 || cy < 0 || cx >= image.width() || cy >= image.height()) return hit;
    hit.inFrame = true;
    for (int y = cy - radius; y <= cy + radius; ++y)
        for (int x = cx - radius; x <= cx + radius; ++x) {
            if (x < 0 || y < 0 || x >= image.width() || y >= image.height()) continue;
            const QRgb p = image.pixel(x, y);
            hit.best = std::min(hit.best, colourDistance(p, wanted));
            hit.farthestFromSky =
                std::max(hit.farthestFromSky, colourDistance(p, Qt3DSceneView::backgroundColor()));
        }
    return hit;
}

QImage capture(SceneView& view) {
    QImage image;
    bool done = false;
    // Let the new state reach the renderer, then take the next frame.
    test::waitFor([] { return false; }, 400);
    view.grabFrame([&](const QImage& frame) {
        image = frame.convertToFormat(QImage::Format_RGB32);
        done = true;
    });
    EXPECT_TRUE(test::waitFor([&] { return done; }, 20000)) << "no frame captured";
    return image;
}

class SceneViewRender : public ::testing::Test {
  protected:
    void SetUp() override {
        view = createSceneView(nullptr);
        ASSERT_TRUE(view->rendersScene())
            << "no OpenGL here: " << view->unavailableReason().toStdString();
        q3d = dynamic_cast<Qt3DSceneView*>(view.get());
        ASSERT_NE(q3d, nullptr);
        view->widget()->resize(1280, 800);
        view->widget()->show();
    }
    Config config = test::fiftyMetre();
    std::unique_ptr<SceneView> view;
    Qt3DSceneView* q3d = nullptr;
};

TEST_F(SceneViewRender, OverviewDrawsTowersCablesAndCabinWhereTheCameraProjectsThem) {
    const FeedTarget zenith = feedTargetAt(config.reflector, zenithFocalPoint(config.reflector));
    const SceneState state = test::sceneAt(config, zenith);
    view->setCameraPreset(CameraPreset::Overview);
    view->show(state);
    ASSERT_TRUE(test::waitFor([&] { return q3d->frameCount() > 5; }, 20000))
        << "Qt3D draws no frames";
    const QImage image = capture(*view);
    ASSERT_FALSE(image.isNull());
    image.save(QStringLiteral(M3_ARTEFACT_DIR "/scene_overview.png"));
    EXPECT_EQ(image.width(), view->widget()->width());

    for (int i = 0; i < kCableCount; ++i) {
        SCOPED_TRACE("tower " + std::to_string(i));
        const Hit top = look(image, q3d->project(state.towerTopsM[i]), QColor(0x9a, 0xa5, 0xb1));
        ASSERT_TRUE(top.inFrame);
        EXPECT_GT(top.farthestFromSky, 90) << "nothing drawn at the tower top";
        EXPECT_LT(top.best, 150) << "no steel-grey tower there";
    }
    for (int i = 0; i < kCableCount; ++i) {
        SCOPED_TRACE("cable " + std::to_string(i));
        const SceneCable& c = state.cables[i];
        const QColor colour = tensionColor(c.tensionN, c.minTensionN, c.maxTensionN);
        const Hit mid = look(image, q3d->project(c.points[c.points.size() / 2]), colour);
        ASSERT_TRUE(mid.inFrame);
        EXPECT_LT(mid.best, 120) << "no cable of its tension colour at its midpoint";
    }
    const Hit cabin =
        look(image, q3d->project(state.cabin * Vec3(0.0, 0.0, 0.25)), QColor(0xd8, 0xdc, 0xe2), 2);
    ASSERT_TRUE(cabin.inFrame);
    EXPECT_GT(cabin.farthestFromSky, 200) << "no cabin at its pose";

    // Far behind the dish, beyond the ground, at 80 % of the towers' height: sky, exactly the
    // background.
    const double r = 0.5 * config.towers.circleDiameterM;
    const auto sky = q3d->project(Vec3(-1.8 * r, 2.7 * r, 0.8 * config.towers.heightM));
    const Hit skyHit = look(image, sky, Qt3DSceneView::backgroundColor(), 4);
    ASSERT_TRUE(skyHit.inFrame);
    EXPECT_LE(skyHit.farthestFromSky, 3);
    // ... and the image's top corners too.
    EXPECT_LE(colourDistance(image.pixel(5, 5), Qt3DSceneView::backgroundColor()), 3);
    EXPECT_LE(colourDistance(image.pixel(image.width() - 6, 5), Qt3DSceneView::backgroundColor()),
              3);
}

TEST_F(SceneViewRender, ANewStateMovesTheCabinInPlace) {
    const FeedTarget zenith = feedTargetAt(config.reflector, zenithFocalPoint(config.reflector));
    view->setCameraPreset(CameraPreset::Overview);
    view->show(test::sceneAt(config, zenith));
    ASSERT_TRUE(test::waitFor([&] { return q3d->frameCount() > 5; }, 20000));
    const qsizetype nodes = q3d->nodeCount();
    // A feed 8 m off the axis on the focal surface (a real target of the planner).
    const Vec3 off = zenithFocalPoint(config.reflector);
    const Vec3 dir = (Vec3(8.0, -6.0, 0.0) + off - config.reflector.centreM).normalized();
    const FeedTarget far = feedTargetAt(
        config.reflector, config.reflector.centreM + config.reflector.focalRadiusM() * dir);
    const SceneState moved = test::sceneAt(config, far);
    ASSERT_GT((moved.cabin.translation() - Vec3(0, 0, off.z())).head<2>().norm(), 5.0);
    view->show(moved);
    EXPECT_EQ(q3d->nodeCount(), nodes) << "show() rebuilt the scene";
    const QImage image = capture(*view);
    ASSERT_FALSE(image.isNull());
    image.save(QStringLiteral(M3_ARTEFACT_DIR "/scene_overview_moved.png"));
    const Hit cabin =
        look(image, q3d->project(moved.cabin * Vec3(0.0, 0.0, 0.25)), QColor(0xd8, 0xdc, 0xe2), 2);
    ASSERT_TRUE(cabin.inFrame);
    EXPECT_GT(cabin.farthestFromSky, 200) << "the cabin did not move to its new pose";
    // Where it was, now (the reflector and its wire behind) no bright cabin.
    const Hit old =
        look(image, q3d->project(Vec3(0.0, 0.0, off.z() + 0.3)), QColor(0xd8, 0xdc, 0xe2), 1);
    EXPECT_GT(old.best, 150) << "a cabin is still drawn at the old pose";
}

TEST_F(SceneViewRender, CabinCloseUpShowsTheLegsAndThePlatform) {
    const FeedTarget zenith = feedTargetAt(config.reflector, zenithFocalPoint(config.reflector));
    const SceneState state = test::sceneAt(config, zenith);
    view->show(state);
    view->setCameraPreset(CameraPreset::CabinCloseUp);
    ASSERT_TRUE(test::waitFor([&] { return q3d->frameCount() > 5; }, 20000));
    const QImage image = capture(*view);
    ASSERT_FALSE(image.isNull());
    image.save(QStringLiteral(M3_ARTEFACT_DIR "/scene_cabin.png"));
    const SceneStewart& st = state.stewart;
    int legsSeen = 0;
    for (int i = 0; i < kLegCount; ++i) {
        const Vec3 mid = 0.5 * (st.baseJointsM[i] + st.platformJointsM[i]);
        const Hit leg = look(image, q3d->project(mid), QColor(0xf0, 0x9a, 0x3e), 3);
        if (leg.inFrame && leg.best < 120) ++legsSeen;
    }
    EXPECT_GE(legsSeen, 4) << "legs hidden or not drawn";  // some may sit behind the others
    const Hit platform =
        look(image, q3d->project(st.platform.translation()), QColor(0xb8, 0xc4, 0xd0), 4);
    EXPECT_TRUE(platform.inFrame);
    EXPECT_GT(platform.farthestFromSky, 100);
}

TEST_F(SceneViewRender, ThePlantsTruthIsDrawnApartAsDashes) {
    const FeedTarget zenith = feedTargetAt(config.reflector, zenithFocalPoint(config.reflector));
    const CabinStart start = planCabinStart(config, zenith);
    SceneInput input;
    input.cabinPose = start.cabinPose;
    input.cableLengthsM = start.lengthsM;
    // The plant's cabin 0.4 m off the controller's belief, on the plant's own lengths.
    TruthInput truth{CableRobotModel::fromConfig(config), start.cabinPose, start.lengthsM,
                     std::nullopt};
    truth.cabinPose[0] += 0.4;
    const SceneState state = SceneBuilder(config).build(input, &truth);
    ASSERT_TRUE(state.truthCables.has_value());
    view->show(state);
    view->setCameraPreset(CameraPreset::CabinCloseUp);
    ASSERT_TRUE(test::waitFor([&] { return q3d->frameCount() > 5; }, 20000));
    const QImage image = capture(*view);
    ASSERT_FALSE(image.isNull());
    image.save(QStringLiteral(M3_ARTEFACT_DIR "/scene_truth.png"));
    int dashes = 0, gaps = 0, inFrame = 0;
    for (int i = 0; i < kCableCount; ++i) {
        const Polyline& p = (*state.truthCables)[i].points;
        // Dash: the segment from point 0 to 1; gap: from point 1 to 2 (every other segment).
        const Hit dash =
            look(image, q3d->project(0.25 * p[0] + 0.75 * p[1]), QColor(0xc0, 0x9c, 0xff), 2);
        const Hit gap = look(image, q3d->project(0.5 * (p[1] + p[2])), QColor(0xc0, 0x9c, 0xff), 1);
        if (!dash.inFrame || !gap.inFrame) continue;
        ++inFrame;
        if (dash.best < 60) ++dashes;
        if (gap.best > 120) ++gaps;
    }
    // Some dashes lie behind the cabin's dome from this camera.
    ASSERT_GE(inFrame, 4);
    EXPECT_GE(dashes, 3) << "truth cables not drawn";
    EXPECT_GE(gaps, inFrame - 1) << "truth cables not dashed";
}

}  // namespace
}  // namespace m3::ui
