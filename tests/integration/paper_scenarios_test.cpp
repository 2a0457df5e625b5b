// The paper's experiments reproduced headless (issue 4's acceptance): the arc with the plant's
// default parameter errors and 1.2 m/s wind, the line with and without preadjustment, and the
// arc's synchronisation under random planning delays.
#include <gtest/gtest.h>

#include <chrono>

#include "tests/integration/SessionFixture.hpp"

namespace m3 {
namespace {

using test::runScenario;
using test::worstAxis;

TEST(PaperScenarios, ArcFeedHoldsMillimetresWhileTheCabinErrsByCentimetres) {
    for (std::uint64_t seed : {1u, 2u}) {
        app::ScenarioOptions options;
        options.scenario = app::Scenario::PaperArc;
        options.seed = seed;
        const app::RunSummary r = runScenario(options);
        ASSERT_TRUE(r.completed) << "seed " << seed << ": " << r.finalState;
        // The plant is as flexible and as mis-modelled as the paper's machine...
        EXPECT_GE(std::max(r.cabinErrorMm[0].peak, r.cabinErrorMm[1].peak), 10.0) << seed;
        for (int a = 0; a < 3; ++a) {
            // ...while the feed stays within the paper's 3 mm and this goal.
            EXPECT_LE(r.feedErrorMm[a].peak, 2.0) << "seed " << seed << " axis " << a;
            EXPECT_LE(r.feedErrorMm[a].rms, 1.0) << "seed " << seed << " axis " << a;
        }
        EXPECT_LE(r.feedOrientationErrorArcmin.rms, 2.0) << seed;
        EXPECT_GE(r.cabinReductionPercent, 94.0) << seed;
        EXPECT_LE(r.maxFeedStepMm, 0.1) << seed;
    }
}

TEST(PaperScenarios, LinePreadjustmentTamesTheInitialCoupling) {
    app::ScenarioOptions with;
    with.scenario = app::Scenario::PaperLine;
    app::ScenarioOptions without = with;
    without.preadjust = false;
    const app::RunSummary a = runScenario(with);
    const app::RunSummary b = runScenario(without);
    ASSERT_TRUE(a.completed) << a.finalState;
    ASSERT_TRUE(b.completed) << b.finalState;
    // The initial error is the paper's, L X1 - L X0 = (10.81, 1.753, -0.22) mm, to within what
    // the cabin moves between the measurement the path is built from and the start (0.1 mm).
    EXPECT_NEAR(1e3 * (a.preadjustTo[0] - a.preadjustFrom[0]), 10.81, 0.1);
    EXPECT_NEAR(1e3 * (a.preadjustTo[1] - a.preadjustFrom[1]), 1.753, 0.1);
    EXPECT_NEAR(1e3 * (a.preadjustTo[2] - a.preadjustFrom[2]), -0.22, 0.1);
    // Without it the cabin swings at least twice as much in the first 20 s and the feed errs more.
    EXPECT_GE(b.cabinPeakToPeakFirst20sMm, 2.0 * a.cabinPeakToPeakFirst20sMm);
    EXPECT_GT(worstAxis(b.feedErrorMm, true), worstAxis(a.feedErrorMm, true));
    EXPECT_LE(worstAxis(a.feedErrorMm, true), 2.0);
    // With it (and the smooth start), the feed errs no more in the initial phase than after,
    // to the tracker's noise (5 um) as below: the homing's longer rest moved this seed's start
    // by a second and its initial peak to 0.0686 mm against 0.0680 mm steady.
    EXPECT_LE(a.feedPeakInitialMm, a.feedPeakSteadyMm + 0.005);
}

TEST(PaperScenarios, TheInitialPhaseIsNoWorseThanTheSteadyOneForOtherMachinesToo) {
    // Other draws of the plant's errors and noise. A peak is resolved to about the tracker's
    // noise (5 um, 1 sigma), which is the margin allowed; the start-up kick of the paper's
    // abrupt start is 50 times that.
    for (std::uint64_t seed : {2u, 3u, 4u}) {
        app::ScenarioOptions options;
        options.scenario = app::Scenario::PaperLine;
        options.seed = seed;
        const app::RunSummary r = runScenario(options);
        ASSERT_TRUE(r.completed) << seed;
        EXPECT_LE(r.feedPeakInitialMm, r.feedPeakSteadyMm + 0.005) << "seed " << seed;
    }
}

TEST(PaperScenarios, ThePapersAbruptStartKicksTheCabin) {
    // Without the smooth start (the paper's start at full speed) the winches' and the
    // platform's velocity step rings the cabin's modes: the initial phase is the worst one.
    app::ScenarioOptions options;
    options.scenario = app::Scenario::PaperLine;
    options.rampS = 0.0;
    const app::RunSummary r = runScenario(options);
    ASSERT_TRUE(r.completed);
    EXPECT_GT(r.feedPeakInitialMm, 2.0 * r.feedPeakSteadyMm);
    EXPECT_LE(worstAxis(r.feedErrorMm, true), 2.0);  // still within the goal
}

TEST(PaperScenarios, RandomPlanningDelaysAreAbsorbedByJudgeAndWait) {
    app::ScenarioOptions options;
    options.scenario = app::Scenario::PaperLine;
    options.plannerDelayMinS = 0.0;
    options.plannerDelayMaxS = 2.0;
    const app::RunSummary r = runScenario(options);
    ASSERT_TRUE(r.completed) << r.finalState;
    EXPECT_GT(r.waitCount, 0);
    EXPECT_GT(r.waitTotalS, 0.0);
    EXPECT_LE(r.maxFeedStepMm, 0.1);  // the feed path stays continuous
    EXPECT_LE(worstAxis(r.feedErrorMm, true), 2.0);
    EXPECT_LE(r.feedOrientationErrorArcmin.rms, 2.0);
}

TEST(PaperScenarios, OuterLoopBeyondThePaperBringsTheCabinCloserToItsPlan) {
    app::ScenarioOptions open;
    open.scenario = app::Scenario::Hold;
    open.holdDurationS = 200.0;
    app::ScenarioOptions closed = open;
    closed.outerLoop = true;
    const app::RunSummary a = runScenario(open);
    const app::RunSummary b = runScenario(closed);
    ASSERT_TRUE(a.completed && b.completed);
    EXPECT_FALSE(a.outerLoop);
    EXPECT_TRUE(b.outerLoop);
    // The open-loop cabin keeps its centimetre error; the outer loop removes much of it...
    EXPECT_LT(worstAxis(b.cabinErrorMm, false), 0.7 * worstAxis(a.cabinErrorMm, false));
    // ...while the feed stays within the goal.
    EXPECT_LE(worstAxis(b.feedErrorMm, true), 2.0);
}

TEST(PaperScenarios, StationKeepingInWind) {
    app::ScenarioOptions options;
    options.scenario = app::Scenario::Hold;
    options.hasWind = true;
    options.windMPerS = 4.0;
    options.holdDurationS = 60.0;
    const app::RunSummary r = runScenario(options);
    ASSERT_TRUE(r.completed) << r.finalState;
    EXPECT_LE(worstAxis(r.feedErrorMm, true), 2.0);
    EXPECT_LE(r.feedOrientationErrorArcmin.rms, 2.0);
}

}  // namespace
}  // namespace m3

namespace m3 {
namespace {

TEST(RealTimeMode, LoopPeriodJitterAndOverrunsAreMeasured) {
    app::ScenarioOptions options;
    options.scenario = app::Scenario::Hold;
    options.holdDurationS = 2.0;
    options.preadjust = false;  // straight to tracking: about 3 s of wall time in all
    options.realTime = true;
    const auto wallStart = std::chrono::steady_clock::now();
    const app::RunSummary r = test::runScenario(options);
    const double wallS =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    ASSERT_TRUE(r.completed) << r.finalState;
    const double periodMs = 1e3 / 330.0;
    EXPECT_GT(r.loopTiming.cycles, 500);
    // Paced to the wall clock: the median period is the control period (the plant's 1 ms
    // step rounds 1/330 s to 3 ms), and the run took at least its simulated tracking time.
    EXPECT_NEAR(r.loopTiming.periodMsMedian, periodMs, 0.5);
    EXPECT_GE(wallS, 2.0);
    EXPECT_GE(r.loopTiming.jitterMsMax, r.loopTiming.jitterMsP99);
    EXPECT_GE(r.loopTiming.overruns, 0);
}

}  // namespace
}  // namespace m3
