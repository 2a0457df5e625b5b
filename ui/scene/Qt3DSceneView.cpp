#include "ui/scene/Qt3DSceneView.hpp"

#include <QByteArray>
#include <QGuiApplication>
#include <QSurfaceFormat>
#include <QWidget>
#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QCylinderMesh>
#include <Qt3DExtras/QForwardRenderer>
#include <Qt3DExtras/QOrbitCameraController>
#include <Qt3DExtras/QPhongMaterial>
#include <Qt3DExtras/QSphereMesh>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DLogic/QFrameAction>
#include <Qt3DRender/QBlendEquation>
#include <Qt3DRender/QBlendEquationArguments>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QCameraSelector>
#include <Qt3DRender/QClearBuffers>
#include <Qt3DRender/QDirectionalLight>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QFilterKey>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QGraphicsApiFilter>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QLayerFilter>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QNoDepthMask>
#include <Qt3DRender/QNoDraw>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QRenderSettings>
#include <Qt3DRender/QRenderSurfaceSelector>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTechnique>
#include <Qt3DRender/QTechniqueFilter>
#include <Qt3DRender/QViewport>
#include <algorithm>
#include <cmath>

namespace m3::ui {

namespace {

using Qt3DCore::QAttribute;
using Qt3DCore::QEntity;

// Control-room palette (dark, low-glare; state colours saturated, scenery muted).
const QColor kSky(0x0b, 0x0f, 0x15);
const QColor kGround(0x14, 0x19, 0x20);
const QColor kGrid(0x23, 0x2b, 0x36);
const QColor kTowerCircle(0x3a, 0x46, 0x55);
const QColor kReflector(0x4f, 0x7d, 0xa8, 70);
const QColor kReflectorWire(0x4a, 0x6b, 0x8a);
const QColor kFocal(0x6e, 0x62, 0x3e);
const QColor kTower(0x9a, 0xa5, 0xb1);
const QColor kCabin(0xd8, 0xdc, 0xe2);
const QColor kLeg(0xf0, 0x9a, 0x3e);
const QColor kPlatform(0xb8, 0xc4, 0xd0);
const QColor kFeed(0x5e, 0xe0, 0xff);
const QColor kFeedAxis(0x3f, 0xa8, 0xc8);
const QColor kDesired(0xff, 0x5c, 0xd6);
const QColor kPathAhead(0x5e, 0xe0, 0xff);
const QColor kPathTravelled(0x6b, 0x7d, 0x90);
const QColor kTruth(0xc0, 0x9c, 0xff);  // the plant's truth: violet, dashed
const QColor kInvalid(0x70, 0x70, 0x70);

const char* kVertexShader = R"(#version 150 core
in vec3 vertexPosition;
uniform mat4 modelViewProjection;
void main() { gl_Position = modelViewProjection * vec4(vertexPosition, 1.0); }
)";
// Lines of a width in pixels: each segment becomes a screen-aligned quad (core-profile OpenGL
// has no wide lines). Segments are clipped at the camera plane first. Qt3D's viewportMatrix
// maps normalised device coordinates to pixels.
const char* kLineGeometryShader = R"(#version 150 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform mat4 viewportMatrix;
uniform float lineWidth;
void main() {
    vec4 p0 = gl_in[0].gl_Position;
    vec4 p1 = gl_in[1].gl_Position;
    const float nearW = 1e-4;
    if (p0.w < nearW && p1.w < nearW) return;
    if (p0.w < nearW) p0 = mix(p0, p1, (nearW - p0.w) / (p1.w - p0.w));
    if (p1.w < nearW) p1 = mix(p1, p0, (nearW - p1.w) / (p0.w - p1.w));
    vec2 s0 = (viewportMatrix * vec4(p0.xyz / p0.w, 1.0)).xy;
    vec2 s1 = (viewportMatrix * vec4(p1.xyz / p1.w, 1.0)).xy;
    vec2 d = s1 - s0;
    float len = length(d);
    d = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 pixel = vec2(abs(viewportMatrix[0][0]), abs(viewportMatrix[1][1]));
    vec2 n = vec2(-d.y, d.x) * (0.5 * lineWidth) / max(pixel, vec2(1.0));
    vec4 ends[4] = vec4[4](p0, p0, p1, p1);
    for (int i = 0; i < 4; ++i) {
        vec2 ndc = ends[i].xy / ends[i].w + (i % 2 == 0 ? n : -n);
        gl_Position = vec4(ndc * ends[i].w, ends[i].z, ends[i].w);
        EmitVertex();
    }
    EndPrimitive();
}
)";
const char* kFragmentShader = R"(#version 150 core
uniform vec4 color;
out vec4 fragColor;
void main() { fragColor = color; }
)";

