#include "ui/console/SceneFeeder.hpp"

namespace m3::ui {

namespace {
constexpr double kTrailSpacingM = 0.002;  ///< a new trail point every 2 mm of feed travel
constexpr std::size_t kTrailPoints = 20000;
}  // namespace

SceneBuildWorker::SceneBuildWorker(const Config& config, std::optional<service::PlantDrawing> plant)
    : builder_(config) {
    if (plant) {
        TruthInput t;
        t.model = CableRobotModel::fromConfig(config);
        t.model.towerTopsM = plant->towerTopsM;
        t.model.anchorsM = plant->anchorsM;
        t.cables = plant->cables;
        truth_ = t;
    }
}

void SceneBuildWorker::build(const service::ServiceSnapshot& s, const Polyline& ahead) {
    SceneInput in;
    in.cabinPose = s.cabinEstimatePose;
    bool haveLengths = false;
    for (double l : s.plannedCableLengthsM) haveLengths = haveLengths || l > 0.0;
    if (haveLengths) in.cableLengthsM = s.plannedCableLengthsM;
    if (s.legTargetsM.cwiseAbs().maxCoeff() > 0.0) in.legLengthsM = s.legTargetsM;
    if (s.desiredFeed.positionM.norm() > 0.0) {  // zero until the controller has a path
        in.desiredFeedPositionM = s.desiredFeed.positionM;
        in.desiredFeedAxis = s.desiredFeed.axis;
    }
    in.pathAheadM = ahead;
    in.pathTravelledM = travelled_;
    std::optional<TruthInput> truth = truth_;
    if (truth) {
        truth->cabinPose = s.plantTrueCabinPose;
        truth->cableLengthsM = s.plantCableLengthsM;
    }
    SceneState state = builder_.build(in, truth ? &*truth : nullptr);
    // The travelled path is the controller's feed (where it believes the feed is).
    if (s.haveCabin &&
        (travelled_.empty() || (travelled_.back() - state.feedPositionM).norm() > kTrailSpacingM)) {
        if (travelled_.size() >= kTrailPoints) travelled_.erase(travelled_.begin());
        travelled_.push_back(state.feedPositionM);
    }
    busy.store(false, std::memory_order_release);
    emit built(state);
}

SceneFeeder::SceneFeeder(const Config& config, std::optional<service::PlantDrawing> plant,
                         QObject* parent)
    : QObject(parent) {
    qRegisterMetaType<SceneState>();
    qRegisterMetaType<Polyline>();
    worker_ = new SceneBuildWorker(config, std::move(plant));
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(this, &SceneFeeder::buildRequested, worker_, &SceneBuildWorker::build);
    connect(worker_, &SceneBuildWorker::built, this, &SceneFeeder::sceneReady);
    thread_.setObjectName("console-scene");
    thread_.start();
}

SceneFeeder::~SceneFeeder() {
    thread_.quit();
    thread_.wait();
}

void SceneFeeder::offer(const service::ServiceSnapshot& snapshot) {
    if (worker_->busy.exchange(true, std::memory_order_acq_rel)) return;
    emit buildRequested(snapshot, ahead_);
}

}  // namespace m3::ui
