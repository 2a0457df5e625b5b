#include "drivers/sim/SimStewartController.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>

namespace m3::sim {

using devices::DeviceStatus;
using devices::HomingState;
using devices::LegSetpoints;
using devices::LifecycleState;
using devices::Result;
using devices::ResultCode;
using devices::StewartFeedback;
using devices::Transition;
namespace axis_fault = devices::axis_fault;

namespace {
constexpr const char* kName = "motion controller";
constexpr std::int64_t kGarbageOffsetCounts = std::int64_t{1} << 40;
}  // namespace

SimStewartController::SimStewartController(PlantPort& plant, const Config& config,
                                           const FaultBook& faults, std::uint64_t seed)
    : plant_(plant),
      faults_(faults),
      countsPerM_(config.stewart.encoderCountsPerM),
      legMinM_(config.stewart.legMinM),
      legMaxM_(config.stewart.legMaxM),
      maxSpeedMPerS_(config.stewart.legMaxSpeedMPerS),
      periodS_(1.0 / config.devices.stewartController.updateRateHz),
      followingErrorLimitM_(config.devices.stewartController.followingErrorLimitM),
      overloadForceN_(config.stewart.legMaxForceN *
                      config.devices.stewartController.overloadFactor),
      overloadTimeS_(config.devices.stewartController.overloadTimeS),
      streamTimeoutS_(config.devices.stewartController.streamTimeoutS),
      homingSpeedMPerS_(config.devices.stewartController.homingSpeedMPerS),
      random_(seed) {
    for (int i = 0; i < kLegCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        // Incremental encoders count from power-up. References are in the leg encoder's terms
        // (PlantPort::setLegReference), lengths measured from the true length: the two differ
        // by the leg's zero offset, which only differences may see.
        zeroM_[k] = trueBaseM_[k] = plant_.legLengthM(i);
        referenceM_[k] = referenceZeroM_[k] = referenceBaseM_[k] = plant_.legEncoderLengthM(i);
        overloadSinceS_[k] = -1.0;
    }
    lastUpdateS_ = nowS();
}

bool SimStewartController::answering() {
    if (!faults_.effective(FaultDevice::StewartController, kAllChannels, nowS()).off) return true;
    if (!(deviceFaults_ & axis_fault::kNotResponding)) {
        deviceFaults_ |= axis_fault::kNotResponding;
        disableAxes();  // a controller that is gone leaves the amplifiers off
        lifecycle_.fail("motion controller not answering (since t = %.3f s)", nowS());
    }
    return false;
}

bool SimStewartController::lost() {
    const double p =
        faults_.effective(FaultDevice::StewartController, kAllChannels, nowS()).dropFraction;
    if (p <= 0.0 || uniform_(random_) >= p) return false;
    ++lostMessages_;
    return true;
}

std::int64_t SimStewartController::countsOf(int leg, double lengthM) const {
    return std::llround((lengthM - zeroM_[static_cast<std::size_t>(leg)]) * countsPerM_);
}

void SimStewartController::disableAxes() {
    enabled_ = false;
    streaming_ = false;
    streamTimedOut_ = false;
    if (homing_ == HomingState::Homing) homing_ = HomingState::NotHomed;
    plant_.setLegsEnabled(false);
}

void SimStewartController::trip(int leg, std::uint32_t bits, const char* pattern, ...) {
    latched_[static_cast<std::size_t>(leg)] |= bits;
    disableAxes();
    char text[devices::Reason::capacity() + 1];
    va_list args;
    va_start(args, pattern);
    std::vsnprintf(text, sizeof text, pattern, args);
    va_end(args);
    lifecycle_.fail("%s", text);
}

Result SimStewartController::configure() {
    if (Result r = lifecycle_.admit(Transition::Configure, kName, answering()); !r.ok()) return r;
    disableAxes();
    lifecycle_.complete(Transition::Configure);
    return Result::success();
}

Result SimStewartController::activate() {
    if (Result r = lifecycle_.admit(Transition::Activate, kName, answering()); !r.ok()) return r;
    lifecycle_.complete(Transition::Activate);  // axes stay disabled until enable()
    return Result::success();
}

Result SimStewartController::deactivate() {
    if (Result r = lifecycle_.admit(Transition::Deactivate, kName, answering()); !r.ok()) return r;
    disableAxes();
    lifecycle_.complete(Transition::Deactivate);
    return Result::success();
}

Result SimStewartController::reset() {
    if (Result r = lifecycle_.check(Transition::Reset, kName); !r.ok()) return r;
    if (faults_.effective(FaultDevice::StewartController, kAllChannels, nowS()).off) {
        return Result::failure(ResultCode::NoResponse, "reset: %s still not answering", kName);
    }
    if (deviceFaults_ & axis_fault::kNotResponding) {
        // It went away: back, it has lost its zero and counts from where the legs are.
        homing_ = HomingState::NotHomed;
        for (int i = 0; i < kLegCount; ++i) {
            const auto k = static_cast<std::size_t>(i);
            zeroM_[k] = plant_.legLengthM(i);
            referenceZeroM_[k] = plant_.legEncoderLengthM(i);
        }
    }
    latched_.fill(0);
    overloadSinceS_.fill(-1.0);
    deviceFaults_ = 0;
    lifecycle_.complete(Transition::Reset);
    return Result::success();
}

DeviceStatus SimStewartController::status() const {
    DeviceStatus s;
    s.state = lifecycle_.state();
    s.simulated = true;
    s.faultBits = deviceFaults_ | (streamTimedOut_ ? axis_fault::kStreamTimeout : 0u);
    for (const std::uint32_t bits : latched_) s.faultBits |= bits;
    s.errorReason = lifecycle_.errorReason();
    return s;
}

Result SimStewartController::enable() {
    if (!answering())
        return Result::failure(ResultCode::NoResponse, "enable: %s not answering", kName);
    if (lifecycle_.is(LifecycleState::Error)) {
        return Result::failure(ResultCode::Fault, "enable: %s in Error: %s", kName,
                               lifecycle_.errorReason().c_str());
    }
    if (!lifecycle_.is(LifecycleState::Active)) {
        return Result::failure(ResultCode::Refused, "enable: %s not active (state %s)", kName,
                               toString(lifecycle_.state()));
    }
    plant_.setLegsEnabled(true);
    for (int i = 0; i < kLegCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        // Hold where the leg is; the displacement bookkeeping starts here.
        referenceM_[k] = referenceBaseM_[k] = plant_.legEncoderLengthM(i);
        trueBaseM_[k] = plant_.legLengthM(i);
        if (homing_ == HomingState::Homed) {  // keep the zero: displacements from home
            referenceM_[k] = referenceZeroM_[k] + (trueBaseM_[k] - zeroM_[k]);
            referenceBaseM_[k] = referenceM_[k];
        }
        plant_.setLegReference(i, referenceM_[k], 0.0);
    }
    enabled_ = true;
    streaming_ = false;
    streamTimedOut_ = false;
    nextTickS_ = nowS();
    lastTickS_ = -1.0;
    return Result::success();
}

Result SimStewartController::disable() {
    if (!answering())
        return Result::failure(ResultCode::NoResponse, "disable: %s not answering", kName);
    if (!lifecycle_.is(LifecycleState::Active)) {
        return Result::failure(ResultCode::Refused, "disable: %s not active (state %s)", kName,
                               toString(lifecycle_.state()));
    }
    disableAxes();
    return Result::success();
}

Result SimStewartController::home() {
    if (!answering())
        return Result::failure(ResultCode::NoResponse, "home: %s not answering", kName);
    if (lifecycle_.is(LifecycleState::Error)) {
        return Result::failure(ResultCode::Fault, "home: %s in Error: %s", kName,
                               lifecycle_.errorReason().c_str());
    }
    if (!lifecycle_.is(LifecycleState::Active)) {
        return Result::failure(ResultCode::Refused, "home: %s not active (state %s)", kName,
                               toString(lifecycle_.state()));
    }
    if (!enabled_) return Result::failure(ResultCode::Refused, "home: axes disabled; enable first");
    homing_ = HomingState::Homing;
    homingSettledSinceS_ = -1.0;
    homingMoving_ = false;
    streaming_ = false;
    streamTimedOut_ = false;
    return Result::success();
}

Result SimStewartController::stream(const LegSetpoints& setpoints) {
    if (!answering())
        return Result::failure(ResultCode::NoResponse, "stream: %s not answering", kName);
    if (lifecycle_.is(LifecycleState::Error)) {
        return Result::failure(ResultCode::Fault, "stream: %s in Error: %s", kName,
                               lifecycle_.errorReason().c_str());
    }
    if (!lifecycle_.is(LifecycleState::Active)) {
        return Result::failure(ResultCode::Refused, "stream: %s not active (state %s)", kName,
                               toString(lifecycle_.state()));
    }
    if (!enabled_)
        return Result::failure(ResultCode::Refused, "stream: axes disabled; enable first");
    if (homing_ != HomingState::Homed) {
        return Result::failure(ResultCode::Refused, "stream: not homed (homing %s); home first",
                               toString(homing_));
    }
    if (lost()) return Result::failure(ResultCode::NoResponse, "stream: no answer (message lost)");
    if (!std::isfinite(setpoints.timeS)) {
        return Result::failure(ResultCode::InvalidArgument, "stream: time stamp %g not finite",
                               setpoints.timeS);
    }
    const auto strokeCounts =
        static_cast<std::int64_t>(std::floor((legMaxM_ - legMinM_) * countsPerM_));
    const double maxCountsPerS = maxSpeedMPerS_ * countsPerM_;
    for (int i = 0; i < kLegCount; ++i) {
        const devices::AxisSetpoint& a = setpoints.axes[static_cast<std::size_t>(i)];
        if (a.positionCounts < 0 || a.positionCounts > strokeCounts) {
            return Result::failure(ResultCode::InvalidArgument,
                                   "stream: axis %d: %lld counts outside the stroke 0..%lld", i,
                                   static_cast<long long>(a.positionCounts),
                                   static_cast<long long>(strokeCounts));
        }
        if (!std::isfinite(a.velocityCountsPerS) ||
            std::abs(a.velocityCountsPerS) > maxCountsPerS) {
            return Result::failure(ResultCode::InvalidArgument,
                                   "stream: axis %d: velocity %g counts/s beyond %.0f counts/s", i,
                                   a.velocityCountsPerS, maxCountsPerS);
        }
    }
    setpoints_ = setpoints;
    streaming_ = true;
    return Result::success();
}

Result SimStewartController::read(StewartFeedback& out) {
    if (!answering())
        return Result::failure(ResultCode::NoResponse, "read: %s not answering", kName);
    if (lifecycle_.is(LifecycleState::Unconfigured)) {
        return Result::failure(ResultCode::Refused, "read: %s not configured", kName);
    }
    if (lost()) return Result::failure(ResultCode::NoResponse, "read: no answer (message lost)");
    const double now = nowS();
    const EffectiveFaults device =
        faults_.effective(FaultDevice::StewartController, kAllChannels, now);
    const auto* latched = device.delayS > 0.0
                              ? history_.latestAtOrBefore(lastUpdateS_ - device.delayS)
                              : history_.newest();
    Counts counts{};
    if (latched != nullptr) {
        counts = latched->value;
        out.timestampS = latched->timeS;
    } else {
        for (int i = 0; i < kLegCount; ++i) {
            counts[static_cast<std::size_t>(i)] = countsOf(i, plant_.legLengthM(i));
        }
        out.timestampS = now;
    }
    for (int i = 0; i < kLegCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const EffectiveFaults f = faults_.effective(FaultDevice::StewartController, i, now);
        std::int64_t value = stuck_[k] ? frozen_[k] : counts[k];
        if (f.wrong) value += std::llround(f.offset);
        if (f.garbage) {
            if (f.garbageKind == GarbageKind::OutOfRange) {
                value += kGarbageOffsetCounts;
            } else {
                value = std::numeric_limits<std::int64_t>::min();
                out.timestampS = std::numeric_limits<double>::quiet_NaN();
            }
        }
        out.lengthCounts[k] = value;
        // Where the leg is on its stroke: from the zero once homed, else taken as true.
        const double lengthM = homing_ == HomingState::Homed
                                   ? legMinM_ + (plant_.legLengthM(i) - zeroM_[k])
                                   : plant_.legLengthM(i);
        std::uint32_t bits = latched_[k];
        if (lengthM <= legMinM_ + kLimitSwitchBandM || lengthM >= legMaxM_ - kLimitSwitchBandM)
            bits |= axis_fault::kLimitSwitch;
        if (!enabled_) bits |= axis_fault::kDisabled;
        if (homing_ != HomingState::Homed) bits |= axis_fault::kNotHomed;
        if (streamTimedOut_) bits |= axis_fault::kStreamTimeout;
        out.axisFaults[k] = bits;
    }
    out.enabled = enabled_;
    out.homing = homing_;
    return Result::success();
}

void SimStewartController::tick(double now, double periodS) {
    bool allAtEnd = true;
    for (int i = 0; i < kLegCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        double& reference = referenceM_[k];
        double velocity = 0.0;
        if (homing_ == HomingState::Homing && !homingMoving_) {
            // First rest where enabling left the legs, so that the displacements homing
            // measures start from a leg standing on its reference.
            allAtEnd =
                allAtEnd && std::abs(plant_.legLengthM(i) - settleStartM_[k]) < kHomingToleranceM;
        } else if (homing_ == HomingState::Homing) {
            const double step = homingSpeedMPerS_ * periodS;
            if (reference > legMinM_ + step) {
                reference -= step;
                velocity = -homingSpeedMPerS_;
            } else if (reference < legMinM_ - step) {
                reference += step;
                velocity = homingSpeedMPerS_;
            } else {
                reference = legMinM_;
            }
            allAtEnd = allAtEnd && reference == legMinM_ &&
                       std::abs(plant_.legLengthM(i) - settleStartM_[k]) < kHomingToleranceM;
        } else if (streaming_) {
            const devices::AxisSetpoint& a = setpoints_.axes[k];
            double ageS = now - setpoints_.timeS;
            streamTimedOut_ = ageS > streamTimeoutS_;
            if (streamTimedOut_) ageS = streamTimeoutS_;  // hold where the extrapolation ended
            const double counts =
                std::clamp(static_cast<double>(a.positionCounts) + a.velocityCountsPerS * ageS, 0.0,
                           (legMaxM_ - legMinM_) * countsPerM_);
            reference = referenceZeroM_[k] + counts / countsPerM_;
            velocity = streamTimedOut_ ? 0.0 : a.velocityCountsPerS / countsPerM_;
        }
        plant_.setLegReference(i, reference, velocity);

        const double lagM = std::abs(followingErrorM(i));
        if (lagM > followingErrorLimitM_) {
            trip(i, axis_fault::kFollowingError, "leg %d: following error %.3f mm above %.3f mm",
                 i + 1, lagM * 1e3, followingErrorLimitM_ * 1e3);
            return;
        }
        const EffectiveFaults f = faults_.effective(FaultDevice::StewartController, i, now);
        double forceN = std::abs(plant_.legForceN(i));
        if (f.legOverload) forceN += f.extraForceN > 0.0 ? f.extraForceN : 2.0 * overloadForceN_;
        if (forceN > overloadForceN_) {
            if (overloadSinceS_[k] < 0.0) overloadSinceS_[k] = now;
            if (now - overloadSinceS_[k] >= overloadTimeS_) {
                trip(i, axis_fault::kOverload, "leg %d: overload, %.0f N above %.0f N for %.2f s",
                     i + 1, forceN, overloadForceN_, now - overloadSinceS_[k]);
                return;
            }
        } else {
            overloadSinceS_[k] = -1.0;
        }
    }
    if (homing_ != HomingState::Homing) return;
    if (!allAtEnd || homingSettledSinceS_ < 0.0) {  // (re)start the rest window
        homingSettledSinceS_ = now;
        for (int i = 0; i < kLegCount; ++i) {
            settleStartM_[static_cast<std::size_t>(i)] = plant_.legLengthM(i);
        }
        return;
    }
    if (now - homingSettledSinceS_ < kHomingSettleS) return;
    if (!homingMoving_) {  // at rest: measure from here, then go
        for (int i = 0; i < kLegCount; ++i) {
            const auto k = static_cast<std::size_t>(i);
            referenceBaseM_[k] = referenceM_[k];
            trueBaseM_[k] = plant_.legLengthM(i);
        }
        homingMoving_ = true;
        homingSettledSinceS_ = -1.0;
        return;
    }
    for (int i = 0; i < kLegCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        // Where the leg stopped, in reference terms: short of leg_min_m if a stroke end held
        // it back (the following error that remains at rest).
        const double trueM = plant_.legLengthM(i);
        referenceZeroM_[k] = referenceBaseM_[k] + (trueM - trueBaseM_[k]);
        referenceM_[k] = referenceBaseM_[k] = referenceZeroM_[k];
        zeroM_[k] = trueBaseM_[k] = trueM;
        plant_.setLegReference(i, referenceM_[k], 0.0);
    }
    homing_ = HomingState::Homed;
}

double SimStewartController::followingErrorM(int leg) const {
    const auto k = static_cast<std::size_t>(leg);
    return (referenceM_[k] - referenceBaseM_[k]) - (plant_.legLengthM(leg) - trueBaseM_[k]);
}

void SimStewartController::update() {
    const double now = nowS();
    lastUpdateS_ = now;
    constexpr double kTimeEpsilonS = 1e-9;
    if (!lifecycle_.is(LifecycleState::Unconfigured) && answering() &&
        lifecycle_.is(LifecycleState::Active) && enabled_ && now + kTimeEpsilonS >= nextTickS_) {
        tick(now, lastTickS_ < 0.0 ? periodS_ : now - lastTickS_);
        lastTickS_ = now;
        nextTickS_ += periodS_;
        if (nextTickS_ <= now) nextTickS_ = now + periodS_;  // fell behind: no burst of ticks
    }
    // Latch the counters after the tick, so that a zero set by homing counts at once.
    Counts counts{};
    for (int i = 0; i < kLegCount; ++i) {
        counts[static_cast<std::size_t>(i)] = countsOf(i, plant_.legLengthM(i));
    }
    history_.push(now, counts);
    for (int i = 0; i < kLegCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const bool stuck = faults_.effective(FaultDevice::StewartController, i, now).stuck;
        if (stuck && !stuck_[k]) frozen_[k] = counts[k];
        stuck_[k] = stuck;
    }
}

}  // namespace m3::sim
