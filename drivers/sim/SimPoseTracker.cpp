#include "drivers/sim/SimPoseTracker.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace m3::sim {

using devices::DeviceStatus;
using devices::LifecycleState;
using devices::PoseSample;
using devices::Result;
using devices::ResultCode;
using devices::TrackerLock;
using devices::Transition;
namespace tracker_fault = devices::tracker_fault;

namespace {
constexpr const char* kName = "laser tracker";
constexpr double kArcsecToRad = kPi / (180.0 * 3600.0);
constexpr double kTimeEpsilonS = 1e-9;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Out-of-range garbage: a position a thousand kilometres off and a matrix that is no rotation.
constexpr double kGarbagePositionM = 1e6;
}  // namespace

SimPoseTracker::SimPoseTracker(PlantPort& plant, const Config& config,
                               const SimTrackerSettings& settings, const FaultBook& faults,
                               std::uint64_t seed, TrackedTarget target)
    : plant_(plant),
      faults_(faults),
      target_(target),
      settings_(settings),
      periodS_(1.0 / config.tracker.rateHz),
      orientationNoiseRad_(settings.orientationNoiseArcsec * kArcsecToRad),
      orientationSystematicRad_(settings.orientationSystematicArcsec * kArcsecToRad),
      random_(seed) {
    // The instrument's own draws, once: its clock's rate, the systematic errors' start.
    const double rate = 1.0 + settings.clockRateSigmaPpm * 1e-6 * normal_(random_);
    periodS_ /= rate;
    for (int axis = 0; axis < 6; ++axis) systematic_[axis] = normal_(random_);
}

Transform SimPoseTracker::trueTarget() const {
    return target_ == TrackedTarget::FeedTarget ? plant_.feedTargetPose() : plant_.targetPose();
}

Vec3 SimPoseTracker::systematicErrorM() const {
    const double distanceM = (currentTarget_.translation() - settings_.stationM).norm();
    const double sigmaM =
        0.5 * (settings_.systematicMpeConstantM + settings_.systematicMpePerM * distanceM);
    return sigmaM * systematic_.head<3>();
}

Transform SimPoseTracker::interpolatedTarget(double timeS) const {
    const double spanS = nowS() - previousTimeS_;
    const double f = spanS > 0.0 ? std::clamp((timeS - previousTimeS_) / spanS, 0.0, 1.0) : 1.0;
    Transform t = Transform::Identity();
    t.translation() = (1.0 - f) * previousTarget_.translation() + f * currentTarget_.translation();
    const Eigen::Quaterniond q0(previousTarget_.linear()), q1(currentTarget_.linear());
    t.linear() = q0.slerp(f, q1).normalized().toRotationMatrix();
    return t;
}

bool SimPoseTracker::answering() {
    if (!faults_.effective(FaultDevice::PoseTracker, kAllChannels, nowS()).off) return true;
    if (!(deviceFaults_ & tracker_fault::kNotResponding)) {
        deviceFaults_ |= tracker_fault::kNotResponding;
        clearTransit();
        lifecycle_.fail("laser tracker not answering (since t = %.3f s)", nowS());
    }
    return false;
}

void SimPoseTracker::clearTransit() {
    ringHead_ = 0;
    ringSize_ = 0;
}

Result SimPoseTracker::configure() {
    if (Result r = lifecycle_.admit(Transition::Configure, kName, answering()); !r.ok()) return r;
    lifecycle_.complete(Transition::Configure);
    return Result::success();
}

Result SimPoseTracker::activate() {
    if (Result r = lifecycle_.admit(Transition::Activate, kName, answering()); !r.ok()) return r;
    // The target is taken as acquired when the measurement starts.
    lock_ = TrackerLock::Locked;
    clearTransit();
    hasLatest_ = false;
    // Its own phase: the first cycle somewhere within a period.
    nextMeasureS_ = nowS() + uniform_(random_) * periodS_;
    previousTimeS_ = lastMeasureS_ = nowS();
    previousTarget_ = currentTarget_ = trueTarget();
    lastDeliverAtS_ = nowS();
    lifecycle_.complete(Transition::Activate);
    return Result::success();
}

