#pragma once
// What every device the controller talks to has in common (DESIGN §4): a lifecycle
// (unconfigured -> inactive -> active, and error with its reason), a simulation flag that is
// always reported, and result codes instead of exceptions, so that the control loop can call
// a device without allocating, throwing or blocking.
#include <cstdint>

#include "core/devices/FixedText.hpp"

namespace m3::devices {

enum class LifecycleState : std::uint8_t {
    Unconfigured,  ///< parameters not yet applied, nothing connected
    Inactive,      ///< configured and connected; reads allowed, no motion commanded
    Active,        ///< accepts commands
    Error,         ///< latched fault: commands refused until reset()
};
const char* toString(LifecycleState state);

enum class ResultCode : std::uint8_t {
    Ok,
    Refused,          ///< not allowed in the current state (lifecycle, enable, homing)
    InvalidArgument,  ///< a value outside its limits, or not finite
    NoResponse,       ///< the device did not answer this call
    NoData,           ///< nothing to deliver yet
    Fault,            ///< the device is in Error
};
const char* toString(ResultCode code);

/// Outcome of a device call; on anything but Ok the reason says why.
struct Result {
    ResultCode code = ResultCode::Ok;
    Reason reason;

    bool ok() const { return code == ResultCode::Ok; }
    static Result success() { return {}; }
    [[gnu::format(printf, 2, 3)]] static Result failure(ResultCode code, const char* pattern, ...);
};

struct DeviceStatus {
    LifecycleState state = LifecycleState::Unconfigured;
    /// True for the simulators, always: the console shows SIMULATION from this flag.
    bool simulated = false;
    /// Device-specific fault bits (see each interface), OR of all channels.
    std::uint32_t faultBits = 0;
    /// Why the device entered Error last (kept after reset() for the record; empty if never).
    Reason errorReason;
};

/// Lifecycle common to the cable drives, the motion controller and the tracker.
///   configure():  Unconfigured -> Inactive
///   activate():   Inactive -> Active
///   deactivate(): Active -> Inactive
///   reset():      Error -> Inactive (Unconfigured if it failed before being configured);
///                 refused while the cause of the error persists
/// Every other transition is refused (ResultCode::Refused) with the reason.
class Device {
  public:
    virtual ~Device() = default;
    virtual Result configure() = 0;
    virtual Result activate() = 0;
    virtual Result deactivate() = 0;
    virtual Result reset() = 0;
    virtual DeviceStatus status() const = 0;
};

}  // namespace m3::devices
