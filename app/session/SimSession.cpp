#include "app/session/SimSession.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "core/feed/CabinTarget.hpp"
#include "core/planner/ThetaPlanner.hpp"
#include "core/records/FigureStatistics.hpp"
#include "core/runtime/BringUpTimes.hpp"
#include "core/stewart/StewartKinematics.hpp"
#include "core/trajectory/ArcFeedPath.hpp"
#include "core/trajectory/CabinStart.hpp"
#include "core/trajectory/HoldFeedPath.hpp"
#include "core/trajectory/LineFeedPath.hpp"
#include "core/workspace/ReferencePaths.hpp"
#include "drivers/sim/plant/PlantParameters.hpp"

namespace m3::app {

namespace {

// The paper's line experiment starts from L X1 = L X0 + (10.81, 1.753, -0.22) mm (its pose
// vectors' differences carry over unchanged, DESIGN 3.4).
const Vec3 kPaperLineInitialOffsetM(10.81e-3, 1.753e-3, -0.22e-3);
constexpr double kPaperWindMPerS = 1.2;  // the paper's arc experiment
constexpr double kSeriesPeriodS = 0.1;
constexpr double kInitialPhaseS = 20.0;
// Real-time pacing: the last part of each wait before a cycle is spent spinning.
constexpr std::chrono::microseconds kRealTimeSpin{300};

}  // namespace

const char* toString(Scenario scenario) {
    switch (scenario) {
        case Scenario::PaperArc:
            return "paper-arc";
        case Scenario::PaperLine:
            return "paper-line";
        case Scenario::Hold:
            return "hold";
        case Scenario::Observations:
            return "observations";
    }
    return "?";
}

bool parseScenario(const std::string& name, Scenario& out) {
    for (Scenario s : {Scenario::PaperArc, Scenario::PaperLine, Scenario::Hold})
        if (name == toString(s)) {
            out = s;
            return true;
        }
    return false;
}

SimSession::SimSession(const Config& config, const sim::SimSettings& settings,
                       const ScenarioOptions& options)
    : config_(config), settings_(settings), options_(options) {
    // This session wires the simulators; a configuration that asks for hardware is refused
    // rather than silently simulated.
    const struct {
        const char* name;
        DeviceImplementation implementation;
    } devices[] = {{"devices.cable_drives", config.devices.cableDrives.implementation},
                   {"devices.stewart_controller", config.devices.stewartController.implementation},
                   {"devices.pose_tracker", config.devices.poseTracker.implementation}};
    for (const auto& d : devices)
        if (d.implementation != DeviceImplementation::Simulator)
            throw std::runtime_error(std::string(d.name) +
                                     ": implementation 'hardware' is not available in this build "
                                     "(simulator only); the simulated session cannot drive it");
    settings_.seed = options.seed;
    // The configuration's wind as given; the paper's scenarios are run in the paper's wind.
    if (options.hasWind)
        settings_.plant.wind.meanSpeedMPerS = options.windMPerS;
    else if (options.scenario == Scenario::PaperArc || options.scenario == Scenario::PaperLine)
        settings_.plant.wind.meanSpeedMPerS = kPaperWindMPerS;
    plant_ = std::make_unique<sim::Plant>(
        sim::PlantParameters::draw(config_, settings_.plant, settings_.seed));
    const double stepS = settings_.plant.timing.stepS;
    controlPeriodS_ = stepS * std::max(1.0, std::round((1.0 / config_.tracker.rateHz) / stepS));

    // Power up with the winches at the lengths the controller plans for the path's start (the
    // encoders' zero is calibrated there; the plant's own zero offsets make the truth differ).
    const FeedTarget start =
        options_.scenario == Scenario::PaperArc
            ? sampleArc(config_.reflector, ArcPath{}, 1.0).front()
            : feedTargetAt(config_.reflector, zenithFocalPoint(config_.reflector));
    const CabinStart cabin = planCabinStart(config_, start);
    if (!cabin.ok())
        throw std::runtime_error(std::string("scenario start infeasible: ") + cabin.reason);
    startLengthsM_ = cabin.lengthsM;
    startCabinPose_ = cabin.cabinPose;
    const StewartGeometry stewart = StewartGeometry::fromConfig(config_.stewart);
    const sim::PlantSettleResult settled = plant_->settle(
        startLengthsM_, inverseKinematics(stewart, config_.stewart.homePose), startCabinPose_);
    if (!settled.ok)
        throw std::runtime_error(std::string("plant did not settle: ") + settled.reason);

    sim::Plant* plant = plant_.get();
    world_ = std::make_unique<sim::SimWorld>(
        *plant_, [plant](double s) { plant->step(s); }, config_, settings_);
    clock_.advanceTo(world_->timeS());
    controller_ = std::make_unique<Controller>(
        config_, world_->cableDrives(), world_->stewartController(), world_->poseTracker(), clock_);
    if (!options_.recordPath.empty()) {
        records::RunHeader header =
            records::RunHeader::fromConfig(config_, toString(options_.scenario));
        records::RunRecorderOptions recording;
        recording.recordRateHz = options_.recordRateHz;
        if (recording.recordRateHz > 0.0) {
            char notes[96];
            std::snprintf(notes, sizeof notes,
                          "measurements, errors and leg setpoints recorded at %g Hz",
                          recording.recordRateHz);
            header.notes = notes;
        }
        recorder_ = std::make_unique<records::RunRecorder>(options_.recordPath, header, recording);
    }
}

SimSession::~SimSession() {
    controller_.reset();  // stops the planner worker before the clock goes
    clock_.interrupt();
    if (recorder_) recorder_->close();
}

void SimSession::advance(double durationS) {
    const auto cycles = static_cast<std::int64_t>(std::llround(durationS / controlPeriodS_));
    for (std::int64_t c = 0; c < std::max<std::int64_t>(1, cycles); ++c) cycleOnce();
}

void SimSession::advanceWorldOnePeriod() {
    world_->advance(controlPeriodS_);
    clock_.advanceTo(world_->timeS());
}

void SimSession::cycleOnce() {
    advanceWorldOnePeriod();
    if (timingLoop_) {
        // Real time: each cycle starts when the wall clock reaches its simulated time (an
        // absolute schedule, so that late cycles do not push the later ones). Sleep to just
        // before it, then spin: a thread woken from sleep starts late and on cold caches.
        const auto due =
            realTimeEpoch_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(clock_.nowS() - realTimeEpochSimS_));
        std::this_thread::sleep_until(due - kRealTimeSpin);
        while (std::chrono::steady_clock::now() < due) {
        }
    }
    const auto wallStart = std::chrono::steady_clock::now();
    controller_->cycle();
    if (timingLoop_) {
        const double computeS =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
        if (lastWallStart_ != std::chrono::steady_clock::time_point{}) {
            const double periodS =
                std::chrono::duration<double>(wallStart - lastWallStart_).count();
            wallPeriodsS_.push_back(periodS);
            const bool overrun = periodS > 1.5 * controlPeriodS_;
            if (overrun) ++overruns_;
            if (recorder_) {
                records::LoopTimingRow row;
                row.timeS = clock_.nowS();
                row.periodS = periodS;
                row.computeS = computeS;
                row.overrun = overrun;
                recorder_->record(row);
            }
        }
        lastWallStart_ = wallStart;
    }
    collect();
}

