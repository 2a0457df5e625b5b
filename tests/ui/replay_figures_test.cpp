// The replay's figure definitions on a made-up record where each definition matters: the
// window is the tracking (not the preadjustment), the reduction takes the horizontal axes
// only, the first 20 s include their last cycle, and counts and unavailable figures.
#include <gtest/gtest.h>

#include <cmath>

#include "core/runtime/Supervisor.hpp"
#include "ui/replay/ReplayFigures.hpp"

namespace m3::ui {
namespace {

int state(SupervisorState s) {
    return static_cast<int>(s);
}

/// Preadjusting from 10 s, tracking from 12 s, a row every 0.5 s to 39.5 s, homed at 40 s.
/// Tracking: cabin (2, 1, 10) mm, feed (0.5, 0.5, 0.5) mm, with a cabin x of 200 mm and a
/// feed x of 1.5 mm at 30 s (20 s after the start, the last cycle of the first 20 s) and a
/// feed z of 9 mm at 35 s. Preadjusting: cabin x 100 mm.
ReplaySeries madeUpRecord() {
    ReplaySeries s;
    s.phases = {{0.0, state(SupervisorState::Ready), "ready"},
                {10.0, state(SupervisorState::Preadjusting), "preadjusting"},
                {12.0, state(SupervisorState::Tracking), "tracking"},
                {40.0, state(SupervisorState::Homed), "homed"}};
    for (int k = 0; k < 60; ++k) {
        const double t = 10.0 + 0.5 * k;
        s.errorTimeS.push_back(t);
        std::array<double, 3> cabin{0.002, 0.001, 0.010};
        std::array<double, 3> feed{0.0005, 0.0005, 0.0005};
        if (t < 12.0) cabin[0] = 0.1;
        if (t == 30.0) {
            cabin[0] = 0.2;
            feed[0] = 0.0015;
        }
        if (t == 35.0) feed[2] = 0.009;
        for (int a = 0; a < 3; ++a) {
            s.cabinErrorM[a].push_back(cabin[a]);
            s.feedErrorM[a].push_back(feed[a]);
        }
        s.feedOrientationErrorRad.push_back(t == 20.0 ? 4.0e-4 : 1.0e-4);
    }
    s.planMs = {3.0, 1.0, 2.0, 10.0};
    s.waitDurationS = {0.25, 0.5};
    s.alarmTexts = {"one", "two", "three"};
    return s;
}

double valueOf(const std::vector<ReplayFigure>& figures, const std::string& key) {
    for (const ReplayFigure& f : figures)
        if (f.key == key) {
            EXPECT_TRUE(f.value.has_value()) << key;
            return f.value.value_or(NAN);
        }
    ADD_FAILURE() << "no figure " << key;
    return NAN;
}

TEST(ReplayFigures, TheErrorFiguresAreOverTheTrackingOnly) {
    const auto figures = computeReplayFigures(madeUpRecord());
    const int n = 56;  // 12.0 ... 39.5 s
    EXPECT_EQ(valueOf(figures, "samples"), n);
    EXPECT_NEAR(valueOf(figures, "cabin_error_mm.x.rms"),
                1e3 * std::sqrt(((n - 1) * 0.002 * 0.002 + 0.2 * 0.2) / n), 1e-9);
    EXPECT_NEAR(valueOf(figures, "cabin_error_mm.x.peak"), 200.0, 1e-9);
    EXPECT_NEAR(valueOf(figures, "cabin_error_mm.z.rms"), 10.0, 1e-9);
    EXPECT_NEAR(valueOf(figures, "feed_error_mm.z.peak"), 9.0, 1e-9);
    const double arcminPerRad = 180.0 / M_PI * 60.0;
    EXPECT_NEAR(valueOf(figures, "feed_orientation_error_arcmin.peak"), 4.0e-4 * arcminPerRad,
                1e-9);
    EXPECT_NEAR(valueOf(figures, "feed_orientation_error_arcmin.rms"),
                arcminPerRad * std::sqrt(((n - 1) * 1.0e-8 + 16.0e-8) / n), 1e-9);
    const ReplayFigure& samples = figures.front();
    EXPECT_EQ(samples.windowFromS, 12.0);
    EXPECT_EQ(samples.windowToS, 39.5);
}

TEST(ReplayFigures, TheReductionIsTheWorseHorizontalAxis) {
    const auto figures = computeReplayFigures(madeUpRecord());
    // x: 1 - 1.5 / 200; y: 1 - 0.5 / 1 (the worse); z (1 - 9 / 10) does not count.
    EXPECT_NEAR(valueOf(figures, "cabin_error_reduction_percent"), 50.0, 1e-9);
}

TEST(ReplayFigures, TheFirst20sIncludeTheirLastCycle) {
    const auto figures = computeReplayFigures(madeUpRecord());
    // From the start (10 s, preadjusting) to 30 s inclusive: cabin x from 2 mm to 200 mm.
    EXPECT_NEAR(valueOf(figures, "cabin_peak_to_peak_first_20s_mm"), 198.0, 1e-9);
    EXPECT_NEAR(valueOf(figures, "feed_peak_initial_mm"), 1.5, 1e-9);
    EXPECT_NEAR(valueOf(figures, "feed_peak_steady_mm"), 9.0, 1e-9);
}

TEST(ReplayFigures, PlannerWaitsAndAlarmsAsTheSummaryCountsThem) {
    const auto figures = computeReplayFigures(madeUpRecord());
    EXPECT_EQ(valueOf(figures, "planner_ms.median"), 2.0);  // k = floor(0.5 * 3) = 1
    EXPECT_EQ(valueOf(figures, "planner_ms.max"), 10.0);
    EXPECT_EQ(valueOf(figures, "waits.count"), 2.0);
    EXPECT_EQ(valueOf(figures, "waits.total_s"), 0.75);
    EXPECT_EQ(valueOf(figures, "alarms"), 3.0);
}

TEST(ReplayFigures, WhatTheRecordLacksIsUnavailableNeverZero) {
    for (const ReplayFigure& f : computeReplayFigures(madeUpRecord()))
        if (f.key == "max_feed_step_mm" || f.key.rfind("loop_us.", 0) == 0 ||
            f.key.rfind("tracker_deviation", 0) == 0) {
            EXPECT_FALSE(f.value.has_value()) << f.key;
            EXPECT_FALSE(f.unavailableReason.empty()) << f.key;
        }
}

TEST(ReplayFigures, NoTrackingLeavesTheErrorFiguresWithoutValue) {
    ReplaySeries s = madeUpRecord();
    s.phases.erase(s.phases.begin() + 2);  // never tracked
    for (const ReplayFigure& f : computeReplayFigures(s))
        if (f.key.find("error") != std::string::npos) {
            EXPECT_FALSE(f.value.has_value()) << f.key;
        }
}

TEST(ReplayFigures, PhaseAtTakesAChangeFromItsOwnInstant) {
    const ReplaySeries s = madeUpRecord();
    EXPECT_EQ(phaseAt(s.phases, -1.0), -1);
    EXPECT_EQ(phaseAt(s.phases, 11.999), state(SupervisorState::Preadjusting));
    EXPECT_EQ(phaseAt(s.phases, 12.0), state(SupervisorState::Tracking));
    EXPECT_EQ(phaseAt(s.phases, 99.0), state(SupervisorState::Homed));
}

}  // namespace
}  // namespace m3::ui
