#include "drivers/sim/SimCableDrives.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>

#include "core/devices/DeviceUnits.hpp"

namespace m3::sim {

using devices::CableDrivesFeedback;
using devices::DeviceStatus;
using devices::LifecycleState;
using devices::PulseCommand;
using devices::Result;
using devices::ResultCode;
using devices::Transition;
namespace cable_fault = devices::cable_fault;

namespace {
constexpr const char* kName = "pulse card";
/// Out-of-range garbage: far beyond the 20 drum turns (3e6 counts) any winch can make.
constexpr std::int64_t kGarbageOffsetCounts = std::int64_t{1} << 40;
}  // namespace

SimCableDrives::SimCableDrives(PlantPort& plant, const Config& config, const FaultBook& faults,
                               std::uint64_t seed)
    : plant_(plant),
      faults_(faults),
      radPerPulse_(devices::CableUnits(config.winch).motorRadPerPulse()),
      maxFrequencyHz_(config.devices.cableDrives.channelMaxFrequencyHz),
      followingErrorLimitPulses_(config.devices.cableDrives.followingErrorLimitPulses),
      overloadTorqueNm_(config.winch.ratedTorqueNm * config.devices.cableDrives.overloadFactor),
      overloadTimeS_(config.devices.cableDrives.overloadTimeS),
      random_(seed) {
    lastUpdateS_ = nowS();
}

bool SimCableDrives::answering() {
    if (!faults_.effective(FaultDevice::CableDrives, kAllChannels, nowS()).off) return true;
    if (!(deviceFaults_ & cable_fault::kNotResponding)) {
        deviceFaults_ |= cable_fault::kNotResponding;
        discardPending();
        holdReferences();
        lifecycle_.fail("pulse card not answering (since t = %.3f s)", nowS());
    }
    return false;
}

bool SimCableDrives::lost() {
    const double p = faults_.effective(FaultDevice::CableDrives, kAllChannels, nowS()).dropFraction;
    if (p <= 0.0 || uniform_(random_) >= p) return false;
    ++lostMessages_;
    return true;
}

std::int64_t SimCableDrives::rawCount(int channel) const {
    return std::llround(plant_.winchMotorAngleRad(channel) / radPerPulse_);
}

double SimCableDrives::referenceRad(const Channel& channel) const {
    return channel.baseAngleRad + static_cast<double>(channel.emitted) * radPerPulse_;
}

void SimCableDrives::discardPending() {
    for (Channel& c : channels_) {
        c.pending = 0;
        c.phase = 0.0;
    }
}

void SimCableDrives::holdReferences() {
    for (int i = 0; i < kCableCount; ++i) {
        plant_.setWinchReference(i, referenceRad(channels_[static_cast<std::size_t>(i)]), 0.0);
    }
}

void SimCableDrives::trip(int channel, std::uint32_t bits, const char* pattern, ...) {
    channels_[static_cast<std::size_t>(channel)].faults |= bits | cable_fault::kDriveAlarm;
    plant_.setWinchEnabled(channel, false);  // the tripped drive's brake falls in
    discardPending();                        // the card stops every pulse train
    holdReferences();
    char text[devices::Reason::capacity() + 1];
    va_list args;
    va_start(args, pattern);
    std::vsnprintf(text, sizeof text, pattern, args);
    va_end(args);
    lifecycle_.fail("%s", text);
}

Result SimCableDrives::configure() {
    if (Result r = lifecycle_.admit(Transition::Configure, kName, answering()); !r.ok()) return r;
    for (int i = 0; i < kCableCount; ++i) plant_.setWinchEnabled(i, false);
    lifecycle_.complete(Transition::Configure);
    return Result::success();
}

Result SimCableDrives::activate() {
    if (Result r = lifecycle_.admit(Transition::Activate, kName, answering()); !r.ok()) return r;
    for (int i = 0; i < kCableCount; ++i) {
        Channel& c = channels_[static_cast<std::size_t>(i)];
        c.baseAngleRad = plant_.winchMotorAngleRad(i);
        c.emitted = 0;
        c.pending = 0;
        c.phase = 0.0;
        c.overloadSinceS = -1.0;
        plant_.setWinchEnabled(i, true);
        plant_.setWinchReference(i, c.baseAngleRad, 0.0);
    }
    lifecycle_.complete(Transition::Activate);
    return Result::success();
}

Result SimCableDrives::deactivate() {
    if (Result r = lifecycle_.admit(Transition::Deactivate, kName, answering()); !r.ok()) return r;
    discardPending();
    holdReferences();
    for (int i = 0; i < kCableCount; ++i) plant_.setWinchEnabled(i, false);
    lifecycle_.complete(Transition::Deactivate);
    return Result::success();
}

Result SimCableDrives::reset() {
    if (Result r = lifecycle_.check(Transition::Reset, kName); !r.ok()) return r;
    if (faults_.effective(FaultDevice::CableDrives, kAllChannels, nowS()).off) {
        return Result::failure(ResultCode::NoResponse, "reset: %s still not answering", kName);
    }
    for (int i = 0; i < kCableCount; ++i) {
        if (faults_.effective(FaultDevice::CableDrives, i, nowS()).winchFault) {
            return Result::failure(ResultCode::Refused, "reset: winch %d drive alarm still present",
                                   i);
        }
    }
    for (int i = 0; i < kCableCount; ++i) {
        Channel& c = channels_[static_cast<std::size_t>(i)];
        c.faults = 0;
        c.overloadSinceS = -1.0;
        plant_.setWinchEnabled(i, false);  // Inactive: braked until activate()
    }
    deviceFaults_ = 0;
    lifecycle_.complete(Transition::Reset);
    return Result::success();
}

DeviceStatus SimCableDrives::status() const {
    DeviceStatus s;
    s.state = lifecycle_.state();
    s.simulated = true;
    s.faultBits = deviceFaults_;
    for (const Channel& c : channels_) s.faultBits |= c.faults;
    s.errorReason = lifecycle_.errorReason();
    return s;
}

Result SimCableDrives::command(const PulseCommand& command) {
    if (!answering())
        return Result::failure(ResultCode::NoResponse, "command: %s not answering", kName);
    if (lifecycle_.is(LifecycleState::Error)) {
        return Result::failure(ResultCode::Fault, "command: %s in Error: %s", kName,
                               lifecycle_.errorReason().c_str());
    }
    if (!lifecycle_.is(LifecycleState::Active)) {
        return Result::failure(ResultCode::Refused, "command: %s not active (state %s)", kName,
                               toString(lifecycle_.state()));
    }
    if (lost()) return Result::failure(ResultCode::NoResponse, "command: no answer (message lost)");
    for (int i = 0; i < kCableCount; ++i) {
        const devices::PulseOrder& order = command.channels[static_cast<std::size_t>(i)];
        if (order.pulses == 0) continue;
        const double f = order.frequencyHz;
        if (!std::isfinite(f) || f <= 0.0) {
            return Result::failure(ResultCode::InvalidArgument,
                                   "command: channel %d: frequency %g Hz must be > 0 for %d pulses",
                                   i, f, order.pulses);
        }
        if (f > maxFrequencyHz_) {
            return Result::failure(ResultCode::InvalidArgument,
                                   "command: channel %d: frequency %g Hz above the card's %g Hz", i,
                                   f, maxFrequencyHz_);
        }
    }
    for (int i = 0; i < kCableCount; ++i) {
        const devices::PulseOrder& order = command.channels[static_cast<std::size_t>(i)];
        if (order.pulses == 0) continue;
        Channel& c = channels_[static_cast<std::size_t>(i)];
        c.pending += order.pulses;
        c.frequencyHz = order.frequencyHz;
        if (c.pending == 0) c.phase = 0.0;
    }
    return Result::success();
}

Result SimCableDrives::stop() {
    if (!answering())
        return Result::failure(ResultCode::NoResponse, "stop: %s not answering", kName);
    if (!lifecycle_.is(LifecycleState::Active)) {
        return Result::failure(ResultCode::Refused, "stop: %s not active (state %s)", kName,
                               toString(lifecycle_.state()));
    }
    discardPending();
    holdReferences();
    return Result::success();
}

Result SimCableDrives::home() {
    if (!answering())
        return Result::failure(ResultCode::NoResponse, "home: %s not answering", kName);
    if (!lifecycle_.is(LifecycleState::Active) && !lifecycle_.is(LifecycleState::Inactive)) {
        return Result::failure(ResultCode::Refused,
                               "home: %s must be Inactive or Active (state %s)", kName,
                               toString(lifecycle_.state()));
    }
    for (int i = 0; i < kCableCount; ++i) {
        if (channels_[static_cast<std::size_t>(i)].pending != 0) {
            return Result::failure(
                ResultCode::Refused, "home: channel %d still has %lld pulses to emit", i,
                static_cast<long long>(channels_[static_cast<std::size_t>(i)].pending));
        }
    }
    for (int i = 0; i < kCableCount; ++i)
        channels_[static_cast<std::size_t>(i)].homeRaw = rawCount(i);
    homed_ = true;
    return Result::success();
}

Result SimCableDrives::read(CableDrivesFeedback& out) {
    if (!answering())
        return Result::failure(ResultCode::NoResponse, "read: %s not answering", kName);
    if (lifecycle_.is(LifecycleState::Unconfigured)) {
        return Result::failure(ResultCode::Refused, "read: %s not configured", kName);
    }
    if (lost()) return Result::failure(ResultCode::NoResponse, "read: no answer (message lost)");
    const double now = nowS();
    const EffectiveFaults device = faults_.effective(FaultDevice::CableDrives, kAllChannels, now);
    // A delay fault hands out the counters as they were delay_s ago.
    const auto* latched = device.delayS > 0.0
                              ? history_.latestAtOrBefore(lastUpdateS_ - device.delayS)
                              : history_.newest();
    Counts raw{};
    if (latched != nullptr) {
        raw = latched->value;
        out.timestampS = latched->timeS;
    } else {
        for (int i = 0; i < kCableCount; ++i) raw[static_cast<std::size_t>(i)] = rawCount(i);
        out.timestampS = now;
    }
    for (int i = 0; i < kCableCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const Channel& c = channels_[k];
        const EffectiveFaults f = faults_.effective(FaultDevice::CableDrives, i, now);
        std::int64_t value = (c.stuck ? c.frozenRaw : raw[k]) - c.homeRaw;
        if (f.wrong) value += std::llround(f.offset);
        if (f.garbage) {
            if (f.garbageKind == GarbageKind::OutOfRange) {
                value += kGarbageOffsetCounts;
            } else {  // a corrupt frame
                value = std::numeric_limits<std::int64_t>::min();
                out.timestampS = std::numeric_limits<double>::quiet_NaN();
            }
        }
        out.encoderCounts[k] = value;
        out.pendingPulses[k] = c.pending;
        out.channelFaults[k] = c.faults;
    }
    out.homed = homed_;
    return Result::success();
}

void SimCableDrives::update() {
    const double now = nowS();
    const double dt = now > lastUpdateS_ ? now - lastUpdateS_ : 0.0;
    lastUpdateS_ = now;
    Counts raw{};
    for (int i = 0; i < kCableCount; ++i) raw[static_cast<std::size_t>(i)] = rawCount(i);
    history_.push(now, raw);
    for (int i = 0; i < kCableCount; ++i) {  // a stuck encoder freezes where the fault found it
        Channel& c = channels_[static_cast<std::size_t>(i)];
        const bool stuck = faults_.effective(FaultDevice::CableDrives, i, now).stuck;
        if (stuck && !c.stuck) c.frozenRaw = raw[static_cast<std::size_t>(i)];
        c.stuck = stuck;
    }
    if (lifecycle_.is(LifecycleState::Unconfigured)) return;
    if (!answering() || !lifecycle_.is(LifecycleState::Active)) return;

    for (int i = 0; i < kCableCount; ++i) {
        Channel& c = channels_[static_cast<std::size_t>(i)];
        if (faults_.effective(FaultDevice::CableDrives, i, now).winchFault) {
            trip(i, cable_fault::kDriveAlarm, "winch %d: drive alarm (servo drive tripped)", i + 1);
            return;
        }
        double speedRadPerS = 0.0;
        if (c.pending != 0) {
            // The pulse train: floor(f dt) whole pulses this step, the fraction carried on.
            c.phase += c.frequencyHz * dt;
            const double whole = std::floor(c.phase);
            const std::int64_t remaining = c.pending > 0 ? c.pending : -c.pending;
            const std::int64_t n = whole < static_cast<double>(remaining)
                                       ? static_cast<std::int64_t>(whole)
                                       : remaining;
            c.phase -= static_cast<double>(n);
            const std::int64_t step = c.pending > 0 ? n : -n;
            c.emitted += step;
            c.pending -= step;
            if (c.pending == 0) {
                c.phase = 0.0;
            } else {
                speedRadPerS = (c.pending > 0 ? 1.0 : -1.0) * c.frequencyHz * radPerPulse_;
            }
        }
        const double reference = referenceRad(c);
        plant_.setWinchReference(i, reference, speedRadPerS);

        const double lagPulses = std::abs(reference - plant_.winchMotorAngleRad(i)) / radPerPulse_;
        if (lagPulses > followingErrorLimitPulses_) {
            trip(i, cable_fault::kFollowingError,
                 "winch %d: following error %.0f pulses above the limit %.0f", i + 1, lagPulses,
                 followingErrorLimitPulses_);
            return;
        }
        const double torqueNm = std::abs(plant_.winchMotorTorqueNm(i));
        if (torqueNm > overloadTorqueNm_) {
            if (c.overloadSinceS < 0.0) c.overloadSinceS = now;
            if (now - c.overloadSinceS >= overloadTimeS_) {
                trip(i, cable_fault::kOverload,
                     "winch %d: overload, %.1f N·m above %.1f N·m for %.2f s", i + 1, torqueNm,
                     overloadTorqueNm_, now - c.overloadSinceS);
                return;
            }
        } else {
            c.overloadSinceS = -1.0;
        }
    }
}

std::int64_t SimCableDrives::emittedPulses(int channel) const {
    return channels_[static_cast<std::size_t>(channel)].emitted;
}

}  // namespace m3::sim
