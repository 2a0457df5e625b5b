#pragma once
// The networked motion controller of the six electric cylinders (DESIGN §1): PID plus
// feed-forward per axis on a 32-bit float DSP, fed a stream of position setpoints with
// velocity and time stamp. Positions are encoder counts (8192 per 5 mm) of stroke from the
// zero that homing establishes at a known leg length (full retraction).
#include <array>
#include <cstdint>

#include "core/config/Config.hpp"
#include "core/devices/Device.hpp"

namespace m3::devices {

struct AxisSetpoint {
    std::int64_t positionCounts = 0;  ///< stroke counts from the homing zero
    double velocityCountsPerS = 0.0;  ///< feed-forward
};

/// One setpoint per axis, valid at `timeS` (controller clock); the controller extrapolates
/// with the velocity until the next one arrives (for at most its stream timeout).
struct LegSetpoints {
    double timeS = 0.0;
    std::array<AxisSetpoint, kLegCount> axes{};
};

/// Per-axis status and fault bits (StewartFeedback::axisFaults, DeviceStatus::faultBits).
namespace axis_fault {
constexpr std::uint32_t kFollowingError = 1u << 0;  ///< latched; the controller disables all axes
constexpr std::uint32_t kOverload = 1u << 1;        ///< latched; leg force above its limit too long
constexpr std::uint32_t kLimitSwitch = 1u << 2;     ///< at a stroke end (status, not latched)
constexpr std::uint32_t kDisabled = 1u << 3;        ///< amplifier off, brake on (status)
constexpr std::uint32_t kNotHomed = 1u << 4;        ///< no zero yet (status)
constexpr std::uint32_t kStreamTimeout = 1u << 5;   ///< setpoints stopped; holding (status)
constexpr std::uint32_t kNotResponding = 1u
                                         << 8;  ///< the controller does not answer (device-level)
}  // namespace axis_fault

enum class HomingState : std::uint8_t { NotHomed, Homing, Homed };
const char* toString(HomingState state);

struct StewartFeedback {
    double timestampS = 0.0;
    /// Stroke counts from the homing zero (from the power-up position before homing).
    std::array<std::int64_t, kLegCount> lengthCounts{};
    std::array<std::uint32_t, kLegCount> axisFaults{};
    bool enabled = false;
    HomingState homing = HomingState::NotHomed;
};

class StewartController : public Device {
  public:
    /// Active only: amplifiers on, brakes released, holding the current lengths.
    virtual Result enable() = 0;
    virtual Result disable() = 0;
    /// Active and enabled: drives every leg to its retracted end switch and sets the zero
    /// there; homing completes later (feedback's `homing` turns Homed).
    virtual Result home() = 0;
    /// Active, enabled and homed; refused as a whole when any axis is outside the stroke,
    /// faster than the leg's limit, or not finite.
    virtual Result stream(const LegSetpoints& setpoints) = 0;
    virtual Result read(StewartFeedback& out) = 0;
};

}  // namespace m3::devices
