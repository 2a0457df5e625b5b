#pragma once
// What a client of the machine service sees (issue 10): the commands it may send, the replies,
// the snapshots and the plotted series, and the link it talks through. In the core so that the
// console (ui/, which includes nothing from app/ or drivers/) and the command-line tool are
// clients of the same interface; app/service/MachineService implements it on the simulated
// world now, a hardware build later behind the same link (as QGroundControl's simulated link
// sits behind the same interface as the real one).
#include <array>
#include <cstdint>
#include <functional>
#include <future>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/catenary/ElasticCatenary.hpp"
#include "core/devices/FixedText.hpp"
#include "core/observations/Observation.hpp"
#include "core/observations/ObservationQueue.hpp"
#include "core/observations/ObservationRunner.hpp"
#include "core/runtime/JogRequest.hpp"
#include "core/runtime/JogStatus.hpp"
#include "core/runtime/Supervisor.hpp"
#include "core/sky/Sky.hpp"
#include "core/workspace/ReferencePaths.hpp"

namespace m3::service {

/// What the queue is asked to do.
enum class QueueAction : std::uint8_t {
    Run,   ///< take the queued observations one after another
    Stop,  ///< take no further observation (the active one goes on)
    Hold,  ///< the running observation
    Resume,
    Abort,
    Add,       ///< Command::observation at the end of the queue
    Remove,    ///< Command::id
    MoveUp,    ///< Command::id
    MoveDown,  ///< Command::id
};
const char* toString(QueueAction action);

/// What a jog command asks (Command::Kind::Jog).
enum class JogAction : std::uint8_t {
    Start,  ///< Command::jog (a continuous jog, or an increment)
    Renew,  ///< keep the running continuous jog alive (at least every jog.deadman_s)
    Stop,   ///< ramp the running jog down (released, focus lost); Command::reason says why
};

/// What the simulation commands do (Command::Kind::Simulation). Simulation only: a link to
/// hardware refuses them with the reason.
enum class SimulationAction : std::uint8_t {
    InjectFault,     ///< Command::fault
    ClearFault,      ///< Command::faultId
    ClearAllFaults,  ///< every injected and configured fault
    SetWind,         ///< Command::wind
};

/// What an alarm command does (Command::Kind::Alarm). The service keeps the acknowledgements
/// (ServiceSnapshot::alarmList): they survive a page change, a console restart, and every
/// console sees the same.
enum class AlarmAction : std::uint8_t {
    Acknowledge,     ///< Command::id: the alarm's sequence number
    AcknowledgeAll,  ///< every alarm raised so far
};

// The simulated devices' faults, as a client describes them (the core's mirror of
// drivers/sim/FaultSpec.hpp, which a client such as the console never includes; same values,
// same meanings, converted and validated by the service).
enum class SimFaultDevice : std::uint8_t { CableDrives, StewartController, PoseTracker };
enum class SimFaultMode : std::uint8_t {
    Off,           ///< the device stops answering
    Stuck,         ///< feedback frozen; looks alive
    Garbage,       ///< feedback out of range or NaN (SimFault::garbage)
    Wrong,         ///< feedback offset by bias + drift * t
    Delayed,       ///< feedback delivered delayS later
    Intermittent,  ///< a fraction of the calls (tracker: samples) lost
    WinchFault,    ///< cable drives: the channel's servo drive trips
    LegOverload,   ///< Stewart controller: the leg's measured force rises by forceN
    BeamBreak,     ///< tracker: the beam is interrupted (then re-acquisition)
};
enum class SimGarbageKind : std::uint8_t { NotANumber, OutOfRange };
inline constexpr int kSimAllChannels = -1;

struct SimFault {
    SimFaultDevice device = SimFaultDevice::CableDrives;
    SimFaultMode mode = SimFaultMode::Off;
    /// Winch or leg 0..5, or kSimAllChannels (off, delayed, intermittent, beam_break: always).
    int channel = kSimAllChannels;
    double startAfterS = 0.0;  ///< from the moment the command is executed (simulated time)
    double durationS = std::numeric_limits<double>::infinity();  ///< infinity: until cleared
    SimGarbageKind garbage = SimGarbageKind::NotANumber;         ///< garbage
    double bias = 0.0;          ///< wrong: encoder counts (drives, legs), metres (tracker)
    double driftPerS = 0.0;     ///< wrong: same units per second
    double delayS = 0.0;        ///< delayed: (0, 1]
    double dropFraction = 0.0;  ///< intermittent: (0, 1]
    double forceN = 0.0;        ///< leg_overload; 0: twice the overload limit
};

/// The simulated plant's wind (mean, direction, gusts).
struct SimWind {
    double meanSpeedMPerS = 0.0;        ///< >= 0
    double towardsAzimuthDeg = 0.0;     ///< from global X towards Y, the way the wind blows
    double turbulenceIntensity = 0.15;  ///< gusts: sigma_u / mean speed, 0 .. 1
};

constexpr const char* toString(SimulationAction a) {
    switch (a) {
        case SimulationAction::InjectFault:
            return "inject fault";
        case SimulationAction::ClearFault:
            return "clear fault";
        case SimulationAction::ClearAllFaults:
            return "clear all faults";
        case SimulationAction::SetWind:
            return "set wind";
    }
    return "unknown";
}
constexpr const char* toString(AlarmAction a) {
    switch (a) {
        case AlarmAction::Acknowledge:
            return "acknowledge";
        case AlarmAction::AcknowledgeAll:
            return "acknowledge all";
    }
    return "unknown";
}
/// The configuration's spellings, as drivers/sim/FaultSpec.hpp ("cable_drives", "beam_break").
constexpr const char* toString(SimFaultDevice d) {
    switch (d) {
        case SimFaultDevice::CableDrives:
            return "cable_drives";
        case SimFaultDevice::StewartController:
            return "stewart_controller";
        case SimFaultDevice::PoseTracker:
            return "pose_tracker";
    }
    return "unknown";
}
constexpr const char* toString(SimFaultMode m) {
    switch (m) {
        case SimFaultMode::Off:
            return "off";
        case SimFaultMode::Stuck:
            return "stuck";
        case SimFaultMode::Garbage:
            return "garbage";
        case SimFaultMode::Wrong:
            return "wrong";
        case SimFaultMode::Delayed:
            return "delayed";
        case SimFaultMode::Intermittent:
            return "intermittent";
        case SimFaultMode::WinchFault:
            return "winch_fault";
        case SimFaultMode::LegOverload:
            return "leg_overload";
        case SimFaultMode::BeamBreak:
            return "beam_break";
    }
    return "unknown";
}
constexpr const char* toString(SimGarbageKind g) {
    return g == SimGarbageKind::NotANumber ? "nan" : "out_of_range";
}

struct Command {
    /// Simulation: Command::simulation (simulation only); Alarm: Command::alarm.
    enum class Kind : std::uint8_t { Operator, Queue, Jog, Simulation, Alarm };
    Kind kind = Kind::Operator;
    OperatorCommand op = OperatorCommand::EStop;
    QueueAction queue = QueueAction::Run;
    std::int64_t id = 0;           ///< the entry (remove, move)
    obs::Observation observation;  ///< add
    std::string reason;            ///< abort ("aborted by the operator" when empty)
    // Status page (simulation and alarm commands).
    SimulationAction simulation = SimulationAction::InjectFault;
    SimFault fault;                                ///< inject
    std::uint32_t faultId = 0;                     ///< clear one (ServiceSnapshot::simFaults[k].id)
    SimWind wind;                                  ///< set wind
    AlarmAction alarm = AlarmAction::Acknowledge;  ///< the alarm: Command::id (its sequence)

