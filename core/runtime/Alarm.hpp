#pragma once
// Alarms of the supervisor (DESIGN §4, issue 4): every safety reaction and every condition the
// supervisor sees carries a code, a severity, the axis it concerns and a sentence saying why.
// They are kept in a fixed-capacity ring with a running sequence number, so that the control
// loop can raise them without allocating and readers (console, run record) can ask for
// "everything after the last one I saw". The ring is not thread-safe: it belongs to the
// thread that runs the supervisor; other threads get copies through snapshots.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/devices/FixedText.hpp"

namespace m3 {

/// Texts of alarms, refusals and reasons on the control loop's path.
using SafetyText = devices::FixedText<160>;

enum class AlarmCode : std::uint16_t {
    EStopCommanded = 1,   ///< the operator's e-stop command
    EStopInput,           ///< the hardware e-stop chain is open
    NonFiniteInput,       ///< NaN (or an infinity) in the supervisor's inputs
    WinchDriveFault,      ///< a winch servo drive or the pulse card reports a fault
    LegDriveFault,        ///< a leg axis or the motion controller reports a fault
    TensionLow,           ///< estimated cable tension below T_min
    TensionHigh,          ///< estimated cable tension above T_max
    LegStroke,            ///< measured leg length outside the stroke
    LegSpeed,             ///< measured leg speed above the limit
    LegAccel,             ///< measured leg acceleration above the limit
    WinchFollowingError,  ///< commanded minus measured cable length above the limit
    LegFollowingError,    ///< commanded minus measured leg length above the limit
    TrackerLost,          ///< the tracker reports no lock
    TrackerStale,         ///< newest tracker measurement older than the limit
    TrackerFrozen,        ///< identical tracker samples for too many cycles
    LegCommandRefused,    ///< the leg command gate refused a command (not finite, limits)
    WinchCommandRefused,  ///< the winch command gate refused a command
    DeviceNotResponding,  ///< a device did not answer for longer than its watchdog
    DeviceInError,        ///< a device reports itself in Error (its reason in the text)
    DeviceDataStale,      ///< a device's feedback is older than its watchdog
    DeviceDataInvalid,    ///< a corrupt frame: time stamp or counts not finite or impossible
    FeedbackContradicts,  ///< feedback that the commands cannot explain (jump, frozen count)
    DeviceCommandFailed,  ///< a device refused a command while the machine moves
    WinchArrivalTimeout,  ///< the winches did not reach a synchronised point in time
    TrackerRejected,      ///< tracker samples rejected as physically impossible for too long
    TrackerDisagreement,  ///< tracker's cabin against the encoder-predicted cabin: too far
    PlanInfeasible,       ///< the planner found a point of the loaded path infeasible
};

enum class AlarmSeverity : std::uint8_t {
    Warning,    ///< a condition is present; nothing moves that it could harm (blocks enable/start)
    Hold,       ///< feed held and winches stopped; resumes only by the operator
    Fault,      ///< every axis stopped and disabled; latched until reset
    Emergency,  ///< e-stop
};

constexpr const char* toString(AlarmCode code) {
    switch (code) {
        case AlarmCode::EStopCommanded:
            return "estop_commanded";
        case AlarmCode::EStopInput:
            return "estop_input";
        case AlarmCode::NonFiniteInput:
            return "non_finite_input";
        case AlarmCode::WinchDriveFault:
            return "winch_drive_fault";
        case AlarmCode::LegDriveFault:
            return "leg_drive_fault";
        case AlarmCode::TensionLow:
            return "tension_low";
        case AlarmCode::TensionHigh:
            return "tension_high";
        case AlarmCode::LegStroke:
            return "leg_stroke";
        case AlarmCode::LegSpeed:
            return "leg_speed";
        case AlarmCode::LegAccel:
            return "leg_accel";
        case AlarmCode::WinchFollowingError:
            return "winch_following_error";
        case AlarmCode::LegFollowingError:
            return "leg_following_error";
        case AlarmCode::TrackerLost:
            return "tracker_lost";
        case AlarmCode::TrackerStale:
            return "tracker_stale";
        case AlarmCode::TrackerFrozen:
            return "tracker_frozen";
        case AlarmCode::LegCommandRefused:
            return "leg_command_refused";
        case AlarmCode::WinchCommandRefused:
            return "winch_command_refused";
        case AlarmCode::DeviceNotResponding:
            return "device_not_responding";
        case AlarmCode::DeviceInError:
            return "device_in_error";
        case AlarmCode::DeviceDataStale:
            return "device_data_stale";
        case AlarmCode::DeviceDataInvalid:
            return "device_data_invalid";
        case AlarmCode::FeedbackContradicts:
            return "feedback_contradicts";
        case AlarmCode::DeviceCommandFailed:
            return "device_command_failed";
        case AlarmCode::WinchArrivalTimeout:
            return "winch_arrival_timeout";
        case AlarmCode::TrackerRejected:
            return "tracker_rejected";
        case AlarmCode::TrackerDisagreement:
            return "tracker_disagreement";
        case AlarmCode::PlanInfeasible:
            return "plan_infeasible";
    }
    return "unknown";
}

constexpr const char* toString(AlarmSeverity severity) {
    switch (severity) {
        case AlarmSeverity::Warning:
            return "warning";
        case AlarmSeverity::Hold:
            return "hold";
        case AlarmSeverity::Fault:
            return "fault";
        case AlarmSeverity::Emergency:
            return "emergency";
    }
    return "unknown";
}

struct Alarm {
    std::uint64_t sequence = 0;  ///< 1 for the first alarm ever raised, then +1 each
    double timeS = 0.0;          ///< controller time when raised
    AlarmCode code = AlarmCode::EStopCommanded;
    AlarmSeverity severity = AlarmSeverity::Warning;
    int axis = 0;  ///< winch/cable or leg number from 1 as on the machine; 0: not axis-specific
    SafetyText text;
};

/// The newest `Capacity` alarms; older ones are overwritten (and counted).
template <std::size_t Capacity>
class AlarmRing {
    static_assert(Capacity > 0);

