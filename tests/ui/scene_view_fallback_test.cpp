// Without OpenGL (QT_QPA_PLATFORM=offscreen, DESIGN §5: Qt3D would crash there) the view is a
// message in place of the 3D scene, and updating it does not crash. Also the tension colours.
#include <gtest/gtest.h>

#include <QApplication>
#include <QLabel>

#include "SceneTestSupport.hpp"
#include "ui/scene/Qt3DSceneView.hpp"
#include "ui/scene/SceneView.hpp"

namespace m3::ui {
namespace {

TEST(SceneViewFallback, OffscreenHasNoOpenGlAndGetsTheMessage) {
    ASSERT_EQ(QGuiApplication::platformName(), QStringLiteral("offscreen"));
    QString reason;
    EXPECT_FALSE(openGlAvailable(&reason));
    EXPECT_FALSE(reason.isEmpty());
    std::unique_ptr<SceneView> view = createSceneView(nullptr);
    ASSERT_NE(view, nullptr);
    EXPECT_FALSE(view->rendersScene());
    EXPECT_EQ(view->unavailableReason(), reason);
    auto* label = qobject_cast<QLabel*>(view->widget());
    ASSERT_NE(label, nullptr);
    EXPECT_TRUE(label->text().contains(QStringLiteral("3D view unavailable")));
    EXPECT_TRUE(label->text().contains(reason.toHtmlEscaped()));

    const Config config = test::fiftyMetre();
    const SceneState state =
        test::sceneAt(config, feedTargetAt(config.reflector, zenithFocalPoint(config.reflector)));
    view->show(state);
    view->setCameraPreset(CameraPreset::FromBelow);
    label->resize(640, 400);
    label->show();
    EXPECT_TRUE(label->text().contains(QString::number(state.cabin.translation().z(), 'f', 3)));
    QImage image;
    view->grabFrame([&](const QImage& frame) { image = frame; });
    EXPECT_FALSE(image.isNull());
}

TEST(SceneViewFallback, ForcedOffByTheEnvironment) {
    qputenv("M3_SCENE_NO_OPENGL", "1");
    QString reason;
    EXPECT_FALSE(openGlAvailable(&reason));
    EXPECT_TRUE(reason.contains(QStringLiteral("M3_SCENE_NO_OPENGL")));
    EXPECT_FALSE(createSceneView(nullptr)->rendersScene());
    qunsetenv("M3_SCENE_NO_OPENGL");
}

TEST(TensionColour, GreenInRangeAmberNearTheTopRedAtTheLimits) {
    const QColor green = tensionColor(2000.0, 200.0, 5000.0);
    EXPECT_GT(green.green(), 150);
    EXPECT_LT(green.red(), 100);
    const QColor amber = tensionColor(200.0 + 0.85 * 4800.0, 200.0, 5000.0);
    EXPECT_GT(amber.red(), 200);
    EXPECT_GT(amber.green(), 120);
    for (double t : {5000.0, 6000.0, 200.0, 100.0}) {
        const QColor red = tensionColor(t, 200.0, 5000.0);
        EXPECT_GT(red.red(), 200) << t;
        EXPECT_LT(red.green(), 100) << t;
    }
    const QColor nearSlack = tensionColor(250.0, 200.0, 5000.0);
    EXPECT_GT(nearSlack.red(), 200);  // warns as the cable nears slack
}

}  // namespace
}  // namespace m3::ui
