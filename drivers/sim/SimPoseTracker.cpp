#include "drivers/sim/SimPoseTracker.hpp"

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
                               std::uint64_t seed)
    : plant_(plant),
      faults_(faults),
      settings_(settings),
      periodS_(1.0 / config.tracker.rateHz),
      orientationNoiseRad_(settings.orientationNoiseArcsec * kArcsecToRad),
      random_(seed) {}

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
    nextMeasureS_ = nowS();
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

void SimPoseTracker::measure(double now, const EffectiveFaults& f) {
    ++sequence_;
    statistics_.measured = sequence_;
    updateLock(now, f.beamBreak);

    PoseSample s;
    s.sequence = sequence_;
    s.timestampS = now;
    s.lock = lock_;
    s.positionSigmaM = settings_.positionNoiseM;
    s.orientationSigmaRad = orientationNoiseRad_;

    // Draw the noise every cycle, measured or not, so that a sample's noise depends only on
    // the seed and its sequence number.
    const Vec3 positionNoise(normal_(random_), normal_(random_), normal_(random_));
    const Vec3 rotationNoise(normal_(random_), normal_(random_), normal_(random_));
    const bool dropped = uniform_(random_) < settings_.dropoutProbability;
    const bool lostToFault = f.dropFraction > 0.0 && uniform_(random_) < f.dropFraction;

    const Transform truth = plant_.cabinPose();
    Vec3 position = truth.translation() + settings_.positionNoiseM * positionNoise;
    const Vec3 rotationVector = orientationNoiseRad_ * rotationNoise;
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
    ring_[(ringHead_ + ringSize_) % kRingCapacity] = {s, now + settings_.latencyS + f.delayS};
    ++ringSize_;
}

void SimPoseTracker::update() {
    if (lifecycle_.is(LifecycleState::Unconfigured)) return;
    if (!answering() || !lifecycle_.is(LifecycleState::Active)) return;
    const double now = nowS();
    if (now + kTimeEpsilonS >= nextMeasureS_) {
        const EffectiveFaults f = faults_.effective(FaultDevice::PoseTracker, kAllChannels, now);
        // Cycles missed by a plant step longer than the period count as lost.
        while (nextMeasureS_ + periodS_ <= now + kTimeEpsilonS) {
            nextMeasureS_ += periodS_;
            ++sequence_;
        }
        measure(now, f);
        nextMeasureS_ += periodS_;
    }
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