bool SimSession::bringUp(std::string& reason) {
    const devices::Result activated = controller_->activateDevices();
    if (!activated.ok()) {
        reason = std::string("devices: ") + activated.reason.c_str();
        return false;
    }
    advance(0.1);  // first tracker samples
    for (OperatorCommand c :
         {OperatorCommand::Reset, OperatorCommand::Enable, OperatorCommand::Home}) {
        if (c == OperatorCommand::Reset &&
            controller_->supervisor().state() != SupervisorState::EStop)
            continue;
        const CommandResult r = controller_->command(c);
        if (!r.accepted) {
            reason = r.reason.c_str();
            return false;
        }
        advance(0.05);
    }
    const double homingBoundS = homingTimeBoundS(config_);
    for (double t = 0.0;
         t < homingBoundS && controller_->supervisor().state() != SupervisorState::Homed; t += 0.1)
        advance(0.1);
    if (controller_->supervisor().state() != SupervisorState::Homed) {
        reason = std::string("homing did not finish: state ") +
                 toString(controller_->supervisor().state());
        return false;
    }
    return true;
}

PlatformCalibrationReport SimSession::calibratePlatform(const PlatformCalibrationOptions& options) {
    PlatformCalibrationRun run(
        *controller_, world_->poseTracker(), world_->feedTargetTracker(), config_,
        [this] { cycleOnce(); }, controlPeriodS_);
    return run.run(options);
}

