#include "ui/replay/ReplayFigureText.hpp"

#include <QCoreApplication>
#include <QStringList>
#include <cmath>

namespace m3::ui {
namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("ReplayFigureText", text);
}

QString statName(const QString& stat) {
    if (stat == QLatin1String("rms")) return tr("rms");
    if (stat == QLatin1String("peak")) return tr("peak");
    if (stat == QLatin1String("median")) return tr("median");
    if (stat == QLatin1String("p99")) return tr("99th percentile");
    if (stat == QLatin1String("max")) return tr("largest");
    return stat;
}

QString span(const ReplayFigure& f) {
    if (std::isnan(f.windowFromS) || std::isnan(f.windowToS)) return tr("no such cycle");
    return tr("%1–%2 s").arg(f.windowFromS, 0, 'f', 2).arg(f.windowToS, 0, 'f', 2);
}

}  // namespace

QString figureLabel(const ReplayFigure& f) {
    const QString key = QString::fromStdString(f.key);
    const QStringList parts = key.split(QLatin1Char('.'));
    const QString head = parts.front();
    const QString last = parts.back();
    if (head == QLatin1String("cabin_error_mm") || head == QLatin1String("feed_error_mm")) {
        const QString what = head.startsWith(QLatin1String("cabin"))
                                 ? tr("Cabin position error %1, %2")
                                 : tr("Feed position error %1, %2");
        return what.arg(parts.value(1).toUpper(), statName(last));
    }
    if (head == QLatin1String("feed_orientation_error_arcmin"))
        return tr("Feed orientation error, %1").arg(statName(last));
    if (head == QLatin1String("planner_ms"))
        return tr("Planner time per step, %1").arg(statName(last));
    if (head == QLatin1String("loop_us"))
        return tr("Controller cycle time, %1").arg(statName(last));
    if (key == QLatin1String("samples")) return tr("Tracking cycles");
    if (key == QLatin1String("cabin_error_reduction_percent"))
        return tr("Cabin error reduced on the feed (worse of X, Y)");
    if (key == QLatin1String("cabin_peak_to_peak_first_20s_mm"))
        return tr("Cabin error peak to peak, first 20 s (worst axis)");
    if (key == QLatin1String("feed_peak_initial_mm"))
        return tr("Feed error peak, first 20 s (worst axis)");
    if (key == QLatin1String("feed_peak_steady_mm"))
        return tr("Feed error peak, after 20 s (worst axis)");
    if (key == QLatin1String("waits.count")) return tr("Judge-and-wait pauses");
    if (key == QLatin1String("waits.total_s")) return tr("Judge-and-wait pauses, total");
    if (key == QLatin1String("alarms")) return tr("Alarms");
    if (key == QLatin1String("max_feed_step_mm")) return tr("Largest step of the desired feed");
    if (key == QLatin1String("tracker_deviation_max_mm"))
        return tr("Tracker against encoders, largest deviation");
    if (key == QLatin1String("tracker_deviation_change_max_mm"))
        return tr("Tracker against encoders, largest change");
    if (key == QLatin1String("loop_timing.cycles")) return tr("Real-time cycles timed");
    if (key == QLatin1String("loop_timing.period_ms_median")) return tr("Real-time period, median");
    if (key == QLatin1String("loop_timing.overruns")) return tr("Real-time overruns");
    if (key == QLatin1String("loop_timing.jitter_ms_p99"))
        return tr("Real-time jitter, 99th percentile");
    if (key == QLatin1String("loop_timing.jitter_ms_max")) return tr("Real-time jitter, largest");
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
    return f.value ? figureNumberText(f, *f.value) : tr("unavailable");
}

QString figureWindowText(const ReplayFigure& f) {
    if (!f.value) return tr("not in the record");
    switch (f.window) {
        case FigureWindow::Tracking:
            return tr("tracking, %1").arg(span(f));
        case FigureWindow::TrackingFirst20s:
            return tr("tracking within 20 s of the start, %1").arg(span(f));
        case FigureWindow::TrackingAfter20s:
            return tr("tracking after the first 20 s, %1").arg(span(f));
        case FigureWindow::First20s:
            return tr("first 20 s from the start, preadjustment included, %1").arg(span(f));
        case FigureWindow::WholeRun:
            return tr("the whole run");
        case FigureWindow::RealTimeLoop:
            return tr("real-time control cycles");
    }
    return {};
}

}  // namespace m3::ui
