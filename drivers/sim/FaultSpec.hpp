#pragma once
// What a simulated device can be made to do wrong (fault injection), following the familiar
// failure modes of a real device: off, stuck, garbage, wrong, delayed, intermittent — plus the
// machine's own: a winch drive fault, a leg overload, a tracker beam break. A fault has a
// start time and a duration (simulated time); it can come from the configuration
// (devices.faults) or be injected at run time (SimulationControl).
#include <cstdint>
#include <limits>
#include <string_view>

#include "core/devices/Device.hpp"

namespace m3::sim {

enum class FaultDevice : std::uint8_t { CableDrives, StewartController, PoseTracker };

enum class FaultMode : std::uint8_t {
    Off,           ///< the device stops answering: calls get NoResponse, the driver goes to Error
    Stuck,         ///< feedback frozen at its value when the fault began; looks alive
    Garbage,       ///< feedback out of range or NaN (see GarbageKind)
    Wrong,         ///< feedback offset by bias + drift * (t - start)
    Delayed,       ///< feedback (tracker: samples) delivered delay_s later than normal
    Intermittent,  ///< a fraction of the calls (tracker: samples) is lost
    WinchFault,    ///< cable drives: the channel's servo drive trips (alarm, brake)
    LegOverload,   ///< Stewart controller: the leg's measured force rises by force_N
    BeamBreak,     ///< tracker: the beam is interrupted (no measurement, then re-acquisition)
};

enum class GarbageKind : std::uint8_t {
    NotANumber,  ///< tracker: NaN pose claiming lock; counters: a corrupt frame (NaN time stamp)
    OutOfRange,  ///< values far outside anything physical
};

constexpr int kAllChannels = -1;
constexpr double kUntilCleared = std::numeric_limits<double>::infinity();
/// Longest extra delay a fault may add (the simulators' history buffers hold more).
constexpr double kMaxFaultDelayS = 1.0;

struct FaultSpec {
    FaultDevice device = FaultDevice::CableDrives;
    FaultMode mode = FaultMode::Off;
    /// Winch or leg 0..5, or kAllChannels. off, delayed, intermittent and beam_break act on
    /// the whole device; the tracker has no channels.
    int channel = kAllChannels;
    double startS = 0.0;
    double durationS = kUntilCleared;

    // Parameters; each mode reads only its own.
    GarbageKind garbage = GarbageKind::NotANumber;  ///< garbage
    /// wrong: offset in the device's units — encoder counts (cable drives, legs), metres added
    /// to each of x, y, z (tracker).
    double bias = 0.0;
    double driftPerS = 0.0;     ///< wrong: same units per second
    double delayS = 0.0;        ///< delayed: (0, kMaxFaultDelayS]
    double dropFraction = 0.0;  ///< intermittent: (0, 1]
    double forceN = 0.0;        ///< leg_overload: added to |force|; 0 means 2 x the overload limit

    bool activeAt(double timeS) const { return timeS >= startS && timeS < startS + durationS; }
};

const char* toString(FaultDevice device);
const char* toString(FaultMode mode);
const char* toString(GarbageKind kind);
/// The configuration's spellings ("cable_drives", "beam_break", "out_of_range"); false if unknown.
bool parseFaultDevice(std::string_view name, FaultDevice& out);
bool parseFaultMode(std::string_view name, FaultMode& out);
bool parseGarbageKind(std::string_view name, GarbageKind& out);

/// Ok, or InvalidArgument naming what does not fit: a mode the device does not have, a
/// channel out of 0..5 (or given for a whole-device mode), a start, duration or parameter
/// out of its range.
devices::Result validate(const FaultSpec& spec);

}  // namespace m3::sim