Result SimPoseTracker::deactivate() {
    if (Result r = lifecycle_.admit(Transition::Deactivate, kName, answering()); !r.ok()) return r;
    clearTransit();
    lifecycle_.complete(Transition::Deactivate);
    return Result::success();
}

Result SimPoseTracker::reset() {
    if (Result r = lifecycle_.check(Transition::Reset, kName); !r.ok()) return r;
    if (faults_.effective(FaultDevice::PoseTracker, kAllChannels, nowS()).off) {
        return Result::failure(ResultCode::NoResponse, "reset: %s still not answering", kName);
    }
    deviceFaults_ = 0;
    hasLatest_ = false;
    lifecycle_.complete(Transition::Reset);
    return Result::success();
}

DeviceStatus SimPoseTracker::status() const {
    DeviceStatus s;
    s.state = lifecycle_.state();
    s.simulated = true;
    s.faultBits = deviceFaults_ | (lock_ != TrackerLock::Locked ? tracker_fault::kBeamBroken : 0u);
    s.errorReason = lifecycle_.errorReason();
    return s;
}

Result SimPoseTracker::latest(PoseSample& out) {
    if (!answering())
        return Result::failure(ResultCode::NoResponse, "latest: %s not answering", kName);
    if (lifecycle_.is(LifecycleState::Error)) {
        return Result::failure(ResultCode::Fault, "latest: %s in Error: %s", kName,
                               lifecycle_.errorReason().c_str());
    }
    if (!lifecycle_.is(LifecycleState::Active)) {
        return Result::failure(ResultCode::Refused, "latest: %s not active (state %s)", kName,
                               toString(lifecycle_.state()));
    }
    if (!hasLatest_) return Result::failure(ResultCode::NoData, "latest: no sample delivered yet");
    out = latest_;
    return Result::success();
}

void SimPoseTracker::updateLock(double now, bool injectedBeamBreak) {
    if (lock_ == TrackerLock::Locked && settings_.beamBreakRatePerS > 0.0 &&
        uniform_(random_) < settings_.beamBreakRatePerS * periodS_) {
        lock_ = TrackerLock::BeamBroken;
        beamBackAtS_ = now + settings_.beamBreakDurationS;
        ++statistics_.beamBreaks;
    }
    if (injectedBeamBreak) {
        lock_ = TrackerLock::BeamBroken;
        if (beamBackAtS_ < now) beamBackAtS_ = now;
        return;
    }
    if (lock_ == TrackerLock::BeamBroken && now + kTimeEpsilonS >= beamBackAtS_) {
        lock_ = TrackerLock::Searching;
        lockedAgainAtS_ = now + settings_.reacquireS;
    }
    if (lock_ == TrackerLock::Searching && now + kTimeEpsilonS >= lockedAgainAtS_) {
        lock_ = TrackerLock::Locked;
    }
}

