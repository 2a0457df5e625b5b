#include "ui/plots/PlotsPage.hpp"

#include <QComboBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QImage>
#include <QKeySequence>
#include <QLabel>
#include <QMessageBox>
#include <QPixmap>
#include <QPushButton>
#include <QSaveFile>
#include <QShortcut>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include "ui/plots/LivePlot.hpp"
#include "ui/plots/PlotFrameChannels.hpp"

namespace m3::ui {

namespace {

// Tableau's palette without its red, which the limit lines use.
const std::array<QColor, 6> kPalette{QColor(31, 119, 180), QColor(255, 127, 14),
                                     QColor(44, 160, 44),  QColor(148, 103, 189),
                                     QColor(140, 86, 75),  QColor(23, 190, 207)};

struct WindowChoice {
    const char* label;  // translated in PlotsPage's context
    double seconds;
};
const std::array<WindowChoice, 6> kWindowChoices{{
    {QT_TRANSLATE_NOOP("m3::ui::PlotsPage", "10 s"), 10.0},
    {QT_TRANSLATE_NOOP("m3::ui::PlotsPage", "30 s"), 30.0},
    {QT_TRANSLATE_NOOP("m3::ui::PlotsPage", "1 min"), 60.0},
    {QT_TRANSLATE_NOOP("m3::ui::PlotsPage", "5 min"), 300.0},
    {QT_TRANSLATE_NOOP("m3::ui::PlotsPage", "15 min"), 900.0},
    {QT_TRANSLATE_NOOP("m3::ui::PlotsPage", "Whole run"), PlotsPage::kWholeRun},
}};

// Shortest text that reads back to the same value; NaN: an empty field.
template <typename Number>
void appendNumber(std::string& line, Number value) {
    if (std::isnan(value)) {
        return;
    }
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    line.append(buffer, result.ptr);
}

bool saveImage(const QImage& image, const QString& path, QString* error) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") || !file.commit()) {
        if (error != nullptr) {
            *error = file.errorString();
        }
        return false;
    }
    return true;
}

}  // namespace

PlotsPage::PlotsPage(QWidget* parent) : PlotsPage(SeriesStore::Options{}, parent) {}

