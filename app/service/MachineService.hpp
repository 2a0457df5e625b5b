#pragma once
// The machine service (issue 10, "the embedded controller, live"): a long-running owner of the
// simulated world and the embedded Controller (a SimSession on Scenario::Observations: powered
// up at the zenith, no path loaded) and of the observation runner on a queue. It is the only
// thing that touches them; everything else sends commands and reads snapshots. No Qt here: the
// console wraps it (commands as queued signals, snapshots polled at its frame rate).
//
// Threads and who touches what
// ----------------------------
// * The control thread owns the SimSession (world, Controller) and the ObservationRunner. It
//   runs one control cycle per period paced to the wall clock: cycle k starts when the steady
//   clock reaches its simulated time (an absolute schedule from an epoch taken at start(), so a
//   late cycle does not push the later ones; the last 300 us of each wait are spun, as
//   SimSession's real-time mode does). The simulated world therefore runs in real time; idle
//   waits are never skipped. Between two cycles, and only there, it
//     1. takes at most one command from the mailbox (try_lock: a caller holding the mailbox
//        never delays a cycle) and executes it: an operator command on the Controller, or a
//        hold / resume / abort of the running observation on the runner;
//     2. every 10 cycles (30 ms) ticks the runner, while the queue is running or an
//        observation is active;
//     3. pushes one sample of the plotted series into a lock-free SPSC ring (every cycle);
//     4. at most 30 times a second (every 12 cycles: 27.8 Hz at 3 ms) fills and publishes a
//        snapshot through a triple buffer (the writer never waits for a reader).
//   An e-stop is also an atomic flag read before every cycle: it acts in the next cycle
//   whatever the mailbox holds.
// * The queue thread (the runner's planning thread) executes the queue edits (add with its
//   check against the sky, remove, move) and prepares the runner's picks. ObservationQueue is
//   thread-safe (one mutex inside), and neither touches the Controller, so they stay off the
//   control thread: an add's check samples the sky for up to a second of CPU, every edit is an
//   SQLite transaction. When the runner wants its next observation (idle, the machine homed),
//   the control thread asks for a pick from where the feed stands; the queue thread plans it
//   (ObservationRunner::prepareNext: the check at its turn, the program, the slew; measured up
//   to 0.6 s) and hands it back; the control thread gives it to the runner's next tick, which
//   only applies it (state change, loadPath). Until it is back the runner is not ticked (it
//   is idle: nothing to supervise).
// * Callers (any thread) only submit commands and read snapshots / drain the series.
//
// Why the runner ticks on the control thread rather than a thread of its own: ObservationRunner
// drives the Controller directly (loadPath, command, snapshot) from inside tick(). On another
// thread it would need the Controller under a lock the control thread also takes every cycle,
// and a tick that plans would then stall the cycle exactly as long as it does here -- the same
// cost with a lock, a handshake and a data race risk added. So the Controller is touched by the
// control thread only and the runner is ticked between cycles, never inside one. Most ticks
// only read the snapshot (microseconds); the ones at a phase change (pick the next observation:
// checkObservation, its program: the pick, measured up to 0.6 s, is prepared on the queue
// thread, see above; loadPath, which builds the via points and starts the planner worker; the
// queue's SQLite write; a late segment remade from now) take milliseconds and make the next
// cycle or few late. The world is simulated at its own time, so a late cycle does not change the
// physics; its cost shows in the loop's timing: the service measures the runner's ticks (p99, max)
// separately from the loop's period jitter, and the overruns they cause are counted with the
// others. The planner itself (theta, cable lengths) stays on the Controller's own worker
// thread. The rest of the runner's planning (a segment remade after a late start or a resume,
// catchUp) still runs in its tick: to move it too, split it as the pick is.
//
// Allocation: the cycle itself (SimSession::cycle) allocates as SimSession does (its statistics
// vectors); the service adds nothing to it: the timing is kept in fixed histograms, the series
// ring and the snapshot slots are preallocated, texts are fixed-size. Between cycles a command's
// reply and a runner tick may allocate (rare events, measured as above).
#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "app/service/TripleBuffer.hpp"
#include "app/session/SimSession.hpp"
#include "core/devices/DeviceUnits.hpp"
#include "core/devices/FixedText.hpp"
#include "core/observations/ObservationQueue.hpp"
#include "core/observations/ObservationRunner.hpp"
#include "core/runtime/SpscQueue.hpp"
#include "core/service/MachineLink.hpp"
#include "core/sky/Sky.hpp"
#include "drivers/sim/FaultBook.hpp"

