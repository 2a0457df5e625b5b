#pragma once
// The macro planner on its own thread (DESIGN §3.3, §3.7): for each coarse via point in order,
// theta by the ThetaPlanner (NLopt, warm-started from the previous point's theta) and the
// cables' unstretched lengths L0_i by CabinStatics::solve at that theta (the planner's final
// evaluation is exactly that solve, so its lengths are taken, not recomputed). Plans go into a
// lock-free SPSC ring that the control loop polls without blocking. Plain C++ (std::thread); a
// Qt layer may wrap it.
//
// Look-ahead. The consumer reports the synchronised point it has reached (advance(k), which
// never blocks: an atomic store and a notify). The worker plans point i only when
// i <= reached + lookAhead, and sleeps on an atomic wait otherwise (C++20 wait/notify: the
// condition variable without a mutex, so the consumer's notify can neither block nor be lost).
//
// Time and the artificial delay (`--planner-delay MIN,MAX`). Every plan carries readyAtS, the
// Clock time from which it counts as ready, and poll() hands a plan over only once
// clock.nowS() >= readyAtS. The worker keeps a schedule in Clock time:
//     start_i   = max(readyAt_{i-1}, release_i)     release_i: when the consumer's advance made
//                                                   room for i (the clock's reading in advance)
//     due_i     = start_i + delay_i                 delay_i ~ U[min, max], drawn in index order
//     readyAt_i = due_i                             on a simulated clock
//               = max(due_i, time the plan was computed)   on a real clock
// so point i's planning occupies [start_i, readyAt_i] of Clock time, one point after another,
// like a planner that is slow by delay_i. The worker never sleeps for the delay; it stamps.
// On a simulated clock computation costs no simulated time: a 2-s delay costs 2 s of simulated
// time and no wall time, and a run is deterministic for a given seed, whatever the wall-clock
// speed of the machine. For that, poll() on a simulated clock must not answer "not yet" merely
// because the worker thread is slower on the wall than the simulation: when a plan is due
// (due_i <= now) but still being computed, poll() waits (wall time; simulated time stands still)
// until the worker has pushed it. That is the one wait poll() can do, and only on a simulated
// clock; on a real clock poll() never waits (it returns NotYet).
//
// Infeasible points: the plan carries the planner's status and reason, is delivered like any
// other, and the worker stops after it (poll() then reports Failed). Per-plan wall time and
// iteration counts are recorded; their variation is what the judge-and-wait absorbs.
#include <array>
#include <atomic>
#include <cstdint>
#include <random>
#include <thread>

#include "core/config/Config.hpp"
#include "core/planner/ThetaPlanner.hpp"
#include "core/runtime/Clock.hpp"
#include "core/runtime/SpscQueue.hpp"
#include "core/trajectory/ViaPointPlan.hpp"

namespace m3 {

/// One coarse via point planned: what the macro side commands to reach N_index.
struct CoarsePlan {
    int index = -1;
    double thetaRad = 0.0;
    std::array<double, kCableCount> unstretchedLengthsM{};  ///< L0_i (0 when not Ok)
    Vec6 cabinPose = Vec6::Zero();                          ///< x, y, z, psi, phi, theta (m, rad)
    ThetaPlanStatus status = ThetaPlanStatus::InvalidInput;
    const char* reason = "";  ///< static text from the planner; "" when Ok
    double planMs = 0.0;      ///< wall time of the planning itself (not the artificial delay)
    int iterations = 0;
    int evaluations = 0;
    /// Per-cable tensions of the planned equilibrium (0 when not Ok): at the cabin end (the F_i
    /// of eq. 2) and at the tower top (what the winch holds, about w h_i more).
    std::array<double, kCableCount> tensionCabinN{};
    std::array<double, kCableCount> tensionTowerN{};
    /// d L0 / d pose at the planned pose (columns x, y, z, psi, phi, theta; metres per metre
    /// and per radian), by central differences of the exact statics: what the optional outer
    /// loop uses to turn a measured cabin deviation into cable length corrections.
    Eigen::Matrix<double, kCableCount, 6> lengthJacobian =
        Eigen::Matrix<double, kCableCount, 6>::Zero();
    double spreadN = 0.0;  ///< max - min cabin-end tension
    double minTensionN = 0.0;
    double maxTensionN = 0.0;
    bool usedGlobalFallback = false;  ///< the warm start failed; theta searched over all bounds
    double delayS = 0.0;              ///< artificial delay applied to this point
    double startS = 0.0;              ///< Clock time the point's planning began (schedule)
    double readyAtS = 0.0;            ///< Clock time from which the plan counts as ready
};

struct MacroPlanWorkerConfig {
    int lookAhead = 8;  ///< plan at most this many coarse points beyond the consumer's
    ThetaMethod method = ThetaMethod::Nlopt;
    double minDelayS = 0.0;  ///< artificial planning delay per coarse point, U[min, max]
    double maxDelayS = 0.0;
    std::uint64_t delaySeed = 1;
    bool hasInitialTheta = false;  ///< warm start for N_0 (e.g. the cabin's present theta)
    double initialThetaRad = 0.0;
};

/// The artificial delays, in index order: reproducible for a seed (mt19937_64, whose sequence
/// the standard fixes, and a 53-bit mapping to [0, 1) of our own rather than the library's
/// distribution, whose output is implementation-defined).
class PlanningDelay {
  public:
    PlanningDelay(double minS, double maxS, std::uint64_t seed)
        : minS_(minS), maxS_(maxS), engine_(seed) {}
    double next() {
        const double unit = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
        return minS_ + (maxS_ - minS_) * unit;
    }