/// Unlit single-colour material: lines of lineWidth pixels, or surfaces when lineWidth is 0.
/// Hairlines (1 px: the grid and the wireframes, most of the segments) are plain GL lines: the
/// wide-line geometry shader costs most of a software renderer's frame.
Qt3DRender::QMaterial* flatMaterial(QEntity* owner, const QColor& color, float lineWidth,
                                    bool translucent, Qt3DRender::QParameter** colorParameter) {
    auto* material = new Qt3DRender::QMaterial(owner);
    auto* parameter = new Qt3DRender::QParameter(QStringLiteral("color"), color);
    material->addParameter(parameter);
    if (lineWidth > 0.0f)
        material->addParameter(new Qt3DRender::QParameter(QStringLiteral("lineWidth"), lineWidth));
    auto* effect = new Qt3DRender::QEffect(material);
    auto* technique = new Qt3DRender::QTechnique(effect);
    technique->graphicsApiFilter()->setApi(Qt3DRender::QGraphicsApiFilter::OpenGL);
    technique->graphicsApiFilter()->setProfile(Qt3DRender::QGraphicsApiFilter::CoreProfile);
    technique->graphicsApiFilter()->setMajorVersion(3);
    technique->graphicsApiFilter()->setMinorVersion(2);
    auto* key = new Qt3DRender::QFilterKey(technique);
    key->setName(QStringLiteral("renderingStyle"));
    key->setValue(QStringLiteral("forward"));
    technique->addFilterKey(key);
    auto* pass = new Qt3DRender::QRenderPass(technique);
    auto* program = new Qt3DRender::QShaderProgram(pass);
    program->setVertexShaderCode(kVertexShader);
    if (lineWidth > 1.0f) program->setGeometryShaderCode(kLineGeometryShader);
    program->setFragmentShaderCode(kFragmentShader);
    pass->setShaderProgram(program);
    if (translucent) {
        auto* arguments = new Qt3DRender::QBlendEquationArguments(pass);
        arguments->setSourceRgba(Qt3DRender::QBlendEquationArguments::SourceAlpha);
        arguments->setDestinationRgba(Qt3DRender::QBlendEquationArguments::OneMinusSourceAlpha);
        pass->addRenderState(arguments);
        auto* equation = new Qt3DRender::QBlendEquation(pass);
        equation->setBlendFunction(Qt3DRender::QBlendEquation::Add);
        pass->addRenderState(equation);
        pass->addRenderState(new Qt3DRender::QNoDepthMask(pass));
    }
    technique->addRenderPass(pass);
    effect->addTechnique(technique);
    material->setEffect(effect);
    if (colorParameter) *colorParameter = parameter;
    return material;
}

Qt3DExtras::QPhongMaterial* litMaterial(QEntity* owner, const QColor& color,
                                        float shininess = 30.0f) {
    auto* m = new Qt3DExtras::QPhongMaterial(owner);
    m->setDiffuse(color);
    m->setAmbient(color.darker(330));
    m->setSpecular(QColor(14, 14, 14));
    m->setShininess(shininess);
    return m;
}

QByteArray packPoints(const std::vector<Vec3>& points) {
    QByteArray bytes;
    bytes.resize(static_cast<qsizetype>(points.size() * 3 * sizeof(float)));
    auto* out = reinterpret_cast<float*>(bytes.data());
    for (const Vec3& p : points) {
        *out++ = static_cast<float>(p.x());
        *out++ = static_cast<float>(p.y());
        *out++ = static_cast<float>(p.z());
    }
    return bytes;
}

QAttribute* positionAttribute(Qt3DCore::QGeometry* geometry, Qt3DCore::QBuffer* buffer) {
    auto* attribute = new QAttribute(geometry);
    attribute->setName(QAttribute::defaultPositionAttributeName());
    attribute->setVertexBaseType(QAttribute::Float);
    attribute->setVertexSize(3);
    attribute->setAttributeType(QAttribute::VertexAttribute);
    attribute->setBuffer(buffer);
    attribute->setByteStride(3 * sizeof(float));
    attribute->setCount(0);
    geometry->addAttribute(attribute);
    return attribute;
}

