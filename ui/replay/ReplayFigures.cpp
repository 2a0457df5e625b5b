#include "ui/replay/ReplayFigures.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry/Pose.hpp"
#include "core/records/FigureStatistics.hpp"
#include "core/runtime/Supervisor.hpp"

namespace m3::ui {
namespace {

constexpr const char* kAxisNames[3] = {"x", "y", "z"};

bool isStarted(int state) {
    return state == static_cast<int>(SupervisorState::Preadjusting) ||
           state == static_cast<int>(SupervisorState::Tracking) ||
           state == static_cast<int>(SupervisorState::Holding);
}

struct Window {
    double fromS = NAN;
    double toS = NAN;
    std::int64_t samples = 0;
    void add(double t) {
        if (std::isnan(fromS)) fromS = t;
        toS = t;
        ++samples;
    }
};

// One window's error sums, as app/session/ErrorWindow accumulates them.
struct ErrorSums {
    std::array<double, 3> cabinSq{}, feedSq{}, cabinPeak{}, feedPeak{}, cabinSum{};
    std::array<double, 3> paperSq{}, paperPeak{};
    std::int64_t paperSamples = 0;
    double orientationSq = 0.0, orientationPeak = 0.0;
    void add(const ReplaySeries& s, std::size_t i) {
        // The paper's measure where the cycle had one (the session writes all three or none).
        if (i < s.feedErrorPaperM[0].size() && !std::isnan(s.feedErrorPaperM[0][i])) {
            ++paperSamples;
            for (int a = 0; a < 3; ++a) {
                const double p = s.feedErrorPaperM[a][i];
                paperSq[a] += p * p;
                paperPeak[a] = std::max(paperPeak[a], std::abs(p));
            }
        }
        for (int a = 0; a < 3; ++a) {
            const double c = s.cabinErrorM[a][i];
            const double f = s.feedErrorM[a][i];
            cabinSq[a] += c * c;
            feedSq[a] += f * f;
            cabinSum[a] += c;
            cabinPeak[a] = std::max(cabinPeak[a], std::abs(c));
            feedPeak[a] = std::max(feedPeak[a], std::abs(f));
        }
        const double o = s.feedOrientationErrorRad[i];
        orientationSq += o * o;
        orientationPeak = std::max(orientationPeak, o);
    }
};

std::optional<double> valueIf(bool have, double v) {
    return have ? std::optional<double>(v) : std::nullopt;
}

// The control rate: the median step between recorded error rows (every cycle on a full-rate
// record).
double recordedRateHz(const std::vector<double>& t) {
    std::vector<double> steps;
    for (std::size_t i = 1; i < t.size(); ++i) steps.push_back(t[i] - t[i - 1]);
    const std::optional<double> step = records::percentile(steps, 0.5);
    return step && *step > 0.0 ? 1.0 / *step : 0.0;
}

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
    ErrorSums track, pre;
    std::array<std::vector<double>, 3> cabinSeries;
    std::array<double, 3> cabinMin20{}, cabinMax20{};
    bool have20 = false;
    double feedPeakInitial = 0.0, feedPeakSteady = 0.0;
    double startS = -1.0;
    Window tracking, preadjusting, trackingFirst20, trackingAfter20, first20;

    const std::size_t rows = s.errorTimeS.size();
    const int trackingState = static_cast<int>(SupervisorState::Tracking);
    const int preadjustingState = static_cast<int>(SupervisorState::Preadjusting);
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
        if (state == preadjustingState) {
            preadjusting.add(now);
            pre.add(s, i);
        }
        if (state != trackingState) continue;
        tracking.add(now);
        track.add(s, i);
        double worstFeed = 0.0;
        for (int a = 0; a < 3; ++a) {
            cabinSeries[a].push_back(s.cabinErrorM[a][i]);
            worstFeed = std::max(worstFeed, std::abs(s.feedErrorM[a][i]));
        }
        if (sinceStart <= kInitialPhaseS) {
            feedPeakInitial = std::max(feedPeakInitial, worstFeed);
            trackingFirst20.add(now);
        } else {
            feedPeakSteady = std::max(feedPeakSteady, worstFeed);
            trackingAfter20.add(now);
        }
    }

    std::vector<ReplayFigure> out;
    const FigureWindow trackWindow = FigureWindow::Tracking;
    const double arcmin = radToDeg(1.0) * 60.0;
    // One window's error figures under `prefix` ("" for the tracking, "preadjustment.").
    const auto errorFigures = [&](const std::string& prefix, const ErrorSums& e, const Window& span,
                                  FigureWindow window) {
        out.push_back(
            figure(prefix + "samples", "", static_cast<double>(span.samples), window, span));
        out.back().isCount = true;
        // summary.json leaves the error figures null when no cycle tracked: so does the replay.
        const bool have = span.samples > 0;
        const double n = static_cast<double>(std::max<std::int64_t>(1, span.samples));
        for (const auto& [name, sq, peak] : {std::tuple{"cabin_error_mm", &e.cabinSq, &e.cabinPeak},
                                             std::tuple{"feed_error_mm", &e.feedSq, &e.feedPeak}})
            for (int a = 0; a < 3; ++a) {
                const std::string axis = prefix + name + "." + kAxisNames[a];
                out.push_back(figure(axis + ".rms", "mm",
                                     valueIf(have, 1e3 * std::sqrt((*sq)[a] / n)), window, span));
                out.push_back(
                    figure(axis + ".peak", "mm", valueIf(have, 1e3 * (*peak)[a]), window, span));
                if (sq == &e.cabinSq)
                    out.push_back(figure(axis + ".mean", "mm",
                                         valueIf(have, 1e3 * (e.cabinSum[a] / n)), window, span));
            }
        out.push_back(figure(prefix + "feed_orientation_error_arcmin.rms", "arcmin",
                             valueIf(have, arcmin * std::sqrt(e.orientationSq / n)), window, span));
        out.push_back(figure(prefix + "feed_orientation_error_arcmin.peak", "arcmin",
                             valueIf(have, arcmin * e.orientationPeak), window, span));
        // The paper's measure over the window's cycles that had one.
        const bool havePaper = e.paperSamples > 0;
        const double np = static_cast<double>(std::max<std::int64_t>(1, e.paperSamples));
        for (int a = 0; a < 3; ++a) {
            const std::string axis = prefix + "feed_error_paper_mm." + kAxisNames[a];
            out.push_back(figure(axis + ".rms", "mm",
                                 valueIf(havePaper, 1e3 * std::sqrt(e.paperSq[a] / np)), window,
                                 span));
            out.push_back(figure(axis + ".peak", "mm", valueIf(havePaper, 1e3 * e.paperPeak[a]),
                                 window, span));
        }
    };
    errorFigures("", track, tracking, trackWindow);
    const bool tracked = tracking.samples > 0;

