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
        // The plant is as flexible and as mis-modelled as the paper's machine: its cabin errs
        // by centimetres (measured peaks X / Y 10.6 / 21.7 mm on seed 1, 12.0 / 36.7 on 2)...
        EXPECT_GE(std::max(r.cabinErrorMm[0].peak, r.cabinErrorMm[1].peak), 15.0) << seed;
        for (int a = 0; a < 3; ++a) {
            // ...while the feed, in the paper's own measure, holds a tenth of a millimetre
            // (measured at most 0.13 mm; the paper: 3 mm)...
            EXPECT_LE(r.tracking.feedErrorPaperMm[a].peak, 0.2) << "seed " << seed << " axis " << a;
            // ...and in truth, with the plant's unknown Stewart joints and registrations,
            // under a millimetre (measured peaks at most 0.52 mm, RMS 0.40 mm).
            EXPECT_LE(r.feedErrorMm[a].peak, 0.8) << "seed " << seed << " axis " << a;
            EXPECT_LE(r.feedErrorMm[a].rms, 0.6) << "seed " << seed << " axis " << a;
        }
        // The joints' 0.1 mm tilt the platform by arcminutes (measured 5.4' and 9.4'): the
        // goal of 2' needs a kinematic calibration of the platform, which is not built.
        EXPECT_LE(r.feedOrientationErrorArcmin.rms, 12.0) << seed;
        EXPECT_GE(r.cabinReductionPercent, 96.0) << seed;  // measured 97.6 and 97.7 %
        // The desired feed's largest step between cycles: the path's 5 mm/s over one 3 ms
        // cycle, measured 0.0150 mm (the plant does not move it).
        EXPECT_LE(r.maxFeedStepMm, 0.0152) << seed;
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
    // Without it the cabin swings at least five times as much in the first 20 s (the paper's
    // Fig. 8; measured 9.5 times on this seed, 5.4-21.8 on seeds 1-6) and the feed errs more.
    EXPECT_GE(b.cabinPeakToPeakFirst20sMm, 5.0 * a.cabinPeakToPeakFirst20sMm);
    EXPECT_GT(worstAxis(b.feedErrorMm, true), 5.0 * worstAxis(a.feedErrorMm, true));
    EXPECT_LE(worstAxis(a.feedErrorMm, true), 0.8);  // measured 0.57 mm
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
    // platform's velocity step rings the cabin's modes. Against the smooth start on the same
    // machine (whose feed keeps the plant's standing offset of about 0.57 mm in Y in both):
    // measured 0.286 against 0.191 mm of cabin peak-to-peak in the first 20 s, and 0.258
    // against 0.102 mm of feed peak in X, the axis of the line's start.
    app::ScenarioOptions smooth;
    smooth.scenario = app::Scenario::PaperLine;
    app::ScenarioOptions abrupt = smooth;
    abrupt.rampS = 0.0;
    const app::RunSummary s = runScenario(smooth);
    const app::RunSummary r = runScenario(abrupt);
    ASSERT_TRUE(s.completed && r.completed);
    EXPECT_GT(r.cabinPeakToPeakFirst20sMm, 1.3 * s.cabinPeakToPeakFirst20sMm);
    EXPECT_GT(r.feedErrorMm[0].peak, 2.0 * s.feedErrorMm[0].peak);
    EXPECT_LE(worstAxis(r.feedErrorMm, true), 0.8);  // still within the goal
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
    // The feed path stays continuous through the pauses: no step above the path's own
    // 5 mm/s x 3 ms (measured 0.0150 mm with 7 pauses).
    EXPECT_LE(r.maxFeedStepMm, 0.0152);
    EXPECT_LE(worstAxis(r.feedErrorMm, true), 0.8);  // measured 0.57 mm without the pauses
    // The plant's Stewart joints tilt the platform (measured 5.0'; see the arc above).
    EXPECT_LE(r.feedOrientationErrorArcmin.rms, 7.0);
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
    // The plant's Stewart joints tilt the platform (measured 5.1'; see the arc above).
    EXPECT_LE(r.feedOrientationErrorArcmin.rms, 7.0);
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
    const double periodMs = 1e3 / r.sampleRateHz;  // 1/330 s on the plant's 1 ms step: 3 ms
    // Every started cycle is timed (measured: 666 of 666), and the hold's 2 s are 2 s of
    // cycles (666 at 3 ms).
    EXPECT_EQ(r.loopTiming.cycles, r.started.samples);
    EXPECT_NEAR(r.loopTiming.cycles, options.holdDurationS / (1e-3 * periodMs), 2.0);
    // Paced to the wall clock on an absolute schedule: the median period is the control
    // period (measured 3.0000 ms at load 15 on two cores), and the run took at least its
    // simulated tracking time.
    EXPECT_NEAR(r.loopTiming.periodMsMedian, periodMs, 0.05);
    EXPECT_GE(wallS, 2.0);
    // The overruns as defined (a period beyond 1.5 control periods): any overrun is a jitter
    // above half a period, and more overruns than the cycles above the 99th percentile put
    // the p99 jitter there too. (Their number depends on the machine's load: not bounded.)
    EXPECT_LE(r.loopTiming.overruns, r.loopTiming.cycles);
    if (r.loopTiming.overruns > 0) {
        EXPECT_GT(r.loopTiming.jitterMsMax, 0.5 * periodMs);
    }
    const int aboveP99 = r.loopTiming.cycles - 1 -
                         static_cast<int>(0.99 * static_cast<double>(r.loopTiming.cycles - 1));
    if (r.loopTiming.overruns > aboveP99) {
        EXPECT_GT(r.loopTiming.jitterMsP99, 0.5 * periodMs);
    }
}

}  // namespace
}  // namespace m3