PlotsPage::PlotsPage(SeriesStore::Options storeOptions, QWidget* parent)
    : QWidget(parent), store_(channel::kCount, storeOptions) {
    setAccessibleName(tr("Live plots"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(buildControls());
    buildCharts();
    auto* grid = new QGridLayout;
    for (std::size_t i = 0; i < kChartCount; ++i) {
        grid->addWidget(charts_[i], static_cast<int>(i / 2), static_cast<int>(i % 2));
    }
    layout->addLayout(grid, 1);

    redrawTimer_ = new QTimer(this);
    redrawTimer_->setInterval(kRedrawPeriodMs);
    connect(redrawTimer_, &QTimer::timeout, this, &PlotsPage::onRedrawTick);
    redrawTimer_->start();
}

PlotsPage::~PlotsPage() = default;

void PlotsPage::buildCharts() {
    const auto make = [this](Chart which, const QString& title, const QString& valueLabel) {
        auto* plot = new LivePlot(store_, title, valueLabel, this);
        charts_[static_cast<std::size_t>(which)] = plot;
        connect(plot, &LivePlot::timeRangeChosen, this, &PlotsPage::onUserZoom);
        connect(plot, &LivePlot::zoomResetRequested, this, &PlotsPage::resetZoom);
        return plot;
    };
    const std::array<QString, 3> axes{tr("X"), tr("Y"), tr("Z")};
    LivePlot* cabin = make(Chart::CabinError, tr("Cabin position error"), tr("Error (mm)"));
    LivePlot* feed = make(Chart::FeedError, tr("Feed position error"), tr("Error (mm)"));
    for (std::size_t i = 0; i < 3; ++i) {
        cabin->addChannel(channel::kCabinErrorX + i, axes[i], kPalette[i]);
        feed->addChannel(channel::kFeedErrorX + i, axes[i], kPalette[i]);
    }
    make(Chart::OrientationError, tr("Feed orientation error"), tr("Error (′)"))
        ->addChannel(channel::kOrientationError, tr("Orientation"), kPalette[0]);
    LivePlot* tensions = make(Chart::Tensions, tr("Cable tensions"), tr("Tension (N)"));
    LivePlot* strokes = make(Chart::LegStrokes, tr("Leg strokes"), tr("Stroke (m)"));
    for (std::size_t i = 0; i < 6; ++i) {
        tensions->addChannel(channel::kTension1 + i, tr("Cable %1").arg(i + 1), kPalette[i]);
        strokes->addChannel(channel::kLegStroke1 + i, tr("Leg %1").arg(i + 1), kPalette[i]);
    }
    LivePlot* theta = make(Chart::ThetaAndPlanner, tr("θ and the planner's time"), tr("θ (°)"));
    theta->addChannel(channel::kTheta, tr("θ"), kPalette[0]);
    theta->addChannel(channel::kPlannerTime, tr("Planner time"), kPalette[1],
                      LivePlot::ValueAxis::Right);
    theta->setRightAxisLabel(tr("Planner time (ms)"));
}

QWidget* PlotsPage::buildControls() {
    auto* bar = new QWidget(this);
    auto* row = new QHBoxLayout(bar);
    row->setContentsMargins(0, 0, 0, 0);

    auto* windowLabel = new QLabel(tr("&Window:"), bar);
    windowSelector_ = new QComboBox(bar);
    for (const WindowChoice& choice : kWindowChoices) {
        windowSelector_->addItem(tr(choice.label), choice.seconds);
    }
    windowSelector_->setCurrentIndex(2);  // 1 min
    windowLabel->setBuddy(windowSelector_);
    windowSelector_->setAccessibleName(tr("Time window"));
    windowSelector_->setToolTip(tr("How much of the run the charts show, up to now (Alt+W)"));
    connect(windowSelector_, &QComboBox::activated, this,
            [this](int index) { setWindowSeconds(windowSelector_->itemData(index).toDouble()); });

    pauseButton_ = new QPushButton(tr("Pause"), bar);
    pauseButton_->setCheckable(true);
    pauseButton_->setAccessibleName(tr("Pause or resume the plots"));
    pauseButton_->setToolTip(
        tr("Freeze the charts; the data are still recorded and shown on Resume (Space)"));
    connect(pauseButton_, &QPushButton::toggled, this, &PlotsPage::setPaused);

    resetZoomButton_ = new QPushButton(tr("Reset zoom"), bar);
    resetZoomButton_->setAccessibleName(tr("Reset zoom"));
    resetZoomButton_->setToolTip(
        tr("Back to the live window after zooming with the wheel or a rectangle (Ctrl+0)"));
    resetZoomButton_->setEnabled(false);
    connect(resetZoomButton_, &QPushButton::clicked, this, &PlotsPage::resetZoom);

    auto* pngButton = new QPushButton(tr("Export PNG…"), bar);
    pngButton->setAccessibleName(tr("Export the plots as a PNG image"));
    pngButton->setToolTip(tr("Save the charts as shown, as a PNG image (Ctrl+Shift+P)"));
    connect(pngButton, &QPushButton::clicked, this, &PlotsPage::chooseExportPng);

    auto* csvButton = new QPushButton(tr("Export CSV…"), bar);
    csvButton->setAccessibleName(tr("Export the samples as CSV"));
    csvButton->setToolTip(
        tr("Save every sample of the shown time range, at full rate, as CSV (Ctrl+Shift+C)"));
    connect(csvButton, &QPushButton::clicked, this, &PlotsPage::chooseExportCsv);

    statusLabel_ = new QLabel(bar);
    statusLabel_->setAccessibleName(tr("Plots status"));

    row->addWidget(windowLabel);
    row->addWidget(windowSelector_);
    row->addWidget(pauseButton_);
    row->addWidget(resetZoomButton_);
    row->addWidget(pngButton);
    row->addWidget(csvButton);
    row->addWidget(statusLabel_, 1);

    // Shortcuts while the focus is on the page, so that they never steal another page's keys.
    const auto shortcut = [this](const QKeySequence& keys, auto&& action) {
        auto* s = new QShortcut(keys, this);
        s->setContext(Qt::WidgetWithChildrenShortcut);
        connect(s, &QShortcut::activated, this, action);
    };
    shortcut(QKeySequence(Qt::Key_Space), [this] { pauseButton_->toggle(); });
    shortcut(QKeySequence(Qt::CTRL | Qt::Key_0), [this] { resetZoom(); });
    shortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P), [this] { chooseExportPng(); });
    shortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C), [this] { chooseExportCsv(); });
    return bar;
}

void PlotsPage::append(const PlotFrame& frame) {
    const auto values = channelValues(frame);
    if (store_.append(frame.timeS, values)) {
        newData_ = true;
    }
}

void PlotsPage::appendMany(std::span<const PlotFrame> frames) {
    for (const PlotFrame& frame : frames) {
        append(frame);
    }
}

void PlotsPage::clear() {
    store_.clear();
    newData_ = false;
    resetZoom();  // a zoom or a frozen range of the last run means nothing in the next
    frozenRange_ = liveRange();
}

void PlotsPage::setTensionLimits(double minN, double maxN) {
    chart(Chart::Tensions)->setLimitLines(minN, maxN);
    viewChanged_ = true;
}

void PlotsPage::setStrokeLimits(double minM, double maxM) {
    chart(Chart::LegStrokes)->setLimitLines(minM, maxM);
    viewChanged_ = true;
}

void PlotsPage::setWindowSeconds(double seconds) {
    windowS_ = seconds > 0.0 ? seconds : kWholeRun;
    int index = -1;
    for (std::size_t i = 0; i < kWindowChoices.size(); ++i) {
        if (kWindowChoices[i].seconds == windowS_) {
            index = static_cast<int>(i);
        }
    }
    windowSelector_->setCurrentIndex(index);
    // A new window is a new view: it ends a zoom, and shows at once even while paused.
    zoomed_ = false;
    resetZoomButton_->setEnabled(false);
    if (paused_) {
        frozenRange_ = liveRange();
    }
    viewChanged_ = true;
}