namespace m3::app {

struct MachineServiceOptions {
    /// The world's settings (seed, wind, ...); the scenario is forced to Observations and the
    /// service always runs in real time.
    ScenarioOptions session;
    /// Simulated UTC at construction: utcNow = utcStartUnixS + simulated time elapsed since.
    double utcStartUnixS = 0.0;
    /// The observation queue's SQLite file (its folder must exist).
    std::string queuePath;
    obs::RunnerOptions runner;
    /// Snapshots published at most this often (wall clock, which is simulated time here).
    double snapshotRateHz = 30.0;
    /// Run the control thread under SCHED_FIFO at this priority (1-99) when the system allows
    /// it (otherwise at normal priority: ServiceSnapshot::realTimePriority says which); 0:
    /// never. With SCHED_RESET_ON_FORK: the threads it creates (the planner worker, started by
    /// loadPath from a runner tick) run at normal priority and never compete with the loop.
    int realTimePriority = 20;
};

// The client-facing types live in the core (core/service/MachineLink.hpp).
using service::AlarmAction;
using service::AlarmEntry;
using service::Command;
using service::CommandReply;
using service::JogAction;
using service::kSnapshotAlarms;
using service::MachineLink;
using service::QueueAction;
using service::SeriesSample;
using service::ServiceLoopTiming;
using service::ServiceSnapshot;
using service::ServiceText;
using service::SimFault;
using service::SimulationAction;
using service::SimWind;

/// The client's description of a fault as the simulators take it (start: `nowS` + startAfterS).
sim::FaultSpec toFaultSpec(const SimFault& fault, double nowS);
SimFault fromFaultSpec(const sim::FaultSpec& spec);

class MachineService final : public MachineLink {
  public:
    /// Builds the world (powered up, e-stopped, devices activated) and opens the queue; no
    /// thread runs until start(). Throws what SimSession and ObservationQueue throw.
    MachineService(const Config& config, const sim::SimSettings& settings,
                   const MachineServiceOptions& options);
    /// Stops and joins.
    ~MachineService();
    MachineService(const MachineService&) = delete;
    MachineService& operator=(const MachineService&) = delete;

    /// Starts the control and queue threads (the wall-clock epoch is taken here).
    void start();
    /// E-stops the machine, stops the loop and joins the threads; pending commands are
    /// refused. Idempotent.
    void stop();
    bool running() const { return running_.load(std::memory_order_acquire); }

    /// From any thread. The reply comes when the command has been executed (operator and
    /// runner commands: between two control cycles; queue edits: on the queue thread), or
    /// at once refused when the service is not running (not started, stopped, or its control
    /// thread failed: the failure is the reason). An e-stop sets the flag eStop() sets before
    /// anything else, so it acts whatever the mailbox holds.
    std::future<CommandReply> submit(Command command) override;
    /// E-stop from any thread, at any time (also from a signal handler): a lock-free flag
    /// the control thread acts on before its next cycle.
    void eStop() noexcept override { eStopRequested_.store(true, std::memory_order_release); }