/// Triangles with normals (lit) from a vertex grid: rows x columns, quads between neighbours.
QEntity* gridMesh(QEntity* parent, const std::vector<Vec3>& positions,
                  const std::vector<Vec3>& normals, int rows, int columns,
                  Qt3DRender::QMaterial* material) {
    auto* entity = new QEntity(parent);
    auto* geometry = new Qt3DCore::QGeometry(entity);
    auto* vertexBuffer = new Qt3DCore::QBuffer(geometry);
    vertexBuffer->setData(packPoints(positions));
    positionAttribute(geometry, vertexBuffer)->setCount(static_cast<uint>(positions.size()));
    auto* normalBuffer = new Qt3DCore::QBuffer(geometry);
    normalBuffer->setData(packPoints(normals));
    auto* normal = new QAttribute(geometry);
    normal->setName(QAttribute::defaultNormalAttributeName());
    normal->setVertexBaseType(QAttribute::Float);
    normal->setVertexSize(3);
    normal->setAttributeType(QAttribute::VertexAttribute);
    normal->setBuffer(normalBuffer);
    normal->setByteStride(3 * sizeof(float));
    normal->setCount(static_cast<uint>(normals.size()));
    geometry->addAttribute(normal);
    std::vector<quint32> indices;
    for (int r = 0; r + 1 < rows; ++r)
        for (int c = 0; c + 1 < columns; ++c) {
            const auto a = static_cast<quint32>(r * columns + c), b = a + 1;
            const auto d = static_cast<quint32>((r + 1) * columns + c), e = d + 1;
            indices.insert(indices.end(), {a, d, b, b, d, e});
        }
    QByteArray indexBytes(reinterpret_cast<const char*>(indices.data()),
                          static_cast<qsizetype>(indices.size() * sizeof(quint32)));
    auto* indexBuffer = new Qt3DCore::QBuffer(geometry);
    indexBuffer->setData(indexBytes);
    auto* index = new QAttribute(geometry);
    index->setAttributeType(QAttribute::IndexAttribute);
    index->setVertexBaseType(QAttribute::UnsignedInt);
    index->setBuffer(indexBuffer);
    index->setCount(static_cast<uint>(indices.size()));
    geometry->addAttribute(index);
    auto* renderer = new Qt3DRender::QGeometryRenderer(entity);
    renderer->setGeometry(geometry);
    renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    entity->addComponent(renderer);
    entity->addComponent(material);
    return entity;
}

/// Hemisphere of radius r, dome up (+z), on its flat face at the origin, closed by a disc.
QEntity* hemisphere(QEntity* parent, double r, Qt3DRender::QMaterial* material) {
    const int rows = 14, columns = 33;
    std::vector<Vec3> p, n;
    for (int i = 0; i < rows; ++i) {
        const double polar = (kPi / 2) * i / (rows - 1);  // 0: pole
        for (int j = 0; j < columns; ++j) {
            const double az = 2 * kPi * j / (columns - 1);
            const Vec3 u(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az),
                         std::cos(polar));
            p.push_back(r * u);
            n.push_back(u);
        }
    }
    // Bottom disc: the equator ring again, collapsing to the centre, facing down.
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < columns; ++j) {
            const double az = 2 * kPi * j / (columns - 1);
            const double rr = i == 0 ? r : 0.0;
            p.emplace_back(rr * std::cos(az), rr * std::sin(az), 0.0);
            n.emplace_back(0.0, 0.0, -1.0);
        }
    auto* entity = new QEntity(parent);
    gridMesh(entity, std::vector<Vec3>(p.begin(), p.begin() + rows * columns),
             std::vector<Vec3>(n.begin(), n.begin() + rows * columns), rows, columns, material);
    gridMesh(entity, std::vector<Vec3>(p.begin() + rows * columns, p.end()),
             std::vector<Vec3>(n.begin() + rows * columns, n.end()), 2, columns, material);
    return entity;
}

QQuaternion yToZ() {
    return QQuaternion::fromAxisAndAngle(1.0f, 0.0f, 0.0f, 90.0f);
}

QMatrix4x4 toQt(const Transform& t) {
    QMatrix4x4 m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(r, c) = static_cast<float>(t.matrix()(r, c));
    return m;
}

/// Rings of constant polar angle and meridians on the sphere (centre, radius), polar angle
/// measured from straight down, as line segments.
std::vector<Vec3> sphereWire(const Vec3& centre, double radius, double maxPolarRad, int rings,
                             int meridians) {
    std::vector<Vec3> segments;
    const int steps = 96;
    auto point = [&](double polar, double az) {
        return Vec3(centre + radius * Vec3(std::sin(polar) * std::cos(az),
                                           std::sin(polar) * std::sin(az), -std::cos(polar)));
    };
    for (int i = 1; i <= rings; ++i) {
        const double polar = maxPolarRad * i / rings;
        for (int k = 0; k < steps; ++k) {
            segments.push_back(point(polar, 2 * kPi * k / steps));
            segments.push_back(point(polar, 2 * kPi * (k + 1) / steps));
        }
    }
    for (int m = 0; m < meridians; ++m) {
        const double az = 2 * kPi * m / meridians;
        for (int k = 0; k < 24; ++k) {
            segments.push_back(point(maxPolarRad * k / 24, az));
            segments.push_back(point(maxPolarRad * (k + 1) / 24, az));
        }
    }
    return segments;
}

}  // namespace