    static Command operatorCommand(OperatorCommand c) {
        Command out;
        out.op = c;
        return out;
    }
    static Command queueAction(QueueAction a, std::int64_t entry = 0) {
        Command out;
        out.kind = Kind::Queue;
        out.queue = a;
        out.id = entry;
        return out;
    }
    static Command add(const obs::Observation& o) {
        Command out = queueAction(QueueAction::Add);
        out.observation = o;
        return out;
    }
    JogAction jogAction = JogAction::Start;  ///< Kind::Jog
    JogRequest jog;                          ///< Kind::Jog, Start
    static Command jogStart(const JogRequest& request) {
        Command out;
        out.kind = Kind::Jog;
        out.jogAction = JogAction::Start;
        out.jog = request;
        return out;
    }
    static Command jogRenew() {
        Command out;
        out.kind = Kind::Jog;
        out.jogAction = JogAction::Renew;
        return out;
    }
    static Command jogStop(std::string why = "released") {
        Command out;
        out.kind = Kind::Jog;
        out.jogAction = JogAction::Stop;
        out.reason = std::move(why);
        return out;
    }
    static Command injectFault(const SimFault& f) {
        Command out;
        out.kind = Kind::Simulation;
        out.simulation = SimulationAction::InjectFault;
        out.fault = f;
        return out;
    }
    static Command clearFault(std::uint32_t faultId) {
        Command out;
        out.kind = Kind::Simulation;
        out.simulation = SimulationAction::ClearFault;
        out.faultId = faultId;
        return out;
    }
    static Command clearAllFaults() {
        Command out;
        out.kind = Kind::Simulation;
        out.simulation = SimulationAction::ClearAllFaults;
        return out;
    }
    static Command setWind(const SimWind& w) {
        Command out;
        out.kind = Kind::Simulation;
        out.simulation = SimulationAction::SetWind;
        out.wind = w;
        return out;
    }
    static Command acknowledge(std::int64_t alarmSequence) {
        Command out;
        out.kind = Kind::Alarm;
        out.alarm = AlarmAction::Acknowledge;
        out.id = alarmSequence;
        return out;
    }
    static Command acknowledgeAll() {
        Command out;
        out.kind = Kind::Alarm;
        out.alarm = AlarmAction::AcknowledgeAll;
        return out;
    }
};

/// Accepted, or refused with the core's reason (the Supervisor's, the runner's, the queue's).
struct CommandReply {
    bool accepted = false;
    std::string reason;   ///< empty when accepted
    std::int64_t id = 0;  ///< add: the new entry's id
    SupervisorState stateAfter = SupervisorState::EStop;
    double utcUnixS = 0.0;  ///< when it was executed (simulated UTC)
    // (inject fault: `id` is the fault's id, ServiceSnapshot::simFaults[k].id)
};

using ServiceText = devices::FixedText<160>;

/// The control loop's timing since start() or the last resetTiming() (wall clock).
struct ServiceLoopTiming {
    std::int64_t cycles = 0;
    double periodMsMean = 0.0;
    double jitterMsP99 = 0.0;  ///< |period - nominal| at the 99th percentile
    double jitterMsMax = 0.0;
    std::int64_t overruns = 0;  ///< cycles that started more than 1.5 periods after the last
    double cycleUsP99 = 0.0;    ///< the cycle's own computation (world and controller)
    double cycleUsMax = 0.0;
    /// The work between two cycles (series sample, command, runner tick, snapshot).
    double betweenUsP99 = 0.0;
    double betweenUsMax = 0.0;
    double snapshotUsMax = 0.0;  ///< filling and publishing one snapshot
    std::int64_t runnerTicks = 0;
    double runnerTickMsP99 = 0.0;
    double runnerTickMsMax = 0.0;
    /// The longest preparation of a pick on the queue thread (off the loop), since start().
    double pickPlanMsMax = 0.0;
};

/// One sample of the plotted series per control cycle.
struct SeriesSample {
    double simTimeS = 0.0;
    SupervisorState state = SupervisorState::EStop;
    std::array<float, 3> cabinErrorMm{};  ///< plant's true cabin minus the planned cabin
    std::array<float, 3> feedErrorMm{};   ///< plant's true feed minus the desired feed
    float orientationErrorArcmin = 0.0f;  ///< true feed axis against the desired axis
    float thetaDeg = 0.0f;                ///< the newest plan's theta
    float plannerMs = 0.0f;               ///< the newest plan's planning time
    /// The controller's tension per cable (ServiceSnapshot::cableTensionN).
    std::array<float, 6> tensionsN{};
    /// Measured leg lengths, joint to joint (ServiceSnapshot::legs[i].lengthM); NaN while
    /// unknown (legs not homed, no answer from the motion controller).
    std::array<float, 6> legStrokesM{};
};

inline constexpr int kSnapshotAlarms = 8;
/// The newest alarms the snapshot lists with their acknowledgement (ServiceSnapshot::alarmList).
inline constexpr int kSnapshotAlarmList = 32;
/// The simulator faults the snapshot lists (the simulators hold at most 32).
inline constexpr int kSnapshotSimFaults = 16;

/// One winch as the controller knows it (its drive's feedback and its orders).
struct WinchStatus {
    bool enabled = false;  ///< drives powered (the supervisor's state allows it)
    bool fault = false;    ///< any channel fault bit (devices::cable_fault)
    std::uint32_t faultBits = 0;
    bool moving = false;               ///< pulses pending on the card, or ordered this cycle
    std::int64_t pendingPulses = 0;    ///< still to be emitted by the card
    std::int64_t encoderCounts = 0;    ///< since homing
    bool followingErrorKnown = false;  ///< the service does not know the controller's issued
    double followingErrorM = 0.0;      ///< pulses yet: see the supervisor's alarms
};

/// One leg as the controller knows it (the motion controller's feedback and the last setpoint).
struct LegStatus {
    bool known = false;    ///< homed and answering: lengthM and followingErrorM mean something
    double lengthM = 0.0;  ///< measured, joint to joint
    double targetM = 0.0;  ///< the last setpoint passed by the supervisor
    double followingErrorM = 0.0;  ///< target - measured (0 before a setpoint)
    std::uint32_t faultBits = 0;   ///< devices::axis_fault bits
};

struct TrackerStatus {
    bool answering = false;  ///< the tracker answered the last read with a sample
    std::uint8_t lock = 2;   ///< devices::TrackerLock (0 locked, 1 beam broken, 2 searching)
    double rateHz = 0.0;     ///< measurements (locked samples) per second, over the last 0.5 s
    double configuredRateHz = 0.0;
    double latencyMs = 0.0;  ///< newest sample: received - measured
    double ageMs = 0.0;      ///< now - the newest sample's measurement
    std::uint64_t sequence = 0;
};

/// The macro planner and judge-and-wait (the newest plan, the feed's waits).
struct PlannerStatus {
    bool havePlan = false;
    int index = -1;  ///< the coarse point the newest plan is for
    double thetaDeg = 0.0;
    double spreadN = 0.0;  ///< max - min cabin-end tension of the plan
    double minTensionN = 0.0;
    double maxTensionN = 0.0;
    double planMs = 0.0;
    bool usedGlobalFallback = false;
    int coarseIndex = 0;  ///< the feed's last synchronised point
    double pathFraction = 0.0;
    bool waiting = false;
    std::uint8_t waitCause = 0;  ///< WaitCause
    double currentWaitS = 0.0;
    int waitCount = 0;
    double totalWaitS = 0.0;
    double longestWaitS = 0.0;
};

/// An alarm with its acknowledgement.
struct AlarmEntry {
    std::uint64_t sequence = 0;  ///< the supervisor's (1, 2, ...): what acknowledge names
    double timeS = 0.0;          ///< simulated (controller) time when raised
    double utcUnixS = 0.0;
    AlarmCode code = AlarmCode::EStopCommanded;
    AlarmSeverity severity = AlarmSeverity::Warning;
    int axis = 0;
    ServiceText text;
    bool acknowledged = false;
    bool active = false;  ///< its condition (code, any axis) is present at the last check
};

/// A simulator fault (SIMULATION ONLY).
struct SimFaultEntry {
    std::uint32_t id = 0;
    SimFault fault;       ///< startAfterS holds the absolute start (simulated time)
    bool acting = false;  ///< acting now (else scheduled)
};

struct ServiceSnapshot {
    std::uint64_t sequence = 0;  ///< counts the snapshots published
    bool running = false;
    bool failed = false;  ///< the control thread stopped on an exception
    ServiceText failure;  ///< its text
    double simTimeS = 0.0;
    double utcUnixS = 0.0;
    double localSiderealDeg = 0.0;  ///< apparent (eraGst06a, UT1 = UTC + dut1) + longitude
    double controlPeriodS = 0.0;
    bool realTimePriority = false;  ///< the cycles run under SCHED_FIFO

