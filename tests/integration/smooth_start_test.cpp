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
    int dryCyclesMoving = 0;  ///< cycles in [1.5 s, end - 1.5 s] with a moving channel dry
    int checkedCycles = 0;
};

LineRun runLine(double rampS) {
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
    std::vector<std::pair<double, bool>> dry;  // (tracking time, some moving channel dry)
    for (int n = 0; n < 400 * 330 && !controller.snapshot().pathFinished; ++n) {
        session.advanceWorldOnePeriod();
        // What the card holds when the cycle begins: dry, it has stopped the winch.
        devices::CableDrivesFeedback feedback;
        session.world().cableDrives().read(feedback);
        const bool wasMoving = controller.snapshot().sync.status == SyncStatus::Moving;
        controller.cycle();
        const ControllerSnapshot& s = controller.snapshot();
        if (s.state != SupervisorState::Tracking) continue;
        if (trackingStartS < 0.0) trackingStartS = s.timeS;
        const double t = s.timeS - trackingStartS;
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
    for (const auto& [t, isDry] : dry) {
        if (t < 1.5 || t > run.endS - 1.5) continue;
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
    // Through the 2 s ramp (the first step), orders every 20 ms, each a small step of speed.
    int inRamp = 0;
    double largestJump = 0.0;
    for (std::size_t k = 1; k < run.orders.size() && run.orders[k].trackingS < 2.0; ++k) {
        ++inRamp;
        for (int i = 0; i < kCableCount; ++i) {
            const double a = run.orders[k - 1].frequencyHz[static_cast<std::size_t>(i)];
            const double b = run.orders[k].frequencyHz[static_cast<std::size_t>(i)];
            if (a > 0.0 && b > 0.0) largestJump = std::max(largestJump, std::abs(b - a));
        }
    }
    EXPECT_GE(inRamp, 90);
    // The S-curve's speed changes at most 1.5 v / ramp per second: 3 % of v per 20 ms part.
    EXPECT_LT(largestJump, 0.05 * cruiseHz);
    // At cruise the paper's one order per coarse step (5 mm at 5 mm/s: 1 s).
    int atCruise = 0;
    for (const OrderSeen& o : run.orders)
        if (o.trackingS > 50.0 && o.trackingS <= 150.0) ++atCruise;
    EXPECT_NEAR(atCruise, 100, 1);
    // And it stops the same way: the last orders are slow again.
    EXPECT_LT(run.orders.back().topFrequencyHz, 0.05 * cruiseHz);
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

}  // namespace
}  // namespace m3
