#pragma once
// A PlotFrame as the store's flat channels, and the channels' machine-readable names with their
// units as the project writes them (`tension_1_N`; the CSV header: never translated, scripts
// read it).
#include <array>
#include <cstddef>
#include <string_view>

#include "ui/plots/PlotFrame.hpp"

namespace m3::ui {

namespace channel {
inline constexpr std::size_t kCabinErrorX = 0;  // .. +2: X, Y, Z
inline constexpr std::size_t kFeedErrorX = 3;   // .. +2
inline constexpr std::size_t kOrientationError = 6;
inline constexpr std::size_t kTension1 = 7;     // .. +5: cables 1-6
inline constexpr std::size_t kLegStroke1 = 13;  // .. +5: legs 1-6
inline constexpr std::size_t kTheta = 19;
inline constexpr std::size_t kPlannerTime = 20;
inline constexpr std::size_t kCount = 21;
}  // namespace channel

inline std::array<float, channel::kCount> channelValues(const PlotFrame& frame) {
    std::array<float, channel::kCount> values{};
    for (std::size_t i = 0; i < 3; ++i) {
        values[channel::kCabinErrorX + i] = frame.cabinErrorMm[i];
        values[channel::kFeedErrorX + i] = frame.feedErrorMm[i];
    }
    values[channel::kOrientationError] = frame.orientationErrorArcmin;
    for (std::size_t i = 0; i < 6; ++i) {
        values[channel::kTension1 + i] = frame.tensionsN[i];
        values[channel::kLegStroke1 + i] = frame.legStrokesM[i];
    }
    values[channel::kTheta] = frame.thetaDeg;
    values[channel::kPlannerTime] = frame.plannerMs;
    return values;
}

/// The CSV's column names, units in the names: the time first, then every channel in order.
inline constexpr std::array<std::string_view, channel::kCount + 1> kCsvColumns{
    "time_s",          "cabin_error_x_mm", "cabin_error_y_mm", "cabin_error_z_mm",
    "feed_error_x_mm", "feed_error_y_mm",  "feed_error_z_mm",  "orientation_error_arcmin",
    "tension_1_N",     "tension_2_N",      "tension_3_N",      "tension_4_N",
    "tension_5_N",     "tension_6_N",      "leg_stroke_1_m",   "leg_stroke_2_m",
    "leg_stroke_3_m",  "leg_stroke_4_m",   "leg_stroke_5_m",   "leg_stroke_6_m",
    "theta_deg",       "planner_ms",
};

}  // namespace m3::ui