QColor tensionColor(double tensionN, double minTensionN, double maxTensionN) {
    const QColor green(0x3c, 0xd0, 0x70), amber(0xff, 0xb0, 0x20), red(0xff, 0x3b, 0x30);
    if (!std::isfinite(tensionN) || maxTensionN <= minTensionN) return kInvalid;
    if (tensionN <= minTensionN || tensionN >= maxTensionN) return red;
    const double u = (tensionN - minTensionN) / (maxTensionN - minTensionN);
    // Near the slack limit the same warning: distance to the nearer limit, as a fraction.
    const double margin = std::min(u, 1.0 - u) * 2.0;  // 1 mid-range, 0 at a limit
    auto mix = [](const QColor& a, const QColor& b, double t) {
        return QColor::fromRgbF(static_cast<float>(a.redF() + (b.redF() - a.redF()) * t),
                                static_cast<float>(a.greenF() + (b.greenF() - a.greenF()) * t),
                                static_cast<float>(a.blueF() + (b.blueF() - a.blueF()) * t));
    };
    if (u < 0.7 && margin > 0.3) return green;
    // Upper side: amber from 70 % of the range, red at the limit; lower side: within 15 % of T_min.
    const double t = u >= 0.5 ? (u - 0.7) / 0.3 : (0.15 - u) / 0.15;
    if (t <= 0.0) return green;
    if (t < 0.5) return mix(green, amber, t / 0.5);
    return mix(amber, red, (t - 0.5) / 0.5);
}

QVector3D toWorld(const Vec3& g) {
    return QVector3D(static_cast<float>(g.x()), static_cast<float>(g.z()),
                     static_cast<float>(-g.y()));
}

QColor Qt3DSceneView::backgroundColor() {
    return kSky;
}

qsizetype Qt3DSceneView::nodeCount() const {
    return root_->findChildren<Qt3DCore::QNode*>().size();
}

void Qt3DSceneView::Line::setPoints(const std::vector<Vec3>& points) {
    buffer->setData(packPoints(points));
    attribute->setCount(static_cast<uint>(points.size()));
    entity->setEnabled(points.size() >= 2);
}

void Qt3DSceneView::Line::setColor(const QColor& c) {
    color->setValue(c);
}

Qt3DSceneView::Line Qt3DSceneView::makeLine(QColor color, float width, bool strip,
                                            bool translucent) {
    Line line;
    line.entity = new QEntity(scene_);
    auto* geometry = new Qt3DCore::QGeometry(line.entity);
    line.buffer = new Qt3DCore::QBuffer(geometry);
    line.attribute = positionAttribute(geometry, line.buffer);
    auto* renderer = new Qt3DRender::QGeometryRenderer(line.entity);
    renderer->setGeometry(geometry);
    renderer->setPrimitiveType(strip ? Qt3DRender::QGeometryRenderer::LineStrip
                                     : Qt3DRender::QGeometryRenderer::Lines);
    line.entity->addComponent(renderer);
    line.entity->addComponent(flatMaterial(line.entity, color, width, translucent, &line.color));
    line.entity->setEnabled(false);
    return line;
}

