#pragma once
// The console's live plots: six charts of the run (cabin error, feed error, feed orientation
// error, cable tensions against their limits, leg strokes against theirs, θ with the planner's
// time), a window selector (10 s … whole run), Pause/Resume, zoom on the time axis and exports.
//
// append() and appendMany() only store (330 Hz costs nothing on screen); a timer redraws at most
// 30 times a second, and only when new data arrived or the view changed. New data alone redraw
// once the window has moved by about one pixel column (30 Hz for 10 s, once a second for the
// whole run: a redraw of the whole run costs 16-37 ms of CPU, measured in plots_page_test). Paused,
// the shown range stands while the data still accumulate; Resume catches up. A zoom (wheel or
// rubber band on any chart: all share the time axis) holds its range until Reset zoom (or a
// double-click).
#include <QElapsedTimer>
#include <QString>
#include <QWidget>
#include <array>
#include <cstddef>
#include <span>
#include <utility>

#include "ui/plots/PlotFrame.hpp"
#include "ui/plots/SeriesStore.hpp"

class QComboBox;
class QLabel;
class QPushButton;
class QTimer;

namespace m3::ui {

class LivePlot;

class PlotsPage : public QWidget {
    Q_OBJECT

  public:
    enum class Chart {
        CabinError,
        FeedError,
        OrientationError,
        Tensions,
        LegStrokes,
        ThetaAndPlanner,
    };
    static constexpr std::size_t kChartCount = 6;
    /// windowSeconds() of the whole run.
    static constexpr double kWholeRun = 0.0;
    /// The redraw timer's period: at most 30 redraws a second.
    static constexpr int kRedrawPeriodMs = 33;
    /// New data are shown within this at the latest, however wide the window.
    static constexpr int kSlowestRedrawPeriodMs = 1000;

    explicit PlotsPage(QWidget* parent = nullptr);
    explicit PlotsPage(SeriesStore::Options storeOptions, QWidget* parent = nullptr);
    ~PlotsPage() override;

    /// Stores one frame (time strictly after the last; otherwise refused and counted by the
    /// store). No drawing here.
    void append(const PlotFrame& frame);
    void appendMany(std::span<const PlotFrame> frames);
    /// Forgets every sample (a new run).
    void clear();

    /// Dashed limit lines on the tension and stroke charts (the value axes keep them in view).
    void setTensionLimits(double minN, double maxN);
    void setStrokeLimits(double minM, double maxM);

    /// The live window's length: one of 10, 30, 60, 300, 900 s or kWholeRun (the selector shows
    /// it; another length is kept but shown as none of the entries).
    void setWindowSeconds(double seconds);
    double windowSeconds() const { return windowS_; }

    void setPaused(bool paused);
    bool isPaused() const { return paused_; }

    /// Shows [t0S, t1S] on every chart until resetZoom().
    void setZoom(double t0S, double t1S);
    void resetZoom();
    bool isZoomed() const { return zoomed_; }

    /// The time range the charts show (or will at the next redraw).
    std::pair<double, double> displayedRange() const;

    /// The full-rate samples inside displayedRange() as CSV (header: kCsvColumns, units in the
    /// names; an empty field is a NaN). Samples of the range already folded into the store's
    /// history (older than its full-rate span) are not in it: they exist as min/max only.
    bool exportCsv(const QString& path, QString* error = nullptr) const;
    /// The page as shown (redrawn first), PNG.
    bool exportPng(const QString& path, QString* error = nullptr);
    /// One chart alone, PNG, at its size on the page.
    bool exportChartPng(Chart chart, const QString& path, QString* error = nullptr);

    /// Redraws now, whatever the timer says (tests, exports).
    void redrawNow();
    std::size_t redrawCount() const { return redrawCount_; }

    LivePlot* chart(Chart which) const { return charts_[static_cast<std::size_t>(which)]; }
    const SeriesStore& store() const { return store_; }

  private:
    void buildCharts();
    QWidget* buildControls();
    void onRedrawTick();
    void onUserZoom(double t0S, double t1S);
    void chooseExportPng();
    void chooseExportCsv();
    std::pair<double, double> liveRange() const;

    SeriesStore store_;
    std::array<LivePlot*, kChartCount> charts_{};
    QComboBox* windowSelector_ = nullptr;
    QPushButton* pauseButton_ = nullptr;
    QPushButton* resetZoomButton_ = nullptr;
    QLabel* statusLabel_ = nullptr;
    QTimer* redrawTimer_ = nullptr;
    double windowS_ = 60.0;
    bool paused_ = false;
    std::pair<double, double> frozenRange_{0.0, 0.0};
    bool zoomed_ = false;
    std::pair<double, double> zoomRange_{0.0, 0.0};
    bool newData_ = false;
    bool viewChanged_ = true;
    std::size_t redrawCount_ = 0;
    QElapsedTimer sinceRedraw_;
};

}  // namespace m3::ui
