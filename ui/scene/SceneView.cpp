#include "ui/scene/SceneView.hpp"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QLabel>
#include <QOffscreenSurface>
#include <QOpenGLContext>

#include "ui/scene/Qt3DSceneView.hpp"

namespace m3::ui {

const char* toString(CameraPreset preset) {
    switch (preset) {
        case CameraPreset::Overview:
            return "overview";
        case CameraPreset::CabinCloseUp:
            return "cabin";
        case CameraPreset::FromBelow:
            return "below";
    }
    return "?";
}

bool openGlAvailable(QString* reason) {
    auto fail = [&](const QString& why) {
        if (reason) *reason = why;
        return false;
    };
    if (qEnvironmentVariableIntValue("M3_SCENE_NO_OPENGL") != 0)
        return fail(
            QCoreApplication::translate("SceneView", "OpenGL disabled by M3_SCENE_NO_OPENGL"));
    if (!QGuiApplication::instance()) return fail(QStringLiteral("no QGuiApplication"));
    const QString platform = QGuiApplication::platformName();
    QOpenGLContext context;
    if (!context.create())
        return fail(QCoreApplication::translate("SceneView",
                                                "no OpenGL context on the \"%1\" display platform")
                        .arg(platform));
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    if (!surface.isValid())
        return fail(QCoreApplication::translate("SceneView",
                                                "no OpenGL surface on the \"%1\" display platform")
                        .arg(platform));
    if (!context.makeCurrent(&surface))
        return fail(QCoreApplication::translate(
                        "SceneView", "the OpenGL context cannot be made current on \"%1\"")
                        .arg(platform));
    context.doneCurrent();
    if (reason) reason->clear();
    return true;
}

std::unique_ptr<SceneView> createSceneView(QWidget* parent) {
    QString reason;
    if (!openGlAvailable(&reason)) return std::make_unique<FallbackSceneView>(reason, parent);
    // Qt3D's RHI renderer returns captures upside down under xcb and crashes without GL; the
    // OpenGL renderer is the one checked on this project's machines (DESIGN §5).
    if (qEnvironmentVariableIsEmpty("QT3D_RENDERER")) qputenv("QT3D_RENDERER", "opengl");
    return std::make_unique<Qt3DSceneView>(parent);
}

FallbackSceneView::FallbackSceneView(QString reason, QWidget* parent)
    : reason_(std::move(reason)), label_(new QLabel(parent)), owned_(parent == nullptr) {
    label_->setObjectName(QStringLiteral("sceneFallback"));
    label_->setAlignment(Qt::AlignCenter);
    label_->setWordWrap(true);
    label_->setMinimumSize(320, 200);
    label_->setStyleSheet(QStringLiteral(
        "QLabel { background: #10151c; color: #d8dee9; border: 1px solid #3b4252; padding: 24px; "
        "font-size: 14px; }"));
    label_->setAccessibleName(QCoreApplication::translate("SceneView", "3D view unavailable"));
    show(SceneState{});
}

FallbackSceneView::~FallbackSceneView() {
    if (owned_) delete label_;
}

void FallbackSceneView::show(const SceneState& state) {
    const Vec3 c = state.cabin.translation();
    const Vec3& f = state.feedPositionM;
    label_->setText(
        QCoreApplication::translate("SceneView",
                                    "<b>3D view unavailable</b><br>%1<br><br>"
                                    "The console works without it; the figures below and the "
                                    "other panels show the machine.<br><br>"
                                    "cabin  x %2  y %3  z %4 m<br>feed  x %5  y %6  z %7 m")
            .arg(reason_.toHtmlEscaped())
            .arg(c.x(), 0, 'f', 3)
            .arg(c.y(), 0, 'f', 3)
            .arg(c.z(), 0, 'f', 3)
            .arg(f.x(), 0, 'f', 3)
            .arg(f.y(), 0, 'f', 3)
            .arg(f.z(), 0, 'f', 3));
}

QWidget* FallbackSceneView::widget() {
    return label_;
}

void FallbackSceneView::grabFrame(std::function<void(const QImage&)> done) {
    done(label_->grab().toImage());
}

QString FallbackSceneView::text() const {
    return label_->text();
}

}  // namespace m3::ui