Qt3DSceneView::Qt3DSceneView(QWidget* parent) {
    if (qEnvironmentVariableIsEmpty("QT3D_RENDERER")) qputenv("QT3D_RENDERER", "opengl");
    window_ = new Qt3DExtras::Qt3DWindow(nullptr, Qt3DRender::API::OpenGL);
    QSurfaceFormat format = window_->format();
    // Multisampling smooths the lines; on software OpenGL it costs frame rate (M3_SCENE_SAMPLES).
    format.setSamples(qEnvironmentVariableIsSet("M3_SCENE_SAMPLES")
                          ? qEnvironmentVariableIntValue("M3_SCENE_SAMPLES")
                          : 4);
    format.setOption(QSurfaceFormat::DeprecatedFunctions);  // wide lines in the core profile
    window_->setFormat(format);
    container_ = QWidget::createWindowContainer(window_, parent);
    container_->setObjectName(QStringLiteral("scene3d"));
    container_->setAccessibleName(QStringLiteral("3D view of the feed support"));
    container_->setMinimumSize(320, 240);
    container_->setFocusPolicy(Qt::StrongFocus);

    // Frame graph: one surface, one camera, one clear; then the opaque
    // scene and, after it, the translucent surfaces (they write no depth, so they must come
    // last whatever order Qt3D keeps the entities in).
    auto* surface = new Qt3DRender::QRenderSurfaceSelector;
    surface->setSurface(window_);
    auto* forward = new Qt3DRender::QTechniqueFilter(surface);
    auto* forwardKey = new Qt3DRender::QFilterKey(forward);
    forwardKey->setName(QStringLiteral("renderingStyle"));
    forwardKey->setValue(QStringLiteral("forward"));
    forward->addMatch(forwardKey);
    auto* viewport = new Qt3DRender::QViewport(forward);
    auto* cameraSelector = new Qt3DRender::QCameraSelector(viewport);
    cameraSelector->setCamera(window_->camera());
    auto* clear = new Qt3DRender::QClearBuffers(cameraSelector);
    clear->setBuffers(Qt3DRender::QClearBuffers::ColorDepthBuffer);
    clear->setClearColor(kSky);
    new Qt3DRender::QNoDraw(clear);
    root_ = new QEntity;
    translucentLayer_ = new Qt3DRender::QLayer(root_);
    translucentLayer_->setRecursive(true);
    auto* opaque = new Qt3DRender::QLayerFilter(cameraSelector);
    opaque->addLayer(translucentLayer_);
    opaque->setFilterMode(Qt3DRender::QLayerFilter::DiscardAnyMatchingLayers);
    auto* translucent = new Qt3DRender::QLayerFilter(cameraSelector);
    translucent->addLayer(translucentLayer_);
    translucent->setFilterMode(Qt3DRender::QLayerFilter::AcceptAnyMatchingLayers);
    capture_ = new Qt3DRender::QRenderCapture(translucent);  // on the last pass: the whole frame
    window_->setActiveFrameGraph(surface);
    window_->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::Always);

    auto* frameAction = new Qt3DLogic::QFrameAction(root_);
    QObject::connect(frameAction, &Qt3DLogic::QFrameAction::triggered, this,
                     [this](float) { ++frames_; });
    root_->addComponent(frameAction);

    auto* lightEntity = new QEntity(root_);
    auto* light = new Qt3DRender::QDirectionalLight(lightEntity);
    light->setWorldDirection(toWorld(Vec3(-0.4, 0.6, -1.0).normalized()));
    light->setColor(QColor(255, 250, 240));
    light->setIntensity(0.9f);
    lightEntity->addComponent(light);
    auto* fillEntity = new QEntity(root_);
    auto* fill = new Qt3DRender::QDirectionalLight(fillEntity);
    fill->setWorldDirection(toWorld(Vec3(0.5, -0.3, 0.8).normalized()));
    fill->setColor(QColor(120, 140, 170));
    fill->setIntensity(0.5f);
    fillEntity->addComponent(fill);

    scene_ = new QEntity(root_);
    auto* frame = new Qt3DCore::QTransform(scene_);
    frame->setRotation(QQuaternion::fromAxisAndAngle(1.0f, 0.0f, 0.0f, -90.0f));  // G -> Y-up world
    scene_->addComponent(frame);

    // Ground: a dark disc (drawn first) and its grid.
    {
        auto* ground = new QEntity(scene_);
        auto* mesh = new Qt3DExtras::QCylinderMesh(ground);
        mesh->setRadius(1.0f);
        mesh->setLength(0.02f);
        mesh->setSlices(96);
        auto* t = new Qt3DCore::QTransform(ground);
        groundTransform_ = t;
        t->setRotation(yToZ());
        t->setTranslation(QVector3D(0.0f, 0.0f, -0.02f));
        ground->addComponent(mesh);
        ground->addComponent(t);
        ground->addComponent(flatMaterial(ground, kGround, 0.0f, false, nullptr));
    }
    groundGrid_ = makeLine(kGrid, 1.0f, false);
    towerCircle_ = makeLine(kTowerCircle, 1.5f, true);

    for (int i = 0; i < kCableCount; ++i) {
        auto* tower = new QEntity(scene_);
        towerMeshes_[i] = new Qt3DExtras::QCylinderMesh(tower);
        towerMeshes_[i]->setRadius(0.25f);
        towerMeshes_[i]->setSlices(12);
        towerTransforms_[i] = new Qt3DCore::QTransform(tower);
        tower->addComponent(towerMeshes_[i]);
        tower->addComponent(towerTransforms_[i]);
        tower->addComponent(litMaterial(tower, kTower));
        auto* top = new QEntity(scene_);
        auto* sphere = new Qt3DExtras::QSphereMesh(top);
        sphere->setRadius(0.45f);
        towerTopTransforms_[i] = new Qt3DCore::QTransform(top);
        top->addComponent(sphere);
        top->addComponent(towerTopTransforms_[i]);
        top->addComponent(litMaterial(top, kTower.lighter(115)));
    }

    for (int i = 0; i < kCableCount; ++i) {
        cables_[i] = makeLine(tensionColor(0, 0, 1), 2.5f, true);
        truthCables_[i] = makeLine(kTruth, 1.5f, false);
    }

    // Cabin (hemisphere on the cabin frame's origin), Stewart platform and feed.
    {
        auto* cabin = new QEntity(scene_);
        cabinTransform_ = new Qt3DCore::QTransform(cabin);
        cabin->addComponent(cabinTransform_);
        hemisphere(cabin, 0.5, litMaterial(cabin, kCabin, 12.0f));
    }
    legs_ = makeLine(kLeg, 3.0f, false);
    baseRing_ = makeLine(kPlatform.darker(130), 1.5f, true);
    platformRing_ = makeLine(kPlatform, 2.0f, true);
    {
        auto* platform = new QEntity(scene_);
        auto* mesh = new Qt3DExtras::QCylinderMesh(platform);
        mesh->setRadius(0.16f);
        mesh->setLength(0.025f);
        mesh->setSlices(32);
        platformTransform_ = new Qt3DCore::QTransform(platform);
        platform->addComponent(mesh);
        platform->addComponent(platformTransform_);
        platform->addComponent(litMaterial(platform, kPlatform));
        auto* feed = new QEntity(scene_);
        auto* sphere = new Qt3DExtras::QSphereMesh(feed);
        sphere->setRadius(0.07f);
        feedTransform_ = new Qt3DCore::QTransform(feed);
        feed->addComponent(sphere);
        feed->addComponent(feedTransform_);
        feed->addComponent(flatMaterial(feed, kFeed, 0.0f, false, nullptr));
    }
    feedAxis_ = makeLine(kFeedAxis, 1.5f, false);
    desiredFeed_ = makeLine(kDesired, 2.0f, false);
    pathAhead_ = makeLine(kPathAhead, 2.5f, true);
    pathTravelled_ = makeLine(kPathTravelled, 2.0f, true);

    // Translucent surfaces last (drawn after what they cover; they write no depth).
    focalWire_ = makeLine(kFocal, 1.0f, false);
    reflectorWire_ = makeLine(kReflectorWire, 1.0f, false);
    {
        auto* reflector = new QEntity(scene_);
        auto* geometry = new Qt3DCore::QGeometry(reflector);
        reflectorMesh_ = new Qt3DCore::QBuffer(geometry);
        reflectorAttribute_ = positionAttribute(geometry, reflectorMesh_);
        auto* renderer = new Qt3DRender::QGeometryRenderer(reflector);
        renderer->setGeometry(geometry);
        renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
        reflector->addComponent(renderer);
        reflector->addComponent(flatMaterial(reflector, kReflector, 0.0f, true, nullptr));
        reflector->addComponent(translucentLayer_);
    }

    Qt3DRender::QCamera* camera = window_->camera();
    camera->lens()->setPerspectiveProjection(40.0f, 16.0f / 10.0f, 0.05f, 2000.0f);
    auto* controller = new Qt3DExtras::QOrbitCameraController(root_);
    controller->setCamera(camera);
    controller->setLinearSpeed(40.0f);
    controller->setLookSpeed(160.0f);
    controller->setZoomInLimit(0.5f);

    window_->setRootEntity(root_);
}