  private:
    double minS_;
    double maxS_;
    std::mt19937_64 engine_;
};

enum class PlanPoll {
    Ready,     ///< `out` holds the next plan in order (check its status)
    NotYet,    ///< the next plan is not ready at clock.nowS()
    Finished,  ///< every coarse point was planned and handed over
    Failed,    ///< the worker stopped after an infeasible plan (already handed over)
    Stopped,   ///< stop() was called before the end
};
const char* toString(PlanPoll poll);

class MacroPlanWorker {
  public:
    static constexpr int kQueueCapacity = 64;
    static constexpr int kMaxLookAhead = kQueueCapacity - 1;

    /// Copies the plan. Throws std::invalid_argument for lookAhead outside [1, kMaxLookAhead]
    /// or delays that are not finite with 0 <= min <= max. `clock` must outlive the worker.
    MacroPlanWorker(const Config& config, ViaPointPlan plan, Clock& clock,
                    const MacroPlanWorkerConfig& options = MacroPlanWorkerConfig{});
    ~MacroPlanWorker();  ///< stop()
    MacroPlanWorker(const MacroPlanWorker&) = delete;
    MacroPlanWorker& operator=(const MacroPlanWorker&) = delete;

    /// Starts the thread (once); the schedule's time origin is clock.nowS() here.
    void start();
    /// Asks the worker to stop, wakes and joins it. Idempotent; safe before start().
    void stop();

    // Consumer side: the control loop's thread only. No allocation; no blocking except the
    // simulated-clock rule above.
    /// The next plan in index order, if ready.
    PlanPoll poll(CoarsePlan& out);
    /// The consumer has reached synchronised point `coarseIndex` (monotone; smaller values are
    /// ignored). Never blocks.
    void advance(int coarseIndex);

    /// Plans pushed so far (any thread).
    int producedCount() const { return produced_.load(std::memory_order_acquire); }
    /// Point the worker is at and what it is doing, for status displays and tests.
    enum class Phase : std::uint8_t {
        NotStarted,
        WaitingForRoom,   ///< look-ahead reached: waiting for advance()
        Computing,        ///< planning `index`
        WaitingForQueue,  ///< ring full: waiting for poll() to take plans
        Finished,
        Failed,
        Stopped,
    };
    struct WorkerState {
        int index = 0;
        Phase phase = Phase::NotStarted;
    };
    WorkerState state() const;

    const ViaPointPlan& plan() const { return plan_; }
    const MacroPlanWorkerConfig& options() const { return options_; }

  private:
    void run();
    CoarsePlan planPoint(int index, double startS, double delayS);
    void publishState(int index, Phase phase);
    void wakeWorker();

    ViaPointPlan plan_;
    Clock& clock_;
    MacroPlanWorkerConfig options_;
    ThetaPlanner planner_;  // worker thread only
    PlanningDelay delay_;   // worker thread only
    bool haveTheta_ = false;
    double lastThetaRad_ = 0.0;
    double startTimeS_ = 0.0;

    SpscQueue<CoarsePlan, kQueueCapacity> queue_;

    // Consumer -> worker.
    std::atomic<int> reached_{0};
    std::array<std::atomic<double>, kQueueCapacity> reachedAtS_{};  ///< by index % capacity
    std::atomic<std::uint32_t> wake_{0};  ///< bumped by advance, poll's take, stop
    std::atomic<bool> stopRequested_{false};

    // Worker -> consumer.
    std::atomic<std::uint64_t> stateWord_{0};
    std::atomic<double> dueS_{0.0};           ///< due time of the point being computed
    std::atomic<std::uint32_t> progress_{0};  ///< bumped at every state change and push
    std::atomic<int> produced_{0};

    // Consumer's own.
    int nextToTake_ = 0;
    int reachedLocal_ = 0;

    std::thread thread_;
};

}  // namespace m3
