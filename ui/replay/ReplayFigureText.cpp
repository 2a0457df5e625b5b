#include "ui/replay/ReplayFigureText.hpp"

#include <QCoreApplication>
#include <QStringList>
#include <cmath>

namespace m3::ui {
namespace {

QString statName(const QString& stat) {
    if (stat == QLatin1String("rms")) return QCoreApplication::translate("ReplayFigureText", "rms");
    if (stat == QLatin1String("peak"))
        return QCoreApplication::translate("ReplayFigureText", "peak");
    if (stat == QLatin1String("median"))
        return QCoreApplication::translate("ReplayFigureText", "median");
    if (stat == QLatin1String("p99"))
        return QCoreApplication::translate("ReplayFigureText", "99th percentile");
    if (stat == QLatin1String("max"))
        return QCoreApplication::translate("ReplayFigureText", "largest");
    if (stat == QLatin1String("mean"))
        return QCoreApplication::translate("ReplayFigureText", "mean");
    if (stat == QLatin1String("dominant_hz"))
        return QCoreApplication::translate("ReplayFigureText", "dominant frequency");
    return stat;
}

QString span(const ReplayFigure& f) {
    if (std::isnan(f.windowFromS) || std::isnan(f.windowToS))
        return QCoreApplication::translate("ReplayFigureText", "no such cycle");
    return QCoreApplication::translate("ReplayFigureText", "%1–%2 s")
        .arg(f.windowFromS, 0, 'f', 2)
        .arg(f.windowToS, 0, 'f', 2);
}

}  // namespace

QString figureLabel(const ReplayFigure& f) {
    static const std::string kPreadjustment = "preadjustment.";
    if (f.key.rfind(kPreadjustment, 0) == 0) {
        ReplayFigure rest = f;
        rest.key = f.key.substr(kPreadjustment.size());
        return QCoreApplication::translate("ReplayFigureText", "Preadjustment: %1")
            .arg(figureLabel(rest));
    }
    const QString key = QString::fromStdString(f.key);
    const QStringList parts = key.split(QLatin1Char('.'));
    const QString head = parts.front();
    const QString last = parts.back();
    if (head == QLatin1String("cabin_error_mm") || head == QLatin1String("feed_error_mm")) {
        const QString what =
            head.startsWith(QLatin1String("cabin"))
                ? QCoreApplication::translate("ReplayFigureText", "Cabin position error %1, %2")
                : QCoreApplication::translate("ReplayFigureText", "Feed position error %1, %2");
        return what.arg(parts.value(1).toUpper(), statName(last));
    }
    if (head == QLatin1String("feed_error_paper_mm"))
        return QCoreApplication::translate("ReplayFigureText",
                                           "Feed position error, paper's measure %1, %2")
            .arg(parts.value(1).toUpper(), statName(last));
    if (head == QLatin1String("cabin_vibration_mm")) {
        if (last == QLatin1String("frequency_resolution_hz"))
            return QCoreApplication::translate("ReplayFigureText",
                                               "Cabin vibration spectrum, resolution");
        if (last == QLatin1String("segment_s"))
            return QCoreApplication::translate("ReplayFigureText",
                                               "Cabin vibration spectrum, segment");
        return QCoreApplication::translate("ReplayFigureText", "Cabin vibration %1, %2")
            .arg(parts.value(1).toUpper(),
                 last == QLatin1String("rms")
                     ? QCoreApplication::translate("ReplayFigureText", "rms about the mean")
                     : statName(last));
    }
    if (head == QLatin1String("cabin_error_reduction_by_axis_percent"))
        return QCoreApplication::translate("ReplayFigureText",
                                           "Cabin error reduced on the feed, %1")
            .arg(last == QLatin1String("worst")
                     ? QCoreApplication::translate("ReplayFigureText", "worst axis")
                     : last.toUpper());
    if (head == QLatin1String("feed_orientation_error_arcmin"))
        return QCoreApplication::translate("ReplayFigureText", "Feed orientation error, %1")
            .arg(statName(last));
    if (head == QLatin1String("planner_ms"))
        return QCoreApplication::translate("ReplayFigureText", "Planner time per step, %1")
            .arg(statName(last));
    if (head == QLatin1String("loop_us"))
        return QCoreApplication::translate("ReplayFigureText", "Controller cycle time, %1")
            .arg(statName(last));
    if (key == QLatin1String("samples"))
        return QCoreApplication::translate("ReplayFigureText", "Tracking cycles");
    if (key == QLatin1String("cabin_error_reduction_percent"))
        return QCoreApplication::translate("ReplayFigureText",
                                           "Cabin error reduced on the feed (worse of X, Y)");
    if (key == QLatin1String("cabin_peak_to_peak_first_20s_mm"))
        return QCoreApplication::translate("ReplayFigureText",
                                           "Cabin error peak to peak, first 20 s (worst axis)");
    if (key == QLatin1String("feed_peak_initial_mm"))
        return QCoreApplication::translate("ReplayFigureText",
                                           "Feed error peak, first 20 s (worst axis)");
    if (key == QLatin1String("feed_peak_steady_mm"))
        return QCoreApplication::translate("ReplayFigureText",
                                           "Feed error peak, after 20 s (worst axis)");
    if (key == QLatin1String("waits.count"))
        return QCoreApplication::translate("ReplayFigureText", "Judge-and-wait pauses");
    if (key == QLatin1String("waits.total_s"))
        return QCoreApplication::translate("ReplayFigureText", "Judge-and-wait pauses, total");
    if (key == QLatin1String("alarms"))
        return QCoreApplication::translate("ReplayFigureText", "Alarms");
    if (key == QLatin1String("max_feed_step_mm"))
        return QCoreApplication::translate("ReplayFigureText", "Largest step of the desired feed");
    if (key == QLatin1String("tracker_deviation_max_mm"))
        return QCoreApplication::translate("ReplayFigureText",
                                           "Tracker against encoders, largest deviation");
    if (key == QLatin1String("tracker_deviation_change_max_mm"))
        return QCoreApplication::translate("ReplayFigureText",
                                           "Tracker against encoders, largest change");
    if (key == QLatin1String("loop_timing.cycles"))
        return QCoreApplication::translate("ReplayFigureText", "Real-time cycles timed");
    if (key == QLatin1String("loop_timing.period_ms_median"))
        return QCoreApplication::translate("ReplayFigureText", "Real-time period, median");
    if (key == QLatin1String("loop_timing.overruns"))
        return QCoreApplication::translate("ReplayFigureText", "Real-time overruns");
    if (key == QLatin1String("loop_timing.jitter_ms_p99"))
        return QCoreApplication::translate("ReplayFigureText", "Real-time jitter, 99th percentile");
    if (key == QLatin1String("loop_timing.jitter_ms_max"))
        return QCoreApplication::translate("ReplayFigureText", "Real-time jitter, largest");
    return key;
}

int figureDecimals(const ReplayFigure& f) {
    if (f.isCount) return 0;
    if (f.unit == "mm" || f.unit == "arcmin") return 4;  // 0.1 µm, 0.006 arcsec
    return 3;
}

QString figureNumberText(const ReplayFigure& f, double value) {
    return QString::number(value, 'f', figureDecimals(f));
}

QString figureValueText(const ReplayFigure& f) {
    if (f.value) return figureNumberText(f, *f.value);
    // Without a value: the record lacks it (with the reason), or its window had no cycle.
    return f.unavailableReason.empty()
               ? QCoreApplication::translate("ReplayFigureText", "none (no cycle)")
               : QCoreApplication::translate("ReplayFigureText", "unavailable");
}

QString figureWindowText(const ReplayFigure& f) {
    if (!f.value) return QCoreApplication::translate("ReplayFigureText", "not in the record");
    switch (f.window) {
        case FigureWindow::Tracking:
            return QCoreApplication::translate("ReplayFigureText", "tracking, %1").arg(span(f));
        case FigureWindow::Preadjusting:
            return QCoreApplication::translate("ReplayFigureText", "preadjustment, %1")
                .arg(span(f));
        case FigureWindow::TrackingFirst20s:
            return QCoreApplication::translate("ReplayFigureText",
                                               "tracking within 20 s of the start, %1")
                .arg(span(f));
        case FigureWindow::TrackingAfter20s:
            return QCoreApplication::translate("ReplayFigureText",
                                               "tracking after the first 20 s, %1")
                .arg(span(f));
        case FigureWindow::First20s:
            return QCoreApplication::translate(
                       "ReplayFigureText", "first 20 s from the start, preadjustment included, %1")
                .arg(span(f));
        case FigureWindow::WholeRun:
            return QCoreApplication::translate("ReplayFigureText", "the whole run");
        case FigureWindow::RealTimeLoop:
            return QCoreApplication::translate("ReplayFigureText", "real-time control cycles");
    }
    return {};
}

}  // namespace m3::ui
