#include "drivers/sim/FaultSpec.hpp"

#include <array>
#include <cmath>
#include <utility>

#include "core/config/Config.hpp"

namespace m3::sim {

namespace {

constexpr std::array<std::pair<FaultDevice, const char*>, 3> kDeviceNames{{
    {FaultDevice::CableDrives, "cable_drives"},
    {FaultDevice::StewartController, "stewart_controller"},
    {FaultDevice::PoseTracker, "pose_tracker"},
}};
constexpr std::array<std::pair<FaultMode, const char*>, 9> kModeNames{{
    {FaultMode::Off, "off"},
    {FaultMode::Stuck, "stuck"},
    {FaultMode::Garbage, "garbage"},
    {FaultMode::Wrong, "wrong"},
    {FaultMode::Delayed, "delayed"},
    {FaultMode::Intermittent, "intermittent"},
    {FaultMode::WinchFault, "winch_fault"},
    {FaultMode::LegOverload, "leg_overload"},
    {FaultMode::BeamBreak, "beam_break"},
}};
constexpr std::array<std::pair<GarbageKind, const char*>, 2> kGarbageNames{{
    {GarbageKind::NotANumber, "nan"},
    {GarbageKind::OutOfRange, "out_of_range"},
}};

template <class Enum, std::size_t N>
const char* nameOf(const std::array<std::pair<Enum, const char*>, N>& names, Enum value) {
    for (const auto& [v, name] : names) {
        if (v == value) return name;
    }
    return "?";
}

template <class Enum, std::size_t N>
bool valueOf(const std::array<std::pair<Enum, const char*>, N>& names, std::string_view name,
             Enum& out) {
    for (const auto& [v, n] : names) {
        if (name == n) {
            out = v;
            return true;
        }
    }
    return false;
}

using devices::Result;
using devices::ResultCode;

}  // namespace

const char* toString(FaultDevice device) {
    return nameOf(kDeviceNames, device);
}
const char* toString(FaultMode mode) {
    return nameOf(kModeNames, mode);
}
const char* toString(GarbageKind kind) {
    return nameOf(kGarbageNames, kind);
}
bool parseFaultDevice(std::string_view name, FaultDevice& out) {
    return valueOf(kDeviceNames, name, out);
}
bool parseFaultMode(std::string_view name, FaultMode& out) {
    return valueOf(kModeNames, name, out);
}
bool parseGarbageKind(std::string_view name, GarbageKind& out) {
    return valueOf(kGarbageNames, name, out);
}

Result validate(const FaultSpec& spec) {
    const char* mode = toString(spec.mode);
    const char* device = toString(spec.device);
    const auto onlyFor = [&](FaultDevice owner) {
        return Result::failure(ResultCode::InvalidArgument, "mode %s is for %s only, not %s", mode,
                               toString(owner), device);
    };
    if (spec.mode == FaultMode::WinchFault && spec.device != FaultDevice::CableDrives) {
        return onlyFor(FaultDevice::CableDrives);
    }
    if (spec.mode == FaultMode::LegOverload && spec.device != FaultDevice::StewartController) {
        return onlyFor(FaultDevice::StewartController);
    }
    if (spec.mode == FaultMode::BeamBreak && spec.device != FaultDevice::PoseTracker) {
        return onlyFor(FaultDevice::PoseTracker);
    }
    const bool wholeDevice = spec.mode == FaultMode::Off || spec.mode == FaultMode::Delayed ||
                             spec.mode == FaultMode::Intermittent ||
                             spec.mode == FaultMode::BeamBreak ||
                             spec.device == FaultDevice::PoseTracker;
    if (wholeDevice && spec.channel != kAllChannels) {
        return Result::failure(ResultCode::InvalidArgument,
                               "channel %d: %s on %s acts on the whole device (leave channel out)",
                               spec.channel, mode, device);
    }
    if (spec.channel != kAllChannels && (spec.channel < 0 || spec.channel >= kCableCount)) {
        return Result::failure(ResultCode::InvalidArgument, "channel %d out of 0..%d", spec.channel,
                               kCableCount - 1);
    }
    if (!std::isfinite(spec.startS) || spec.startS < 0.0) {
        return Result::failure(ResultCode::InvalidArgument, "start_s %g must be finite and >= 0",
                               spec.startS);
    }
    if (std::isnan(spec.durationS) || spec.durationS <= 0.0) {
        return Result::failure(ResultCode::InvalidArgument, "duration_s %g must be > 0",
                               spec.durationS);
    }
    switch (spec.mode) {
        case FaultMode::Wrong:
            if (!std::isfinite(spec.bias) || !std::isfinite(spec.driftPerS)) {
                return Result::failure(ResultCode::InvalidArgument,
                                       "bias %g and drift_per_s %g must be finite", spec.bias,
                                       spec.driftPerS);
            }
            break;
        case FaultMode::Delayed:
            if (!(spec.delayS > 0.0 && spec.delayS <= kMaxFaultDelayS)) {
                return Result::failure(ResultCode::InvalidArgument,
                                       "delay_s %g out of range (> 0 and <= %g)", spec.delayS,
                                       kMaxFaultDelayS);
            }
            break;
        case FaultMode::Intermittent:
            if (!(spec.dropFraction > 0.0 && spec.dropFraction <= 1.0)) {
                return Result::failure(ResultCode::InvalidArgument,
                                       "drop_fraction %g out of range (> 0 and <= 1)",
                                       spec.dropFraction);
            }
            break;
        case FaultMode::LegOverload:
            if (!(std::isfinite(spec.forceN) && spec.forceN >= 0.0)) {
                return Result::failure(ResultCode::InvalidArgument,
                                       "force_N %g must be finite and >= 0", spec.forceN);
            }
            break;
        default:
            break;
    }
    return Result::success();
}

}  // namespace m3::sim