    SupervisorState state = SupervisorState::EStop;
    ServiceText stopReason;   ///< the supervisor's (EStop, Fault, Holding)
    ServiceText lastRefusal;  ///< the controller's newest refusal
    bool homingInProgress = false;
    bool platformAtHome = false;  ///< legs commanded to the home pose

    bool haveCabin = false;
    Vec6 cabinEstimatePose = Vec6::Zero();  ///< the controller's estimate (x y z psi phi theta)
    FeedTarget desiredFeed;
    Vec6 legTargetsM = Vec6::Zero();
    /// The newest plan's unstretched cable lengths (the controller's belief; zero before one).
    std::array<double, kCableCount> plannedCableLengthsM{};

    // SIMULATION ONLY -- the plant's truth, which the controller never sees.
    Vec3 plantTrueFeedM = Vec3::Zero();
    Vec6 plantTrueCabinPose = Vec6::Zero();
    std::array<double, kCableCount> plantCableLengthsM{};  ///< unstretched, true

    // The observation runner.
    bool queueRunning = false;
    obs::RunnerPhase runnerPhase = obs::RunnerPhase::Idle;
    std::int64_t activeId = 0;
    obs::State activeState = obs::State::Queued;
    ServiceText runnerEvent;  ///< its last event text
    ServiceText haltReason;