std::shared_ptr<const FeedPath> SimSession::scenarioPath() const {
    switch (options_.scenario) {
        case Scenario::PaperArc:
            return std::make_shared<ArcFeedPath>(config_.reflector, ArcPath{});
        case Scenario::Observations:
            return nullptr;  // the observation runner gives the paths
        case Scenario::Hold:
            return std::make_shared<HoldFeedPath>(
                config_.reflector, zenithFocalPoint(config_.reflector), options_.holdDurationS);
        case Scenario::PaperLine: {
            // Start where the platform, at the paper's L X1, puts the feed on the cabin as the
            // tracker sees it now: the initial error the preadjustment must take up is the paper's.
            Transform cabin = Transform::Identity();
            if (!controller_->measuredCabin(cabin)) return nullptr;
            Transform base = Transform::Identity();
            base.translation() = config_.stewart.baseOriginInCabinM;
            const Vec3 platformHome = config_.stewart.homePose.head<3>();
            const Vec3 start = cabin * base * (platformHome + kPaperLineInitialOffsetM);
            return std::make_shared<LineFeedPath>(config_.reflector, LinePath{}, start);
        }
    }
    return nullptr;
}

bool SimSession::settleAtHome(SupervisorState state, double settleS) {
    // Commanded to the home pose (the positioning move done) and given settleS there.
    const Vec6 homeLegs = inverseKinematics(controller_->stewart(), config_.stewart.homePose);
    double atHomeS = 0.0;
    const double boundS = positioningTimeBoundS(config_) + settleS;
    for (double t = 0.0; t < boundS; t += 0.1) {
        advance(0.1);
        const ControllerSnapshot& s = controller_->snapshot();
        const bool atHome = controller_->supervisor().state() == state &&
                            (s.legTargetsM - homeLegs).cwiseAbs().maxCoeff() < 1e-6;
        atHomeS = atHome ? atHomeS + 0.1 : 0.0;
        if (atHomeS >= settleS) return true;
    }
    return false;
}

bool SimSession::loadScenarioPath(std::string& reason) {
    // The paper's line starts from the cabin as the tracker sees it with the platform at home:
    // wait for the positioning move to end and the cabin to settle before measuring it.
    if (options_.scenario == Scenario::PaperLine && !settleAtHome(SupervisorState::Homed, 2.0)) {
        reason = std::string("platform not at home: state ") +
                 toString(controller_->supervisor().state()) +
                 "; last refusal: " + controller_->snapshot().lastRefusal.c_str();
        return false;
    }
    path_ = scenarioPath();
    ControllerOptions options;
    options.preadjust = options_.preadjust;
    options.outerLoop = options_.outerLoop;
    options.via.rampS = options_.rampS;
    options.planner.minDelayS = options_.plannerDelayMinS;
    options.planner.maxDelayS = options_.plannerDelayMaxS;
    options.planner.delaySeed = options_.seed;
    options.planner.hasInitialTheta = true;
    options.planner.initialThetaRad = startCabinPose_[5];
    const CommandResult r = controller_->loadPath(path_, options);
    if (!r.accepted) {
        reason = r.reason.c_str();
        return false;
    }
    if (settleAtHome(SupervisorState::Ready, 1.0)) return true;
    reason = std::string("path not ready: state ") + toString(controller_->supervisor().state()) +
             "; last refusal: " + controller_->snapshot().lastRefusal.c_str();
    return false;
}

Transform SimSession::trueFeed(const sim::PlantSnapshot& truth) const {
    return truth.feedGlobal;  // the plant's own Stewart geometry and base registration
}

Vec3 SimSession::trueFeedPositionM() const {
    return trueFeed(plant_->snapshot()).translation();
}

