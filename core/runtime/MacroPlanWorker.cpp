#include "core/runtime/MacroPlanWorker.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace m3 {

namespace {

constexpr std::uint64_t packState(int index, MacroPlanWorker::Phase phase) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(index)) << 8) |
           static_cast<std::uint64_t>(phase);
}

const MacroPlanWorkerConfig& validated(const MacroPlanWorkerConfig& options) {
    if (options.lookAhead < 1 || options.lookAhead > MacroPlanWorker::kMaxLookAhead)
        throw std::invalid_argument("macro plan worker: look-ahead must be 1.." +
                                    std::to_string(MacroPlanWorker::kMaxLookAhead));
    if (!std::isfinite(options.minDelayS) || !std::isfinite(options.maxDelayS) ||
        options.minDelayS < 0.0 || options.maxDelayS < options.minDelayS)
        throw std::invalid_argument(
            "macro plan worker: planning delay needs finite 0 <= min <= max seconds");
    if (options.hasInitialTheta && !std::isfinite(options.initialThetaRad))
        throw std::invalid_argument("macro plan worker: initial theta must be finite");
    return options;
}

}  // namespace

const char* toString(PlanPoll poll) {
    switch (poll) {
        case PlanPoll::Ready:
            return "ready";
        case PlanPoll::NotYet:
            return "not yet";
        case PlanPoll::Finished:
            return "finished";
        case PlanPoll::Failed:
            return "failed";
        case PlanPoll::Stopped:
            return "stopped";
    }
    return "?";
}

MacroPlanWorker::MacroPlanWorker(const Config& config, ViaPointPlan plan, Clock& clock,
                                 const MacroPlanWorkerConfig& options)
    : plan_(std::move(plan)),
      clock_(clock),
      options_(validated(options)),
      planner_(config, options.method),
      delay_(options.minDelayS, options.maxDelayS, options.delaySeed),
      haveTheta_(options.hasInitialTheta),
      lastThetaRad_(options.initialThetaRad) {}

MacroPlanWorker::~MacroPlanWorker() {
    stop();
}

void MacroPlanWorker::start() {
    if (thread_.joinable() || stopRequested_.load(std::memory_order_acquire)) return;
    startTimeS_ = clock_.nowS();
    reachedAtS_[0].store(startTimeS_, std::memory_order_relaxed);
    // Before the thread runs: a simulated-clock poll must wait for point 0, not see NotStarted.
    publishState(0, Phase::WaitingForRoom);
    thread_ = std::thread([this] { run(); });
}

void MacroPlanWorker::stop() {
    stopRequested_.store(true, std::memory_order_release);
    wakeWorker();
    if (thread_.joinable()) thread_.join();
}

void MacroPlanWorker::wakeWorker() {
    wake_.fetch_add(1, std::memory_order_acq_rel);
    wake_.notify_one();
}

void MacroPlanWorker::publishState(int index, Phase phase) {
    stateWord_.store(packState(index, phase), std::memory_order_release);
    progress_.fetch_add(1, std::memory_order_acq_rel);
    progress_.notify_all();
}

MacroPlanWorker::WorkerState MacroPlanWorker::state() const {
    const std::uint64_t word = stateWord_.load(std::memory_order_acquire);
    return {static_cast<int>(static_cast<std::uint32_t>(word >> 8)),
            static_cast<Phase>(word & 0xffu)};
}

void MacroPlanWorker::advance(int coarseIndex) {
    const int old = reachedLocal_;
    if (coarseIndex <= old) return;
    const double nowS = clock_.nowS();
    // Release times of every newly reached point (only the last kQueueCapacity can matter).
    for (int j = std::max(old + 1, coarseIndex - kQueueCapacity + 1); j <= coarseIndex; ++j)
        reachedAtS_[static_cast<std::size_t>(j % kQueueCapacity)].store(nowS,
                                                                        std::memory_order_relaxed);
    reachedLocal_ = coarseIndex;
    reached_.store(coarseIndex, std::memory_order_release);
    wakeWorker();
}

PlanPoll MacroPlanWorker::poll(CoarsePlan& out) {
    for (;;) {
        // Progress first, so that any change after these reads ends the wait below at once.
        const std::uint32_t seen = progress_.load(std::memory_order_acquire);
        const WorkerState worker = state();
        if (const CoarsePlan* next = queue_.front()) {
            if (!(next->readyAtS <= clock_.nowS())) return PlanPoll::NotYet;
            out = *next;
            queue_.pop();
            ++nextToTake_;
            wakeWorker();  // a slot is free
            return PlanPoll::Ready;
        }
        // Empty ring. A terminal state was published after the worker's last push, so the
        // ring read after it is definitive.
        switch (worker.phase) {
            case Phase::Finished:
                return PlanPoll::Finished;
            case Phase::Failed:
                return PlanPoll::Failed;
            case Phase::Stopped:
                return PlanPoll::Stopped;
            case Phase::NotStarted:
                return PlanPoll::NotYet;
            default:
                break;
        }
        if (!clock_.simulated()) return PlanPoll::NotYet;
        // Simulated clock: answer "not yet" only when simulated time decides it; otherwise the
        // worker's unfinished wall-clock work decides, so wait for it.
        if (worker.index == nextToTake_) {
            if (worker.phase == Phase::Computing &&
                dueS_.load(std::memory_order_acquire) > clock_.nowS())
                return PlanPoll::NotYet;
            if (worker.phase == Phase::WaitingForRoom &&
                worker.index > reachedLocal_ + options_.lookAhead)
                return PlanPoll::NotYet;
        }
        progress_.wait(seen, std::memory_order_acquire);
    }
}

