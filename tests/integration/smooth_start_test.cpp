// The smooth start and stop on the whole stack (the paper's line on the simulated world): the
// winches' pulse rate follows the feed's S-curve in small steps rather than jumping to full
// speed, one order per step at cruise as in the paper, the card never runs dry while the feed
// moves, and the paper's abrupt start when asked for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/integration/SessionFixture.hpp"

namespace m3 {
namespace {

struct OrderSeen {
    double trackingS = 0.0;       ///< since the state went to tracking
    double topFrequencyHz = 0.0;  ///< of the channel with the most pulses
    int channel = 0;
    std::array<double, kCableCount> frequencyHz{};
};

struct LineRun {
    std::vector<OrderSeen> orders;
    double endS = 0.0;        ///< tracking time when the path finished
    int dryCyclesMoving = 0;  ///< cycles in [0.25 s, end - 0.5 s] with a moving channel dry
    int checkedCycles = 0;
    bool finished = false;
    /// Largest change of the compensation's cabin pose's per-cycle step at cruise (50 to
    /// 150 s), in the cycle that crosses a synchronised point and elsewhere.
    double cabinStepAtSyncM = 0.0;
    double cabinStepElsewhereM = 0.0;
    std::array<std::int64_t, kCableCount> finalEncoderCounts{};
};

/// An operator hold at `holdAtS` of tracking time, resumed `holdForS` later (none: holdAtS < 0).
LineRun runLine(double rampS, double holdAtS = -1.0, double holdForS = 0.5) {
    const Config config = loadConfig(test::defaultConfigPath());
    app::ScenarioOptions options;
    options.scenario = app::Scenario::PaperLine;
    options.rampS = rampS;
    app::SimSession session(config, sim::loadSimSettings(test::defaultConfigPath()), options);
    LineRun run;
    std::string reason;
    if (!session.bringUp(reason) || !session.loadScenarioPath(reason)) {
        ADD_FAILURE() << reason;
        return run;
    }
    if (!session.controller().command(OperatorCommand::Start).accepted) {
        ADD_FAILURE() << "start refused";
        return run;
    }
    Controller& controller = session.controller();
    double trackingStartS = -1.0;
    double heldAtS = -1.0;
    Vec3 previousCabin = Vec3::Zero();
    Vec3 previousCabinStep = Vec3::Zero();
    int previousCoarse = -1;
    std::vector<std::pair<double, bool>> dry;  // (tracking time, some moving channel dry)
    for (int n = 0; n < 400 * 330 && !controller.snapshot().pathFinished; ++n) {
        session.advanceWorldOnePeriod();
        // What the card holds when the cycle begins: dry, it has stopped the winch.
        devices::CableDrivesFeedback feedback;
        session.world().cableDrives().read(feedback);
        const bool wasMoving = controller.snapshot().sync.status == SyncStatus::Moving;
        controller.cycle();
        const ControllerSnapshot& s = controller.snapshot();
        if (heldAtS >= 0.0 && s.state == SupervisorState::Holding &&
            s.timeS >= heldAtS + holdForS) {
            if (!controller.command(OperatorCommand::Resume).accepted) ADD_FAILURE() << "resume";
            heldAtS = -2.0;  // once
        }
        if (s.state != SupervisorState::Tracking) continue;
        if (trackingStartS < 0.0) trackingStartS = s.timeS;
        const double t = s.timeS - trackingStartS;
        if (t > 50.0 && t < 150.0) {
            const Vec3 cabinStep = s.cabinEstimate.translation() - previousCabin;
            const double stepM = (cabinStep - previousCabinStep).norm();  // the change of speed
            const bool atSync = s.sync.coarseIndex != previousCoarse;
            double& worst = atSync ? run.cabinStepAtSyncM : run.cabinStepElsewhereM;
            worst = std::max(worst, stepM);
        }
        previousCabinStep = s.cabinEstimate.translation() - previousCabin;
        previousCabin = s.cabinEstimate.translation();
        previousCoarse = s.sync.coarseIndex;
        if (holdAtS >= 0.0 && heldAtS == -1.0 && t >= holdAtS) {
            if (!controller.command(OperatorCommand::Hold).accepted) ADD_FAILURE() << "hold";
            heldAtS = s.timeS;
        }
        if (s.winchesCommanded) {
            OrderSeen seen;
            seen.trackingS = t;
            int most = 0;
            for (int i = 0; i < kCableCount; ++i) {
                seen.frequencyHz[i] = s.winchOrder.channels[i].frequencyHz;
                if (std::abs(s.winchOrder.channels[i].pulses) >
                    std::abs(s.winchOrder.channels[most].pulses))
                    most = i;
            }
            seen.channel = most;
            seen.topFrequencyHz = seen.frequencyHz[most];
            run.orders.push_back(seen);
        }
        // The channel that moves most: its pulses must never run out between orders.
        const int channel = run.orders.empty() ? 0 : run.orders.back().channel;
        dry.emplace_back(
            t, wasMoving && feedback.pendingPulses[static_cast<std::size_t>(channel)] == 0);
        run.endS = t;
    }
    run.finished = controller.snapshot().pathFinished;
    devices::CableDrivesFeedback last;
    session.world().cableDrives().read(last);
    run.finalEncoderCounts = last.encoderCounts;
    for (const auto& [t, isDry] : dry) {
        // At the very ends of the ramps less than a pulse falls in an order's lead: there the
        // card idles between single pulses by nature.
        if (t < 0.25 || t > run.endS - 0.5) continue;
        ++run.checkedCycles;
        if (isDry) ++run.dryCyclesMoving;
    }
    return run;
}

double cruiseFrequency(const LineRun& run) {
    // The orders in the middle of the line, one per 5 mm step.
    for (const OrderSeen& o : run.orders)
        if (o.trackingS > 100.0) return o.topFrequencyHz;
    return 0.0;
}

TEST(SmoothStart, WinchOrdersFollowTheFeedsSCurveAndArePapersAtCruise) {
    const LineRun run = runLine(2.0);
    ASSERT_GT(run.orders.size(), 300u);
    const double cruiseHz = cruiseFrequency(run);
    ASSERT_GT(cruiseHz, 100.0);
    // The first order starts the winches at a crawl, not at full speed.
    EXPECT_LT(run.orders.front().topFrequencyHz, 0.05 * cruiseHz);
    // Through the 2 s ramps (the first and the last step), orders every 20 ms, each a small
    // step of speed: the S-curve's speed changes at most 1.5 v / ramp per second, 3 % of v per
    // 20 ms part.
    for (const auto& [from, to] : {std::pair{0.0, 2.0}, std::pair{run.endS - 2.0, run.endS}}) {
        int inRamp = 0;
        double largestJump = 0.0;
        for (std::size_t k = 1; k < run.orders.size(); ++k) {
            if (run.orders[k].trackingS < from || run.orders[k - 1].trackingS > to) continue;
            ++inRamp;
            for (int i = 0; i < kCableCount; ++i) {
                const double a = run.orders[k - 1].frequencyHz[static_cast<std::size_t>(i)];
                const double b = run.orders[k].frequencyHz[static_cast<std::size_t>(i)];
                if (a > 0.0 && b > 0.0) largestJump = std::max(largestJump, std::abs(b - a));
            }
        }
        EXPECT_GE(inRamp, 90) << "ramp from " << from;
        EXPECT_LT(largestJump, 0.05 * cruiseHz) << "ramp from " << from;
    }
    // At cruise the paper's one order per coarse step (5 mm at 5 mm/s: 1 s).
    int atCruise = 0;
    for (const OrderSeen& o : run.orders)
        if (o.trackingS > 50.0 && o.trackingS <= 150.0) ++atCruise;
    EXPECT_NEAR(atCruise, 100, 1);
    // And it stops the same way: the last orders are slow again.
    EXPECT_LT(run.orders.back().topFrequencyHz, 0.05 * cruiseHz);
    // The cabin pose the compensation works from changes its per-cycle step by less than
    // 0.1 um, at the synchronised points (where one step's plan hands over to the next) and
    // between them: nothing quantised (encoder counts) or discontinuous reaches the legs.
    EXPECT_LT(run.cabinStepAtSyncM, 1e-7);
    EXPECT_LT(run.cabinStepElsewhereM, 1e-7);
    // The line's 300 s plus the 2 s the two ramps cost.
    EXPECT_NEAR(run.endS, 302.0, 0.1);
    // Every order reached the card before the previous one ran out.
    ASSERT_GT(run.checkedCycles, 290 * 330);
    EXPECT_EQ(run.dryCyclesMoving, 0);
}

TEST(SmoothStart, ThePapersAbruptStartWhenAskedFor) {
    const LineRun run = runLine(0.0);
    ASSERT_GT(run.orders.size(), 200u);
    const double cruiseHz = cruiseFrequency(run);
    EXPECT_NEAR(run.orders.front().topFrequencyHz, cruiseHz, 0.02 * cruiseHz);
    EXPECT_NEAR(run.endS, 300.0, 0.1);
}

TEST(SmoothStart, AnOperatorHoldMidStepLosesNoCable) {
    // A hold stops the winches where they are and the card discards what it held; those pulses
    // are owed to the plan and go out again on resume. At cruise in the middle of a step, and
    // inside the start ramp, the run still ends with every winch where the undisturbed run
    // ends (within the pulses the card emits between the last read and the stop). The feed and
    // the winches set off again on a smooth start.
    const LineRun reference = runLine(2.0);
    ASSERT_TRUE(reference.finished);
    for (double holdAtS : {100.05, 100.5, 1.3}) {
        const LineRun held = runLine(2.0, holdAtS);
        ASSERT_TRUE(held.finished) << "hold at " << holdAtS;
        for (int i = 0; i < kCableCount; ++i)
            EXPECT_NEAR(
                static_cast<double>(held.finalEncoderCounts[static_cast<std::size_t>(i)]),
                static_cast<double>(reference.finalEncoderCounts[static_cast<std::size_t>(i)]), 2.0)
                << "hold at " << holdAtS << ", winch " << i + 1;
        if (holdAtS > 50.0) {
            // At cruise: the hold's 0.5 s and the half ramp a smooth start from rest costs.
            EXPECT_NEAR(held.endS, reference.endS + 0.5 + 1.0, 0.1) << holdAtS;
            // The winches set off again slowly, not at the speed they had.
            const double cruiseHz = cruiseFrequency(reference);
            for (const OrderSeen& o : held.orders) {
                if (o.trackingS < holdAtS + 0.5) continue;
                EXPECT_LT(o.topFrequencyHz, 0.1 * cruiseHz) << holdAtS;
                break;
            }
        } else {
            EXPECT_GT(held.endS, reference.endS + 0.5) << holdAtS;
            EXPECT_LT(held.endS, reference.endS + 1.6) << holdAtS;
        }
    }
}

}  // namespace
}  // namespace m3
