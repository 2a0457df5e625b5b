#pragma once
// The supervisor (issue 4, DESIGN §4): the machine's state, the operator's commands, and the
// limits, enforced here and not in the UI. It runs on the control loop's thread, allocates
// nothing and throws nothing; every refusal and every alarm carries its reason.
//
// States and what the actuators may do in them:
//
//   state         drives  winches  legs                 feed clock
//   EStop         off     stopped  disabled             held
//   Disabled      off     stopped  disabled             held
//   Enabled       on      stopped  hold (homing runs)   held
//   Homed         on      stopped  positioning moves    held       (home pose, jogs)
//   Ready         on      stopped  positioning moves    held       (a path is loaded)
//   Preadjusting  on      stopped  move (preadjust)     held
//   Tracking      on      move     move                 runs
//   Holding       on      stopped  move while tracker   held
//                                  data are good
//   Fault         off     stopped  disabled             held       (latched until reset)
//
// Transitions (anything else is refused with the reason):
//   reset         EStop (e-stop input released), Fault -> Disabled; never further
//   enable        Disabled -> Enabled, once check() has run and while no condition is active
//   disable       Enabled, Homed, Ready -> Disabled (refused while moving: hold or abort first)
//   home          Enabled, Homed, Ready -> Enabled with homing running (path discarded)
//   HomingDone    Enabled with homing running -> Homed        (event from the runtime)
//   PathLoaded    Homed, Ready -> Ready                       (event: path prepared, first plan)
//   start         Ready -> Preadjusting, while no condition is active (tracker good too)
//   PreadjustDone Preadjusting -> Tracking                    (event; sent at once when the
//                                                              preadjustment is switched off)
//   PathDone      Tracking -> Homed                           (event)
//   hold          Preadjusting, Tracking -> Holding
//   resume        Holding -> the state it was entered from, while no condition is active
//   abort         Ready, Preadjusting, Tracking, Holding -> Homed (path discarded)
//   e-stop        any state -> EStop, accepted always
// and, from check():
//   e-stop input              any state -> EStop
//   fault condition           Enabled ... Holding -> Fault (drive fault, non-finite input,
//                             tension, leg stroke/speed/acceleration, following errors)
//   tracker condition         Preadjusting, Tracking -> Holding (lost, stale, frozen)
// In Disabled, EStop and Fault the conditions raise Warning alarms and block `enable`.
//
// Use per control cycle: apply the operator's commands and the runtime's events (command(),
// notify()), then check() with this cycle's inputs, then act on the verdict, passing every leg
// and winch command through the gates. A command changes the state at once, so an e-stop
// applied before check() takes effect in the same cycle.
//
// Homing is redone after every enable: the supervisor does not carry positions across a
// power cycle of the amplifiers.
#include <array>
#include <cstdint>

#include "core/config/Config.hpp"
#include "core/devices/CableDrives.hpp"
#include "core/runtime/Alarm.hpp"
#include "core/runtime/SafetyLimits.hpp"
#include "core/stewart/StewartGeometry.hpp"

namespace m3 {

enum class SupervisorState : std::uint8_t {
    EStop,
    Disabled,
    Enabled,
    Homed,
    Ready,
    Preadjusting,
    Tracking,
    Holding,
    Fault,
};
const char* toString(SupervisorState state);

enum class OperatorCommand : std::uint8_t {
    Enable,
    Disable,
    Home,
    Start,
    Hold,
    Resume,
    Abort,
    EStop,
    Reset,
};
const char* toString(OperatorCommand command);

/// Events the runtime reports to the supervisor.
enum class SupervisorEvent : std::uint8_t {
    HomingDone,     ///< winches and legs homed
    PathLoaded,     ///< a path is prepared and its first coarse step planned
    PreadjustDone,  ///< the platform has taken up the initial error (eqs. 6-10)
    PathDone,       ///< the last fine point of the path was reached
};
const char* toString(SupervisorEvent event);

/// A condition the runtime found in the devices' answers (a watchdog, corrupt or contradicting
/// feedback, a refused command, the tracker against the encoders), for the supervisor to act
/// on like its own.
struct ReportedCondition {
    AlarmCode code = AlarmCode::DeviceNotResponding;
    int axis = 0;  ///< winch or leg from 1; 0: the whole device
    SafetyText text;
};

/// What the supervisor looks at every cycle. Every number must be finite (a NaN anywhere is a
/// fault), except trackerAgeS, which is +infinity while no tracker sample has ever arrived.
struct SafetyInputs {
    bool eStopPressed = false;  ///< hardware e-stop chain open