    // Alarms raised since the previous snapshot (the first kSnapshotAlarms of them).
    int newAlarmCount = 0;
    std::array<ServiceText, kSnapshotAlarms> newAlarms{};
    std::int64_t alarmsTotal = 0;

    ServiceLoopTiming timing;
    std::int64_t seriesDropped = 0;  ///< samples the ring had no room for
    /// Changes whenever the planned feed path (MachineLink::plannedFeedPath) does.
    std::uint64_t plannedPathVersion = 0;
    /// Commissioning jogs: active, kind/axis, commanded beside actual, the last refusal or
    /// stop reason (the controller's JogStatus).
    JogStatus jog;

    // Status page: what the controller knows (its estimates, its devices' feedback).
    /// The controller's tension per cable: the plan's cabin-end tension at the feed's
    /// synchronised point, what the supervisor checks (the limits' mid-point before a plan).
    std::array<double, kCableCount> cableTensionN{};
    bool tensionFromPlan = false;
    std::array<WinchStatus, kCableCount> winches{};
    std::array<LegStatus, kLegCount> legs{};
    TrackerStatus tracker;
    PlannerStatus planner;
    /// The newest kSnapshotAlarmList alarms, oldest first, with their acknowledgement.
    int alarmListCount = 0;
    std::array<AlarmEntry, kSnapshotAlarmList> alarmList{};
    int unacknowledgedAlarms = 0;  ///< among all alarms raised (not only the listed ones)