Qt3DSceneView::~Qt3DSceneView() {
    // The container owns the window (and the window its entities) when it has a parent widget;
    // otherwise the view does.
    if (container_ && !container_->parentWidget()) delete container_;
}

void Qt3DSceneView::buildScenery(const SceneState& s) {
    for (int i = 0; i < kCableCount; ++i) {
        const Vec3& foot = s.towerFeetM[i];
        const Vec3& top = s.towerTopsM[i];
        const double height = std::max(top.z() - foot.z(), 0.1);
        towerMeshes_[i]->setLength(static_cast<float>(height));
        towerTransforms_[i]->setRotation(yToZ());
        towerTransforms_[i]->setTranslation(QVector3D(static_cast<float>(foot.x()),
                                                      static_cast<float>(foot.y()),
                                                      static_cast<float>(foot.z() + height / 2)));
        towerTopTransforms_[i]->setTranslation(QVector3D(
            static_cast<float>(top.x()), static_cast<float>(top.y()), static_cast<float>(top.z())));
    }
    double towerRadius = 0.0;
    for (const Vec3& t : s.towerTopsM) towerRadius = std::max(towerRadius, t.head<2>().norm());
    const double groundRadius = 1.6 * std::max(towerRadius, s.reflectorApertureRadiusM);
    // Scale the ground disc.
    groundTransform_->setScale3D(
        QVector3D(static_cast<float>(groundRadius), 1.0f, static_cast<float>(groundRadius)));
    // Grid every 5 m (50 m model) scaled with the machine; circle through the towers.
    const double spacing = std::pow(10.0, std::floor(std::log10(std::max(towerRadius, 1.0) / 2.0)));
    std::vector<Vec3> grid;
    const int n = static_cast<int>(groundRadius / spacing);
    for (int k = -n; k <= n; ++k) {
        const double a = k * spacing;
        const double half = std::sqrt(std::max(groundRadius * groundRadius - a * a, 0.0));
        grid.emplace_back(a, -half, 0.0);
        grid.emplace_back(a, half, 0.0);
        grid.emplace_back(-half, a, 0.0);
        grid.emplace_back(half, a, 0.0);
    }
    groundGrid_.setPoints(grid);
    std::vector<Vec3> circle;
    for (int k = 0; k <= 120; ++k) {
        const double az = 2 * kPi * k / 120;
        circle.emplace_back(towerRadius * std::cos(az), towerRadius * std::sin(az), 0.01);
    }
    towerCircle_.setPoints(circle);

    // Reflector: the spherical cap below O' out to the aperture radius.
    const double capPolar =
        std::asin(std::min(s.reflectorApertureRadiusM / s.reflectorRadiusM, 1.0));
    std::vector<Vec3> triangles;
    const int rings = 24, sectors = 72;
    auto cap = [&](int i, int j) {
        const double polar = capPolar * i / rings, az = 2 * kPi * j / sectors;
        return Vec3(s.reflectorCentreM + s.reflectorRadiusM * Vec3(std::sin(polar) * std::cos(az),
                                                                   std::sin(polar) * std::sin(az),
                                                                   -std::cos(polar)));
    };
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < sectors; ++j) {
            const Vec3 a = cap(i, j), b = cap(i, j + 1), c = cap(i + 1, j), d = cap(i + 1, j + 1);
            triangles.insert(triangles.end(), {a, c, b, b, c, d});
        }
    reflectorMesh_->setData(packPoints(triangles));
    reflectorAttribute_->setCount(static_cast<uint>(triangles.size()));
    reflectorWire_.setPoints(sphereWire(s.reflectorCentreM, s.reflectorRadiusM, capPolar, 6, 24));
    focalWire_.setPoints(
        sphereWire(s.reflectorCentreM, s.focalRadiusM, degToRad(s.maxZenithDeg), 4, 12));
}