CoarsePlan MacroPlanWorker::planPoint(int index, double startS, double delayS) {
    const CoarseViaPoint& via = plan_.coarse(index);
    ThetaPlanInput input;
    input.positionM = via.cabin.positionM;
    input.psiRad = via.cabin.psiRad;
    input.phiRad = via.cabin.phiRad;
    input.hasSeed = haveTheta_;
    input.seedThetaRad = lastThetaRad_;

    CoarsePlan plan;
    plan.index = index;
    plan.startS = startS;
    plan.delayS = delayS;
    const auto began = std::chrono::steady_clock::now();
    ThetaPlanOutput result;
    try {
        planner_.update(input, result);
    } catch (const std::exception&) {
        result = ThetaPlanOutput{};
        result.status = ThetaPlanStatus::Infeasible;
        result.reason = "the theta planner raised an exception";
    }
    plan.planMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
    plan.status = result.status;
    plan.reason = result.reason;
    plan.thetaRad = result.thetaRad;
    plan.cabinPose << via.cabin.positionM, via.cabin.psiRad, via.cabin.phiRad, result.thetaRad;
    plan.iterations = result.iterations;
    plan.evaluations = result.evaluations;
    plan.usedGlobalFallback = result.usedGlobalFallback;
    if (result.status == ThetaPlanStatus::Ok) {
        for (std::size_t c = 0; c < static_cast<std::size_t>(kCableCount); ++c) {
            const CableState& cable = result.statics.cables[c];
            plan.unstretchedLengthsM[c] = cable.unstretchedLengthM;
            plan.tensionCabinN[c] = cable.tensionCabinN;
            plan.tensionTowerN[c] = cable.tensionTowerN;
        }
        plan.spreadN = result.spreadN;
        const double steps[6] = {1e-4, 1e-4, 1e-4, 1e-5, 1e-5, 1e-5};  // m, rad
        for (int j = 0; j < 6; ++j) {
            Vec6 plus = plan.cabinPose;
            Vec6 minus = plan.cabinPose;
            plus[j] += steps[j];
            minus[j] -= steps[j];
            const StaticsResult a = planner_.statics().solve(plus);
            const StaticsResult b = planner_.statics().solve(minus);
            if (a.status != StaticsStatus::Ok || b.status != StaticsStatus::Ok) continue;
            for (int c = 0; c < kCableCount; ++c)
                plan.lengthJacobian(c, j) =
                    (a.cables[static_cast<std::size_t>(c)].unstretchedLengthM -
                     b.cables[static_cast<std::size_t>(c)].unstretchedLengthM) /
                    (2.0 * steps[j]);
        }
        plan.minTensionN = result.statics.minTensionN;
        plan.maxTensionN = result.statics.maxTensionN;
        haveTheta_ = true;
        lastThetaRad_ = result.thetaRad;
    }
    return plan;
}

void MacroPlanWorker::run() {
    // Planning is background work: as a batch thread it does not preempt the control loop
    // when the loop wakes it (one real-time run on two cores: jitter p99 0.39 ms, 1.30 without).
    // Unprivileged; if refused, the default policy stays.
    sched_param batch{};
    batch.sched_priority = 0;
    pthread_setschedparam(pthread_self(), SCHED_BATCH, &batch);
    double previousReadyS = startTimeS_;
    const int count = plan_.coarseCount();
    for (int i = 0; i < count; ++i) {
        const double delayS = delay_.next();  // drawn in index order whatever the timing

        for (;;) {  // look-ahead
            const std::uint32_t seen = wake_.load(std::memory_order_acquire);
            if (stopRequested_.load(std::memory_order_acquire)) {
                publishState(i, Phase::Stopped);
                return;
            }
            if (i <= reached_.load(std::memory_order_acquire) + options_.lookAhead) break;
            publishState(i, Phase::WaitingForRoom);
            wake_.wait(seen, std::memory_order_acquire);
        }

        const int releasedBy = i - options_.lookAhead;
        const double releaseS =
            releasedBy <= 0
                ? startTimeS_
                : reachedAtS_[static_cast<std::size_t>(releasedBy % kQueueCapacity)].load(
                      std::memory_order_relaxed);
        const double startS = std::max(previousReadyS, releaseS);
        const double dueS = startS + delayS;
        dueS_.store(dueS, std::memory_order_relaxed);
        publishState(i, Phase::Computing);

        CoarsePlan plan = planPoint(i, startS, delayS);
        plan.readyAtS = clock_.simulated() ? dueS : std::max(dueS, clock_.nowS());
        previousReadyS = plan.readyAtS;

        for (;;) {  // ring room
            const std::uint32_t seen = wake_.load(std::memory_order_acquire);
            if (stopRequested_.load(std::memory_order_acquire)) {
                publishState(i, Phase::Stopped);
                return;
            }
            if (queue_.tryPush(plan)) break;
            publishState(i, Phase::WaitingForQueue);
            wake_.wait(seen, std::memory_order_acquire);
        }
        produced_.store(i + 1, std::memory_order_release);
        if (plan.status != ThetaPlanStatus::Ok) {
            publishState(i, Phase::Failed);
            return;
        }
        // The next state (look-ahead wait or computing i + 1) is published in the next turn;
        // until then a simulated-clock poll sees a stale index and waits for it.
        progress_.fetch_add(1, std::memory_order_acq_rel);
        progress_.notify_all();
    }
    publishState(count, Phase::Finished);
}

}  // namespace m3