    /// The newest snapshot (false before the first); any thread.
    bool latest(ServiceSnapshot& out) override { return snapshots_.read(out); }
    std::size_t drainSeriesInto(const std::function<void(const SeriesSample&)>& sink) override {
        return drainSeries(sink);
    }
    /// The service runs the simulated world (a hardware build would say false).
    bool simulated() const override { return true; }
    std::vector<obs::QueueEntry> queueEntries() override { return queue_->list(); }
    std::optional<service::PlantDrawing> simulatedPlantDrawing() const override;
    std::vector<Vec3> plannedFeedPath(std::uint64_t& version) const override;
    static constexpr std::size_t kSeriesCapacity = 8192;  ///< about 25 s at 330 Hz
    /// One reader only: moves every sample received so far to `sink(const SeriesSample&)`.
    /// A ring left full (nobody reading) drops the newest samples and counts them
    /// (ServiceSnapshot::seriesDropped); the control thread never waits for the reader.
    template <typename Sink>
    std::size_t drainSeries(Sink&& sink) {
        std::size_t n = 0;
        while (const SeriesSample* s = series_.front()) {
            sink(*s);
            series_.pop();
            ++n;
        }
        return n;
    }
    /// Tests only: the control thread throws (as a failing model or device would) after its
    /// next cycle, which it must catch, e-stop the machine and report.
    void injectFailureForTests() { injectFailure_.store(true, std::memory_order_release); }
    /// Restarts the loop's timing statistics (from the next cycle on).
    void resetTiming() { resetTiming_.store(true, std::memory_order_release); }

    /// Convenience for tests (an operator clicks these): reset (when e-stopped), enable, home,
    /// then waits until homed with the platform at home. False with the reason otherwise.
    bool bringUp(std::string& reason, double timeoutS = 30.0);

    double controlPeriodS() const { return periodS_; }
    double utcNow() const { return utcNow_.load(std::memory_order_acquire); }
    /// The world's simulated time now (the series' and the snapshot's clock).
    double simTimeS() const { return simNow_.load(std::memory_order_acquire); }
    const Config& config() const override { return config_; }
    const sky::SkyModel& sky() const override { return *sky_; }
    obs::ObservationQueue& queue() { return *queue_; }

  private:
    struct Pending {
        Command command;
        std::promise<CommandReply> reply;
    };
    struct Histogram;
    void controlLoop();
    void queueLoop();
    void betweenCycles(std::int64_t cycle);
    void tickRunner();
    /// The control thread's scheduling: SCHED_FIFO (reset on fork) when allowed.
    void setCyclePriority();
    void executeOnControlThread(Pending& pending);
    CommandReply executeQueueEdit(const Command& command);
    /// Command::Kind::Jog on the control thread (start, renew, stop).
    static CommandResult executeJog(Controller& controller, const Command& command);
    void sampleSeries();
    void publishSnapshot();
    void fillTiming(ServiceLoopTiming& out) const;
    void refuseAll(std::deque<Pending>& pending, const std::string& why);
    /// Keeps the feed path a prepared pick will follow (queue thread).
    void notePlannedPath(const obs::PreparedPick& pick);
    CommandReply refusal(const std::string& reason) const;
    // Status page (control thread).
    CommandResult executeSimulation(const Command& command);
    CommandResult executeAlarm(const Command& command);
    void collectAlarms();
    void readStatusDevices();
    void fillStatus(ServiceSnapshot& s);

    Config config_;
    MachineServiceOptions options_;
    std::unique_ptr<sky::SkyModel> sky_;
    std::unique_ptr<SimSession> session_;
    std::unique_ptr<obs::ObservationQueue> queue_;
    std::unique_ptr<obs::ObservationRunner> runner_;
    double periodS_ = 1.0 / 330.0;
    double simStartS_ = 0.0;
    Vec6 homeLegs_ = Vec6::Zero();
    Transform feedBase_ = Transform::Identity();  ///< the platform's base in the cabin frame
    int publishEvery_ = 12;

