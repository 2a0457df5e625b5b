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
#include <optional>
#include <future>
#include <string>
#include <vector>

#include "core/catenary/ElasticCatenary.hpp"
#include "core/devices/FixedText.hpp"
#include "core/observations/Observation.hpp"
#include "core/observations/ObservationQueue.hpp"
#include "core/observations/ObservationRunner.hpp"
#include "core/sky/Sky.hpp"
#include "core/runtime/Supervisor.hpp"
#include "core/runtime/JogRequest.hpp"
#include "core/runtime/JogStatus.hpp"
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

struct Command {
    enum class Kind : std::uint8_t { Operator, Queue, Jog };
    Kind kind = Kind::Operator;
    OperatorCommand op = OperatorCommand::EStop;
    QueueAction queue = QueueAction::Run;
    std::int64_t id = 0;           ///< the entry (remove, move)
    obs::Observation observation;  ///< add
    std::string reason;            ///< abort ("aborted by the operator" when empty)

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
};

/// Accepted, or refused with the core's reason (the Supervisor's, the runner's, the queue's).
struct CommandReply {
    bool accepted = false;
    std::string reason;   ///< empty when accepted
    std::int64_t id = 0;  ///< add: the new entry's id
    SupervisorState stateAfter = SupervisorState::EStop;
    double utcUnixS = 0.0;  ///< when it was executed (simulated UTC)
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
};

inline constexpr int kSnapshotAlarms = 8;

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