    // 1 - feed peak / cabin peak per axis; the summary's scalar is the worse of X and Y.
    std::array<std::optional<double>, 3> reduction{};
    double horizontal = 100.0;
    std::optional<double> worst;
    for (int a = 0; a < 3; ++a)
        if (track.cabinPeak[a] > 0.0) {
            reduction[a] = 100.0 * (1.0 - track.feedPeak[a] / track.cabinPeak[a]);
            if (a < 2) horizontal = std::min(horizontal, *reduction[a]);
            worst = worst ? std::min(*worst, *reduction[a]) : *reduction[a];
        }
    out.push_back(figure("cabin_error_reduction_percent", "%",
                         valueIf(tracked && (reduction[0] || reduction[1]), horizontal),
                         trackWindow, tracking));
    for (int a = 0; a < 3; ++a)
        out.push_back(figure(std::string("cabin_error_reduction_by_axis_percent.") + kAxisNames[a],
                             "%", tracked ? reduction[a] : std::nullopt, trackWindow, tracking));
    out.push_back(figure("cabin_error_reduction_by_axis_percent.worst", "%",
                         tracked ? worst : std::nullopt, trackWindow, tracking));

    // The cabin error's vibration over the tracking.
    const double rateHz = recordedRateHz(s.errorTimeS);
    std::array<records::Vibration, 3> vibration{};
    for (int a = 0; a < 3; ++a) vibration[a] = records::vibrationOf(cabinSeries[a], rateHz);
    for (int a = 0; a < 3; ++a) {
        const std::string axis = std::string("cabin_vibration_mm.") + kAxisNames[a];
        out.push_back(figure(axis + ".rms", "mm", valueIf(tracked, 1e3 * vibration[a].rmsAboutMean),
                             trackWindow, tracking));
        out.push_back(
            figure(axis + ".dominant_hz", "Hz", vibration[a].dominantHz, trackWindow, tracking));
    }
    const bool spectrum = vibration[0].dominantHz.has_value();
    out.push_back(figure("cabin_vibration_mm.frequency_resolution_hz", "Hz",
                         valueIf(spectrum, vibration[0].resolutionHz), trackWindow, tracking));
    out.push_back(figure("cabin_vibration_mm.segment_s", "s",
                         valueIf(spectrum, vibration[0].segmentS), trackWindow, tracking));

    errorFigures("preadjustment.", pre, preadjusting, FigureWindow::Preadjusting);

    double peakToPeak = 0.0;
    for (int a = 0; a < 3; ++a)
        peakToPeak = std::max(peakToPeak, 1e3 * (cabinMax20[a] - cabinMin20[a]));
    out.push_back(figure("cabin_peak_to_peak_first_20s_mm", "mm", valueIf(have20, peakToPeak),
                         FigureWindow::First20s, first20));
    out.push_back(figure("feed_peak_initial_mm", "mm",
                         valueIf(trackingFirst20.samples > 0, 1e3 * feedPeakInitial),
                         FigureWindow::TrackingFirst20s, trackingFirst20));
    out.push_back(figure("feed_peak_steady_mm", "mm",
                         valueIf(trackingAfter20.samples > 0, 1e3 * feedPeakSteady),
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

    out.push_back(figure("planner_ms.median", "ms", records::percentile(s.planMs, 0.5),
                         FigureWindow::WholeRun, whole));
    out.push_back(figure("planner_ms.p99", "ms", records::percentile(s.planMs, 0.99),
                         FigureWindow::WholeRun, whole));
    out.push_back(figure("planner_ms.max", "ms",
                         s.planMs.empty() ? std::nullopt
                                          : std::optional<double>(*std::max_element(
                                                s.planMs.begin(), s.planMs.end())),
                         FigureWindow::WholeRun, whole));

    out.push_back(figure("alarms", "", static_cast<double>(s.alarmTexts.size()),
                         FigureWindow::WholeRun, whole));
    out.back().isCount = true;

    Window timed;
    out.push_back(figure("loop_timing.cycles", "", static_cast<double>(s.loopPeriodS.size()),
                         FigureWindow::RealTimeLoop, timed));
    out.back().isCount = true;
    const std::optional<double> periodS = records::percentile(s.loopPeriodS, 0.5);
    out.push_back(figure("loop_timing.period_ms_median", "ms",
                         periodS ? std::optional<double>(1e3 * *periodS) : std::nullopt,
                         FigureWindow::RealTimeLoop, timed));
    const auto overruns = std::count(s.loopOverrun.begin(), s.loopOverrun.end(), 1);
    out.push_back(figure("loop_timing.overruns", "",
                         valueIf(!s.loopPeriodS.empty(), static_cast<double>(overruns)),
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