void SimPoseTracker::measure(double now, const Transform& truth, const EffectiveFaults& f) {
    ++sequence_;
    statistics_.measured = sequence_;
    const bool blocked =
        settings_.beamClearanceM > 0.0 &&
        plant_.beamBlocked(settings_.stationM, truth.translation(), settings_.beamClearanceM);
    if (blocked) ++statistics_.beamBlocked;
    updateLock(now, f.beamBreak || blocked);

    // Draw the noise every cycle, measured or not, so that a sample's noise depends only on
    // the seed and its sequence number.
    const Vec3 positionNoise(normal_(random_), normal_(random_), normal_(random_));
    const Vec3 rotationNoise(normal_(random_), normal_(random_), normal_(random_));
    const bool dropped = uniform_(random_) < settings_.dropoutProbability;
    const bool lostToFault = f.dropFraction > 0.0 && uniform_(random_) < f.dropFraction;
    Vec6 drive;
    for (int axis = 0; axis < 6; ++axis) drive[axis] = normal_(random_);
    const double latencyJitterS = settings_.latencyJitterS * uniform_(random_);
    const double stampJitterS = settings_.timestampJitterS * normal_(random_);

    // The systematic error: exact discretisation of dx = -x / tau dt + sqrt(2 / tau) dW.
    const double a = std::exp(-(now - lastMeasureS_) / settings_.systematicTimeConstantS);
    systematic_ = a * systematic_ + std::sqrt(std::max(0.0, 1.0 - a * a)) * drive;
    lastMeasureS_ = now;
    const double distanceM = (truth.translation() - settings_.stationM).norm();
    const double systematicSigmaM =
        0.5 * (settings_.systematicMpeConstantM + settings_.systematicMpePerM * distanceM);

    PoseSample s;
    s.sequence = sequence_;
    // The tracker's own time stamp, kept increasing.
    s.timestampS = std::max(now + settings_.clockOffsetS + stampJitterS, lastStampS_ + 1e-9);
    lastStampS_ = s.timestampS;
    s.lock = lock_;
    s.positionSigmaM = settings_.positionNoiseM;
    s.orientationSigmaRad = orientationNoiseRad_;

    Vec3 position = truth.translation() + settings_.positionNoiseM * positionNoise +
                    systematicSigmaM * systematic_.head<3>();
    const Vec3 rotationVector =
        orientationNoiseRad_ * rotationNoise + orientationSystematicRad_ * systematic_.tail<3>();
    const double angle = rotationVector.norm();
    Mat3 rotation = truth.linear();
    if (angle > 0.0)
        rotation = Eigen::AngleAxisd(angle, rotationVector / angle).toRotationMatrix() * rotation;

    if (f.stuck && !stuck_) {
        frozenPositionM_ = position;
        frozenRotation_ = rotation;
    }
    stuck_ = f.stuck;
    if (stuck_) {
        position = frozenPositionM_;
        rotation = frozenRotation_;
    }
    if (f.wrong) position += Vec3::Constant(f.offset);
    if (f.garbage) {
        if (f.garbageKind == GarbageKind::NotANumber) {
            position = Vec3::Constant(kNaN);
            rotation = Mat3::Constant(kNaN);
        } else {
            position = Vec3::Constant(kGarbagePositionM);
            rotation *= 2.0;
        }
    }
    if (lock_ == TrackerLock::Locked) {
        s.positionM = position;
        s.rotation = rotation;
    } else {
        s.positionM = Vec3::Constant(kNaN);
        s.rotation = Mat3::Constant(kNaN);
    }

    if (dropped) {
        ++statistics_.droppedInTransit;
        return;
    }
    if (lostToFault) {
        ++statistics_.lostToFaults;
        return;
    }
    if (ringSize_ == kRingCapacity) {  // cannot happen within kMaxTrackerLatencyS; keep newest
        ringHead_ = (ringHead_ + 1) % kRingCapacity;
        --ringSize_;
    }
    // Latency with jitter; a sample never overtakes the one before it.
    const double deliverAtS =
        std::max(now + settings_.latencyS + latencyJitterS + f.delayS, lastDeliverAtS_);
    lastDeliverAtS_ = deliverAtS;
    ring_[(ringHead_ + ringSize_) % kRingCapacity] = {s, deliverAtS};
    ++ringSize_;
}

void SimPoseTracker::update() {
    if (lifecycle_.is(LifecycleState::Unconfigured)) return;
    if (!answering() || !lifecycle_.is(LifecycleState::Active)) return;
    const double now = nowS();
    currentTarget_ = trueTarget();
    if (now + kTimeEpsilonS >= nextMeasureS_) {
        // Cycles further back than one plant step (a long advance between updates) have no
        // state to interpolate from: they count as lost.
        while (nextMeasureS_ < previousTimeS_ - kTimeEpsilonS) {
            nextMeasureS_ += periodS_;
            ++sequence_;
        }
        while (nextMeasureS_ <= now + kTimeEpsilonS) {
            // Faults as they stand at the sample's own instant (a drift, a window's edge).
            const EffectiveFaults f =
                faults_.effective(FaultDevice::PoseTracker, kAllChannels, nextMeasureS_);
            measure(nextMeasureS_, interpolatedTarget(nextMeasureS_), f);
            nextMeasureS_ += periodS_;
        }
    }
    previousTimeS_ = now;
    previousTarget_ = currentTarget_;
    while (ringSize_ > 0 && ring_[ringHead_].deliverAtS <= now + kTimeEpsilonS) {
        latest_ = ring_[ringHead_].sample;
        latest_.receivedS = now;
        hasLatest_ = true;
        ++statistics_.delivered;
        ringHead_ = (ringHead_ + 1) % kRingCapacity;
        --ringSize_;
    }
}

}  // namespace m3::sim
