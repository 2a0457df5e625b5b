#pragma once
// One live chart: a title, a value axis with its unit (and optionally a second one at the right),
// named channels read from a SeriesStore, and optional limit lines (dashed, in limitColour()).
// It draws only when told (showTimeRange): PlotsPage's timer decides when, at most 30 Hz.
//
// Drawn with QCustomPlot (Qt6 build; Debian libqcustomplot-dev, libqcustomplot2.1-qt6), chosen
// by measurement: tests/bench/plot_bench.cpp (m3_plot_bench), one chart of 3 channels,
// 800 x 300 px, into a QImage offscreen, decimated to 720 columns afresh at every redraw;
// medians of 5, CPU time (wall in brackets), on the shared 2-core machine at a load of 4.5:
//
//   window                     Qt Charts      QCustomPlot    QCustomPlot fast   plain QPainter
//   last 10 s (3300 samples)   4.65 (9.9) ms  0.74 (1.5) ms  0.67 (1.2) ms      0.49 (0.6) ms
//   whole 30 min (594 000)     13.1 (27.4)    6.2 (12.3)     3.3 (5.4)          4.1 (4.8)
//   (the decimation's share: 0.07 and 1.1 ms)
//
// QCustomPlot ("fast": its fast polylines, no antialiasing; the decimated line is dense vertical
// strokes, antialiasing buys nothing there) is 7 times faster than Qt Charts on the live window
// and 4 times on the whole run (two earlier runs at loads of 6 and 10: 7-9 and 2.6-4 times), as
// fast as drawing by hand, and gives axes, ticks, legend, wheel and rubber-band zoom for free.
// Qt Charts' QGraphicsScene costs 5 ms a chart even for 10 s: six charts would take most of a
// 30 Hz frame. The whole page (6 charts, 21 channels, 1400 x 900, plots_page_test, same
// machine): 8.5-13 ms of CPU a redraw for 10 s, 16-37 ms for the whole run (22-54 ms at 30 min),
// half of it Qt's raster engine drawing the lines; hence PlotsPage redraws a long window seldom.
#include <QColor>
#include <QString>
#include <QWidget>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "ui/plots/SeriesStore.hpp"

class QCustomPlot;
class QCPGraph;
class QCPItemStraightLine;
class QCPRange;

namespace m3::ui {

class LivePlot : public QWidget {
    Q_OBJECT

  public:
    enum class ValueAxis { Left, Right };

    /// `valueLabel` names the left axis with its unit, e.g. tr("Error (mm)").
    LivePlot(const SeriesStore& store, const QString& title, const QString& valueLabel,
             QWidget* parent = nullptr);
    ~LivePlot() override;

    void addChannel(std::size_t storeChannel, const QString& name, const QColor& colour,
                    ValueAxis axis = ValueAxis::Left);
    void setRightAxisLabel(const QString& label);

    /// Horizontal lines at `lower` and `upper` on the left axis (dashed, limitColour()); the
    /// value axis always keeps them in view.
    void setLimitLines(double lower, double upper);
    void clearLimitLines();
    std::optional<std::pair<double, double>> limitLines() const { return limits_; }
    static QColor limitColour();

    /// Decimates the channels over [t0S, t1S] to the plot's pixel width and draws them now.
    void showTimeRange(double t0S, double t1S);
    /// The time axis's range as last drawn (or as the user zoomed it).
    std::pair<double, double> timeRange() const;

    /// The plot area's width in pixels (one decimation column each), as last laid out.
    int plotWidthPx() const;

    QString title() const { return title_; }
    std::size_t channelCount() const { return channels_.size(); }
    QColor channelColour(std::size_t index) const { return channels_.at(index).colour; }
    /// Points drawn for a channel at the last redraw (at most 4 per pixel column).
    int drawnPointCount(std::size_t index) const;
    QCustomPlot* customPlot() const { return plot_; }

  signals:
    /// The user zoomed the time axis (wheel or rubber band) to [t0S, t1S].
    void timeRangeChosen(double t0S, double t1S);
    /// The user double-clicked the chart: back to the live window.
    void zoomResetRequested();

  private:
    struct Channel {
        std::size_t storeChannel;
        QColor colour;
        ValueAxis axis;
        QCPGraph* graph;
    };

    void onTimeAxisChanged(const QCPRange& range);
    void fitValueAxes();

    const SeriesStore& store_;
    QString title_;
    QCustomPlot* plot_;
    std::vector<Channel> channels_;
    std::optional<std::pair<double, double>> limits_;
    QCPItemStraightLine* lowerLimit_ = nullptr;
    QCPItemStraightLine* upperLimit_ = nullptr;
    bool settingRange_ = false;  // our own setRange, not the user's zoom
};

}  // namespace m3::ui
