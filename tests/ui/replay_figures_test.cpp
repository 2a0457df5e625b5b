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
    for (const ReplayFigure& f : computeReplayFigures(s)) {
        const bool preadjustment = f.key.rfind("preadjustment.", 0) == 0;
        if (f.key.find("error") != std::string::npos && !preadjustment) {
            EXPECT_FALSE(f.value.has_value()) << f.key;
            // A window without cycles, not something the record lacks.
            if (f.key.find("paper") == std::string::npos) {
                EXPECT_TRUE(f.unavailableReason.empty()) << f.key;
            }
        }
        if (f.key.rfind("cabin_vibration_mm", 0) == 0 || f.key == "feed_peak_initial_mm" ||
            f.key == "feed_peak_steady_mm") {
            EXPECT_FALSE(f.value.has_value()) << f.key;
        }
        // Without the change to tracking the preadjustment runs on to 40 s: its own window
        // has values (cabin x peak: the 200 mm at 30 s).
        if (f.key == "preadjustment.cabin_error_mm.x.peak") {
            EXPECT_NEAR(f.value.value_or(NAN), 200.0, 1e-9);
        }
    }
}

TEST(ReplayFigures, TheReductionPerAxisAndItsWorst) {
    const auto figures = computeReplayFigures(madeUpRecord());
    EXPECT_NEAR(valueOf(figures, "cabin_error_reduction_by_axis_percent.x"),
                100.0 * (1.0 - 1.5 / 200.0), 1e-9);
    EXPECT_NEAR(valueOf(figures, "cabin_error_reduction_by_axis_percent.y"), 50.0, 1e-9);
    EXPECT_NEAR(valueOf(figures, "cabin_error_reduction_by_axis_percent.z"), 10.0, 1e-9);
    EXPECT_NEAR(valueOf(figures, "cabin_error_reduction_by_axis_percent.worst"), 10.0, 1e-9);
}

TEST(ReplayFigures, ThePreadjustmentIsAWindowOfItsOwn) {
    const auto figures = computeReplayFigures(madeUpRecord());
    EXPECT_EQ(valueOf(figures, "preadjustment.samples"), 4.0);  // 10.0 ... 11.5 s
    EXPECT_NEAR(valueOf(figures, "preadjustment.cabin_error_mm.x.mean"), 100.0, 1e-9);
    EXPECT_NEAR(valueOf(figures, "preadjustment.cabin_error_mm.y.mean"), 1.0, 1e-9);
    EXPECT_NEAR(valueOf(figures, "preadjustment.feed_error_mm.z.peak"), 0.5, 1e-9);
    // The tracking's mean does not see the preadjustment's 100 mm.
    const int n = 56;
    EXPECT_NEAR(valueOf(figures, "cabin_error_mm.x.mean"), ((n - 1) * 2.0 + 200.0) / n, 1e-9);
}

TEST(ReplayFigures, TheCabinVibrationIsItsSpreadAboutTheMeanAndItsDominantFrequency) {
    // Tracking at 100 Hz for 200 s: cabin x = 30 mm offset + 5 mm/min drift + 1 mm at 3.5 Hz
    // + 0.3 mm at 0.7 Hz. The dominant frequency is the 3.5 Hz line, not the drift or DC.
    ReplaySeries s;
    s.phases = {{0.0, state(SupervisorState::Tracking), "tracking"}};
    const double rateHz = 100.0;
    double sq = 0.0;
    std::vector<double> x;
    for (int k = 0; k < 20000; ++k) {
        const double t = k / rateHz;
        s.errorTimeS.push_back(t);
        const double v = 0.030 + 0.005 / 60.0 * t + 0.001 * std::sin(2.0 * M_PI * 3.5 * t) +
                         0.0003 * std::sin(2.0 * M_PI * 0.7 * t);
        x.push_back(v);
        for (int a = 0; a < 3; ++a) {
            s.cabinErrorM[a].push_back(a == 0 ? v : 0.0);
            s.feedErrorM[a].push_back(0.0);
        }
        s.feedOrientationErrorRad.push_back(0.0);
    }
    double mean = 0.0;
    for (double v : x) mean += v / static_cast<double>(x.size());
    for (double v : x) sq += (v - mean) * (v - mean);
    const auto figures = computeReplayFigures(s);
    EXPECT_NEAR(valueOf(figures, "cabin_vibration_mm.x.rms"),
                1e3 * std::sqrt(sq / static_cast<double>(x.size())), 1e-9);
    // 16384-sample segments at 100 Hz: 0.0061 Hz bins; 3.5 Hz falls within half a bin.
    const double resolution = valueOf(figures, "cabin_vibration_mm.frequency_resolution_hz");
    EXPECT_NEAR(resolution, 100.0 / 16384.0, 1e-9);
    EXPECT_NEAR(valueOf(figures, "cabin_vibration_mm.segment_s"), 163.84, 1e-9);
    EXPECT_NEAR(valueOf(figures, "cabin_vibration_mm.x.dominant_hz"), 3.5, 0.5 * resolution);
    EXPECT_NEAR(valueOf(figures, "cabin_error_mm.x.mean"), 1e3 * mean, 1e-6);
    // A still axis has no line to find: no dominant frequency (its spectrum is zero).
    for (const ReplayFigure& f : figures)
        if (f.key == "cabin_vibration_mm.y.dominant_hz") {
            EXPECT_FALSE(f.value.has_value());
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
