// Judge and wait (DESIGN §3.7, the paper's Fig. 4): no waits when the macro side is ahead, one
// wait of the right length at the right synchronised point when a plan is late, continuity of
// the desired feed across waits, never ahead of the macro side, the end of the path, and no
// allocation in update().
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>
#include <random>

#include "core/runtime/JudgeAndWait.hpp"
#include "core/trajectory/ArcFeedPath.hpp"
#include "core/trajectory/LineFeedPath.hpp"
#include "tests/core/AllocationCounter.hpp"
#include "tests/core/TestConfig.hpp"

// Allocation counter for this thread: update() must not allocate. The replacement operators pair
// malloc with free, which GCC's inliner mistakes for a new/free mismatch.

namespace m3 {
namespace {

constexpr double kTrackerPeriodS = 1.0 / 330.0;

class JudgeAndWaitTest : public ::testing::Test {
  protected:
    Config config = test::fiftyMetreModel();

    /// The rule is tested on the paper's timing: full speed from the first instant, so that
    /// N_k is due at exactly k s (the smooth start and stop have tests of their own below).
    static ViaPointConfig paperTiming() {
        ViaPointConfig via;
        via.rampS = 0.0;
        return via;
    }
    /// 10 steps of 5 mm along +X: N_k at 5 k mm, fine period 10 ms, nominal 10 s.
    ViaPointPlan shortLine(const ViaPointConfig& via = paperTiming()) const {
        LinePath line;
        line.lengthM = 0.05;
        return ViaPointPlan(std::make_shared<LineFeedPath>(config.reflector, line), config, via);
    }
    ViaPointPlan paperArc(const ViaPointConfig& via = paperTiming()) const {
        return ViaPointPlan(std::make_shared<ArcFeedPath>(config.reflector), config, via);
    }
    static MacroProgress ahead(const ViaPointPlan& plan, double dtS = kTrackerPeriodS) {
        return {dtS, plan.stepCount(), plan.stepCount()};
    }
    double fineSpacingM(const ViaPointPlan& plan) const {
        return plan.via().coarseSpacingM / plan.finePerStep();
    }
};

TEST_F(JudgeAndWaitTest, NoWaitsWhenTheMacroSideIsAlwaysAhead) {
    const ViaPointPlan plan = paperArc();
    JudgeAndWait judge(plan);
    SyncOutput out;
    int cycles = 0;
    int previousCoarse = 0;
    while (judge.update(ahead(plan), out) != SyncStatus::Finished) {
        ASSERT_EQ(out.status, SyncStatus::Moving);
        ASSERT_GE(out.coarseIndex, previousCoarse);
        previousCoarse = out.coarseIndex;
        ASSERT_LT(++cycles, 10'000'000);
    }
    EXPECT_EQ(out.waitCount, 0);
    EXPECT_EQ(out.totalWaitS, 0.0);
    EXPECT_EQ(out.coarseIndex, plan.stepCount());
    EXPECT_DOUBLE_EQ(out.pathFraction, 1.0);
    // The arc's 6.283 m at 5 mm/s, reached within one tracker period.
    EXPECT_NEAR(out.elapsedS, plan.nominalDurationS(), kTrackerPeriodS);
    EXPECT_NEAR(out.elapsedS, 2.0 * kPi * 4.0 / 4.0 / 0.005, kTrackerPeriodS);
}

TEST_F(JudgeAndWaitTest, MacroSideJustInTimeCausesNoWait) {
    // Plans one point ahead and winches that reach N_k at its nominal time k s: the micro side
    // arrives at N_k at k s too and must find everything in place.
    const ViaPointPlan plan = shortLine();
    JudgeAndWait judge(plan);
    SyncOutput out;
    double t = 0.0;
    for (int n = 0; n < 20 * 330 && out.status != SyncStatus::Finished; ++n) {
        t += kTrackerPeriodS;
        const int arrived = std::min(plan.stepCount(), static_cast<int>(std::floor(t + 1e-9)));
        judge.update({kTrackerPeriodS, std::min(plan.stepCount(), arrived + 1), arrived}, out);
    }
    EXPECT_EQ(out.status, SyncStatus::Finished);
    EXPECT_EQ(out.waitCount, 0);
}

TEST_F(JudgeAndWaitTest, ALatePlanCausesOneWaitOfTheRightLengthAtTheRightPoint) {
    // The plan of N_6 becomes ready at 9.0 s; the micro side reaches N_5 at 5.0 s and may not
    // enter step 5 (towards N_6) before: one wait of 4.0 s at N_5 (fine index 500), plus less
    // than one control period (the cycle in which the plan is first seen).
    const ViaPointPlan plan = shortLine();
    JudgeAndWait judge(plan);
    const FeedTarget n5 = plan.coarse(5).feed;
    SyncOutput out;
    double t = 0.0;
    int endedWaits = 0;
    while (out.status != SyncStatus::Finished && t < 60.0) {
        t += kTrackerPeriodS;
        const int planned = t >= 9.0 ? plan.stepCount() : 5;
        judge.update({kTrackerPeriodS, planned, plan.stepCount()}, out);
        if (out.waiting) {
            EXPECT_EQ(out.fineIndex, 500);
            EXPECT_EQ(out.fineFraction, 0.0);
            EXPECT_EQ(out.waitCause, WaitCause::PlanNotReady);
            EXPECT_EQ(out.desiredFeed.positionM, n5.positionM);
            EXPECT_GT(t, 5.0 - kTrackerPeriodS);
            EXPECT_LT(t, 9.0);
        }
        if (out.waitEnded) {
            ++endedWaits;
            EXPECT_EQ(out.endedWaitCoarseIndex, 5);
            EXPECT_GE(out.endedWaitS, 4.0 - 1e-9);
            EXPECT_LT(out.endedWaitS, 4.0 + kTrackerPeriodS);
            EXPECT_GE(t, 9.0);
            EXPECT_LT(t, 9.0 + kTrackerPeriodS);
            EXPECT_EQ(out.fineProgress, 500.0);  // leaves N_5 from the next cycle
        }
    }
    EXPECT_EQ(out.status, SyncStatus::Finished);
    EXPECT_EQ(endedWaits, 1);
    EXPECT_EQ(out.waitCount, 1);
    EXPECT_GE(out.totalWaitS, 4.0 - 1e-9);
    EXPECT_LT(out.totalWaitS, 4.0 + kTrackerPeriodS);
    EXPECT_EQ(out.longestWaitS, out.totalWaitS);
    // The whole run takes the nominal 10 s plus the wait.
    // (It finishes within the cycle that reaches N_10; roundoff may leave that to the next.)
    EXPECT_GE(out.elapsedS, 10.0 + out.totalWaitS - 1e-9);
    EXPECT_LE(out.elapsedS, 10.0 + out.totalWaitS + kTrackerPeriodS + 1e-9);
}

TEST_F(JudgeAndWaitTest, WinchesNotArrivedHoldTheFeedAtTheSynchronisedPoint) {
    const ViaPointPlan plan = shortLine();
    JudgeAndWait judge(plan);
    SyncOutput out;
    // Everything planned, winches stuck before N_3: the feed stops at N_3.
    for (int n = 0; n < 10 * 330; ++n) judge.update({kTrackerPeriodS, plan.stepCount(), 2}, out);
    EXPECT_EQ(out.status, SyncStatus::Waiting);
    EXPECT_EQ(out.waitCause, WaitCause::WinchesNotArrived);
    EXPECT_EQ(out.fineIndex, 300);
    EXPECT_EQ(out.coarseIndex, 3);
    EXPECT_NEAR(out.currentWaitS, 10.0 - 3.0, kTrackerPeriodS);
    judge.update({kTrackerPeriodS, plan.stepCount(), 3}, out);
    EXPECT_EQ(out.status, SyncStatus::Moving);
    EXPECT_TRUE(out.waitEnded);
    EXPECT_EQ(out.fineProgress, 300.0);  // released at the end of this cycle
    judge.update({kTrackerPeriodS, plan.stepCount(), 3}, out);
    EXPECT_GT(out.fineProgress, 300.0);
}

TEST_F(JudgeAndWaitTest, WaitsAtTheStartUntilTheFirstPlansAreReady) {
    const ViaPointPlan plan = shortLine();
    JudgeAndWait judge(plan);
    SyncOutput out;
    judge.update({0.5, 0, 0}, out);  // only N_0 planned: step 0 needs the plan of N_1
    EXPECT_EQ(out.status, SyncStatus::Waiting);
    EXPECT_EQ(out.waitCause, WaitCause::PlanNotReady);
    EXPECT_EQ(out.fineProgress, 0.0);
    EXPECT_EQ(out.waitCount, 1);
    EXPECT_DOUBLE_EQ(out.currentWaitS, 0.5);
    judge.update({0.25, 1, 0}, out);  // plan of N_1 seen at the end of this cycle
    EXPECT_EQ(out.status, SyncStatus::Moving);
    EXPECT_TRUE(out.waitEnded);
    EXPECT_DOUBLE_EQ(out.endedWaitS, 0.75);
    EXPECT_EQ(out.fineProgress, 0.0);
    judge.update({0.25, 1, 0}, out);
    EXPECT_DOUBLE_EQ(out.fineProgress, 25.0);  // 0.25 s at 10 ms per fine point
}

TEST_F(JudgeAndWaitTest, ALongCycleCrossesSeveralSynchronisedPointsAndStopsAtTheFirstClosedOne) {
    // 3.5 s in one update with plans up to N_2: passes N_0 (needs plan 1) and N_1 (needs 2),
    // stops at N_2 (needs 3) after 2.0 s, so 1.5 s of the cycle are held.
    const ViaPointPlan plan = shortLine();
    JudgeAndWait judge(plan);
    SyncOutput out;
    judge.update({3.5, 2, plan.stepCount()}, out);
    EXPECT_EQ(out.status, SyncStatus::Waiting);
    EXPECT_EQ(out.fineIndex, 200);
    EXPECT_NEAR(out.currentWaitS, 1.5, 1e-12);
    EXPECT_EQ(out.waitCount, 1);
}

TEST_F(JudgeAndWaitTest, FeedPathIsContinuousAcrossWaitsAndNeverAheadOfTheMacroSide) {
    // A macro side with random planning times (0..2.5 s per point) and random winch arrival lag
    // (0..0.4 s after the micro side reaches the point), both monotone.
    const ViaPointPlan plan = paperArc();
    JudgeAndWait judge(plan);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> planTime(0.0, 2.5);
    std::uniform_real_distribution<double> lag(0.0, 0.4);
    const int steps = 200;  // first 200 steps of the arc are enough
    std::vector<double> plannedAt(static_cast<std::size_t>(plan.coarseCount()));
    double readyS = 0.0;
    for (double& at : plannedAt) at = (readyS += planTime(random));
    std::vector<double> reachedByMicroAt(plannedAt.size(), -1.0);
    std::vector<double> arrivalLag(plannedAt.size());
    for (double& l : arrivalLag) l = lag(random);

    const double maxJump = fineSpacingM(plan);  // spacing / 100
    SyncOutput out;
    judge.update({0.0, -1, -1}, out);
    FeedTarget previous = out.desiredFeed;
    int planned = -1;
    int arrived = -1;
    int waitsSeen = 0;
    double t = 0.0;
    while (out.coarseIndex < steps) {
        t += kTrackerPeriodS;
        while (planned + 1 < plan.coarseCount() &&
               plannedAt[static_cast<std::size_t>(planned + 1)] <= t)
            ++planned;
        // Winches arrive at N_k some lag after the micro side got there (and N_k was planned).
        while (arrived + 1 <= planned) {
            const double reached = reachedByMicroAt[static_cast<std::size_t>(arrived + 1)];
            if (reached < 0.0 || t < reached + arrivalLag[static_cast<std::size_t>(arrived + 1)])
                break;
            ++arrived;
        }
        judge.update({kTrackerPeriodS, planned, arrived}, out);
        if (out.fineFraction == 0.0 && out.fineIndex % plan.finePerStep() == 0 &&
            reachedByMicroAt[static_cast<std::size_t>(out.coarseIndex)] < 0.0)
            reachedByMicroAt[static_cast<std::size_t>(out.coarseIndex)] = t;

        ASSERT_LE((out.desiredFeed.positionM - previous.positionM).norm(), maxJump + 1e-12)
            << "t = " << t;
        previous = out.desiredFeed;
        // Inside step k only with N_{k+1} planned and the winches at N_k.
        const bool atPoint = out.fineFraction == 0.0 && out.fineIndex % plan.finePerStep() == 0;
        if (!atPoint) {
            ASSERT_GE(planned, out.coarseIndex + 1) << "t = " << t;
            ASSERT_GE(arrived, out.coarseIndex) << "t = " << t;
        }
        // And it waits only for a reason.
        if (out.waiting) {
            ASSERT_TRUE(atPoint);
            ASSERT_TRUE(planned < out.coarseIndex + 1 || arrived < out.coarseIndex);
        }
        if (out.waitEnded) ++waitsSeen;
        ASSERT_LT(t, 5000.0);
    }
    EXPECT_GT(waitsSeen, 50);  // the arrival lag alone makes nearly every point wait
    EXPECT_EQ(out.waitCount, waitsSeen + (out.waiting ? 1 : 0));
    EXPECT_LE(out.longestWaitS, out.totalWaitS);
}

TEST_F(JudgeAndWaitTest, EndOfThePathWaitsForTheWinchesThenFinishes) {
    const ViaPointPlan plan = shortLine();
    JudgeAndWait judge(plan);
    SyncOutput out;
    for (int n = 0; n < 11 * 330; ++n) judge.update({kTrackerPeriodS, 10, 9}, out);
    EXPECT_EQ(out.status, SyncStatus::Waiting);
    EXPECT_EQ(out.waitCause, WaitCause::WinchesNotArrived);
    EXPECT_EQ(out.fineIndex, plan.lastFineIndex());
    EXPECT_EQ(out.desiredFeed.positionM, plan.coarse(10).feed.positionM);
    EXPECT_EQ(judge.update({kTrackerPeriodS, 10, 10}, out), SyncStatus::Finished);
    EXPECT_TRUE(out.waitEnded);
    EXPECT_EQ(out.waitCount, 1);
    EXPECT_EQ(judge.update({kTrackerPeriodS, 10, 10}, out), SyncStatus::Finished);
    EXPECT_FALSE(out.waitEnded);
    EXPECT_EQ(out.fineIndex, plan.lastFineIndex());
    EXPECT_DOUBLE_EQ(out.pathFraction, 1.0);
    EXPECT_NEAR((out.desiredFeed.positionM - Vec3(0.05, 0.0, 13.98)).norm(), 0.0, 1e-12);
}

TEST_F(JudgeAndWaitTest, RefusesInvalidInputWithoutChangingState) {
    const ViaPointPlan plan = shortLine();
    JudgeAndWait judge(plan);
    SyncOutput out;
    judge.update(ahead(plan, 0.1234), out);
    const double progress = out.fineProgress;
    EXPECT_EQ(judge.update(ahead(plan, std::nan("")), out), SyncStatus::InvalidInput);
    EXPECT_EQ(judge.update(ahead(plan, -0.01), out), SyncStatus::InvalidInput);
    EXPECT_EQ(out.fineProgress, progress);
    EXPECT_NEAR(out.elapsedS, 0.1234, 1e-15);
    judge.reset();
    judge.update(ahead(plan, 0.0), out);
    EXPECT_EQ(out.fineProgress, 0.0);
}

TEST_F(JudgeAndWaitTest, TheFeedStartsAndStopsOnTheSmoothTimeLaw) {
    // The product's timing: a 2 s S-curve at each end of the 10 s line.
    const ViaPointPlan plan = shortLine(ViaPointConfig{});
    ASSERT_EQ(plan.via().rampS, 2.0);
    JudgeAndWait judge(plan);
    SyncOutput out;
    const double fineSpacing = fineSpacingM(plan);
    const double nominalSpeed = plan.via().speedMPerS;
    // The largest change of speed per cycle the S-curve allows: 1.5 v / ramp per second.
    const double maxSpeedChange = 1.5 * nominalSpeed / plan.via().rampS * kTrackerPeriodS;
    double previousProgress = 0.0;
    double previousSpeed = 0.0;
    double topSpeed = 0.0;
    int cycles = 0;
    while (judge.update(ahead(plan), out) != SyncStatus::Finished) {
        const double speed = (out.fineProgress - previousProgress) * fineSpacing / kTrackerPeriodS;
        ASSERT_LE(std::abs(speed - previousSpeed), maxSpeedChange * 1.001 + 1e-12) << cycles;
        ASSERT_NEAR(speed, nominalSpeed * out.feedRate, maxSpeedChange) << cycles;
        topSpeed = std::max(topSpeed, speed);
        previousSpeed = speed;
        previousProgress = out.fineProgress;
        ASSERT_LT(++cycles, 100'000);
    }
    EXPECT_NEAR(topSpeed, nominalSpeed, 1e-9);
    EXPECT_LT(previousSpeed, 0.01 * nominalSpeed);  // it arrives at rest
    EXPECT_EQ(out.feedRate, 0.0);
    EXPECT_EQ(out.waitCount, 0);
    // The whole line takes its nominal 10 s plus one ramp duration of motion.
    EXPECT_NEAR(plan.motionDurationS(), 12.0, 1e-12);
    EXPECT_NEAR(out.elapsedS, plan.motionDurationS(), kTrackerPeriodS);
    EXPECT_NEAR(out.motionS, plan.motionDurationS(), 1e-9);
}

TEST_F(JudgeAndWaitTest, AfterAWaitTheFeedSetsOffOnASmoothStart) {
    // N_1 is not planned in time: the feed stops there, in the middle of a 4 s start ramp
    // (which spans the first two steps; the stop is abrupt, as in the paper), its clock held
    // through the wait. On release it sets off again from rest on a new S-curve instead of at
    // the speed it had, and the path stays continuous.
    ViaPointConfig via;
    via.rampS = 4.0;
    const ViaPointPlan plan = shortLine(via);
    const double atN1S = plan.motionTimeAt(plan.fineIndexOfCoarse(1));
    ASSERT_GT(plan.timeLaw().rateAt(atN1S), 0.4);  // the speed it stops from
    JudgeAndWait judge(plan);
    SyncOutput out;
    const double v = plan.via().speedMPerS;
    const double maxSpeedChange = 1.5 * v / via.rampS * kTrackerPeriodS;
    FeedTarget previous = plan.desiredFeedAt(0.0);
    double maxStepM = 0.0;
    double previousProgress = 0.0;
    double previousSpeed = 0.0;
    double largestChangeAfter = 0.0;
    double firstSpeedAfter = -1.0;
    bool released = false;
    int cycles = 0;
    while (judge.update(
               {kTrackerPeriodS, cycles < 330 * 4 ? 1 : plan.stepCount(), plan.stepCount()}, out) !=
           SyncStatus::Finished) {
        maxStepM = std::max(maxStepM, (out.desiredFeed.positionM - previous.positionM).norm());
        previous = out.desiredFeed;
        const double speed =
            (out.fineProgress - previousProgress) * fineSpacingM(plan) / kTrackerPeriodS;
        if (cycles == 330 * 4 - 1) {
            ASSERT_EQ(out.status, SyncStatus::Waiting);
            EXPECT_EQ(out.fineIndex, plan.fineIndexOfCoarse(1));
            EXPECT_EQ(out.feedRate, 0.0);
            EXPECT_NEAR(out.motionS, atN1S, 1e-12);  // the clock held, whatever the wait
        }
        if (released) {
            if (firstSpeedAfter < 0.0 && speed > 0.0) firstSpeedAfter = speed;
            if (firstSpeedAfter >= 0.0)
                largestChangeAfter = std::max(largestChangeAfter, std::abs(speed - previousSpeed));
        }
        if (out.waitEnded) released = true;
        previousProgress = out.fineProgress;
        previousSpeed = speed;
        ASSERT_LT(++cycles, 100'000);
    }
    EXPECT_EQ(out.waitCount, 1);
    EXPECT_NEAR(out.elapsedS, out.motionS + out.totalWaitS, 1e-9);
    // From rest, and never faster a change of speed than the S-curve's.
    EXPECT_LT(firstSpeedAfter, 0.01 * v);
    EXPECT_LE(largestChangeAfter, maxSpeedChange * 1.001 + 1e-12);
    // From N_1 on, the law is a whole new smooth start and stop over the rest of the path.
    const FeedTimeLaw rest(plan.nominalDurationS() - plan.nominalTimeAt(plan.fineIndexOfCoarse(1)),
                           via.rampS);
    EXPECT_NEAR(out.motionS, atN1S + rest.motionDurationS(), 1e-9);
    EXPECT_GT(out.motionS, plan.motionDurationS() + 1.0);  // the restart's cost
    // The desired feed never jumps: no cycle moves it further than the nominal speed would.
    EXPECT_LE(maxStepM, v * kTrackerPeriodS * (1.0 + 1e-9));
}

TEST_F(JudgeAndWaitTest, UpdateDoesNotAllocate) {
    const ViaPointPlan plan = paperArc();
    JudgeAndWait judge(plan);
    SyncOutput out;
    const long before = gAllocations;
    for (int n = 0; n < 100'000; ++n) {
        const int planned = (n / 500) % 3 == 0 ? 1 + n / 2000 : plan.stepCount();  // some waits
        judge.update({kTrackerPeriodS, planned, plan.stepCount()}, out);
    }
    EXPECT_EQ(gAllocations, before);
    EXPECT_GT(out.waitCount, 0);
}

}  // namespace
}  // namespace m3
