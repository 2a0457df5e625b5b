#include "ui/replay/ReplayFigures.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry/Pose.hpp"
#include "core/runtime/Supervisor.hpp"

namespace m3::ui {
namespace {

constexpr const char* kAxisNames[3] = {"x", "y", "z"};

// SimSession's percentile: the k-th element with k = floor(p (n - 1)), 0 for none.
double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    const auto k =
        static_cast<std::size_t>(std::clamp(p, 0.0, 1.0) * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
    return v[k];
}

bool isStarted(int state) {
    return state == static_cast<int>(SupervisorState::Preadjusting) ||
           state == static_cast<int>(SupervisorState::Tracking) ||
           state == static_cast<int>(SupervisorState::Holding);
}

struct Window {
    double fromS = NAN;
    double toS = NAN;
    void add(double t) {
        if (std::isnan(fromS)) fromS = t;
        toS = t;
    }
};

ReplayFigure figure(std::string key, std::string unit, std::optional<double> value,
                    FigureWindow window, const Window& span) {
    ReplayFigure f;
    f.key = std::move(key);
    f.unit = std::move(unit);
    f.value = value;
    f.window = window;
    f.windowFromS = span.fromS;
    f.windowToS = span.toS;
    return f;
}

ReplayFigure unavailable(std::string key, std::string unit, std::string reason) {
    ReplayFigure f;
    f.key = std::move(key);
    f.unit = std::move(unit);
    f.window = FigureWindow::WholeRun;
    f.windowFromS = NAN;
    f.windowToS = NAN;
    f.unavailableReason = std::move(reason);
    return f;
}

}  // namespace

int phaseAt(const std::vector<ReplayPhaseChange>& phases, double timeS) {
    const auto after = std::upper_bound(
        phases.begin(), phases.end(), timeS,
        [](double t, const ReplayPhaseChange& change) { return t < change.timeS; });
    return after == phases.begin() ? -1 : std::prev(after)->state;
}

std::vector<ReplayFigure> computeReplayFigures(const ReplaySeries& s) {
    // Accumulated as SimSession::collect() does, cycle by cycle in record order, so that the
    // sums, and so the figures, come out bit for bit the same.
    std::array<double, 3> cabinSq{}, feedSq{}, cabinPeak{}, feedPeak{};
    std::array<double, 3> cabinMin20{}, cabinMax20{};
    bool have20 = false;
    double orientationSq = 0.0, orientationPeak = 0.0;
    double feedPeakInitial = 0.0, feedPeakSteady = 0.0;
    std::int64_t samples = 0;
    double startS = -1.0;
    Window tracking, trackingFirst20, trackingAfter20, first20;

    const std::size_t rows = s.errorTimeS.size();
    const int trackingState = static_cast<int>(SupervisorState::Tracking);
    for (std::size_t i = 0; i < rows; ++i) {
        const double now = s.errorTimeS[i];
        const int state = phaseAt(s.phases, now);
        if (!isStarted(state)) continue;
        if (startS < 0.0) startS = now;
        const double sinceStart = now - startS;
        if (sinceStart <= kInitialPhaseS) {
            for (int a = 0; a < 3; ++a) {
                const double e = s.cabinErrorM[a][i];
                cabinMin20[a] = have20 ? std::min(cabinMin20[a], e) : e;
                cabinMax20[a] = have20 ? std::max(cabinMax20[a], e) : e;
            }
            have20 = true;
            first20.add(now);
        }
        if (state != trackingState) continue;
        ++samples;
        tracking.add(now);
        double worstFeed = 0.0;
        for (int a = 0; a < 3; ++a) {
            const double c = s.cabinErrorM[a][i];
            const double f = s.feedErrorM[a][i];
            cabinSq[a] += c * c;
            feedSq[a] += f * f;
            cabinPeak[a] = std::max(cabinPeak[a], std::abs(c));
            feedPeak[a] = std::max(feedPeak[a], std::abs(f));
            worstFeed = std::max(worstFeed, std::abs(f));
        }
        const double o = s.feedOrientationErrorRad[i];
        orientationSq += o * o;
        orientationPeak = std::max(orientationPeak, o);
        if (sinceStart <= kInitialPhaseS) {
            feedPeakInitial = std::max(feedPeakInitial, worstFeed);
            trackingFirst20.add(now);
        } else {
            feedPeakSteady = std::max(feedPeakSteady, worstFeed);
            trackingAfter20.add(now);
        }
    }

    std::vector<ReplayFigure> out;
    const FigureWindow track = FigureWindow::Tracking;
    out.push_back(figure("samples", "", static_cast<double>(samples), track, tracking));
    out.back().isCount = true;
    // summary.json leaves the error figures null when no cycle tracked: so does the replay.
    const auto errorFigure = [&](double v) {
        return samples > 0 ? std::optional<double>(v) : std::nullopt;
    };
    const double n = static_cast<double>(std::max<std::int64_t>(1, samples));
    for (const auto& [name, sq, peak] : {std::tuple{"cabin_error_mm", &cabinSq, &cabinPeak},
                                         std::tuple{"feed_error_mm", &feedSq, &feedPeak}})
        for (int a = 0; a < 3; ++a) {
            const std::string axis = std::string(name) + "." + kAxisNames[a];
            out.push_back(figure(axis + ".rms", "mm", errorFigure(1e3 * std::sqrt((*sq)[a] / n)),
                                 track, tracking));
            out.push_back(
                figure(axis + ".peak", "mm", errorFigure(1e3 * (*peak)[a]), track, tracking));
        }
    const double arcmin = radToDeg(1.0) * 60.0;
    out.push_back(figure("feed_orientation_error_arcmin.rms", "arcmin",
                         errorFigure(arcmin * std::sqrt(orientationSq / n)), track, tracking));
    out.push_back(figure("feed_orientation_error_arcmin.peak", "arcmin",
                         errorFigure(arcmin * orientationPeak), track, tracking));
    // 1 - feed peak / cabin peak, the worse of the horizontal axes (x, y), as summarise().
    double reduction = 100.0;
    for (int a = 0; a < 2; ++a)
        if (cabinPeak[a] > 0.0)
            reduction = std::min(reduction, 100.0 * (1.0 - feedPeak[a] / cabinPeak[a]));
    out.push_back(
        figure("cabin_error_reduction_percent", "%", errorFigure(reduction), track, tracking));

    double peakToPeak = 0.0;
    for (int a = 0; a < 3; ++a)
        peakToPeak = std::max(peakToPeak, 1e3 * (cabinMax20[a] - cabinMin20[a]));
    out.push_back(figure("cabin_peak_to_peak_first_20s_mm", "mm", peakToPeak,
                         FigureWindow::First20s, first20));
    out.push_back(figure("feed_peak_initial_mm", "mm", 1e3 * feedPeakInitial,
                         FigureWindow::TrackingFirst20s, trackingFirst20));
    out.push_back(figure("feed_peak_steady_mm", "mm", 1e3 * feedPeakSteady,
                         FigureWindow::TrackingAfter20s, trackingAfter20));

    Window whole;
    if (!s.errorTimeS.empty()) {
        whole.fromS = s.errorTimeS.front();
        whole.toS = s.errorTimeS.back();
    }
    out.push_back(figure("waits.count", "", static_cast<double>(s.waitDurationS.size()),
                         FigureWindow::WholeRun, whole));
    out.back().isCount = true;
    double waitTotalS = 0.0;
    for (double d : s.waitDurationS) waitTotalS += d;
    out.push_back(figure("waits.total_s", "s", waitTotalS, FigureWindow::WholeRun, whole));

    out.push_back(figure("planner_ms.median", "ms", percentile(s.planMs, 0.5),
                         FigureWindow::WholeRun, whole));
    out.push_back(
        figure("planner_ms.p99", "ms", percentile(s.planMs, 0.99), FigureWindow::WholeRun, whole));
    out.push_back(
        figure("planner_ms.max", "ms",
               s.planMs.empty() ? 0.0 : *std::max_element(s.planMs.begin(), s.planMs.end()),
               FigureWindow::WholeRun, whole));

    out.push_back(figure("alarms", "", static_cast<double>(s.alarmTexts.size()),
                         FigureWindow::WholeRun, whole));
    out.back().isCount = true;

    Window timed;
    out.push_back(figure("loop_timing.cycles", "", static_cast<double>(s.loopPeriodS.size()),
                         FigureWindow::RealTimeLoop, timed));
    out.back().isCount = true;
    out.push_back(figure("loop_timing.period_ms_median", "ms", 1e3 * percentile(s.loopPeriodS, 0.5),
                         FigureWindow::RealTimeLoop, timed));
    const auto overruns = std::count(s.loopOverrun.begin(), s.loopOverrun.end(), 1);
    out.push_back(figure("loop_timing.overruns", "", static_cast<double>(overruns),
                         FigureWindow::RealTimeLoop, timed));
    out.back().isCount = true;

    // What the record does not hold.
    const char* loopReason =
        "the controller's per-cycle compute time (loop_us) is not in the record";
    for (const char* k : {"loop_us.median", "loop_us.p99", "loop_us.max"})
        out.push_back(unavailable(k, "us", loopReason));
    out.push_back(
        unavailable("max_feed_step_mm", "mm", "the desired feed position is not in the record"));
    out.push_back(unavailable("tracker_deviation_max_mm", "mm",
                              "the tracker-against-encoder deviation is not in the record"));
    out.push_back(unavailable("tracker_deviation_change_max_mm", "mm",
                              "the tracker-against-encoder deviation is not in the record"));
    out.push_back(unavailable("loop_timing.jitter_ms_p99", "ms",
                              "the nominal control period is not in the record"));
    out.push_back(unavailable("loop_timing.jitter_ms_max", "ms",
                              "the nominal control period is not in the record"));
    return out;
}

}  // namespace m3::ui
