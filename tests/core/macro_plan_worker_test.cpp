// Macro plan worker and its SPSC ring (DESIGN §3.3, §3.7): plans in order with continuous theta
// and cable lengths that reproduce the cabin pose (macro forward kinematics), a consumer that is
// never blocked, the look-ahead bound, reproducible delays in simulated time, infeasible points,
// clean stop, and a two-thread stress test of the ring.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>
#include <thread>
#include <vector>

#include "core/runtime/JudgeAndWait.hpp"
#include "core/runtime/MacroPlanWorker.hpp"
#include "core/runtime/SpscQueue.hpp"
#include "core/statics/MacroForwardKinematics.hpp"
#include "core/trajectory/ArcFeedPath.hpp"
#include "core/trajectory/LineFeedPath.hpp"
#include "tests/core/AllocationCounter.hpp"
#include "tests/core/TestConfig.hpp"

// Allocation counter for the calling thread (the worker's own allocations are its business).
// The replacement operators pair malloc with free, which GCC's inliner mistakes for a mismatch.

namespace m3 {
namespace {

using Clk = std::chrono::steady_clock;
constexpr double kTrackerPeriodS = 1.0 / 330.0;

double secondsSince(Clk::time_point start) {
    return std::chrono::duration<double>(Clk::now() - start).count();
}

/// Waits (wall time, bounded) until `done` holds.
template <class Predicate>
bool eventually(Predicate done, double timeoutS = 20.0) {
    const auto start = Clk::now();
    while (!done()) {
        if (secondsSince(start) > timeoutS) return false;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    return true;
}

class MacroPlanWorkerTest : public ::testing::Test {
  protected:
    Config config = test::fiftyMetreModel();

    /// The paper's arc with coarse points every 2.5 cm (252 steps): the same geometry as the
    /// 5 mm plan at a fifth of the planning.
    ViaPointPlan arcPlan(double spacingM = 0.025) const {
        ViaPointConfig via;
        via.coarseSpacingM = spacingM;
        via.speedMPerS = spacingM;  // 1 s per step
        return ViaPointPlan(std::make_shared<ArcFeedPath>(config.reflector), config, via);
    }
    /// 10 steps of 5 mm from the zenith focal point.
    ViaPointPlan shortLine() const {
        LinePath line;
        line.lengthM = 0.05;
        return ViaPointPlan(std::make_shared<LineFeedPath>(config.reflector, line), config);
    }

    /// Takes every plan as soon as it is ready, advancing with it; real clock.
    static std::vector<CoarsePlan> drain(MacroPlanWorker& worker, PlanPoll& last) {
        std::vector<CoarsePlan> plans;
        const auto start = Clk::now();
        for (;;) {
            CoarsePlan plan;
            last = worker.poll(plan);
            if (last == PlanPoll::Ready) {
                plans.push_back(plan);
                worker.advance(plan.index);
            } else if (last != PlanPoll::NotYet || secondsSince(start) > 60.0) {
                return plans;
            } else {
                std::this_thread::sleep_for(std::chrono::microseconds(100));
            }
        }
    }
};

TEST_F(MacroPlanWorkerTest, PlansComeInOrderWithContinuousThetaAndLengthsThatReproduceThePose) {
    const ViaPointPlan plan = arcPlan();
    SteadyClock clock;
    MacroPlanWorker worker(config, plan, clock);
    worker.start();
    PlanPoll last = PlanPoll::NotYet;
    const std::vector<CoarsePlan> plans = drain(worker, last);
    EXPECT_EQ(last, PlanPoll::Finished);
    ASSERT_EQ(static_cast<int>(plans.size()), plan.coarseCount());

    const double maxStepRad = degToRad(config.planner.maxThetaStepDeg);
    const MacroForwardKinematics fk(config);
    for (std::size_t i = 0; i < plans.size(); ++i) {
        const CoarsePlan& p = plans[i];
        ASSERT_EQ(p.index, static_cast<int>(i));
        ASSERT_EQ(p.status, ThetaPlanStatus::Ok) << p.reason;
        EXPECT_GT(p.planMs, 0.0);
        EXPECT_GT(p.iterations, 0);
        EXPECT_GE(p.evaluations, p.iterations);
        EXPECT_GE(p.minTensionN, config.cable.minTensionN);
        EXPECT_LE(p.maxTensionN, config.cable.maxTensionN);
        for (std::size_t c = 0; c < p.tensionCabinN.size(); ++c) {
            EXPECT_GE(p.tensionCabinN[c], p.minTensionN);
            EXPECT_LE(p.tensionCabinN[c], p.maxTensionN);
            EXPECT_GT(p.tensionTowerN[c], p.tensionCabinN[c]);  // the cable's own weight
        }
        // The pose is the via point's cabin target with the planned theta.
        const CoarseViaPoint& n = plan.coarse(p.index);
        EXPECT_EQ(p.cabinPose.head<3>(), n.cabin.positionM);
        EXPECT_EQ(p.cabinPose[5], p.thetaRad);
        if (i > 0) {
            EXPECT_LE(std::abs(p.thetaRad - plans[i - 1].thetaRad), maxStepRad + 1e-12)
                << "point " << i;
        }
        // Round trip: the cabin hanging on cables of these lengths settles at the planned pose.
        if (i % 25 == 0 || i + 1 == plans.size()) {
            Vec6 seed = p.cabinPose;
            seed.head<3>() += Vec3(0.02, -0.02, 0.02);
            seed[5] += degToRad(1.0);
            const MacroFkResult settled = fk.solve(p.unstretchedLengthsM, seed);
            ASSERT_EQ(settled.status, StaticsStatus::Ok) << "point " << i;
            EXPECT_LT((settled.cabinPose.head<3>() - p.cabinPose.head<3>()).norm(), 1e-6);
            EXPECT_LT((settled.cabinPose.tail<3>() - p.cabinPose.tail<3>()).norm(), 1e-6);
        }
    }
}

TEST_F(MacroPlanWorkerTest, ConsumerPollingAtTenKilohertzGetsNotYetInsteadOfWaiting) {
    // Each plan takes an artificial 0.3 s; a poll that waited for one would take up to 0.3 s.
    SteadyClock clock;
    MacroPlanWorkerConfig options;
    options.minDelayS = options.maxDelayS = 0.3;
    MacroPlanWorker worker(config, shortLine(), clock, options);
    worker.start();
    int ready = 0;
    int notYet = 0;
    double longestPollS = 0.0;
    std::vector<double> pollS;
    pollS.reserve(20000);
    const long allocationsBefore = gAllocations;
    const auto start = Clk::now();
    while (secondsSince(start) < 1.0) {
        CoarsePlan plan;
        const auto before = Clk::now();
        const PlanPoll result = worker.poll(plan);
        const double took = secondsSince(before);
        longestPollS = std::max(longestPollS, took);
        if (pollS.size() < pollS.capacity()) pollS.push_back(took);
        if (result == PlanPoll::Ready) {
            ++ready;
            worker.advance(plan.index);
        } else {
            ASSERT_EQ(result, PlanPoll::NotYet);
            ++notYet;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    worker.stop();
    EXPECT_GE(ready, 2);  // 0.3, 0.6, 0.9 s
    EXPECT_LE(ready, 4);
    EXPECT_GT(notYet, 1000);
    EXPECT_LT(longestPollS, 0.1);  // never the 0.3 s of a plan (generous for a busy machine)
    std::sort(pollS.begin(), pollS.end());
    EXPECT_LT(pollS[pollS.size() / 2], 50e-6);
    EXPECT_EQ(gAllocations, allocationsBefore);  // poll and advance do not allocate
}

TEST_F(MacroPlanWorkerTest, LookAheadBoundIsRespected) {
    SteadyClock clock;
    MacroPlanWorkerConfig options;
    options.lookAhead = 4;
    MacroPlanWorker worker(config, arcPlan(), clock, options);
    worker.start();
    // At N_0 the worker plans N_0..N_4 and then waits for the consumer.
    ASSERT_TRUE(eventually([&] {
        const auto s = worker.state();
        return s.phase == MacroPlanWorker::Phase::WaitingForRoom && s.index == 5;
    }));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(worker.producedCount(), 5);
    worker.advance(3);  // may now plan up to N_7
    ASSERT_TRUE(eventually([&] {
        const auto s = worker.state();
        return s.phase == MacroPlanWorker::Phase::WaitingForRoom && s.index == 8;
    }));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(worker.producedCount(), 8);
    for (int i = 0; i < 8; ++i) {
        CoarsePlan plan;
        ASSERT_EQ(worker.poll(plan), PlanPoll::Ready);
        EXPECT_EQ(plan.index, i);
    }
    CoarsePlan plan;
    EXPECT_EQ(worker.poll(plan), PlanPoll::NotYet);  // taking plans does not advance
    EXPECT_EQ(worker.producedCount(), 8);
}

TEST_F(MacroPlanWorkerTest, DelaysAreDrawnWithinBoundsAndReproducibleBySeed) {
    PlanningDelay a(0.5, 2.0, 42);
    PlanningDelay b(0.5, 2.0, 42);
    PlanningDelay c(0.5, 2.0, 43);
    double sum = 0.0;
    int differ = 0;
    const int n = 10000;
    for (int i = 0; i < n; ++i) {
        const double x = a.next();
        EXPECT_GE(x, 0.5);
        EXPECT_LT(x, 2.0);
        EXPECT_EQ(x, b.next());
        differ += x != c.next();
        sum += x;
    }
    EXPECT_GT(differ, n - 10);
    // Uniform on [0.5, 2]: mean 1.25, standard error 1.5 / sqrt(12 n) = 0.0043.
    EXPECT_NEAR(sum / n, 1.25, 0.02);
    PlanningDelay none(0.0, 0.0, 1);
    EXPECT_EQ(none.next(), 0.0);
}

TEST_F(MacroPlanWorkerTest, ADelayCostsSimulatedTimeNotWallTimeOnAVirtualClock) {
    // Every point takes 2 s: on a simulated clock plan i is ready at exactly 2 (i + 1) s (one
    // point after another), whatever the wall-clock speed; the 22 s of simulated time pass in
    // far less wall time.
    VirtualClock clock;
    MacroPlanWorkerConfig options;
    options.minDelayS = options.maxDelayS = 2.0;
    MacroPlanWorker worker(config, shortLine(), clock, options);
    worker.start();
    const auto wallStart = Clk::now();
    std::vector<double> takenAtS;
    PlanPoll result = PlanPoll::NotYet;
    for (int cycle = 1; result != PlanPoll::Finished && cycle < 100 * 330; ++cycle) {
        clock.advanceTo(cycle * kTrackerPeriodS);
        CoarsePlan plan;
        while ((result = worker.poll(plan)) == PlanPoll::Ready) {
            EXPECT_EQ(plan.index, static_cast<int>(takenAtS.size()));
            EXPECT_EQ(plan.readyAtS, 2.0 * (plan.index + 1));
            EXPECT_EQ(plan.delayS, 2.0);
            takenAtS.push_back(clock.nowS());
            worker.advance(plan.index);
        }
    }
    EXPECT_EQ(result, PlanPoll::Finished);
    ASSERT_EQ(takenAtS.size(), 11u);
    for (int i = 0; i < 11; ++i) {
        const double readyS = 2.0 * (i + 1);
        EXPECT_GE(takenAtS[static_cast<std::size_t>(i)], readyS);
        EXPECT_LT(takenAtS[static_cast<std::size_t>(i)], readyS + kTrackerPeriodS + 1e-9);
    }
    EXPECT_LT(secondsSince(wallStart), 5.0);
}

/// A headless run on a virtual clock: the worker with random delays feeding the judge, the
/// winches arriving at each point when its plan is taken. Returns the judge's final output.
SyncOutput simulateRun(const Config& config, const ViaPointPlan& plan, std::uint64_t seed,
                       std::vector<CoarsePlan>& taken) {
    VirtualClock clock;
    MacroPlanWorkerConfig options;
    options.minDelayS = 0.0;
    options.maxDelayS = 2.0;
    options.delaySeed = seed;
    MacroPlanWorker worker(config, plan, clock, options);
    JudgeAndWait judge(plan);
    worker.start();
    SyncOutput out;
    int planned = -1;
    for (int cycle = 1; out.status != SyncStatus::Finished && cycle < 3000 * 330; ++cycle) {
        clock.advanceTo(cycle * kTrackerPeriodS);
        CoarsePlan p;
        while (worker.poll(p) == PlanPoll::Ready) {
            taken.push_back(p);
            planned = p.index;
        }
        judge.update({kTrackerPeriodS, planned, planned}, out);
        worker.advance(out.coarseIndex);
    }
    return out;
}

TEST_F(MacroPlanWorkerTest, VirtualTimeRunsAreDeterministicAndRespectTheSchedule) {
    const ViaPointPlan plan = arcPlan(0.1);  // 63 steps
    std::vector<CoarsePlan> first;
    std::vector<CoarsePlan> second;
    const SyncOutput a = simulateRun(config, plan, 5, first);
    const SyncOutput b = simulateRun(config, plan, 5, second);
    ASSERT_EQ(a.status, SyncStatus::Finished);
    ASSERT_EQ(first.size(), second.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(first[i].delayS, second[i].delayS);
        EXPECT_EQ(first[i].readyAtS, second[i].readyAtS);
        EXPECT_EQ(first[i].thetaRad, second[i].thetaRad);
        // Sequential: a point's planning starts when the previous one is ready (or later, when
        // the look-ahead releases it), and lasts its delay exactly on a simulated clock.
        EXPECT_GE(first[i].startS, i == 0 ? 0.0 : first[i - 1].readyAtS);
        EXPECT_EQ(first[i].readyAtS, first[i].startS + first[i].delayS);
        EXPECT_GE(first[i].delayS, 0.0);
        EXPECT_LT(first[i].delayS, 2.0);
    }
    EXPECT_EQ(a.waitCount, b.waitCount);
    EXPECT_EQ(a.totalWaitS, b.totalWaitS);
    EXPECT_EQ(a.elapsedS, b.elapsedS);
    // Planning takes 1 s per point on average, as long as a step: waits must occur, and the
    // run takes the nominal 63 s and the smooth start and stop, plus the waits.
    EXPECT_GT(a.waitCount, 0);
    EXPECT_NEAR(a.elapsedS, plan.motionDurationS() + a.totalWaitS, 2 * kTrackerPeriodS);
    std::vector<CoarsePlan> other;
    const SyncOutput c = simulateRun(config, plan, 6, other);
    EXPECT_NE(c.totalWaitS, a.totalWaitS);
}

TEST_F(MacroPlanWorkerTest, AnInfeasiblePointCarriesItsReasonAndStopsTheWorker) {
    // A line 30 m out along +X from the zenith focal point leaves the 50 m tower circle: the
    // cables cannot hold the cabin out there.
    LinePath out;
    out.lengthM = 30.0;
    ViaPointConfig via;
    via.coarseSpacingM = 0.5;
    via.speedMPerS = 0.5;
    const ViaPointPlan plan(std::make_shared<LineFeedPath>(config.reflector, out), config, via);
    SteadyClock clock;
    MacroPlanWorker worker(config, plan, clock);
    worker.start();
    PlanPoll last = PlanPoll::NotYet;
    const std::vector<CoarsePlan> plans = drain(worker, last);
    EXPECT_EQ(last, PlanPoll::Failed);
    ASSERT_GE(plans.size(), 2u);
    const CoarsePlan& failed = plans.back();
    EXPECT_NE(failed.status, ThetaPlanStatus::Ok);
    EXPECT_GT(std::string(failed.reason).size(), 0u);
    EXPECT_LT(plan.coarse(failed.index).cabin.positionM.x(), 25.0);  // inside the tower circle
    for (std::size_t i = 0; i + 1 < plans.size(); ++i)
        EXPECT_EQ(plans[i].status, ThetaPlanStatus::Ok);
    EXPECT_EQ(worker.producedCount(), failed.index + 1);
    EXPECT_EQ(worker.state().phase, MacroPlanWorker::Phase::Failed);
}

TEST_F(MacroPlanWorkerTest, StopsAndJoinsCleanlyInEveryState) {
    SteadyClock clock;
    {
        MacroPlanWorker never(config, shortLine(), clock);  // never started
    }
    {
        MacroPlanWorker waiting(config, arcPlan(), clock);  // waiting for the look-ahead
        waiting.start();
        ASSERT_TRUE(eventually([&] {
            const auto s = waiting.state();
            return s.phase == MacroPlanWorker::Phase::WaitingForRoom && s.index == 9;
        }));
        const auto start = Clk::now();
        waiting.stop();
        EXPECT_LT(secondsSince(start), 1.0);
        EXPECT_EQ(waiting.state().phase, MacroPlanWorker::Phase::Stopped);
        CoarsePlan plan;
        for (int i = 0; i < 9; ++i) EXPECT_EQ(waiting.poll(plan), PlanPoll::Ready);
        EXPECT_EQ(waiting.poll(plan), PlanPoll::Stopped);
        waiting.stop();  // idempotent
    }
    {
        VirtualClock virtualClock;
        MacroPlanWorker busy(config, arcPlan(), virtualClock);  // destroyed while planning
        busy.start();
    }
}

TEST_F(MacroPlanWorkerTest, RefusesBadOptions) {
    SteadyClock clock;
    MacroPlanWorkerConfig options;
    options.lookAhead = 0;
    EXPECT_THROW(MacroPlanWorker(config, shortLine(), clock, options), std::invalid_argument);
    options.lookAhead = MacroPlanWorker::kQueueCapacity;
    EXPECT_THROW(MacroPlanWorker(config, shortLine(), clock, options), std::invalid_argument);
    options = MacroPlanWorkerConfig{};
    options.minDelayS = 1.0;
    options.maxDelayS = 0.5;
    EXPECT_THROW(MacroPlanWorker(config, shortLine(), clock, options), std::invalid_argument);
    options.minDelayS = -1.0;
    EXPECT_THROW(MacroPlanWorker(config, shortLine(), clock, options), std::invalid_argument);
}

// ---- the ring ----

TEST(SpscQueueTest, FifoWithFixedCapacity) {
    SpscQueue<int, 3> queue;
    int out = 0;
    EXPECT_FALSE(queue.tryPop(out));
    EXPECT_EQ(queue.front(), nullptr);
    EXPECT_TRUE(queue.tryPush(1));
    EXPECT_TRUE(queue.tryPush(2));
    EXPECT_TRUE(queue.tryPush(3));
    EXPECT_FALSE(queue.tryPush(4));  // full
    EXPECT_EQ(queue.sizeApprox(), 3u);
    ASSERT_NE(queue.front(), nullptr);
    EXPECT_EQ(*queue.front(), 1);
    queue.pop();
    EXPECT_TRUE(queue.tryPush(4));  // wraps around
    for (int expected : {2, 3, 4}) {
        ASSERT_TRUE(queue.tryPop(out));
        EXPECT_EQ(out, expected);
    }
    EXPECT_FALSE(queue.tryPop(out));
    EXPECT_TRUE(queue.emptyApprox());
}

TEST(SpscQueueTest, TwoThreadStressKeepsOrderAndLosesNothing) {
    struct Item {
        std::uint64_t sequence = 0;
        std::uint64_t check = 0;  // a function of the sequence: detects torn copies
        double payload[6] = {};
    };
    SpscQueue<Item, 64> queue;
    constexpr std::uint64_t kCount = 200'000;  // bounded run time on a loaded 2-core machine
    const auto start = Clk::now();
    std::thread producer([&] {
        for (std::uint64_t i = 0; i < kCount;) {
            Item item;
            item.sequence = i;
            item.check = i * 0x9E3779B97F4A7C15ull;
            item.payload[5] = static_cast<double>(i);
            if (queue.tryPush(item))
                ++i;
            else
                std::this_thread::yield();
        }
    });
    std::uint64_t expected = 0;
    std::uint64_t bad = 0;
    while (expected < kCount && secondsSince(start) < 30.0) {
        Item item;
        if (!queue.tryPop(item)) continue;
        bad += item.sequence != expected || item.check != expected * 0x9E3779B97F4A7C15ull ||
               item.payload[5] != static_cast<double>(expected);
        ++expected;
    }
    producer.join();
    EXPECT_EQ(expected, kCount);
    EXPECT_EQ(bad, 0u);
    EXPECT_TRUE(queue.emptyApprox());
    EXPECT_LT(secondsSince(start), 30.0);
}

}  // namespace
}  // namespace m3
