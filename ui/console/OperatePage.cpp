#include "ui/console/OperatePage.hpp"

#include <QButtonGroup>
#include <QHBoxLayout>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>
#include <cmath>

#include "ui/console/MachineClient.hpp"
#include "ui/console/SceneFeeder.hpp"
#include "ui/plots/PlotsPage.hpp"

namespace m3::ui {

OperatePage::OperatePage(MachineClient& client, QWidget* parent)
    : QWidget(parent), client_(client) {
    setObjectName(QStringLiteral("operatePage"));
    auto* layout = new QHBoxLayout(this);
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->setObjectName(QStringLiteral("operateSplitter"));
    layout->addWidget(splitter);

    auto* left = new QWidget(splitter);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    view_ = createSceneView(left);
    view_->widget()->setAccessibleName(tr("3D view of towers, cables, cabin and feed"));
    view_->widget()->setMinimumSize(480, 360);
    leftLayout->addWidget(view_->widget(), 1);
    auto* presets = new QHBoxLayout;
    struct Preset {
        const char* name;
        CameraPreset preset;
        const char* key;
    };
    const Preset list[] = {{QT_TR_NOOP("Overview"), CameraPreset::Overview, "Ctrl+1"},
                           {QT_TR_NOOP("Cabin close-up"), CameraPreset::CabinCloseUp, "Ctrl+2"},
                           {QT_TR_NOOP("From below"), CameraPreset::FromBelow, "Ctrl+3"}};
    for (const Preset& p : list) {
        auto* b = new QPushButton(tr(p.name), left);
        b->setObjectName(QStringLiteral("camera_%1").arg(toString(p.preset)));
        b->setAccessibleName(tr("Camera: %1").arg(tr(p.name)));
        b->setToolTip(
            tr("Camera preset %1 (%2). Right-drag orbits, left-drag pans, the wheel zooms")
                .arg(tr(p.name), QLatin1String(p.key)));
        b->setShortcut(QKeySequence(QLatin1String(p.key)));
        const CameraPreset preset = p.preset;
        connect(b, &QPushButton::clicked, this, [this, preset] { view_->setCameraPreset(preset); });
        presets->addWidget(b);
    }
    presets->addStretch(1);
    leftLayout->addLayout(presets);
    readout_ = new QLabel(left);
    readout_->setObjectName(QStringLiteral("poseReadout"));
    readout_->setAccessibleName(tr("Cabin and feed readout"));
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QFont mono = readout_->font();
    mono.setFamily(QStringLiteral("DejaVu Sans Mono"));
    readout_->setFont(mono);
    // Three lines at most, width from the layout: its changing text must not relayout the page.
    readout_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    readout_->setFixedHeight(readout_->fontMetrics().lineSpacing() * 3 + 4);
    leftLayout->addWidget(readout_);

    auto* right = new QWidget(splitter);
    plotArea_ = new QVBoxLayout(right);
    plotArea_->setContentsMargins(0, 0, 0, 0);
    plots_ = new PlotsPage(right);
    plots_->setObjectName(QStringLiteral("livePlots"));
    const Config& config = client_.config();
    plots_->setTensionLimits(config.cable.minTensionN, config.cable.maxTensionN);
    plots_->setStrokeLimits(config.stewart.legMinM, config.stewart.legMaxM);
    plotArea_->addWidget(plots_);
    connect(&client_, &MachineClient::seriesArrived, this, [this](const SeriesBatch& batch) {
        frames_.clear();
        for (const service::SeriesSample& s : batch) frames_.push_back(toPlotFrame(s));
        plots_->appendMany(frames_);
    });
    splitter->addWidget(left);
    splitter->addWidget(right);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);

    feeder_ = new SceneFeeder(client_.config(), client_.link().simulatedPlantDrawing(), this);
    connect(feeder_, &SceneFeeder::sceneReady, this,
            [this](const SceneState& state) { view_->show(state); });
    connect(&client_, &MachineClient::snapshotUpdated, this, &OperatePage::onSnapshot);
}

OperatePage::~OperatePage() = default;

PlotFrame toPlotFrame(const service::SeriesSample& s) {
    PlotFrame f;
    f.timeS = s.simTimeS;
    f.cabinErrorMm = s.cabinErrorMm;
    f.feedErrorMm = s.feedErrorMm;
    f.orientationErrorArcmin = s.orientationErrorArcmin;
    f.tensionsN = s.tensionsN;
    f.legStrokesM = s.legStrokesM;
    f.thetaDeg = s.thetaDeg;
    f.plannerMs = s.plannerMs;
    return f;
}

void OperatePage::setPathAhead(const Polyline& pointsM) {
    feeder_->setPathAhead(pointsM);
}

void OperatePage::onSnapshot(const service::ServiceSnapshot& s) {
    if (s.plannedPathVersion != pathVersion_) {
        std::uint64_t version = 0;
        feeder_->setPathAhead(client_.link().plannedFeedPath(version));
        pathVersion_ = version;
    }
    if (isVisible()) feeder_->offer(s);
    const Vec6& c = s.cabinEstimatePose;
    QString text = s.haveCabin ? tr("Cabin (tracker)  x %1  y %2  z %3 m   ψ %4  φ %5  θ %6 °")
                                     .arg(c[0], 0, 'f', 4)
                                     .arg(c[1], 0, 'f', 4)
                                     .arg(c[2], 0, 'f', 4)
                                     .arg(c[3] * 180.0 / M_PI, 0, 'f', 3)
                                     .arg(c[4] * 180.0 / M_PI, 0, 'f', 3)
                                     .arg(c[5] * 180.0 / M_PI, 0, 'f', 3)
                               : tr("Cabin: no tracker sample yet");
    // The desired feed is zero until the controller has a path (the focal surface never
    // passes through the origin, which is the reflector's vertex).
    if (s.desiredFeed.positionM.norm() > 0.0) {
        const Vec3& f = s.desiredFeed.positionM;
        text += QLatin1Char('\n') + tr("Feed (desired)  x %1  y %2  z %3 m")
                                        .arg(f[0], 0, 'f', 4)
                                        .arg(f[1], 0, 'f', 4)
                                        .arg(f[2], 0, 'f', 4);
        if (client_.link().simulated()) {
            const double errMm = (s.plantTrueFeedM - f).norm() * 1e3;
            text +=
                QLatin1Char('\n') + tr("SIMULATION truth: feed error %1 mm").arg(errMm, 0, 'f', 3);
        }
    }
    if (readout_->text() != text) readout_->setText(text);
}

}  // namespace m3::ui