void SimSession::recordEvent(const char* name, const std::string& text) {
    if (!recorder_) return;
    records::EventRow row;
    row.timeS = clock_.nowS();
    row.kind = records::EventKind::Event;
    row.setName(name);
    row.setText(text);
    recorder_->record(row);
}

Vec3 SimSession::trueFeedErrorM() const {
    return trueFeed(plant_->snapshot()).translation() -
           controller_->snapshot().desiredFeed.positionM;
}

void SimSession::collect() {
    const ControllerSnapshot& s = controller_->snapshot();
    const double now = clock_.nowS();

    // Alarms, as they come.
    const AlarmLog& log = controller_->supervisor().alarms();
    while (lastAlarmSequence_ < log.latestSequence()) {
        const Alarm* alarm = log.find(++lastAlarmSequence_);
        if (alarm == nullptr) continue;
        alarms_.emplace_back(alarm->text.c_str());
        if (recorder_) {
            records::EventRow row;
            row.timeS = alarm->timeS;
            row.kind = records::EventKind::Alarm;
            row.sequence = alarm->sequence;
            row.code = static_cast<std::int32_t>(alarm->code);
            row.severity = static_cast<std::int32_t>(alarm->severity);
            row.axis = alarm->axis;
            row.setName(toString(alarm->code));
            row.setText(alarm->text.view());
            recorder_->record(row);
        }
    }
    // Every plan received since the last cycle (several may arrive in one).
    for (int k = lastRecordedPlan_ + 1; k <= s.plannedThroughIndex; ++k) {
        const CoarsePlan* plan = controller_->planAt(k);
        lastRecordedPlan_ = k;
        if (plan == nullptr) continue;
        planMs_.push_back(plan->planMs);
        if (recorder_) {
            records::PlannerRow row;
            row.timeS = now;
            row.coarseIndex = plan->index;
            row.thetaRad = plan->thetaRad;
            row.planMs = plan->planMs;
            row.iterations = plan->iterations;
            row.evaluations = plan->evaluations;
            row.status = static_cast<std::int32_t>(plan->status);
            recorder_->record(row);
        }
    }
    if (s.sync.waitEnded && recorder_) {
        records::WaitRow row;
        row.startS = now - s.sync.endedWaitS;
        row.durationS = s.sync.endedWaitS;
        row.coarseIndex = s.sync.endedWaitCoarseIndex;
        recorder_->record(row);
    }
    lastSync_ = s.sync;
    if (recorder_ && s.state != lastState_) {
        records::EventRow row;
        row.timeS = now;
        row.kind = records::EventKind::Event;
        row.code = static_cast<std::int32_t>(s.state);
        row.setName("state");
        std::string text =
            std::string("state ") + toString(lastState_) + " -> " + toString(s.state);
        row.setText(text);
        recorder_->record(row);
    }
    lastState_ = s.state;
    if (recorder_ && s.winchesCommanded) {
        records::CommandRow c;
        c.timeS = now;
        for (int i = 0; i < kCableCount; ++i) {
            c.winchPulses[i] = s.winchOrder.channels[i].pulses;
            c.winchFrequencyHz[i] = s.winchOrder.channels[i].frequencyHz;
        }
        for (int i = 0; i < kLegCount; ++i) c.legSetpointM[i] = s.legTargetsM[i];
        recorder_->record(c);
    }

    // The paper's "measured cabin": the newest locked tracker sample as received.
    if (s.haveTrackerSample && s.trackerSample.lock == devices::TrackerLock::Locked &&
        s.trackerSample.positionM.allFinite()) {
        measuredCabin_.linear() = s.trackerSample.rotation;
        measuredCabin_.translation() = s.trackerSample.positionM;
        haveMeasuredCabin_ = true;
    }

    const bool tracking = s.state == SupervisorState::Tracking;
    const bool preadjusting = s.state == SupervisorState::Preadjusting;
    const bool started = preadjusting || tracking || s.state == SupervisorState::Holding;
    if (started && startS_ < 0.0) startS_ = now;
    if (!started) return;
    started_.add(now);
    loopUs_.push_back(s.loopUs);
    trackerDeviationMax_ = std::max(trackerDeviationMax_, s.trackerDeviationM);
    trackerDeviationChangeMax_ = std::max(trackerDeviationChangeMax_, s.trackerDeviationChangeM);

    // True errors against the simulated world.
    const sim::PlantSnapshot truth = plant_->snapshot();
    const Transform feedTrue = trueFeed(truth);
    const Vec3 cabinError = truth.cabinPose.head<3>() - s.cabinTarget.head<3>();
    const Vec3 feedError = feedTrue.translation() - s.desiredFeed.positionM;
    const double orientationError =
        std::acos(std::clamp(feedTrue.linear().col(2).dot(s.desiredFeed.axis), -1.0, 1.0));
    // The paper's measure of the feed error: the measured cabin and the legs' forward
    // kinematics from their encoders on the controller's nominal geometry.
    bool havePaper = false;
    Vec3 feedErrorPaper = Vec3::Zero();
    if (haveMeasuredCabin_ && (tracking || preadjusting)) {
        const StewartFkResult fk =
            forwardKinematics(controller_->stewart(), s.measuredLegsM, s.platformPose, 1e-9);
        if (fk.status == StewartFkResult::Status::Ok) {
            Transform base = Transform::Identity();
            base.translation() = config_.stewart.baseOriginInCabinM;
            feedErrorPaper = (measuredCabin_ * base * poseToTransform(fk.pose)).translation() -
                             s.desiredFeed.positionM;
            havePaper = true;
        }
    }

    if (havePreviousFeed_)
        maxFeedStepM_ = std::max(maxFeedStepM_, (s.desiredFeed.positionM - previousFeed_).norm());
    previousFeed_ = s.desiredFeed.positionM;
    havePreviousFeed_ = true;

    const double sinceStart = now - startS_;
    if (sinceStart <= kInitialPhaseS) {
        for (int a = 0; a < 3; ++a) {
            cabinMin20_[a] = have20_ ? std::min(cabinMin20_[a], cabinError[a]) : cabinError[a];
            cabinMax20_[a] = have20_ ? std::max(cabinMax20_[a], cabinError[a]) : cabinError[a];
        }
        have20_ = true;
        first20s_.add(now);
    }
    if (preadjusting) {
        preadjusting_.add(now, cabinError, feedError, orientationError);
        if (havePaper) preadjusting_.addPaper(feedErrorPaper);
    }
    if (tracking && statisticsGate_) {
        tracking_.add(now, cabinError, feedError, orientationError);
        if (havePaper) tracking_.addPaper(feedErrorPaper);
        const double worstFeed = feedError.cwiseAbs().maxCoeff();
        if (sinceStart <= kInitialPhaseS) {
            feedPeakInitial_ = std::max(feedPeakInitial_, worstFeed);
            trackingFirst20s_.add(now);
        } else {
            feedPeakSteady_ = std::max(feedPeakSteady_, worstFeed);
            trackingAfter20s_.add(now);
        }
    }

    if (recorder_) {
        records::MeasurementRow m;
        m.timeS = now;
        const Vec6 estimate = transformToPose(s.cabinEstimate);
        for (int k = 0; k < 6; ++k) m.cabinPose[k] = estimate[k];
        for (int i = 0; i < kLegCount; ++i) m.legLengthM[i] = truth.legLengthM[i];
        recorder_->record(m);
        records::ErrorRow e;
        e.timeS = now;
        for (int a = 0; a < 3; ++a) {
            e.cabinErrorM[a] = cabinError[a];
            e.feedErrorM[a] = feedError[a];
        }
        e.feedOrientationErrorRad = orientationError;
        e.trueError = true;
        if (havePaper)
            for (int a = 0; a < 3; ++a) e.feedErrorPaperM[a] = feedErrorPaper[a];
        recorder_->record(e);
        if (s.legsCommanded && !s.winchesCommanded) {
            records::CommandRow c;
            c.timeS = now;
            for (int i = 0; i < kLegCount; ++i) c.legSetpointM[i] = s.legTargetsM[i];
            recorder_->record(c);
        }
        // A headless run outpaces the writer: let it catch up (never in real time).
        if (recorder_->pendingRows() > 8192) recorder_->flush();
    }

    if (now >= nextSeriesS_) {
        nextSeriesS_ = now + kSeriesPeriodS;
        series_.timeS.push_back(sinceStart);
        std::array<double, kCableCount> lengths{};
        for (int i = 0; i < kCableCount; ++i) lengths[i] = plant_->unstretchedLengthM(i);
        series_.unstretchedLengthsM.push_back(lengths);
        series_.thetaDeg.push_back(radToDeg(s.cabinTarget[5]));
        series_.cabinErrorMm.push_back(
            {1e3 * cabinError.x(), 1e3 * cabinError.y(), 1e3 * cabinError.z()});
        series_.feedErrorMm.push_back(
            {1e3 * feedError.x(), 1e3 * feedError.y(), 1e3 * feedError.z()});
    }
}