    // Tracker, as the cabin estimator sees it (CabinEstimator::health).
    /// A sample has been taken since start-up (or since the estimator was last told to
    /// re-acquire). Until then the tracker is "not acquired yet": that blocks enable and start
    /// with its reason but raises no alarm (a lock never acquired is not a lock lost).
    bool trackerAcquired = true;
    bool trackerLocked = false;
    double trackerAgeS = 0.0;        ///< now minus the newest accepted measurement's time
    int trackerRepeatedSamples = 0;  ///< consecutive identical samples
    Vec6 cabinPose = Vec6::Zero();   ///< estimated cabin pose (x, y, z, psi, phi, theta)

    // Cables and winches, per cable i (winch i pulls cable i).
    std::array<double, kCableCount> cableTensionN{};          ///< estimated
    std::array<double, kCableCount> winchFollowingErrorM{};   ///< commanded - measured length
    std::array<std::uint32_t, kCableCount> winchFaultBits{};  ///< devices::cable_fault bits

    // Legs, per leg i.
    Vec6 legLengthsM = Vec6::Zero();                      ///< measured, joint to joint
    Vec6 legSpeedsMPerS = Vec6::Zero();                   ///< measured (filtered)
    Vec6 legAccelsMPerS2 = Vec6::Zero();                  ///< measured (filtered)
    Vec6 legFollowingErrorM = Vec6::Zero();               ///< commanded - measured length
    std::array<std::uint32_t, kLegCount> legFaultBits{};  ///< devices::axis_fault bits

    static constexpr int kMaxReported = 12;
    std::array<ReportedCondition, kMaxReported> reported{};
    int reportedCount = 0;
    /// Adds a condition (the first kMaxReported of a cycle are kept).
    void report(AlarmCode code, int axis, const SafetyText& text) {
        if (reportedCount >= kMaxReported) return;
        reported[static_cast<std::size_t>(reportedCount++)] = {code, axis, text};
    }
};

/// What the actuators may do this cycle.
struct SafetyVerdict {
    SupervisorState state = SupervisorState::EStop;
    /// Amplifiers may be on. When false: stop the winches, disable the legs.
    bool drivesEnabled = false;
    /// Winch orders may be sent (through gateWinchCommand). When false: stop the winches.
    bool allowWinchMotion = false;
    /// Leg setpoints may be streamed (through gateLegLengths / gatePlatformPose). When false
    /// the legs hold where they are.
    bool allowLegMotion = false;
    /// The feed trajectory's clock stands still.
    bool holdFeed = true;
    /// Sequence of the newest alarm (news for the console and the record).
    std::uint64_t latestAlarmSequence = 0;
};

struct CommandResult {
    bool accepted = false;
    SupervisorState before = SupervisorState::EStop;
    SupervisorState after = SupervisorState::EStop;
    /// Why it was refused, e.g. "start refused: not homed"; empty when accepted.
    SafetyText reason;
};

struct GateResult {
    bool passed = false;
    /// The lengths to send (equal to the request when passed).
    Vec6 legLengthsM = Vec6::Zero();
    /// Why it was refused, e.g. "leg command refused: leg 3 length 0.65400 m above the
    /// maximum 0.65300 m".
    SafetyText reason;
};

class Supervisor {
  public:
    /// Starts in EStop. The limits must validate (std::invalid_argument otherwise; setup only).
    explicit Supervisor(const SafetyLimits& limits);

    CommandResult command(OperatorCommand command, double timeS);
    CommandResult notify(SupervisorEvent event, double timeS);

    /// Evaluates every condition on `inputs`, takes the transitions they force, raises an
    /// alarm for every condition that has just appeared, and says what may move.
    void check(const SafetyInputs& inputs, double timeS, SafetyVerdict& out);

    /// The last line before the legs: passes the six target lengths only when leg motion is
    /// allowed (now), every value is finite and within the stroke less the margin, and the
    /// motion is within the limits: the first command after a pause (legs not allowed to move,
    /// or not commanded since the previous check) may differ from the measured lengths by at
    /// most legCommandMaxJumpM; from the second on, the speed from the previous passed
    /// command, and from the third on the acceleration, are judged. At most one call per
    /// cycle, time increasing.
    /// A refusal for any reason but "legs may not move now" raises LegCommandRefused and
    /// faults the machine: the legs keep their last good setpoint.
    bool gateLegLengths(const Vec6& legTargetsM, double timeS, GateResult& out);