    std::atomic<bool> running_{false};
    std::atomic<bool> stopRequested_{false};
    std::atomic<bool> eStopRequested_{false};
    std::atomic<bool> resetTiming_{false};
    std::atomic<bool> queueRunning_{false};
    std::atomic<bool> injectFailure_{false};
    bool realTimePriority_ = false;  ///< control thread only
    std::atomic<double> utcNow_{0.0};
    std::atomic<double> simNow_{0.0};
    std::thread controlThread_;
    std::thread queueThread_;

    std::mutex mailboxMutex_;
    std::deque<Pending> mailbox_;  ///< for the control thread
    std::mutex queueMutex_;
    std::condition_variable queueWake_;
    std::deque<Pending> queueEdits_;  ///< for the queue thread
    /// A pick to prepare (under queueMutex_): where the feed stands, when.
    bool pickRequest_ = false;
    Vec3 pickFromM_ = Vec3::Zero();
    double pickNowUnixS_ = 0.0;
    std::mutex pickMutex_;
    std::optional<obs::PreparedPick> prepared_;  ///< under pickMutex_
    std::atomic<bool> pickReady_{false};
    std::atomic<double> pickPlanMaxS_{0.0};  ///< the longest preparation (queue thread)
    bool pickRequested_ = false;             ///< control thread only

    mutable std::mutex plannedPathMutex_;
    std::vector<Vec3> plannedPath_;  ///< under plannedPathMutex_
    std::atomic<std::uint64_t> plannedPathVersion_{0};

    TripleBuffer<ServiceSnapshot> snapshots_;
    SpscQueue<SeriesSample, kSeriesCapacity> series_;
    std::atomic<std::int64_t> seriesDropped_{0};

    // Control thread only.
    std::unique_ptr<Histogram> jitter_;   ///< |period - nominal|, 1 us bins
    std::unique_ptr<Histogram> compute_;  ///< the cycle's computation, 1 us bins
    std::unique_ptr<Histogram> ticks_;    ///< the runner's ticks, 10 us bins
    std::unique_ptr<Histogram> between_;  ///< the work between cycles, 1 us bins
    double snapshotMaxS_ = 0.0;
    double periodSumS_ = 0.0;
    std::int64_t overruns_ = 0;
    std::size_t alarmsSeen_ = 0;
    std::uint64_t sequence_ = 0;
    ServiceText failure_;
    std::atomic<bool> failed_{false};
    std::string failureText_;  ///< written before failed_ is set, read after

    // Status page: control thread only, preallocated.
    static constexpr std::size_t kAlarmKeep = 256;  ///< as the supervisor's ring
    /// By (sequence - 1) % kAlarmKeep.
    std::unique_ptr<std::array<AlarmEntry, kAlarmKeep>> alarmTable_;
    std::uint64_t alarmNewest_ = 0;  ///< newest sequence taken into the table
    std::int64_t unackedLost_ = 0;   ///< unacknowledged alarms overwritten in the table
    std::array<Alarm, 16> alarmScratch_{};
    std::array<sim::FaultRecord, sim::FaultBook::kCapacity> faultScratch_{};
    devices::LegUnits legUnits_;
    devices::StewartFeedback legsFeedback_{};
    bool legsAnswered_ = false;
    devices::CableDrivesFeedback drivesFeedback_{};
    bool drivesAnswered_ = false;
    devices::PoseSample trackerSample_{};
    bool trackerAnswered_ = false;
    std::uint64_t lastTrackerSequence_ = 0;
    std::uint64_t lockedSamples_ = 0;  ///< measurements (locked samples) counted so far
    std::uint64_t rateSequence_ = 0;   ///< lockedSamples_ at the rate window's start
    double rateWindowS_ = -1.0;        ///< its simulated time (< 0: not begun)
    double trackerRateHz_ = 0.0;
    sim::FaultId injectedFaultId_ = 0;  ///< the newest injected fault's (its reply's id)
};

}  // namespace m3::app
