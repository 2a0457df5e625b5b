#include "core/runtime/Controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <Eigen/LU>

#include "core/feed/FeedOrientation.hpp"
#include "core/runtime/BringUpTimes.hpp"
#include "core/stewart/StewartKinematics.hpp"

namespace m3 {

namespace {

// Leg moves the controller makes on its own (going home, the preadjustment's fastest form)
// stay this far inside the actuators' speed and acceleration limits.
constexpr double kLegRateMargin = 0.9;
// How much of the gap between the card's reported pending count and the scheduled one each
// winch order takes up.
constexpr double kPendingCorrection = 0.1;

std::array<devices::PulseQuantiser, kCableCount> makeQuantisers(const devices::CableUnits& units) {
    return {devices::PulseQuantiser(units), devices::PulseQuantiser(units),
            devices::PulseQuantiser(units), devices::PulseQuantiser(units),
            devices::PulseQuantiser(units), devices::PulseQuantiser(units)};
}

// Difference of two pose vectors (translation and small X-Y-Z angles), for offsets that are
// applied to a pose and decay to zero.
Vec6 poseOffset(const Vec6& to, const Vec6& from) {
    return to - from;
}

template <typename... Args>
SafetyText formatted(const char* pattern, Args... args) {
    SafetyText text;
    text.format(pattern, args...);
    return text;
}

}  // namespace

Controller::Controller(const Config& config, devices::CableDrives& drives,
                       devices::StewartController& legs, devices::PoseTracker& tracker,
                       Clock& clock)
    : config_(config),
      drives_(drives),
      legs_(legs),
      tracker_(tracker),
      clock_(clock),
      stewart_(StewartGeometry::fromConfig(config.stewart)),
      homeLegsM_(inverseKinematics(stewart_, config.stewart.homePose)),
      cableUnits_(config.winch),
      legUnits_(config.stewart),
      supervisor_(SafetyLimits::fromConfig(config)),
      estimator_(CabinEstimatorSettings::fromConfig(config)),
      monitor_(DeviceMonitorSettings::fromConfig(config, supervisor_.limits())),
      consistency_(supervisor_.limits()),
      quantisers_(makeQuantisers(cableUnits_)),
      deviation_(config.compensation.deviationFilterHz, config.compensation.deviationFilterKind),
      jogLimits_(config, supervisor_.limits().legCommandMarginM) {
    baseInCabin_.translation() = config.stewart.baseOriginInCabinM;
    // A continuous cabin jog's way: a point every cabin_check_spacing_m over its range, and
    // those the bisection at its limit adds.
    jogCabinPoints_.reserve(static_cast<std::size_t>(std::ceil(config.jog.continuousRangeM /
                                                               config.jog.cabinCheckSpacingM)) +
                            64);
    lastCycleS_ = clock.nowS();
}

Controller::~Controller() {
    if (worker_) worker_->stop();
}

devices::Result Controller::activateDevices() {
    devices::Device* devices[] = {&drives_, &legs_, &tracker_};
    for (devices::Device* device : devices) {
        if (device->status().state == devices::LifecycleState::Unconfigured) {
            const devices::Result r = device->configure();
            if (!r.ok()) return r;
        }
        if (device->status().state == devices::LifecycleState::Inactive) {
            const devices::Result r = device->activate();
            if (!r.ok()) return r;
        }
    }
    return devices::Result::success();
}

void Controller::stopWinches() {
    // The card discards what it still holds: those pulses are owed to the plan and go out
    // again when the winches may move (commandOwedPulses), so no length is lost by a hold.
    devices::CableDrivesFeedback before;
    const bool known = drives_.read(before).ok() && std::isfinite(before.timestampS);
    // An active card must take the stop; one in Error or inactive emits nothing anyway.
    const bool active = drives_.status().state == devices::LifecycleState::Active;
    const devices::Result stopped = drives_.stop();
    if (active) monitor_.noteDrivesCommand(stopped, clock_.nowS(), "the stop");
    monitor_.drivesStopped();
    if (known) {
        for (int i = 0; i < kCableCount; ++i) {
            // Only counts the card can hold (a corrupt frame is no count).
            const std::int64_t pending = std::clamp<std::int64_t>(
                before.pendingPulses[i], -(std::int64_t{1} << 32), std::int64_t{1} << 32);
            owedPulses_[i] += pending;
            issuedPulses_[i] -= pending;
        }
    }
    partRatePulsesPerS_.fill(0.0);  // nothing pending any more
    owedStretchActive_ = false;     // what is owed now goes out on the next stretch
}

void Controller::disableLegs() {
    // An active motion controller must take it; one in Error has its amplifiers off already.
    const bool active = legs_.status().state == devices::LifecycleState::Active;
    const devices::Result disabled = legs_.disable();
    if (active) monitor_.noteLegsCommand(disabled, clock_.nowS(), "the disable");
}

void Controller::refuse(const SafetyText& reason) {
    snapshot_.lastRefusal = reason;
}

CommandResult Controller::command(OperatorCommand command) {
    const double now = clock_.nowS();
    CommandResult result = supervisor_.command(command, now);
    if (!result.accepted) {
        refuse(result.reason);
        return result;
    }
    // Any mode change cancels a jog.
    endJog("jog cancelled: the command %s", toString(command), true);
    switch (command) {
        case OperatorCommand::Enable: {
            const devices::Result r = legs_.enable();
            if (!r.ok()) refuse(formatted("enable: %s", r.reason.c_str()));
            break;
        }
        case OperatorCommand::Disable:
        case OperatorCommand::EStop:
            stopWinches();
            disableLegs();
            if (worker_ && command == OperatorCommand::EStop) worker_->stop();
            break;
        case OperatorCommand::Home: {
            worker_.reset();
            plan_.reset();
            sync_.reset();
            const devices::Result legsHome = legs_.home();
            const devices::Result drivesHome = drives_.home();
            monitor_.rebaseDrives();  // the encoders count from here now
            estimator_.reset();       // re-acquire the cabin from scratch
            consistency_.reset();
            if (!legsHome.ok()) refuse(formatted("home: %s", legsHome.reason.c_str()));
            if (!drivesHome.ok()) refuse(formatted("home: %s", drivesHome.reason.c_str()));
            homingRequested_ = true;
            haveLegTargets_ = false;
            legsJogged_ = false;           // homing ends with the platform at home
            cableReferenceKnown_ = false;  // the encoders' zero moved
            cableJogOrdered_ = false;
            options_.holdPlatformAfterPath = false;  // homing ends with the platform at home
            for (auto& q : quantisers_) q.reset();
            commandedCoarse_ = 0;
            orderedToProgress_ = 0.0;
            issuedPulses_.fill(0);
            owedPulses_.fill(0);
            owedStretchActive_ = false;
            arrivedIndex_ = -1;
            break;
        }
        case OperatorCommand::Start:
            beginPreadjust(now);
            break;
        case OperatorCommand::Hold:
            stopWinches();
            break;
        case OperatorCommand::Resume:
            break;
        case OperatorCommand::Abort:
            stopWinches();
            owedPulses_.fill(0);  // the path is given up
            owedStretchActive_ = false;
            if (worker_) worker_->stop();
            worker_.reset();
            sync_.reset();
            plan_.reset();
            preadjusting_ = false;
            // A tracker held off by implausible data is taken afresh: the operator's decision.
            estimator_.reset();
            consistency_.reset();
            break;
        case OperatorCommand::Reset: {
            devices::Device* devices[] = {&drives_, &legs_, &tracker_};
            for (devices::Device* device : devices)
                if (device->status().state == devices::LifecycleState::Error) device->reset();
            activateDevices();
            break;
        }
    }
    return result;
}

CommandResult Controller::loadPath(std::shared_ptr<const FeedPath> path,
                                   const ControllerOptions& options) {
    CommandResult result;
    result.before = result.after = supervisor_.state();
    if (supervisor_.state() != SupervisorState::Homed &&
        supervisor_.state() != SupervisorState::Ready) {
        result.reason.format("load path refused: state %s (homed or ready needed)",
                             toString(supervisor_.state()));
        refuse(result.reason);
        return result;
    }
    if (!path) {
        result.reason.format("load path refused: no path");
        refuse(result.reason);
        return result;
    }
    endJog("jog cancelled: %s", "a path was loaded", true);
    legsJogged_ = false;  // Ready: the platform goes to its home pose
    options_ = options;
    if (worker_) worker_->stop();
    worker_.reset();
    plan_ = std::make_unique<ViaPointPlan>(std::move(path), config_, options.via);
    sync_ = std::make_unique<JudgeAndWait>(*plan_);
    worker_ = std::make_unique<MacroPlanWorker>(config_, *plan_, clock_, options.planner);
    plannedThrough_ = -1;
    planFailed_ = false;
    outerCorrectionM_.fill(0.0);
    deviation_.reset();
    commandedCoarse_ = 0;
    orderedToProgress_ = 0.0;
    owedPulses_.fill(0);
    owedStretchActive_ = false;
    arrivedIndex_ = -1;
    snapshot_.pathFinished = false;
    for (auto& q : quantisers_) q.reset();
    worker_->start();
    result.accepted = true;
    return result;
}

bool Controller::measuredCabin(Transform& out) const {
    CabinPrediction prediction;
    if (!estimator_.predict(clock_.nowS(), prediction)) return false;
    out = prediction.pose;
    return true;
}

const CoarsePlan* Controller::planAt(int index) const {
    if (index < 0 || index > plannedThrough_) return nullptr;
    const CoarsePlan& p = plans_[static_cast<std::size_t>(index) % plans_.size()];
    return p.index == index ? &p : nullptr;
}

void Controller::readDevices(double nowS) {
    devices::PoseSample sample;
    const devices::Result latest = tracker_.latest(sample);
    monitor_.checkTracker(latest, tracker_.status(), nowS);
    if (latest.ok() && (!haveTrackerSample_ || sample.sequence != lastTrackerSequence_)) {
        haveTrackerSample_ = true;
        lastTrackerSequence_ = sample.sequence;
        trackerSample_ = sample;
        estimator_.update(TrackerSample::fromDevice(sample));  // it judges lock and values
    }

    // Feedback is used only once the monitor has passed it: never arithmetic on a corrupt
    // frame; the last good feedback stands in until the supervisor stops the machine.
    devices::CableDrivesFeedback drives;
    const devices::Result drivesRead = drives_.read(drives);
    if (monitor_.checkDrives(drivesRead, drives, drives_.status(), orderedSinceRead_, nowS))
        drivesFeedback_ = drives;
    else if (drivesRead.ok())
        drivesFeedback_.channelFaults = drives.channelFaults;  // flags: safe whatever the rest
    orderedSinceRead_.fill(0);

    devices::StewartFeedback legs;
    const devices::Result legsRead = legs_.read(legs);
    if (legsRead.ok() && legs.homing != previousHoming_) monitor_.rebaseLegs();  // a new zero
    std::array<std::int64_t, kLegCount> commandedCounts{};
    for (int i = 0; i < kLegCount; ++i)
        commandedCounts[i] = legUnits_.countsFromLength(lastLegTargetsM_[i]);
    const bool legsGood = monitor_.checkLegs(legsRead, legs, legs_.status(), commandedCounts,
                                             legsCommandedLastCycle_ && haveLegTargets_, nowS);
    if (!legsGood && legsRead.ok()) legsFeedback_.axisFaults = legs.axisFaults;
    if (legsGood) {
        legsFeedback_ = legs;
        const double dt = nowS - lastCycleS_;
        for (int i = 0; i < kLegCount; ++i)
            measuredLegsM_[i] = legUnits_.lengthFromCounts(legsFeedback_.lengthCounts[i]);
        // Homing moves the zero: the lengths jump, the legs did not.
        const bool zeroMoved = legsFeedback_.homing != previousHoming_;
        previousHoming_ = legsFeedback_.homing;
        if (zeroMoved) legSpeedsMPerS_.setZero();
        if (!firstCycle_ && dt > 0.0 && !zeroMoved) {
            // First-order filter of the finite difference: encoder steps are 0.6 µm.
            const Vec6 raw = (measuredLegsM_ - previousLegsM_) / dt;
            legSpeedsMPerS_ += std::min(1.0, dt / 0.01) * (raw - legSpeedsMPerS_);
        }
        previousLegsM_ = measuredLegsM_;
    }
}

void Controller::takePlans() {
    if (!worker_) return;
    CoarsePlan plan;
    while (true) {
        const PlanPoll poll = worker_->poll(plan);
        if (poll != PlanPoll::Ready) break;
        plans_[static_cast<std::size_t>(plan.index) % plans_.size()] = plan;
        if (plan.status != ThetaPlanStatus::Ok) {
            planFailure_ =
                formatted("planner: coarse point %d infeasible: %s", plan.index, plan.reason);
            planFailed_ = true;
            refuse(planFailure_);
            break;
        }
        plannedThrough_ = plan.index;
        if (plan.index == 0) {
            // N_0: the winch encoders' zero stands for the lengths at homing, which the
            // session calibrates to N_0's planned lengths; nothing to move.
            for (int i = 0; i < kCableCount; ++i)
                targetPulses_[0][i] = issuedPulses_[i] = drivesFeedback_.encoderCounts[i];
            supervisor_.notify(SupervisorEvent::PathLoaded, clock_.nowS());
        }
    }
}

void Controller::updateArrival() {
    if (plannedThrough_ < 0) return;
    const auto& target =
        targetPulses_[static_cast<std::size_t>(commandedCoarse_) % targetPulses_.size()];
    const double tolPulses = cableUnits_.pulsesFromMetres(options_.winchArrivalToleranceM);
    bool arrived = true;
    arrivalGapM_ = 0.0;
    for (int i = 0; i < kCableCount; ++i) {
        const double gapPulses =
            std::abs(static_cast<double>(drivesFeedback_.encoderCounts[i] - target[i]));
        if (gapPulses > tolPulses) arrived = false;
        if (cableUnits_.metresFromPulses(gapPulses) > arrivalGapM_) {
            arrivalGapM_ = cableUnits_.metresFromPulses(gapPulses);
            arrivalGapWinch_ = i;
        }
    }
    if (arrived) arrivedIndex_ = std::max(arrivedIndex_, commandedCoarse_);
}

double Controller::nextPartEnd(int step, double fromProgress) const {
    const double end = plan_->fineIndexOfCoarse(step + 1);
    if (sync_->stepAtCruise(step)) return end;
    // What is left of the step, cut in parts of equal motion time of about one order period:
    // the winches' speed changes by the same small amount at each. Recomputed from where the
    // ordering stands, so that a new time law (a restart) re-cuts only what is left.
    const double t0 = sync_->motionTimeAt(fromProgress);
    const double t1 = sync_->motionTimeAt(end);
    const double period = std::max(1e-3, options_.winchOrderPeriodInRampsS);
    const int parts =
        std::clamp(static_cast<int>(std::ceil((t1 - t0) / period - 1e-9)), 1, kMaxPartsPerStep);
    if (parts == 1) return end;
    return std::min(end, sync_->progressAtMotionTime(t0 + (t1 - t0) / parts));
}

void Controller::commandDueWinchOrders(double nowS, double cyclePeriodS) {
    const double progress = snapshot_.sync.fineProgress;
    // While the feed moves, a part (the whole step at cruise) is ordered winchOrderLeadS before
    // the feed reaches its start, so that the card has it before the previous part runs out and
    // the pulse train never pauses (a pause is a velocity dip that shakes the cabin). Held at a
    // synchronised point, the feed must have left it. Never beyond what is planned, never a
    // step ahead of winches not yet seen at its start, and a bounded number of orders a cycle.
    const bool moving = snapshot_.sync.status == SyncStatus::Moving;
    const double leadS = std::max(options_.winchOrderLeadS, 2.5 * cyclePeriodS);
    const double nowMotionS = sync_->motionTimeAt(progress);
    const double dueMotionS = nowMotionS + (moving ? leadS : 0.0);
    int sent = 0;
    if (moving) commandOwedPulses(progress, nowMotionS, dueMotionS, nowS);
    while (commandedCoarse_ + 1 <= plannedThrough_ && commandedCoarse_ < plan_->stepCount() &&
           sent < kMaxWinchOrdersPerCycle) {
        const int step = commandedCoarse_;
        const double start = orderedToProgress_;
        const bool firstPart = start <= plan_->fineIndexOfCoarse(step);
        const bool left = progress > start + 1e-9;
        const bool early = moving && dueMotionS > sync_->motionTimeAt(start) &&
                           (!firstPart || arrivedIndex_ >= step);
        if (!left && !early) break;
        const double end = nextPartEnd(step, start);
        if (!commandWinchPart(step, start, end, firstPart, nowMotionS, nowS)) return;
        ++sent;
        orderedToProgress_ = end;
        if (end >= plan_->fineIndexOfCoarse(step + 1)) {
            commandedCoarse_ = step + 1;
            orderedToProgress_ = plan_->fineIndexOfCoarse(commandedCoarse_);
        }
    }
}

bool Controller::sendWinchOrder(const std::array<std::int64_t, kCableCount>& pulses,
                                const std::array<double, kCableCount>& idealPulses, double aheadS,
                                double spanS, double nowS) {
    // The order goes out a little before its stretch begins (aheadS, the lead); the card then
    // emits what is left of the previous order at the new frequency too. So the frequency
    // spreads that rest, as scheduled, and this order over the time to the stretch's end: the
    // train keeps to the schedule through a ramp instead of drifting ahead of it. The exact
    // rate, not the rounded count over the duration: rounded counts make the speed jump by a
    // pulse per order in patterns whose frequencies sweep through the cabin's modes in a ramp
    // (the card carries its phase while pulses are pending).
    devices::PulseCommand order;
    std::array<double, kCableCount> rates{};
    for (int i = 0; i < kCableCount; ++i) {
        // What the card still holds: as scheduled, nudged towards the count it reports so that
        // no error persists (the count alone is a whole number, whose jitter at a few pulses
        // an order would shake the cabin).
        const double scheduled = partRatePulsesPerS_[i] * aheadS;
        const double held =
            scheduled + kPendingCorrection *
                            (static_cast<double>(drivesFeedback_.pendingPulses[i]) - scheduled);
        rates[i] = idealPulses[i] / spanS;
        order.channels[i].pulses = static_cast<std::int32_t>(pulses[i]);
        order.channels[i].frequencyHz =
            pulses[i] == 0 ? 0.0
                           : std::max(1.0, std::abs(held + idealPulses[i]) / (aheadS + spanS));
    }
    SafetyText reason;
    if (!supervisor_.gateWinchCommand(order, nowS, reason)) {
        refuse(reason);
        return false;
    }
    const devices::Result r = drives_.command(order);
    monitor_.noteDrivesCommand(r, nowS);
    if (!r.ok()) {
        refuse(formatted("winch command: %s", r.reason.c_str()));
        return false;
    }
    for (int i = 0; i < kCableCount; ++i) {
        issuedPulses_[i] += pulses[i];
        orderedSinceRead_[i] += pulses[i];
        if (pulses[i] != 0) partRatePulsesPerS_[i] = rates[i];  // 0 pulses: the card keeps on
    }
    snapshot_.winchOrder = order;
    snapshot_.winchesCommanded = true;
    return true;
}

void Controller::commandOwedPulses(double progress, double nowMotionS, double dueMotionS,
                                   double nowS) {
    bool owed = false;
    for (const std::int64_t p : owedPulses_) owed = owed || p != 0;
    if (!owed) {
        owedStretchActive_ = false;
        return;
    }
    if (!owedStretchActive_) {
        // Owed since a stop: what the stopped orders still had to wind, due between here and
        // the end of the last order, where the next part begins. They go out in slices along
        // the feed's law (which sets off again from rest), as the parts do.
        owedStretchActive_ = true;
        owedFromProgress_ = progress;
        owedToProgress_ = std::max(progress, orderedToProgress_);
        owedSliceStart_ = progress;
        owedTotal_ = owedPulses_;
        owedSent_.fill(0);
    }
    const double startS = sync_->motionTimeAt(owedSliceStart_);
    if (!(dueMotionS > startS)) return;
    const double endS = sync_->motionTimeAt(owedToProgress_);
    const double period = std::max(1e-3, options_.winchOrderPeriodInRampsS);
    double sliceEnd = owedToProgress_;
    if (endS - startS > 1.5 * period)
        sliceEnd = std::min(owedToProgress_, sync_->progressAtMotionTime(startS + period));
    const double span = owedToProgress_ - owedFromProgress_;
    const double before = span > 0.0 ? (owedSliceStart_ - owedFromProgress_) / span : 0.0;
    const double after = span > 0.0 ? (sliceEnd - owedFromProgress_) / span : 1.0;
    std::array<std::int64_t, kCableCount> pulses{};
    std::array<double, kCableCount> ideal{};
    for (int i = 0; i < kCableCount; ++i) {
        const double total = static_cast<double>(owedTotal_[i]);
        pulses[i] = std::llround(total * after) - owedSent_[i];
        ideal[i] = total * (after - before);
    }
    if (!sendWinchOrder(pulses, ideal, std::max(0.0, startS - nowMotionS),
                        std::max(1e-3, sync_->motionTimeAt(sliceEnd) - startS), nowS))
        return;
    for (int i = 0; i < kCableCount; ++i) {
        owedSent_[i] += pulses[i];
        owedPulses_[i] -= pulses[i];
    }
    owedSliceStart_ = sliceEnd;
    if (sliceEnd >= owedToProgress_) owedStretchActive_ = false;  // what is left is rounding
}

bool Controller::commandWinchPart(int step, double fineFrom, double fineTo, bool firstPart,
                                  double nowMotionS, double nowS) {
    const CoarsePlan* from = planAt(step);
    const CoarsePlan* to = planAt(step + 1);
    if (from == nullptr || to == nullptr) return false;
    const auto& previous = targetPulses_[static_cast<std::size_t>(step) % targetPulses_.size()];
    auto& target = targetPulses_[static_cast<std::size_t>(step + 1) % targetPulses_.size()];
    // The cable lengths change linearly along the step; fine points are even along it.
    const double share = (fineTo - fineFrom) / plan_->finePerStep();
    const double fromS = sync_->motionTimeAt(fineFrom);
    if (firstPart) {
        // Outer loop: the lengths that would take the cabin from where the tracker sees it (its
        // low-passed deviation from the plan) back to the plan, approached at the loop's gain.
        stepCorrectionM_.fill(0.0);
        if (options_.outerLoop && deviation_.seeded()) {
            const double stepS = sync_->motionTimeAt(plan_->fineIndexOfCoarse(step + 1)) - fromS;
            const Eigen::Matrix<double, kCableCount, 1> wanted =
                -(to->lengthJacobian * deviation_.value());
            for (int i = 0; i < kCableCount; ++i) {
                const double correction =
                    options_.outerLoopGainPerS * stepS * (wanted[i] - outerCorrectionM_[i]);
                const double limit = options_.outerLoopMaxRateMPerS * stepS;
                stepCorrectionM_[i] =
                    std::isfinite(correction) ? std::clamp(correction, -limit, limit) : 0.0;
            }
        }
    }
    std::array<devices::PulseQuantiser, kCableCount> quantisers = quantisers_;
    std::array<std::int64_t, kCableCount> pulses{};
    std::array<double, kCableCount> ideal{};
    for (int i = 0; i < kCableCount; ++i) {
        const double deltaM =
            (to->unstretchedLengthsM[i] - from->unstretchedLengthsM[i] + stepCorrectionM_[i]) *
            share;
        pulses[i] = quantisers[i].take(deltaM);
        ideal[i] = cableUnits_.pulsesFromMetres(deltaM);
    }
    if (!sendWinchOrder(pulses, ideal, std::max(0.0, fromS - nowMotionS),
                        std::max(1e-3, sync_->motionTimeAt(fineTo) - fromS), nowS))
        return false;
    // Sent: only now do the quantisers' remainders and the totals move on.
    quantisers_ = quantisers;
    for (int i = 0; i < kCableCount; ++i) {
        if (firstPart) target[i] = previous[i];
        target[i] += pulses[i];
        outerCorrectionM_[i] += stepCorrectionM_[i] * share;
    }
    return true;
}

// The compensation's bandwidth and why it is bounded: DeviationFilter.cpp.
Transform Controller::compensatedCabin(const Transform& estimate, double dtS) {
    const Vec6& planned = snapshot_.cabinTarget;  // this cycle's, after judge-and-wait
    if (!plan_ || planned == Vec6::Zero()) return estimate;
    const Transform plan = poseToTransform(planned);
    Vec6 measured;
    measured << estimate.translation() - plan.translation(),
        rotationVector(estimate.linear() * plan.linear().transpose());
    const Vec6& deviation = deviation_.update(measured, dtS);
    Transform out = Transform::Identity();
    out.translation() = plan.translation() + deviation.head<3>();
    const Vec3 r = deviation.tail<3>();
    out.linear() = (r.norm() > 0.0 ? Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix()
                                   : Mat3::Identity()) *
                   plan.linear();
    return out;
}

bool Controller::computePlatformPose(const FeedTarget& feed, Vec6& poseLocal) {
    CabinPrediction prediction;
    if (!estimator_.predict(clock_.nowS() + config_.compensation.predictionLeadS, prediction))
        return false;
    prediction.pose = compensatedCabin(prediction.pose, std::max(0.0, clock_.nowS() - lastCycleS_));
    snapshot_.haveCabin = true;
    snapshot_.cabinEstimate = prediction.pose;
    Transform feedPose = Transform::Identity();
    feedPose.translation() = feed.positionM;
    feedPose.linear() =
        feedRotation(prediction.pose.linear(), feed.positionM, config_.reflector.centreM);
    snapshot_.desiredFeedRotation = feedPose.linear();
    poseLocal = platformPoseLocal(prediction.pose, baseInCabin_, feedPose);
    return poseLocal.allFinite();
}

void Controller::beginPreadjust(double nowS) {
    // L X0: where the platform was last commanded (forward kinematics of the leg targets, so
    // that the first preadjustment command continues the last one); L X1: where the path's
    // first point needs it at the cabin's present pose.
    const StewartFkResult fk = forwardKinematics(
        stewart_, haveLegTargets_ ? lastLegTargetsM_ : measuredLegsM_, homePose());
    preadjustFrom_ = fk.status == StewartFkResult::Status::Ok ? fk.pose : homePose();
    Vec6 live = homePose();
    if (plan_) computePlatformPose(plan_->desiredFeedAt(0.0), live);
    preadjustTo_ = live;
    PreadjustInput input;
    input.from = preadjustFrom_;
    input.to = preadjustTo_;
    input.lambdaTranslation = options_.lambdaTranslation;
    input.lambdaRotation = options_.lambdaRotation;
    if (options_.preadjust) {
        input.durationS = options_.preadjustDurationS;
    } else {
        // Without the preadjustment the platform makes up the error at once, as fast as its
        // legs allow: the shortest trapezoid whose peak speed and acceleration stay within
        // the limits (a proxy on the platform's translation; rotation follows the same clock).
        const double distance = (preadjustTo_.head<3>() - preadjustFrom_.head<3>()).norm();
        const double vMax = kLegRateMargin * config_.stewart.legMaxSpeedMPerS;
        const double aMax = kLegRateMargin * config_.stewart.legMaxAccelMPerS2;
        // Eqs. 6-9: Vm = (1 + lambda) D / t_f and t_at = t_f lambda / (1 + lambda), so the
        // peak acceleration is (1 + lambda)^2 D / (lambda t_f^2). Rotation enters through the
        // arc it turns the platform's joint circle by.
        const double arcM = 0.5 * config_.stewart.platformJointCircleDiameterM *
                            (preadjustTo_.tail<3>() - preadjustFrom_.tail<3>()).norm();
        const double d = distance + arcM;
        const double lambda = input.lambdaTranslation;
        const double tSpeed = (1.0 + lambda) * d / vMax;
        const double tAccel = (1.0 + lambda) * std::sqrt(d / (lambda * aMax));
        input.durationS = std::max({0.05, tSpeed, tAccel});
    }
    preadjust_.plan(input);
    preadjustStartS_ = nowS;
    preadjusting_ = true;
    if (!options_.preadjust) {
        // Tracking starts at once; the platform catches up with the error while the feed moves.
        supervisor_.notify(SupervisorEvent::PreadjustDone, nowS);
    }
}

void Controller::superviseTracker(double nowS, const TrackerHealth& health,
                                  const Transform* measured, SafetyInputs& in) {
    const SafetyLimits& limits = supervisor_.limits();
    // Rejections that have left the estimator without data for longer than the watchdog (the
    // moment the data turn stale): the reason of the hold is why they were rejected.
    if (health.consecutiveRejections > 0 && health.ageS > limits.trackerMaxAgeS) {
        SafetyText text;
        text.format("tracker samples rejected for %.3f s (%d in a row): %s, %.1f mm",
                    nowS - health.rejectingSinceS, health.consecutiveRejections,
                    toString(health.lastRejectCause), 1e3 * health.lastRejectDistanceM);
        in.report(AlarmCode::TrackerRejected, 0, text);
    }
    // Against the encoder-predicted cabin: the plan at the feed's progress, while one is loaded
    // and the estimator has the cabin.
    if (!plan_ || snapshot_.cabinTarget == Vec6::Zero() || measured == nullptr) {
        consistency_.reset();
        return;
    }
    Transform predicted = poseToTransform(snapshot_.cabinTarget);
    const CoarsePlan* here = planAt(std::max(0, snapshot_.sync.coarseIndex));
    if (options_.outerLoop && here != nullptr) {
        // The outer loop's corrections moved the cabin off the plan on purpose.
        Eigen::Matrix<double, kCableCount, 1> corrections;
        for (int i = 0; i < kCableCount; ++i) corrections[i] = outerCorrectionM_[i];
        const Vec6 moved = here->lengthJacobian.partialPivLu().solve(corrections);
        if (moved.allFinite()) {
            predicted.translation() += moved.head<3>();
            const Vec3 r = moved.tail<3>();
            if (r.norm() > 0.0)
                predicted.linear() =
                    Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix() *
                    predicted.linear();
        }
    }
    consistency_.update(*measured, predicted, nowS, in);
    snapshot_.trackerDeviationM = consistency_.deviationM();
    snapshot_.trackerDeviationChangeM = consistency_.windowChangeM();
}

void Controller::superviseArrival(SafetyInputs& in) {
    if (!sync_ || !plan_ || !snapshot_.sync.waiting ||
        snapshot_.sync.waitCause != WaitCause::WinchesNotArrived)
        return;
    // The winches had the step's whole order before the feed reached its end; what they may
    // still need is settling (a fraction of the step) and the gap at the shafts' full speed.
    const int k = std::max(1, snapshot_.sync.coarseIndex);
    const double stepS = sync_->motionTimeAt(plan_->fineIndexOfCoarse(k)) -
                         sync_->motionTimeAt(plan_->fineIndexOfCoarse(k - 1));
    const double maxSpeedMPerS = cableUnits_.metresFromPulses(supervisor_.limits().winchMaxPulseHz);
    const double boundS = 0.5 * stepS + 0.25 + arrivalGapM_ / maxSpeedMPerS;
    if (snapshot_.sync.currentWaitS <= boundS) return;
    SafetyText text;
    text.format(
        "winches not at synchronised point %d after %.2f s (bound %.2f s: half the %.2f s step, "
        "0.25 s to settle, the gap at full speed): winch %d is %.1f mm away",
        k, snapshot_.sync.currentWaitS, boundS, stepS, arrivalGapWinch_ + 1, 1e3 * arrivalGapM_);
    in.report(AlarmCode::WinchArrivalTimeout, arrivalGapWinch_ + 1, text);
}

Vec6 Controller::interpolatedCabinTarget() const {
    if (!plan_ || !sync_) return Vec6::Zero();
    const double coarseProgress = snapshot_.sync.fineProgress / plan_->finePerStep();
    const int k = std::clamp(static_cast<int>(std::floor(coarseProgress)), 0, plan_->stepCount());
    const CoarsePlan* a = planAt(k);
    const CoarsePlan* b = planAt(std::min(k + 1, plan_->stepCount()));
    if (a == nullptr) return Vec6::Zero();
    if (b == nullptr) return a->cabinPose;
    return a->cabinPose + std::clamp(coarseProgress - k, 0.0, 1.0) * (b->cabinPose - a->cabinPose);
}

void Controller::streamLegs(const Vec6& requestedM, double nowS) {
    const double dt = std::max(1e-4, nowS - lastCycleS_);
    // Setpoint shaping: the request (compensation of the measured cabin motion, tracker noise
    // included) is followed as closely as the actuators can, within kLegRateMargin of their
    // speed and acceleration limits, so that a noisy cycle never asks for the impossible.
    Vec6 lengthsM = requestedM;
    if (haveLegTargets_ && requestedM.allFinite()) {
        const double vMax = kLegRateMargin * config_.stewart.legMaxSpeedMPerS;
        const double dvMax = kLegRateMargin * config_.stewart.legMaxAccelMPerS2 * dt;
        for (int i = 0; i < kLegCount; ++i) {
            const double wanted = (requestedM[i] - lastLegTargetsM_[i]) / dt;
            const double v = std::clamp(
                std::clamp(wanted, lastLegSpeedsMPerS_[i] - dvMax, lastLegSpeedsMPerS_[i] + dvMax),
                -vMax, vMax);
            lengthsM[i] = lastLegTargetsM_[i] + v * dt;
        }
    }
    GateResult gate;
    if (!supervisor_.gateLegLengths(lengthsM, nowS, gate)) {
        refuse(gate.reason);
        return;
    }
    devices::LegSetpoints setpoints;
    setpoints.timeS = nowS;
    for (int i = 0; i < kLegCount; ++i) {
        const double velocity =
            haveLegTargets_ ? (gate.legLengthsM[i] - lastLegTargetsM_[i]) / dt : 0.0;
        setpoints.axes[i].positionCounts = legUnits_.countsFromLength(gate.legLengthsM[i]);
        setpoints.axes[i].velocityCountsPerS = velocity * legUnits_.countsPerMetre();
    }
    const devices::Result r = legs_.stream(setpoints);
    monitor_.noteLegsCommand(r, nowS);
    if (!r.ok()) {
        refuse(formatted("leg stream: %s", r.reason.c_str()));
        return;
    }
    lastLegSpeedsMPerS_ =
        haveLegTargets_ ? Vec6((gate.legLengthsM - lastLegTargetsM_) / dt) : Vec6::Zero();
    lastLegTargetsM_ = gate.legLengthsM;
    haveLegTargets_ = true;
    snapshot_.legTargetsM = gate.legLengthsM;
    snapshot_.legsCommanded = true;
}

void Controller::cycle() {
    const auto wallStart = std::chrono::steady_clock::now();
    const double now = clock_.nowS();
    const double dt = firstCycle_ ? 0.0 : std::max(0.0, now - lastCycleS_);
    snapshot_.legsCommanded = false;
    snapshot_.winchesCommanded = false;
    readDevices(now);
    const auto plansStart = std::chrono::steady_clock::now();
    takePlans();
    // On a simulated clock poll() waits for planning that is due in simulated time but still
    // running in wall time (what keeps headless runs deterministic); a real clock never waits.
    // That wait is the simulation's, not the loop's.
    const auto simulationWait = clock_.simulated() ? std::chrono::steady_clock::now() - plansStart
                                                   : std::chrono::steady_clock::duration::zero();
    updateArrival();

    // Homing completes when the legs report it (the winches home at once).
    if (homingRequested_ && legsFeedback_.homing == devices::HomingState::Homed &&
        supervisor_.state() == SupervisorState::Enabled) {
        supervisor_.notify(SupervisorEvent::HomingDone, now);
        homingRequested_ = false;
    }

    // Safety inputs.
    SafetyInputs in;
    monitor_.reportInto(in);
    const TrackerHealth health = estimator_.health(now);
    // The cabin now, as the tracker sees it: once a cycle, for the supervisor and the check
    // against the encoders.
    CabinPrediction cabinNow;
    const bool haveCabinNow = estimator_.predict(now, cabinNow);
    superviseTracker(now, health, haveCabinNow ? &cabinNow.pose : nullptr, in);
    superviseArrival(in);
    if (planFailed_ && plan_) in.report(AlarmCode::PlanInfeasible, 0, planFailure_);
    in.trackerAcquired = health.hasData;
    // A lock lost, or samples lost, for less than the watchdog are ridden through on the
    // estimator's prediction.
    in.trackerLocked =
        health.locked || (health.hasData && health.ageS <= supervisor_.limits().trackerMaxAgeS);
    in.trackerAgeS = health.ageS;
    in.trackerRepeatedSamples = health.repeatedSamples;
    if (haveCabinNow) in.cabinPose = transformToPose(cabinNow.pose);
    const CoarsePlan* current = planAt(std::max(0, snapshot_.sync.coarseIndex));
    for (int i = 0; i < kCableCount; ++i) {
        in.cableTensionN[i] = current != nullptr
                                  ? current->tensionCabinN[i]
                                  : 0.5 * (config_.cable.minTensionN + config_.cable.maxTensionN);
        // Pulses the card has emitted that the shaft has not followed.
        const double lagPulses =
            plannedThrough_ >= 0 || cableJogOrdered_
                ? static_cast<double>(issuedPulses_[i] - drivesFeedback_.pendingPulses[i] -
                                      drivesFeedback_.encoderCounts[i])
                : 0.0;
        in.winchFollowingErrorM[i] = cableUnits_.metresFromPulses(lagPulses);
        in.winchFaultBits[i] = drivesFeedback_.channelFaults[i];
    }
    // Before homing the encoders count from wherever the legs powered up: their lengths are
    // unknown, and the stroke check waits for the zero (mid-stroke stands in for "unknown").
    const bool legsHomed = legsFeedback_.homing == devices::HomingState::Homed;
    in.legLengthsM =
        legsHomed ? measuredLegsM_ : Vec6::Constant(0.5 * (stewart_.legMinM + stewart_.legMaxM));
    in.legSpeedsMPerS = legsHomed ? legSpeedsMPerS_ : Vec6::Zero();
    in.legFollowingErrorM =
        haveLegTargets_ ? Vec6(lastLegTargetsM_ - measuredLegsM_) : Vec6::Zero();
    for (int i = 0; i < kLegCount; ++i) in.legFaultBits[i] = legsFeedback_.axisFaults[i];

    const SupervisorState before = supervisor_.state();
    SafetyVerdict verdict;
    supervisor_.check(in, now, verdict);
    if (before != verdict.state) {
        if (!verdict.allowWinchMotion) stopWinches();
        if (!verdict.drivesEnabled) disableLegs();
    }
    superviseJog(now, before, verdict);
    if (verdict.state == SupervisorState::Homed) cycleCableJog(now, dt);

    // Judge and wait: the feed's clock runs only while tracking.
    if (!sync_) snapshot_.cabinTarget.setZero();
    if (sync_) {
        MacroProgress progress;
        progress.dtS = verdict.holdFeed ? 0.0 : dt;
        progress.plannedThroughIndex = plannedThrough_;
        progress.arrivedIndex = arrivedIndex_;
        sync_->update(progress, snapshot_.sync);
        snapshot_.cabinTarget = interpolatedCabinTarget();
        const int k = snapshot_.sync.coarseIndex;
        if (verdict.allowWinchMotion) commandDueWinchOrders(now, dt);
        if (worker_) worker_->advance(k);
        if (snapshot_.sync.status == SyncStatus::Finished && before == SupervisorState::Tracking) {
            supervisor_.notify(SupervisorEvent::PathDone, now);
            snapshot_.pathFinished = true;
        }
        snapshot_.desiredFeed = snapshot_.sync.desiredFeed;
    }

    // The platform: live compensation, less the part of the initial error the preadjustment
    // has not yet taken up.
    const SupervisorState state = supervisor_.state();
    Vec6 pose = homePose();
    bool havePose = false;
    if (sync_ && (state == SupervisorState::Preadjusting || state == SupervisorState::Tracking ||
                  state == SupervisorState::Holding)) {
        havePose = computePlatformPose(snapshot_.desiredFeed, pose);
        if (havePose && preadjusting_) {
            const double elapsed = now - preadjustStartS_;
            if (elapsed >= preadjust_.input().durationS) {
                preadjusting_ = false;
                if (state == SupervisorState::Preadjusting)
                    supervisor_.notify(SupervisorEvent::PreadjustDone, now);
            } else {
                pose -= poseOffset(preadjustTo_, preadjust_.sample(elapsed));
            }
        }
    } else if (state == SupervisorState::Homed || state == SupervisorState::Ready) {
        // Positioning move to the home pose after homing: gentle, and smooth at both ends.
        const Vec6& homeLegs = homeLegsM_;
        const Vec6 from = haveLegTargets_ ? lastLegTargetsM_ : measuredLegsM_;
        const bool holdWhereLeft =
            (options_.holdPlatformAfterPath || legsJogged_) && haveLegTargets_;
        if (verdict.allowLegMotion && state == SupervisorState::Homed && cycleLegJog(now)) {
            positioning_.clear();  // the jog streamed the legs
        } else if (!verdict.allowLegMotion || holdWhereLeft) {
            positioning_.clear();
        } else if ((homeLegs - from).cwiseAbs().maxCoeff() > 1e-7 || positioning_.active()) {
            if (!positioning_.active() || positioning_.target() != homeLegs)
                positioning_.plan(from, homeLegs, kPositioningSpeedMPerS, kPositioningAccelMPerS2,
                                  now);
            streamLegs(positioning_.sample(now), now);
            if (positioning_.finished(now)) positioning_.clear();
        }
    } else {
        positioning_.clear();
    }
    if (havePose && verdict.allowLegMotion) {
        snapshot_.platformPose = pose;
        streamLegs(inverseKinematics(stewart_, pose), now);
    }

    if (!snapshot_.legsCommanded) lastLegSpeedsMPerS_.setZero();  // the legs hold still
    legsCommandedLastCycle_ = snapshot_.legsCommanded;
    snapshot_.timeS = now;
    snapshot_.state = supervisor_.state();
    snapshot_.plannedThroughIndex = plannedThrough_;
    snapshot_.arrivedIndex = arrivedIndex_;
    snapshot_.commandedCoarseIndex = commandedCoarse_;
    snapshot_.latestAlarmSequence = verdict.latestAlarmSequence;
    snapshot_.haveTrackerSample = haveTrackerSample_;
    snapshot_.trackerSample = trackerSample_;
    snapshot_.measuredLegsM = measuredLegsM_;
    fillJogReadout(now);
    lastCycleS_ = now;
    firstCycle_ = false;
    snapshot_.loopUs = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() -
                                                                 wallStart - simulationWait)
                           .count();
}

}  // namespace m3