void Qt3DSceneView::show(const SceneState& s) {
    std::vector<double> key;
    for (int i = 0; i < kCableCount; ++i)
        for (int k = 0; k < 3; ++k) key.insert(key.end(), {s.towerTopsM[i][k], s.towerFeetM[i][k]});
    key.insert(key.end(), {s.reflectorRadiusM, s.reflectorCentreM.x(), s.reflectorCentreM.y(),
                           s.reflectorCentreM.z(), s.reflectorApertureRadiusM, s.focalRadiusM,
                           s.maxZenithDeg});
    if (key != sceneryKey_) {
        buildScenery(s);
        sceneryKey_ = key;
    }

    for (int i = 0; i < kCableCount; ++i) {
        const SceneCable& c = s.cables[i];
        cables_[i].setPoints(c.points);
        cables_[i].setColor(c.valid ? tensionColor(c.tensionN, c.minTensionN, c.maxTensionN)
                                    : kInvalid);
        if (s.truthCables) {
            const Polyline& p = (*s.truthCables)[i].points;
            std::vector<Vec3> dashes;  // every other segment of the polyline
            for (std::size_t k = 0; k + 1 < p.size(); k += 2) {
                dashes.push_back(p[k]);
                dashes.push_back(p[k + 1]);
            }
            truthCables_[i].setPoints(dashes);
        } else {
            truthCables_[i].setPoints({});
        }
    }

    cabinTransform_->setMatrix(toQt(s.cabin));
    const SceneStewart& st = s.stewart;
    std::vector<Vec3> legs, baseRing, platformRing;
    for (int i = 0; i < kLegCount; ++i) {
        legs.push_back(st.baseJointsM[i]);
        legs.push_back(st.platformJointsM[i]);
    }
    for (int i = 0; i <= kLegCount; ++i) {
        baseRing.push_back(st.baseJointsM[i % kLegCount]);
        platformRing.push_back(st.platformJointsM[i % kLegCount]);
    }
    legs_.setPoints(legs);
    baseRing_.setPoints(baseRing);
    platformRing_.setPoints(platformRing);
    Transform disc = st.platform;
    disc.rotate(Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()));  // cylinder's y along the platform z
    platformTransform_->setMatrix(toQt(disc));
    feedTransform_->setTranslation(QVector3D(static_cast<float>(s.feedPositionM.x()),
                                             static_cast<float>(s.feedPositionM.y()),
                                             static_cast<float>(s.feedPositionM.z())));

    // Feed axis: the ray the feed looks along (-axis) down to the reflector, and a stub above.
    {
        const Vec3 d = -s.feedAxis.normalized();
        const Vec3 m = s.feedPositionM - s.reflectorCentreM;
        const double b = m.dot(d), c = m.squaredNorm() - s.reflectorRadiusM * s.reflectorRadiusM;
        const double disc2 = b * b - c;
        const double t = disc2 >= 0 ? -b + std::sqrt(disc2) : s.focalRadiusM;
        feedAxis_.setPoints(
            {s.feedPositionM + 0.8 * s.feedAxis, s.feedPositionM + std::max(t, 0.0) * d});
    }
    if (s.desiredFeedPositionM) {
        const Vec3& p = *s.desiredFeedPositionM;
        const double a = 0.15;
        desiredFeed_.setPoints({p - a * Vec3::UnitX(), p + a * Vec3::UnitX(), p - a * Vec3::UnitY(),
                                p + a * Vec3::UnitY(), p - a * Vec3::UnitZ(),
                                p + a * Vec3::UnitZ()});
    } else {
        desiredFeed_.setPoints({});
    }
    pathAhead_.setPoints(s.pathAheadM);
    pathTravelled_.setPoints(s.pathTravelledM);

    const bool first = !haveState_;
    last_ = s;
    haveState_ = true;
    if (first) setCameraPreset(preset_);
}