RunSummary SimSession::summarise(double wallS) {
    RunSummary r;
    r.scenario = toString(options_.scenario);
    r.outerLoop = options_.outerLoop;
    r.rampS = options_.rampS;
    r.finalState = toString(controller_->supervisor().state());
    r.alarms = alarms_;
    r.sampleRateHz = 1.0 / controlPeriodS_;
    r.tracking = tracking_.figures(r.sampleRateHz);
    r.preadjusting = preadjusting_.figures(r.sampleRateHz);
    r.started = started_;
    r.first20s = first20s_;
    r.trackingFirst20s = trackingFirst20s_;
    r.trackingAfter20s = trackingAfter20s_;
    r.samples = r.tracking.span.samples;
    r.cabinErrorMm = r.tracking.cabinErrorMm;
    r.feedErrorMm = r.tracking.feedErrorMm;
    r.feedOrientationErrorArcmin = r.tracking.feedOrientationErrorArcmin;
    r.cabinReductionPercent = r.tracking.reductionHorizontalPercent;
    r.plans = static_cast<int>(planMs_.size());
    r.waitCount = lastSync_.waitCount;
    r.waitTotalS = lastSync_.totalWaitS;
    r.plannerMsMedian = records::percentile(planMs_, 0.5).value_or(0.0);
    r.plannerMsP99 = records::percentile(planMs_, 0.99).value_or(0.0);
    r.plannerMsMax = planMs_.empty() ? 0.0 : *std::max_element(planMs_.begin(), planMs_.end());
    r.loopUsMedian = records::percentile(loopUs_, 0.5).value_or(0.0);
    r.loopUsP99 = records::percentile(loopUs_, 0.99).value_or(0.0);
    r.loopUsMax = loopUs_.empty() ? 0.0 : *std::max_element(loopUs_.begin(), loopUs_.end());
    r.simTimeS = clock_.nowS();
    r.wallS = wallS;
    r.maxFeedStepMm = 1e3 * maxFeedStepM_;
    for (int a = 0; a < 3; ++a)
        r.cabinPeakToPeakFirst20sMm =
            std::max(r.cabinPeakToPeakFirst20sMm, 1e3 * (cabinMax20_[a] - cabinMin20_[a]));
    r.feedPeakInitialMm = 1e3 * feedPeakInitial_;
    r.feedPeakSteadyMm = 1e3 * feedPeakSteady_;
    r.trackerDeviationMaxMm = 1e3 * trackerDeviationMax_;
    r.trackerDeviationChangeMaxMm = 1e3 * trackerDeviationChangeMax_;
    r.preadjustFrom = controller_->preadjustFrom();
    r.preadjustTo = controller_->preadjustTo();
    r.series = series_;
    if (!wallPeriodsS_.empty()) {
        std::vector<double> jitter;
        jitter.reserve(wallPeriodsS_.size());
        for (double p : wallPeriodsS_) jitter.push_back(std::abs(p - controlPeriodS_));
        r.loopTiming.cycles = static_cast<int>(wallPeriodsS_.size());
        r.loopTiming.periodMsMedian = 1e3 * *records::percentile(wallPeriodsS_, 0.5);
        r.loopTiming.jitterMsP99 = 1e3 * *records::percentile(jitter, 0.99);
        r.loopTiming.jitterMsMax = 1e3 * *std::max_element(jitter.begin(), jitter.end());
        r.loopTiming.overruns = overruns_;
    }
    return r;
}

