#include "core/runtime/Supervisor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <stdexcept>

#include "core/devices/StewartController.hpp"
#include "core/stewart/StewartLimits.hpp"

namespace m3 {
namespace {

bool energised(SupervisorState s) {
    return s == SupervisorState::Enabled || s == SupervisorState::Homed ||
           s == SupervisorState::Ready || s == SupervisorState::Preadjusting ||
           s == SupervisorState::Tracking || s == SupervisorState::Holding;
}

bool moving(SupervisorState s) {
    return s == SupervisorState::Preadjusting || s == SupervisorState::Tracking ||
           s == SupervisorState::Holding;
}

bool isTrackerCode(AlarmCode code) {
    return code == AlarmCode::TrackerLost || code == AlarmCode::TrackerStale ||
           code == AlarmCode::TrackerFrozen || code == AlarmCode::TrackerRejected ||
           code == AlarmCode::TrackerDisagreement;
}

int slotOf(AlarmCode code) {
    return static_cast<int>(code);
}

// Conditions in the order they are reported when several are active at once: the most
// fundamental first.
constexpr AlarmCode kConditionOrder[] = {
    AlarmCode::EStopInput,
    AlarmCode::NonFiniteInput,
    AlarmCode::WinchDriveFault,
    AlarmCode::LegDriveFault,
    AlarmCode::DeviceNotResponding,
    AlarmCode::DeviceDataInvalid,
    AlarmCode::DeviceDataStale,
    AlarmCode::DeviceInError,
    AlarmCode::FeedbackContradicts,
    AlarmCode::DeviceCommandFailed,
    AlarmCode::WinchArrivalTimeout,
    AlarmCode::PlanInfeasible,
    AlarmCode::TensionLow,
    AlarmCode::TensionHigh,
    AlarmCode::LegStroke,
    AlarmCode::LegSpeed,
    AlarmCode::LegAccel,
    AlarmCode::WinchFollowingError,
    AlarmCode::LegFollowingError,
    AlarmCode::TrackerRejected,
    AlarmCode::TrackerDisagreement,
    AlarmCode::TrackerLost,
    AlarmCode::TrackerStale,
    AlarmCode::TrackerFrozen,
};
static_assert(static_cast<int>(AlarmCode::PlanInfeasible) < 32, "condition slots");

// "drive alarm, overload" from the fault bits of one channel.
void describeWinchFaults(std::uint32_t bits, SafetyText& out) {
    namespace cf = devices::cable_fault;
    const struct {
        std::uint32_t bit;
        const char* name;
    } names[] = {{cf::kDriveAlarm, "drive alarm"},
                 {cf::kFollowingError, "following error"},
                 {cf::kOverload, "overload"},
                 {cf::kNotResponding, "not responding"}};
    bool first = true;
    for (const auto& n : names) {
        if (!(bits & n.bit)) continue;
        if (!first) out.append(", ");
        out.append(n.name);
        first = false;
    }
    if (first) out.append("unknown fault");
}

void describeLegFaults(std::uint32_t bits, SafetyText& out) {
    namespace af = devices::axis_fault;
    const struct {
        std::uint32_t bit;
        const char* name;
    } names[] = {{af::kFollowingError, "following error"},
                 {af::kOverload, "overload"},
                 {af::kLimitSwitch, "limit switch"},
                 {af::kNotResponding, "not responding"}};
    bool first = true;
    for (const auto& n : names) {
        if (!(bits & n.bit)) continue;
        if (!first) out.append(", ");
        out.append(n.name);
        first = false;
    }
    if (first) out.append("unknown fault");
}

}  // namespace

const char* toString(SupervisorState state) {
    switch (state) {
        case SupervisorState::EStop:
            return "estop";
        case SupervisorState::Disabled:
            return "disabled";
        case SupervisorState::Enabled:
            return "enabled";
        case SupervisorState::Homed:
            return "homed";
        case SupervisorState::Ready:
            return "ready";
        case SupervisorState::Preadjusting:
            return "preadjusting";
        case SupervisorState::Tracking:
            return "tracking";
        case SupervisorState::Holding:
            return "holding";
        case SupervisorState::Fault:
            return "fault";
    }
    return "unknown";
}

const char* toString(OperatorCommand command) {
    switch (command) {
        case OperatorCommand::Enable:
            return "enable";
        case OperatorCommand::Disable:
            return "disable";
        case OperatorCommand::Home:
            return "home";
        case OperatorCommand::Start:
            return "start";
        case OperatorCommand::Hold:
            return "hold";
        case OperatorCommand::Resume:
            return "resume";
        case OperatorCommand::Abort:
            return "abort";
        case OperatorCommand::EStop:
            return "e-stop";
        case OperatorCommand::Reset:
            return "reset";
    }
    return "unknown";
}

const char* toString(SupervisorEvent event) {
    switch (event) {
        case SupervisorEvent::HomingDone:
            return "homing done";
        case SupervisorEvent::PathLoaded:
            return "path loaded";
        case SupervisorEvent::PreadjustDone:
            return "preadjust done";
        case SupervisorEvent::PathDone:
            return "path done";
    }
    return "unknown";
}

Supervisor::Supervisor(const SafetyLimits& limits) : limits_(limits) {
    SafetyText reason;
    if (!limits_.validate(reason)) throw std::invalid_argument(reason.c_str());
    for (AlarmCode code : kConditionOrder) conditions_[slotOf(code)].code = code;
    gateGeometry_ = limits_.legGeometry;
    gateGeometry_.legMinM += limits_.legCommandMarginM;
    gateGeometry_.legMaxM -= limits_.legCommandMarginM;
}

// ---------------------------------------------------------------------------------------------
// Operator commands and runtime events

void Supervisor::refuse(CommandResult& result, const char* pattern, ...) {
    char buffer[SafetyText::capacity() + 1];
    va_list args;
    va_start(args, pattern);
    std::vsnprintf(buffer, sizeof buffer, pattern, args);
    va_end(args);
    result.accepted = false;
    result.reason.assign(buffer);
}

void Supervisor::enter(SupervisorState next) {
    if (next != state_) winchJog_ = false;
    state_ = next;
    if (next != SupervisorState::Enabled) homing_ = false;
}

CommandResult Supervisor::command(OperatorCommand command, double timeS) {
    CommandResult result;
    result.before = state_;
    result.accepted = true;
    const char* const now = toString(state_);
    const Condition* blocking = firstActive(true);

    switch (command) {
        case OperatorCommand::EStop:
            enterEStop(timeS, AlarmCode::EStopCommanded, "e-stop commanded by the operator");
            break;

        case OperatorCommand::Reset:
            if (state_ == SupervisorState::Fault) {
                enter(SupervisorState::Disabled);
            } else if (state_ == SupervisorState::EStop) {
                if (eStopPressed_)
                    refuse(result, "reset refused: e-stop input still pressed");
                else
                    enter(SupervisorState::Disabled);
            } else {
                refuse(result, "reset refused: nothing to reset (state %s)", now);
            }
            break;

        case OperatorCommand::Enable:
            if (state_ == SupervisorState::EStop)
                refuse(result, "enable refused: e-stop active; reset first");
            else if (state_ == SupervisorState::Fault)
                refuse(result, "enable refused: fault latched; reset first");
            else if (state_ != SupervisorState::Disabled)
                refuse(result, "enable refused: already enabled (state %s)", now);
            else if (!checked_)
                refuse(result, "enable refused: no safety check yet");
            else if (blocking)
                refuse(result, "enable refused: fault active: %s", blocking->text.c_str());
            else
                enter(SupervisorState::Enabled);
            break;

        case OperatorCommand::Disable:
            if (moving(state_))
                refuse(result,
                       "disable refused: motion in progress (state %s); hold or abort first", now);
            else if (!energised(state_))
                refuse(result, "disable refused: drives already off (state %s)", now);
            else
                enter(SupervisorState::Disabled);
            break;

        case OperatorCommand::Home:
            if (state_ == SupervisorState::EStop || state_ == SupervisorState::Fault ||
                state_ == SupervisorState::Disabled)
                refuse(result, "home refused: not enabled (state %s)", now);
            else if (moving(state_))
                refuse(result, "home refused: motion in progress (state %s)", now);
            else if (homing_)
                refuse(result, "home refused: homing in progress");
            else {
                enter(SupervisorState::Enabled);
                homing_ = true;
            }
            break;

        case OperatorCommand::Start:
            if (state_ == SupervisorState::EStop)
                refuse(result, "start refused: e-stop active");
            else if (state_ == SupervisorState::Fault)
                refuse(result, "start refused: fault latched");
            else if (state_ == SupervisorState::Disabled)
                refuse(result, "start refused: not enabled");
            else if (state_ == SupervisorState::Enabled)
                refuse(result, "start refused: not homed");
            else if (state_ == SupervisorState::Homed)
                refuse(result, "start refused: no path loaded");
            else if (moving(state_))
                refuse(result, "start refused: already running (state %s)", now);
            else if (blocking)
                refuse(result, "start refused: fault active: %s", blocking->text.c_str());
            else
                enter(SupervisorState::Preadjusting);
            break;

        case OperatorCommand::Hold:
            if (state_ == SupervisorState::Holding)
                refuse(result, "hold refused: already holding");
            else if (state_ != SupervisorState::Preadjusting && state_ != SupervisorState::Tracking)
                refuse(result, "hold refused: not moving (state %s)", now);
            else {
                heldFrom_ = state_;
                enter(SupervisorState::Holding);
                stopReason_.assign("holding: operator hold");
            }
            break;

        case OperatorCommand::Resume:
            if (state_ != SupervisorState::Holding)
                refuse(result, "resume refused: not holding (state %s)", now);
            else if (blocking)
                refuse(result, "resume refused: fault active: %s", blocking->text.c_str());
            else
                enter(heldFrom_);
            break;

        case OperatorCommand::Abort:
            if (state_ == SupervisorState::Ready || moving(state_))
                enter(SupervisorState::Homed);
            else
                refuse(result, "abort refused: nothing to abort (state %s)", now);
            break;
    }
    result.after = state_;
    return result;
}

CommandResult Supervisor::notify(SupervisorEvent event, double /*timeS*/) {
    CommandResult result;
    result.before = state_;
    result.accepted = true;
    const char* const name = toString(event);
    const char* const now = toString(state_);
    switch (event) {
        case SupervisorEvent::HomingDone:
            if (state_ == SupervisorState::Enabled && homing_)
                enter(SupervisorState::Homed);
            else
                refuse(result, "%s refused: no homing in progress (state %s)", name, now);
            break;
        case SupervisorEvent::PathLoaded:
            if (state_ == SupervisorState::Homed || state_ == SupervisorState::Ready)
                enter(SupervisorState::Ready);
            else if (moving(state_))
                refuse(result, "%s refused: motion in progress (state %s)", name, now);
            else
                refuse(result, "%s refused: not homed (state %s)", name, now);
            break;
        case SupervisorEvent::PreadjustDone:
            if (state_ == SupervisorState::Preadjusting)
                enter(SupervisorState::Tracking);
            else
                refuse(result, "%s refused: not preadjusting (state %s)", name, now);
            break;
        case SupervisorEvent::PathDone:
            if (state_ == SupervisorState::Tracking)
                enter(SupervisorState::Homed);
            else
                refuse(result, "%s refused: not tracking (state %s)", name, now);
            break;
    }
    result.after = state_;
    return result;
}

// ---------------------------------------------------------------------------------------------
// Conditions

void Supervisor::setCondition(AlarmCode code, int axis, const SafetyText& text, bool quiet) {
    Condition& c = conditions_[slotOf(code)];
    if (c.axisMask == 0) {
        c.text = text;
        c.quiet = quiet;
    } else if (!quiet) {
        c.quiet = false;
    }
    c.axisMask = static_cast<std::uint8_t>(c.axisMask | (1u << axis));
}

void Supervisor::evaluate(const SafetyInputs& in) {
    for (Condition& c : conditions_) {
        c.axisMask = 0;
        c.quiet = false;
    }
    SafetyText& t = scratch_;

    // What the runtime found in the devices' answers.
    for (int k = 0; k < std::min(in.reportedCount, SafetyInputs::kMaxReported); ++k) {
        const ReportedCondition& r = in.reported[static_cast<std::size_t>(k)];
        setCondition(r.code, std::clamp(r.axis, 0, 7), r.text);
    }

    if (in.eStopPressed) {
        t.assign("e-stop input pressed");
        setCondition(AlarmCode::EStopInput, 0, t);
    }

    // Non-finite values anywhere, e.g. "non-finite input: leg 3 speed".
    const auto nonFinite = [&](double v, const char* part, int axis, const char* field) {
        if (std::isfinite(v)) return;
        if (axis > 0)
            t.format("non-finite input: %s %d %s", part, axis, field);
        else
            t.format("non-finite input: %s %s", part, field);
        setCondition(AlarmCode::NonFiniteInput, axis, t);
    };
    // +infinity is the tracker age before the first sample; NaN or -infinity is an error.
    if (std::isnan(in.trackerAgeS) || in.trackerAgeS == -HUGE_VAL)
        nonFinite(NAN, "tracker", 0, "age");
    static const char* const kPoseNames[] = {"x", "y", "z", "psi", "phi", "theta"};
    for (int k = 0; k < 6; ++k) nonFinite(in.cabinPose[k], "cabin pose", 0, kPoseNames[k]);
    for (int i = 0; i < kCableCount; ++i) {
        nonFinite(in.cableTensionN[i], "cable", i + 1, "tension");
        nonFinite(in.winchFollowingErrorM[i], "winch", i + 1, "following error");
    }
    for (int i = 0; i < kLegCount; ++i) {
        nonFinite(in.legLengthsM[i], "leg", i + 1, "length");
        nonFinite(in.legSpeedsMPerS[i], "leg", i + 1, "speed");
        nonFinite(in.legAccelsMPerS2[i], "leg", i + 1, "acceleration");
        nonFinite(in.legFollowingErrorM[i], "leg", i + 1, "following error");
    }

    // Drive faults. The end switch is the legs' homing target, and they rest on it until the
    // positioning move to the home pose leaves it, so it is a fault only while a path runs.
    namespace af = devices::axis_fault;
    std::uint32_t legFaultMask = af::kFollowingError | af::kOverload | af::kNotResponding;
    if (moving(state_)) legFaultMask |= af::kLimitSwitch;
    for (int i = 0; i < kCableCount; ++i) {
        if (in.winchFaultBits[i] == 0) continue;
        t.format("winch %d drive fault: ", i + 1);
        describeWinchFaults(in.winchFaultBits[i], t);
        setCondition(AlarmCode::WinchDriveFault, i + 1, t);
    }
    for (int i = 0; i < kLegCount; ++i) {
        const std::uint32_t bits = in.legFaultBits[i] & legFaultMask;
        if (bits == 0) continue;
        t.format("leg %d drive fault: ", i + 1);
        describeLegFaults(bits, t);
        setCondition(AlarmCode::LegDriveFault, i + 1, t);
    }

    // Tension window.
    for (int i = 0; i < kCableCount; ++i) {
        const double tension = in.cableTensionN[i];
        if (tension < limits_.minTensionN) {
            t.format("cable %d tension %.1f N below the minimum %.1f N", i + 1, tension,
                     limits_.minTensionN);
            setCondition(AlarmCode::TensionLow, i + 1, t);
        } else if (tension > limits_.maxTensionN) {
            t.format("cable %d tension %.1f N above the maximum %.1f N", i + 1, tension,
                     limits_.maxTensionN);
            setCondition(AlarmCode::TensionHigh, i + 1, t);
        }
    }

    // Legs: stroke ends, speed, acceleration, following error.
    const StewartGeometry& g = limits_.legGeometry;
    const double maxSpeed = g.legMaxSpeedMPerS * limits_.measuredRateFactor;
    const double maxAccel = g.legMaxAccelMPerS2 * limits_.measuredRateFactor;
    for (int i = 0; i < kLegCount; ++i) {
        const int leg = i + 1;
        const double length = in.legLengthsM[i];
        if (length < g.legMinM) {
            t.format("leg %d length %.5f m below the minimum %.5f m", leg, length, g.legMinM);
            setCondition(AlarmCode::LegStroke, leg, t);
        } else if (length > g.legMaxM) {
            t.format("leg %d length %.5f m above the maximum %.5f m", leg, length, g.legMaxM);
            setCondition(AlarmCode::LegStroke, leg, t);
        }
        if (std::abs(in.legSpeedsMPerS[i]) > maxSpeed) {
            t.format("leg %d speed %.4f m/s above the limit %.4f m/s", leg,
                     std::abs(in.legSpeedsMPerS[i]), maxSpeed);
            setCondition(AlarmCode::LegSpeed, leg, t);
        }
        if (std::abs(in.legAccelsMPerS2[i]) > maxAccel) {
            t.format("leg %d acceleration %.3f m/s^2 above the limit %.3f m/s^2", leg,
                     std::abs(in.legAccelsMPerS2[i]), maxAccel);
            setCondition(AlarmCode::LegAccel, leg, t);
        }
        if (std::abs(in.legFollowingErrorM[i]) > limits_.legFollowingErrorLimitM) {
            t.format("leg %d following error %.3f mm above the limit %.3f mm", leg,
                     1e3 * std::abs(in.legFollowingErrorM[i]),
                     1e3 * limits_.legFollowingErrorLimitM);
            setCondition(AlarmCode::LegFollowingError, leg, t);
        }
    }
    for (int i = 0; i < kCableCount; ++i) {
        const double error = std::abs(in.winchFollowingErrorM[i]);
        if (error > limits_.supervision.winchFollowingErrorLimitM) {
            t.format("winch %d following error %.1f mm above the limit %.1f mm", i + 1, 1e3 * error,
                     1e3 * limits_.supervision.winchFollowingErrorLimitM);
            setCondition(AlarmCode::WinchFollowingError, i + 1, t);
        }
    }

    // Tracker.
    if (!in.trackerAcquired) {
        t.assign("tracker not acquired yet (no sample taken)");
        setCondition(AlarmCode::TrackerStale, 0, t, true);
    } else if (!in.trackerLocked) {
        t.assign("tracker lock lost");
        setCondition(AlarmCode::TrackerLost, 0, t);
    }
    if (!in.trackerAcquired) {
        // Reported above.
    } else if (in.trackerAgeS == HUGE_VAL) {
        t.assign("tracker data stale (no sample yet)");
        setCondition(AlarmCode::TrackerStale, 0, t);
    } else if (in.trackerAgeS > limits_.trackerMaxAgeS) {
        t.format("tracker data stale (age %.2f s > %.2f s)", in.trackerAgeS,
                 limits_.trackerMaxAgeS);
        setCondition(AlarmCode::TrackerStale, 0, t);
    }
    if (in.trackerRepeatedSamples >= limits_.trackerFrozenSamples) {
        t.format("tracker data frozen (%d identical samples, limit %d)", in.trackerRepeatedSamples,
                 limits_.trackerFrozenSamples);
        setCondition(AlarmCode::TrackerFrozen, 0, t);
    }
}

const Supervisor::Condition* Supervisor::firstActive(bool includeTracker) const {
    for (AlarmCode code : kConditionOrder) {
        if (!includeTracker && isTrackerCode(code)) continue;
        const Condition& c = conditions_[slotOf(code)];
        if (c.axisMask != 0) return &c;
    }
    return nullptr;
}

bool Supervisor::conditionActive(AlarmCode code) const {
    return conditions_[slotOf(code)].axisMask != 0;
}

const SafetyText& Supervisor::firstActiveCondition() const {
    static const SafetyText kNone;
    const Condition* c = firstActive(true);
    return c ? c->text : kNone;
}

void Supervisor::raiseNewConditions(double timeS, SupervisorState stateAtCheck) {
    for (AlarmCode code : kConditionOrder) {
        if (code == AlarmCode::EStopInput) continue;  // raised by enterEStop
        const int slot = slotOf(code);
        const Condition& c = conditions_[slot];
        const std::uint8_t fresh = static_cast<std::uint8_t>(c.axisMask & ~previousMasks_[slot]);
        if (fresh == 0 || c.quiet) continue;
        AlarmSeverity severity = AlarmSeverity::Warning;
        if (isTrackerCode(code)) {
            if (state_ == SupervisorState::Holding) severity = AlarmSeverity::Hold;
        } else if (energised(stateAtCheck) && state_ == SupervisorState::Fault) {
            severity = AlarmSeverity::Fault;
        }
        // One alarm per axis that has just shown the condition; the stored text is the first
        // axis's, so other axes get a short form with the same code.
        bool firstOfCode = true;
        for (int axis = 0; axis <= 7; ++axis) {
            if (!(fresh & (1u << axis))) continue;
            const bool textIsThisAxis = firstOfCode && (c.axisMask & ((1u << axis) - 1u)) == 0;
            if (textIsThisAxis) {
                alarms_.raise(timeS, code, severity, axis, c.text.view());
            } else {
                scratch_.format("%s (axis %d)", toString(code), axis);
                alarms_.raise(timeS, code, severity, axis, scratch_.view());
            }
            firstOfCode = false;
        }
    }
}

void Supervisor::enterEStop(double timeS, AlarmCode code, const char* text) {
    alarms_.raise(timeS, code, AlarmSeverity::Emergency, 0, text);
    stopReason_.format("e-stop: %s", text);
    enter(SupervisorState::EStop);
}

void Supervisor::enterFault(double timeS, AlarmCode code, int axis, const SafetyText& text,
                            bool raiseAlarm) {
    if (raiseAlarm) alarms_.raise(timeS, code, AlarmSeverity::Fault, axis, text.view());
    stopReason_.format("fault: %s", text.c_str());
    enter(SupervisorState::Fault);
}

void Supervisor::enterHolding(const Condition& cause) {
    heldFrom_ = state_;
    stopReason_.format("holding: %s", cause.text.c_str());
    enter(SupervisorState::Holding);
}

bool Supervisor::legMotionAllowed() const {
    // Homed and Ready: positioning moves (to the home pose after homing, commissioning jogs).
    return state_ == SupervisorState::Homed || state_ == SupervisorState::Ready ||
           state_ == SupervisorState::Preadjusting || state_ == SupervisorState::Tracking ||
           (state_ == SupervisorState::Holding && trackerGood_);
}

void Supervisor::check(const SafetyInputs& in, double timeS, SafetyVerdict& out) {
    const SupervisorState stateAtCheck = state_;
    const bool eStopWasPressed = eStopPressed_;
    eStopPressed_ = in.eStopPressed;
    checked_ = true;
    evaluate(in);

    if (in.eStopPressed) {
        if (!eStopWasPressed || state_ != SupervisorState::EStop)
            enterEStop(timeS, AlarmCode::EStopInput, "e-stop input pressed");
    } else if (energised(state_)) {
        if (const Condition* fault = firstActive(false)) {
            const AlarmCode code = fault->code;
            const bool isNew = (fault->axisMask & ~previousMasks_[slotOf(code)]) != 0;
            int axis = 0;
            while (axis < 8 && !(fault->axisMask & (1u << axis))) ++axis;
            enterFault(timeS, code, axis, fault->text, !isNew);
        } else if (state_ == SupervisorState::Preadjusting || state_ == SupervisorState::Tracking) {
            if (const Condition* tracker = firstActive(true)) {
                const AlarmCode code = tracker->code;
                const bool isNew = (tracker->axisMask & ~previousMasks_[slotOf(code)]) != 0;
                enterHolding(*tracker);
                if (!isNew || tracker->quiet)
                    alarms_.raise(timeS, code, AlarmSeverity::Hold, 0, tracker->text.view());
            }
        }
    }
    raiseNewConditions(timeS, stateAtCheck);
    // A quiet condition is not remembered as raised: when it turns into a real one (a tracker
    // that was acquired and then goes stale), that one is news.
    for (int s = 0; s < kConditionSlots; ++s)
        previousMasks_[s] = conditions_[s].quiet ? std::uint8_t{0} : conditions_[s].axisMask;

    trackerGood_ = true;
    for (AlarmCode code : kConditionOrder)
        if (isTrackerCode(code) && conditionActive(code)) trackerGood_ = false;
    verdict_.state = state_;
    verdict_.drivesEnabled = energised(state_);
    verdict_.allowWinchMotion = state_ == SupervisorState::Tracking;
    verdict_.allowLegMotion = legMotionAllowed();
    verdict_.holdFeed = state_ != SupervisorState::Tracking;
    verdict_.latestAlarmSequence = alarms_.latestSequence();
    // The gate's reference is the measured legs whenever they may not move or were not
    // commanded since the last check (so that it never goes stale).
    if (!verdict_.allowLegMotion || !gatePassedSinceCheck_) reseedGate(in.legLengthsM, timeS);
    gatePassedSinceCheck_ = false;
    out = verdict_;
}

// ---------------------------------------------------------------------------------------------
// Command gates

void Supervisor::reseedGate(const Vec6& measuredM, double timeS) {
    gateSeeded_ = measuredM.allFinite();
    gateLengthsM_ = measuredM;
    gateSpeedsMPerS_.setZero();
    gateTimeS_ = timeS;
    gatePassedSinceSeed_ = 0;
}

void Supervisor::refuseAndFault(AlarmCode code, int axis, double timeS, const SafetyText& reason) {
    alarms_.raise(timeS, code, AlarmSeverity::Fault, axis, reason.view());
    enterFault(timeS, code, axis, reason, false);
}

bool Supervisor::gateRates(const Vec6& lengthsM, double timeS, GateResult& out,
                           const char* prefix) {
    if (!gateSeeded_) {
        out.reason.format("%s: no reference lengths (measured lengths not finite)", prefix);
        refuseAndFault(AlarmCode::LegCommandRefused, 0, timeS, out.reason);
        return false;
    }
    const StewartGeometry& g = gateGeometry_;
    Vec6 speeds = Vec6::Zero();
    if (gatePassedSinceSeed_ == 0) {
        // First command after a pause: judged against the measured lengths, which lag the
        // last command by the settled following error and carry no time of their own.
        for (int i = 0; i < kLegCount; ++i) {
            const double jump = std::abs(lengthsM[i] - gateLengthsM_[i]);
            if (jump > limits_.legCommandMaxJumpM) {
                out.reason.format(
                    "%s: leg %d jumps %.3f mm from its measured length (limit %.3f mm)", prefix,
                    i + 1, 1e3 * jump, 1e3 * limits_.legCommandMaxJumpM);
                refuseAndFault(AlarmCode::LegCommandRefused, i + 1, timeS, out.reason);
                return false;
            }
        }
    } else {
        const double dt = timeS - gateTimeS_;
        if (!(dt > 0.0) || !std::isfinite(timeS)) {
            out.reason.format("%s: time %.6f s not after the previous command at %.6f s", prefix,
                              timeS, gateTimeS_);
            refuseAndFault(AlarmCode::LegCommandRefused, 0, timeS, out.reason);
            return false;
        }
        speeds = (lengthsM - gateLengthsM_) / dt;
        for (int i = 0; i < kLegCount; ++i) {
            if (std::abs(speeds[i]) > g.legMaxSpeedMPerS) {
                out.reason.format("%s: leg %d speed %.4f m/s above the limit %.4f m/s", prefix,
                                  i + 1, std::abs(speeds[i]), g.legMaxSpeedMPerS);
                refuseAndFault(AlarmCode::LegCommandRefused, i + 1, timeS, out.reason);
                return false;
            }
        }
        // Acceleration between two commanded speeds.
        if (gatePassedSinceSeed_ >= 2) {
            const Vec6 accels = (speeds - gateSpeedsMPerS_) / dt;
            for (int i = 0; i < kLegCount; ++i) {
                if (std::abs(accels[i]) > g.legMaxAccelMPerS2) {
                    out.reason.format(
                        "%s: leg %d acceleration %.3f m/s^2 above the limit %.3f m/s^2", prefix,
                        i + 1, std::abs(accels[i]), g.legMaxAccelMPerS2);
                    refuseAndFault(AlarmCode::LegCommandRefused, i + 1, timeS, out.reason);
                    return false;
                }
            }
        }
    }
    gateLengthsM_ = lengthsM;
    gateSpeedsMPerS_ = speeds;
    gateTimeS_ = timeS;
    if (gatePassedSinceSeed_ < 2) ++gatePassedSinceSeed_;
    gatePassedSinceCheck_ = true;
    out.passed = true;
    out.legLengthsM = lengthsM;
    out.reason.clear();
    return true;
}

bool Supervisor::gateLegLengths(const Vec6& legTargetsM, double timeS, GateResult& out) {
    static constexpr const char* kPrefix = "leg command refused";
    out.passed = false;
    out.legLengthsM = legTargetsM;
    if (!legMotionAllowed()) {
        out.reason.format("%s: legs may not move (state %s)", kPrefix, toString(state_));
        return false;
    }
    const StewartGeometry& g = gateGeometry_;
    for (int i = 0; i < kLegCount; ++i) {
        const double length = legTargetsM[i];
        // Inside the margin but within the stroke and moving back out of the margin (after
        // homing the legs rest on the retracted end): allowed.
        const bool leavingMargin =
            (length < g.legMinM && length >= g.legMinM - limits_.legCommandMarginM &&
             length >= gateLengthsM_[i]) ||
            (length > g.legMaxM && length <= g.legMaxM + limits_.legCommandMarginM &&
             length <= gateLengthsM_[i]);
        if (!std::isfinite(length)) {
            out.reason.format("%s: leg %d target not finite", kPrefix, i + 1);
        } else if (leavingMargin) {
            continue;
        } else if (length < g.legMinM) {
            out.reason.format("%s: leg %d length %.5f m below the minimum %.5f m", kPrefix, i + 1,
                              length, g.legMinM);
        } else if (length > g.legMaxM) {
            out.reason.format("%s: leg %d length %.5f m above the maximum %.5f m", kPrefix, i + 1,
                              length, g.legMaxM);
        } else {
            continue;
        }
        refuseAndFault(AlarmCode::LegCommandRefused, i + 1, timeS, out.reason);
        return false;
    }
    return gateRates(legTargetsM, timeS, out, kPrefix);
}

bool Supervisor::gatePlatformPose(const Vec6& platformPose, double timeS, GateResult& out) {
    static constexpr const char* kPrefix = "leg command refused";
    out.passed = false;
    if (!legMotionAllowed()) {
        out.reason.format("%s: legs may not move (state %s)", kPrefix, toString(state_));
        return false;
    }
    if (!platformPose.allFinite()) {
        out.reason.format("%s: platform pose not finite", kPrefix);
        refuseAndFault(AlarmCode::LegCommandRefused, 0, timeS, out.reason);
        return false;
    }
    const StewartLimitReport report = checkStewartLimits(gateGeometry_, platformPose);
    out.legLengthsM = report.legLengthsM;
    if (!report.withinLimits) {
        const StewartGeometry& g = gateGeometry_;
        int axis = 0;
        if (report.outsideTaskSphere) {
            out.reason.format("%s: platform %.5f m from home, outside the task sphere of %.5f m",
                              kPrefix, report.taskOffsetM, g.taskSphereRadiusM);
        }
        for (int i = kLegCount - 1; i >= 0; --i) {  // so that the lowest leg number wins
            const std::uint8_t bits = report.legViolations[i];
            if (bits == 0) continue;
            axis = i + 1;
            if (bits & kLegTooShort)
                out.reason.format("%s: leg %d length %.5f m below the minimum %.5f m", kPrefix,
                                  axis, report.legLengthsM[i], g.legMinM);
            else if (bits & kLegTooLong)
                out.reason.format("%s: leg %d length %.5f m above the maximum %.5f m", kPrefix,
                                  axis, report.legLengthsM[i], g.legMaxM);
            else if (bits & kBaseJointAngle)
                out.reason.format("%s: leg %d base joint angle %.2f deg above the limit %.2f deg",
                                  kPrefix, axis, radToDeg(report.baseJointAngleRad[i]),
                                  radToDeg(g.maxJointAngleRad));
            else
                out.reason.format(
                    "%s: leg %d platform joint angle %.2f deg above the limit %.2f deg", kPrefix,
                    axis, radToDeg(report.platformJointAngleRad[i]), radToDeg(g.maxJointAngleRad));
        }
        refuseAndFault(AlarmCode::LegCommandRefused, axis, timeS, out.reason);
        return false;
    }
    return gateRates(report.legLengthsM, timeS, out, kPrefix);
}

bool Supervisor::gateWinchCommand(const devices::PulseCommand& command, double timeS,
                                  SafetyText& reason) {
    static constexpr const char* kPrefix = "winch command refused";
    const bool jogging = winchJog_ && state_ == SupervisorState::Homed;
    if (state_ != SupervisorState::Tracking && !jogging) {
        reason.format("%s: winches may not move (state %s)", kPrefix, toString(state_));
        return false;
    }
    for (int i = 0; i < kCableCount; ++i) {
        const devices::PulseOrder& order = command.channels[i];
        const double f = order.frequencyHz;
        if (!std::isfinite(f)) {
            reason.format("%s: winch %d frequency not finite", kPrefix, i + 1);
        } else if (order.pulses != 0 && !(f > 0.0)) {
            reason.format("%s: winch %d has %d pulses at %.1f Hz", kPrefix, i + 1,
                          static_cast<int>(order.pulses), f);
        } else if (f > limits_.winchMaxPulseHz) {
            reason.format("%s: winch %d frequency %.0f Hz above the maximum %.0f Hz", kPrefix,
                          i + 1, f, limits_.winchMaxPulseHz);
        } else {
            continue;
        }
        alarms_.raise(timeS, AlarmCode::WinchCommandRefused, AlarmSeverity::Fault, i + 1,
                      reason.view());
        enterFault(timeS, AlarmCode::WinchCommandRefused, i + 1, reason, false);
        return false;
    }
    reason.clear();
    return true;
}

}  // namespace m3