void PlotsPage::setPaused(bool paused) {
    if (paused == paused_) {
        return;
    }
    if (paused) {
        frozenRange_ = displayedRange();  // what is on screen now
    }
    paused_ = paused;
    {
        const QSignalBlocker block(pauseButton_);
        pauseButton_->setChecked(paused);
    }
    pauseButton_->setText(paused ? tr("Resume") : tr("Pause"));
    statusLabel_->setText(paused ? tr("Paused: the data are still recorded") : QString());
    viewChanged_ = true;
}

void PlotsPage::setZoom(double t0S, double t1S) {
    if (!(t1S > t0S)) {
        return;
    }
    zoomed_ = true;
    zoomRange_ = {t0S, t1S};
    resetZoomButton_->setEnabled(true);
    viewChanged_ = true;
}

void PlotsPage::resetZoom() {
    zoomed_ = false;
    resetZoomButton_->setEnabled(false);
    viewChanged_ = true;
}

void PlotsPage::onUserZoom(double t0S, double t1S) {
    setZoom(t0S, t1S);
}

std::pair<double, double> PlotsPage::liveRange() const {
    const double firstS = store_.firstTimeS();
    const double lastS = store_.lastTimeS();
    if (windowS_ == kWholeRun) {
        return {firstS, std::max(lastS, firstS + 1.0)};
    }
    // Until the run is as long as the window, the window starts at the first sample and fills.
    const double endS = std::max(lastS, firstS + windowS_);
    return {endS - windowS_, endS};
}

std::pair<double, double> PlotsPage::displayedRange() const {
    if (zoomed_) {
        return zoomRange_;
    }
    return paused_ ? frozenRange_ : liveRange();
}

void PlotsPage::onRedrawTick() {
    if (viewChanged_) {
        redrawNow();
        return;
    }
    if (!newData_ || paused_ || zoomed_) {
        return;  // the range shown does not move with the data
    }
    // The window moves by one pixel column in columnS: redrawing more often shows nothing new.
    const auto [t0S, t1S] = displayedRange();
    const double columnS = (t1S - t0S) / chart(Chart::CabinError)->plotWidthPx();
    const double periodMs = std::clamp(columnS * 1e3, static_cast<double>(kRedrawPeriodMs),
                                       static_cast<double>(kSlowestRedrawPeriodMs));
    if (!sinceRedraw_.isValid() || static_cast<double>(sinceRedraw_.elapsed()) + 1.0 >= periodMs) {
        redrawNow();
    }
}

void PlotsPage::redrawNow() {
    const auto [t0S, t1S] = displayedRange();
    for (LivePlot* plot : charts_) {
        plot->showTimeRange(t0S, t1S);
    }
    newData_ = false;
    viewChanged_ = false;
    ++redrawCount_;
    sinceRedraw_.start();
}

bool PlotsPage::exportCsv(const QString& path, QString* error) const {
    const auto [t0S, t1S] = displayedRange();
    const auto [first, last] = store_.fullRateRange(t0S, t1S);
    std::string text;
    text.reserve((last - first + 1) * 200);
    for (std::size_t c = 0; c < kCsvColumns.size(); ++c) {
        text.append(c == 0 ? "" : ",").append(kCsvColumns[c]);
    }
    text.push_back('\n');
    for (std::size_t i = first; i < last; ++i) {
        appendNumber(text, store_.timeAt(i));
        for (std::size_t c = 0; c < channel::kCount; ++c) {
            text.push_back(',');
            appendNumber(text, store_.valueAt(c, i));
        }
        text.push_back('\n');
    }
    // A temporary beside the file, renamed over it: never half a file under its name.
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(text.data(), static_cast<qint64>(text.size())) !=
            static_cast<qint64>(text.size()) ||
        !file.commit()) {
        if (error != nullptr) {
            *error = file.errorString();
        }
        return false;
    }
    return true;
}

bool PlotsPage::exportPng(const QString& path, QString* error) {
    redrawNow();
    return saveImage(grab().toImage(), path, error);
}

bool PlotsPage::exportChartPng(Chart which, const QString& path, QString* error) {
    redrawNow();
    return saveImage(chart(which)->grab().toImage(), path, error);
}

void PlotsPage::chooseExportPng() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the plots as PNG"),
                                                      QString(), tr("PNG images (*.png)"));
    QString error;
    if (!path.isEmpty() && !exportPng(path, &error)) {
        QMessageBox::warning(this, tr("Export PNG"), tr("Could not write %1: %2").arg(path, error));
    }
}

void PlotsPage::chooseExportCsv() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the samples as CSV"),
                                                      QString(), tr("CSV files (*.csv)"));
    QString error;
    if (!path.isEmpty() && !exportCsv(path, &error)) {
        QMessageBox::warning(this, tr("Export CSV"), tr("Could not write %1: %2").arg(path, error));
    }
}

}  // namespace m3::ui
