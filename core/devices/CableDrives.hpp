#pragma once
// The six winches behind the pulse distribution card (DESIGN §1): each AC servo drive runs in
// position mode and follows the pulse train the card emits for its channel — the number of
// pulses is the motion, the pulse frequency is the speed. Feedback is the motor encoder
// (2500 counts per motor turn), counted from homing.
#include <array>
#include <cstdint>

#include "core/config/Config.hpp"
#include "core/devices/Device.hpp"

namespace m3::devices {

/// One channel's order: emit `pulses` pulses (sign = direction, positive pays cable out) at
/// `frequencyHz` (> 0 whenever pulses != 0). The card adds a new order to the pulses still
/// pending on that channel — nothing is lost when an order arrives before the previous one
/// has run out — and from then on emits at the new frequency. pulses == 0 leaves the channel
/// as it is.
struct PulseOrder {
    std::int32_t pulses = 0;
    double frequencyHz = 0.0;
};

struct PulseCommand {
    std::array<PulseOrder, kCableCount> channels{};
};

/// Per-channel fault bits (CableDrivesFeedback::channelFaults, DeviceStatus::faultBits).
namespace cable_fault {
constexpr std::uint32_t kDriveAlarm = 1u << 0;      ///< the servo drive tripped
constexpr std::uint32_t kFollowingError = 1u << 1;  ///< shaft too far behind its reference
constexpr std::uint32_t kOverload = 1u << 2;        ///< torque above the overload limit too long
constexpr std::uint32_t kNotResponding = 1u << 8;   ///< the card does not answer (device-level)
}  // namespace cable_fault

struct CableDrivesFeedback {
    double timestampS = 0.0;  ///< when the counters were latched (device clock)
    /// Motor encoder counts since homing (since power-up before the first homing).
    std::array<std::int64_t, kCableCount> encoderCounts{};
    /// Pulses the card still has to emit per channel (signed).
    std::array<std::int64_t, kCableCount> pendingPulses{};
    std::array<std::uint32_t, kCableCount> channelFaults{};
    bool homed = false;
};

class CableDrives : public Device {
  public:
    /// Active only. Refused as a whole (nothing emitted) when any order is out of limits:
    /// frequency not finite, <= 0 with pulses, or above the channel's maximum.
    virtual Result command(const PulseCommand& command) = 0;
    /// Discards every pending pulse: the winches stop where they are.
    virtual Result stop() = 0;
    /// Zeroes the encoder counters at the current shaft positions (Inactive or Active, no
    /// pulses pending). The controller knows the cable lengths at this moment (calibration).
    virtual Result home() = 0;
    /// Latest counters; Inactive, Active or Error (for diagnosis).
    virtual Result read(CableDrivesFeedback& out) = 0;
};

}  // namespace m3::devices