    // SIMULATION ONLY: the simulators' faults and the plant's wind and motion (truth).
    int simFaultCount = 0;
    std::array<SimFaultEntry, kSnapshotSimFaults> simFaults{};
    SimWind plantWind;
    Vec3 plantWindVelocityMPerS = Vec3::Zero();
    Vec3 plantCabinVelocityMPerS = Vec3::Zero();  ///< the cabin's true velocity
};

/// SIMULATION ONLY: the plant's own cable geometry (its tower tops, anchors and per-cable
/// weight and stiffness, which differ from the controller's model), so that a console can draw
/// the plant's true cables apart from the controller's belief. Never used for control.
struct PlantDrawing {
    std::array<Vec3, kCableCount> towerTopsM{};
    std::array<Vec3, kCableCount> anchorsM{};
    std::array<CatenaryCable, kCableCount> cables{};
};

/// The service as its clients see it. Every member may be called from any thread, except
/// drainSeries (one reader).
class MachineLink {
  public:
    virtual ~MachineLink() = default;
    /// The reply comes when the command has been executed, or at once refused with the reason.
    virtual std::future<CommandReply> submit(Command command) = 0;
    /// E-stop at any time: acts before the next control cycle whatever else is pending.
    virtual void eStop() noexcept = 0;
    /// The newest snapshot (false before the first).
    virtual bool latest(ServiceSnapshot& out) = 0;
    /// Moves every series sample received so far to `sink`, in order; returns how many.
    virtual std::size_t drainSeriesInto(const std::function<void(const SeriesSample&)>& sink) = 0;
    /// True when any device is simulated (the console's SIMULATION banner).
    virtual bool simulated() const = 0;
    /// The queue's entries in order (an SQLite read of the queue's file: milliseconds, so not
    /// from a GUI thread's every frame).
    virtual std::vector<obs::QueueEntry> queueEntries() = 0;
    /// The configuration the machine runs on (immutable while the service lives).
    virtual const Config& config() const = 0;
    /// The site's sky (ERFA; thread-safe: it holds no mutable state).
    virtual const sky::SkyModel& sky() const = 0;
    /// SIMULATION ONLY (nullopt on the machine): what the console needs to draw the truth.
    virtual std::optional<PlantDrawing> simulatedPlantDrawing() const { return std::nullopt; }
    /// The feed path the current or next observation follows (slew included), every second of
    /// its time, and its version (which changes with every new pick); empty before one.
    virtual std::vector<Vec3> plannedFeedPath(std::uint64_t& version) const = 0;
};

}  // namespace m3::service