  public:
    const Alarm& raise(double timeS, AlarmCode code, AlarmSeverity severity, int axis,
                       std::string_view text) {
        Alarm& slot = slots_[nextSequence_ % Capacity];
        slot.sequence = ++nextSequence_;
        slot.timeS = timeS;
        slot.code = code;
        slot.severity = severity;
        slot.axis = axis;
        slot.text.assign(text);
        return slot;
    }

    /// Sequence number of the newest alarm; 0 while none has been raised.
    std::uint64_t latestSequence() const { return nextSequence_; }
    /// Alarms currently held (at most Capacity).
    std::size_t size() const { return nextSequence_ < Capacity ? nextSequence_ : Capacity; }
    /// Alarms lost to overwriting.
    std::uint64_t overwritten() const { return nextSequence_ - size(); }
    static constexpr std::size_t capacity() { return Capacity; }

    /// The alarm with this sequence number, or nullptr if not raised yet or overwritten.
    const Alarm* find(std::uint64_t sequence) const {
        if (sequence == 0 || sequence > nextSequence_ || sequence <= overwritten()) return nullptr;
        return &slots_[(sequence - 1) % Capacity];
    }
    /// The newest alarm, or nullptr while none has been raised.
    const Alarm* newest() const { return find(nextSequence_); }

    /// Copies, oldest first, up to `maxCount` alarms whose sequence is above `afterSequence`;
    /// returns how many were copied.
    std::size_t copySince(std::uint64_t afterSequence, Alarm* out, std::size_t maxCount) const {
        std::uint64_t first = afterSequence + 1;
        if (first <= overwritten()) first = overwritten() + 1;
        std::size_t copied = 0;
        for (std::uint64_t s = first; s <= nextSequence_ && copied < maxCount; ++s)
            out[copied++] = slots_[(s - 1) % Capacity];
        return copied;
    }

  private:
    std::array<Alarm, Capacity> slots_{};
    std::uint64_t nextSequence_ = 0;
};

using AlarmLog = AlarmRing<256>;

}  // namespace m3