void Qt3DSceneView::placeCamera(const Vec3& eyeG, const Vec3& centreG, float fovDeg) {
    Qt3DRender::QCamera* camera = window_->camera();
    camera->setFieldOfView(fovDeg);
    camera->setPosition(toWorld(eyeG));
    camera->setUpVector(QVector3D(0.0f, 1.0f, 0.0f));
    camera->setViewCenter(toWorld(centreG));
}

void Qt3DSceneView::setCameraPreset(CameraPreset preset) {
    preset_ = preset;
    double towerRadius = 25.0, towerHeight = 21.0;
    if (haveState_) {
        towerRadius = 0.0;
        towerHeight = 0.0;
        for (const Vec3& t : last_.towerTopsM) {
            towerRadius = std::max(towerRadius, t.head<2>().norm());
            towerHeight = std::max(towerHeight, t.z());
        }
    }
    const Vec3 cabin = haveState_ ? Vec3(last_.cabin.translation()) : Vec3(0, 0, 0.6 * towerHeight);
    const double size = haveState_ ? last_.cabinDiameterM : 1.0;
    switch (preset) {
        case CameraPreset::Overview:
            placeCamera(Vec3(1.5 * towerRadius, -2.25 * towerRadius,
                             1.5 * towerHeight + 0.45 * towerRadius),
                        Vec3(0.0, 0.0, 0.3 * towerHeight), 40.0f);
            break;
        case CameraPreset::CabinCloseUp:
            placeCamera(cabin + size * Vec3(2.2, -3.0, 0.9), cabin + size * Vec3(0.0, 0.0, -0.25),
                        40.0f);
            break;
        case CameraPreset::FromBelow:
            placeCamera(cabin + size * Vec3(1.2, -2.2, -4.5), cabin + size * Vec3(0.0, 0.0, -0.3),
                        50.0f);
            break;
    }
}

std::optional<QPointF> Qt3DSceneView::project(const Vec3& pointG) const {
    const Qt3DRender::QCamera* camera = window_->camera();
    const QVector4D clip =
        camera->projectionMatrix() * camera->viewMatrix() * QVector4D(toWorld(pointG), 1.0f);
    if (clip.w() <= 0.0f) return std::nullopt;
    const float x = clip.x() / clip.w(), y = clip.y() / clip.w();
    return QPointF(0.5 * (x + 1.0), 0.5 * (1.0 - y));
}

void Qt3DSceneView::grabFrame(std::function<void(const QImage&)> done) {
    Qt3DRender::QRenderCaptureReply* reply = capture_->requestCapture();
    QObject::connect(reply, &Qt3DRender::QRenderCaptureReply::completed, this, [reply, done]() {
        done(reply->image());
        reply->deleteLater();
    });
}

}  // namespace m3::ui
