#pragma once
// A recorded run's figures, recomputed from its record with the definitions the simulated
// session uses for summary.json (app/session/SimSession.cpp, summarise() and collect()): the
// same cycles (the supervisor tracking), the same rms and peak, the same reduction, the same
// first 20 s, the same vibration spectrum (core/records/FigureStatistics). Figures the record
// cannot give are present, without a value, with the reason; figures whose window holds no
// cycle are present without a value and without a reason (summary.json's null).
#include <optional>
#include <string>
#include <vector>

#include "ui/replay/ReplaySeries.hpp"

namespace m3::ui {

/// Which part of the run a figure is taken over.
enum class FigureWindow {
    Tracking,          ///< every cycle the supervisor was tracking
    Preadjusting,      ///< every cycle of the preadjustment
    TrackingFirst20s,  ///< tracking cycles within 20 s of the start (preadjustment on)
    TrackingAfter20s,  ///< tracking cycles later than that
    First20s,          ///< every cycle within 20 s of the start, preadjustment included
    WholeRun,          ///< the whole record
    RealTimeLoop,      ///< the control loop's timed cycles (real-time runs)
};

struct ReplayFigure {
    std::string key;              ///< its place in summary.json, e.g. "cabin_error_mm.x.rms"
    std::string unit;             ///< "mm", "arcmin", "%", "s", "ms", "" for counts
    std::optional<double> value;  ///< empty: the record does not hold what it needs
    bool isCount = false;
    FigureWindow window = FigureWindow::Tracking;
    double windowFromS = 0.0;  ///< controller time the window starts (NaN: no such cycle)
    double windowToS = 0.0;
    std::string unavailableReason;  ///< why there is no value (English, for the log)
};

/// The summary's start: the first cycle that preadjusted, tracked or held.
constexpr double kInitialPhaseS = 20.0;

std::vector<ReplayFigure> computeReplayFigures(const ReplaySeries& series);

/// The supervisor's state at `timeS` from the phase changes (a change at t holds from t on);
/// -1 before the first.
int phaseAt(const std::vector<ReplayPhaseChange>& phases, double timeS);

}  // namespace m3::ui