    /// As gateLegLengths, for a platform pose in the local (base) frame: adds the joint cones
    /// and the task sphere (core/stewart/StewartLimits) and returns the lengths to send.
    bool gatePlatformPose(const Vec6& platformPose, double timeS, GateResult& out);

    /// Passes a winch command only while winch motion is allowed and every order is valid:
    /// frequencies finite, > 0 with pulses, <= winchMaxPulseHz. An invalid order raises
    /// WinchCommandRefused and faults the machine.
    bool gateWinchCommand(const devices::PulseCommand& command, double timeS, SafetyText& reason);

    /// A commissioning cable or cabin jog is running (the controller's): winch commands then
    /// pass the gate in Homed as well as in Tracking. Cleared on every state change.
    void setWinchJog(bool active) { winchJog_ = active && state_ == SupervisorState::Homed; }
    bool winchJog() const { return winchJog_; }

    SupervisorState state() const { return state_; }
    /// Homing was commanded and HomingDone has not arrived yet.
    bool homingInProgress() const { return homing_; }
    const AlarmLog& alarms() const { return alarms_; }
    /// Why the machine last went to EStop, Fault or Holding (empty before that).
    const SafetyText& stopReason() const { return stopReason_; }
    /// Whether a condition was active at the last check() (any axis).
    bool conditionActive(AlarmCode code) const;
    /// The text of the first active condition at the last check(), empty if none.
    const SafetyText& firstActiveCondition() const;
    const SafetyLimits& limits() const { return limits_; }

  private:
    struct Condition {
        AlarmCode code = AlarmCode::NonFiniteInput;
        std::uint8_t axisMask = 0;  ///< bit 0: not axis-specific; bit i: axis i (1-based)
        bool quiet = false;         ///< blocks enable and start, raises no alarm
        SafetyText text;            ///< for the first axis that shows it
    };
    static constexpr int kConditionSlots = 32;

    void evaluate(const SafetyInputs& in);
    void setCondition(AlarmCode code, int axis, const SafetyText& text, bool quiet = false);
    const Condition* firstActive(bool includeTracker) const;
    void raiseNewConditions(double timeS, SupervisorState stateAtCheck);
    void enter(SupervisorState next);
    void enterEStop(double timeS, AlarmCode code, const char* text);
    void enterFault(double timeS, AlarmCode code, int axis, const SafetyText& text,
                    bool raiseAlarm);
    void enterHolding(const Condition& cause);
    [[gnu::format(printf, 3, 4)]] void refuse(CommandResult& result, const char* pattern, ...);
    void refuseAndFault(AlarmCode code, int axis, double timeS, const SafetyText& reason);
    bool legMotionAllowed() const;
    bool gateRates(const Vec6& lengthsM, double timeS, GateResult& out, const char* prefix);
    void reseedGate(const Vec6& measuredM, double timeS);

    SafetyLimits limits_;
    StewartGeometry gateGeometry_;  ///< stroke shrunk by the command margin
    SupervisorState state_ = SupervisorState::EStop;
    SupervisorState heldFrom_ = SupervisorState::Tracking;
    bool homing_ = false;
    bool eStopPressed_ = false;
    bool checked_ = false;  ///< check() has run at least once (enable needs its conditions)
    bool trackerGood_ = false;
    SafetyVerdict verdict_;
    std::array<Condition, kConditionSlots> conditions_{};
    std::array<std::uint8_t, kConditionSlots> previousMasks_{};
    AlarmLog alarms_;
    SafetyText stopReason_;
    SafetyText scratch_;

    // Gate memory: the last passed (or measured, after a pause) lengths.
    Vec6 gateLengthsM_ = Vec6::Zero();
    Vec6 gateSpeedsMPerS_ = Vec6::Zero();
    double gateTimeS_ = 0.0;
    bool gateSeeded_ = false;
    int gatePassedSinceSeed_ = 0;  ///< commands passed since the last reseed (counts to 2)
    bool gatePassedSinceCheck_ = false;
    bool winchJog_ = false;  ///< setWinchJog: winch orders allowed in Homed
};

}  // namespace m3