RunSummary SimSession::run() {
    const auto wallStart = std::chrono::steady_clock::now();
    const auto wall = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    };
    // A stop asked for by a signal (only a flag, set by the handler): looked at between the
    // phases and every cycle. The machine stops as on the operator's e-stop, with the stop's
    // reason in the record, and the run ends not completed.
    std::string stopReason;
    const auto stopAsked = [&] {
        const int signal =
            options_.stopSignal ? options_.stopSignal->load(std::memory_order_relaxed) : 0;
        if (signal != 0 && stopReason.empty()) {
            const char* name = sigabbrev_np(signal);
            stopReason = name ? std::string("stopped by SIG") + name
                              : "stopped by signal " + std::to_string(signal);
        }
        return !stopReason.empty();
    };
    const auto stopped = [&] {
        if (recorder_) {
            records::EventRow row;
            row.timeS = clock_.nowS();
            row.kind = records::EventKind::Event;
            row.setName("stop");
            row.setText(stopReason);
            recorder_->record(row);
        }
        controller_->command(OperatorCommand::EStop);
        advance(0.1);  // the stop reaches the devices and the record
        if (recorder_) recorder_->flush();
        RunSummary summary = summarise(wall());
        summary.stopReason = stopReason;
        summary.stopSignal = options_.stopSignal ? options_.stopSignal->load() : 0;
        return summary;
    };
    std::string reason;
    if (stopAsked()) return stopped();
    if (!bringUp(reason) || stopAsked() || !loadScenarioPath(reason)) {
        if (stopAsked()) return stopped();
        RunSummary failed = summarise(wall());
        failed.alarms.push_back(reason);
        failed.stopReason = reason;
        return failed;
    }
    if (stopAsked()) return stopped();
    if (options_.realTime) {
        timingLoop_ = true;
        realTimeEpoch_ = std::chrono::steady_clock::now();
        realTimeEpochSimS_ = clock_.nowS();
        if (recorder_) {
            // Controller time against the wall clock from here on, for reading the record.
            const double unixS =
                std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
                    .count();
            char text[96];
            std::snprintf(text, sizeof text, "paced to the wall clock from here: unix %.6f s",
                          unixS);
            records::EventRow row;
            row.timeS = realTimeEpochSimS_;
            row.kind = records::EventKind::Event;
            row.setName("real_time");
            row.setText(text);
            recorder_->record(row);
        }
    }
    const CommandResult started = controller_->command(OperatorCommand::Start);
    if (!started.accepted) {
        RunSummary failed = summarise(wall());
        failed.alarms.emplace_back(started.reason.c_str());
        failed.stopReason = std::string("start refused: ") + started.reason.c_str();
        return failed;
    }
    const double limitS = options_.maxSimTimeS > 0.0
                              ? options_.maxSimTimeS
                              : 2.0 * controller_->plan()->nominalDurationS() + 60.0 +
                                    options_.plannerDelayMaxS * controller_->plan()->coarseCount();
    const double endS = clock_.nowS() + limitS;
    double heldSinceS = -1.0;
    while (clock_.nowS() < endS) {
        if (stopAsked()) return stopped();
        cycleOnce();
        const SupervisorState state = controller_->supervisor().state();
        if (controller_->snapshot().pathFinished || state == SupervisorState::Fault ||
            state == SupervisorState::EStop)
            break;
        if (state != SupervisorState::Holding) {
            heldSinceS = -1.0;
        } else if (heldSinceS < 0.0) {
            heldSinceS = clock_.nowS();
        } else if (clock_.nowS() - heldSinceS >= options_.heldRunEndS) {
            break;
        }
    }
    if (recorder_) recorder_->flush();
    RunSummary summary = summarise(wall());
    summary.completed = controller_->snapshot().pathFinished;
    if (!summary.completed) {
        summary.stopReason = controller_->supervisor().stopReason().c_str();
        if (summary.stopReason.empty())
            summary.stopReason = "time limit reached (" + std::to_string(limitS) + " s)";
    }
    return summary;
}

}  // namespace m3::app
