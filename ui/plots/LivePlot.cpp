#include "ui/plots/LivePlot.hpp"

#include <qcustomplot.h>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

namespace m3::ui {

namespace {

// The decimated line of one channel: per column its first value, its min and max in the order
// they occurred, its last, so that the line is continuous and a spike is a vertical stroke.
void decimatedLine(const std::vector<ColumnExtent>& columns, QVector<double>& keys,
                   QVector<double>& values) {
    keys.clear();
    values.clear();
    keys.reserve(static_cast<qsizetype>(4 * columns.size()));
    values.reserve(static_cast<qsizetype>(4 * columns.size()));
    const auto add = [&](double timeS, float value) {
        keys.append(timeS);
        values.append(static_cast<double>(value));
    };
    for (const ColumnExtent& c : columns) {
        add(c.firstTimeS, c.first);
        if (c.minTimeS <= c.maxTimeS) {
            add(c.minTimeS, c.min);
            add(c.maxTimeS, c.max);
        } else {
            add(c.maxTimeS, c.max);
            add(c.minTimeS, c.min);
        }
        add(c.lastTimeS, c.last);
    }
}

QCPItemStraightLine* horizontalLine(QCustomPlot* plot, const QPen& pen) {
    auto* line = new QCPItemStraightLine(plot);
    line->setPen(pen);
    line->setSelectable(false);
    return line;
}

void placeHorizontal(QCPItemStraightLine* line, double value) {
    line->point1->setCoords(0.0, value);
    line->point2->setCoords(1.0, value);
}

}  // namespace

LivePlot::LivePlot(const SeriesStore& store, const QString& title, const QString& valueLabel,
                   QWidget* parent)
    : QWidget(parent), store_(store), title_(title), plot_(new QCustomPlot(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(plot_);
    setAccessibleName(title);
    plot_->setAccessibleName(title);
    plot_->setToolTip(tr("%1: the mouse wheel zooms the time axis, a rectangle dragged with the "
                         "left button zooms to it, a double-click returns to the live window")
                          .arg(title));
    setMinimumHeight(160);

    // Measured (see the header): fast polylines without antialiasing.
    plot_->setPlottingHints(QCP::phFastPolylines | QCP::phCacheLabels);
    plot_->setNotAntialiasedElements(QCP::aeAll);

    plot_->plotLayout()->insertRow(0);
    auto* titleElement = new QCPTextElement(plot_, title, QFont(font().family(), 10, QFont::Bold));
    plot_->plotLayout()->addElement(0, 0, titleElement);
    plot_->xAxis->setLabel(tr("Time (s)"));
    plot_->yAxis->setLabel(valueLabel);
    plot_->legend->setVisible(true);
    plot_->legend->setFont(QFont(font().family(), 8));
    plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);

    // Zoom on the time axis only: the value axis fits the data.
    plot_->setInteraction(QCP::iRangeZoom, true);
    plot_->axisRect()->setRangeZoom(Qt::Horizontal);
    plot_->axisRect()->setRangeZoomAxes(plot_->xAxis, nullptr);
    plot_->setSelectionRectMode(QCP::srmZoom);
    connect(plot_->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
            &LivePlot::onTimeAxisChanged);
    connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] { emit zoomResetRequested(); });
}

LivePlot::~LivePlot() = default;

void LivePlot::addChannel(std::size_t storeChannel, const QString& name, const QColor& colour,
                          ValueAxis axis) {
    QCPAxis* valueAxis = axis == ValueAxis::Left ? plot_->yAxis : plot_->yAxis2;
    if (axis == ValueAxis::Right) {
        plot_->yAxis2->setVisible(true);
    }
    QCPGraph* graph = plot_->addGraph(plot_->xAxis, valueAxis);
    graph->setName(name);
    graph->setPen(QPen(colour, 1.0));
    graph->setAdaptiveSampling(false);  // the store has decimated already
    channels_.push_back(Channel{storeChannel, colour, axis, graph});
}

void LivePlot::setRightAxisLabel(const QString& label) {
    plot_->yAxis2->setVisible(true);
    plot_->yAxis2->setLabel(label);
}

QColor LivePlot::limitColour() {
    return QColor(200, 0, 40);
}

void LivePlot::setLimitLines(double lower, double upper) {
    if (lowerLimit_ == nullptr) {
        QPen pen(limitColour(), 2.0, Qt::DashLine);
        lowerLimit_ = horizontalLine(plot_, pen);
        upperLimit_ = horizontalLine(plot_, pen);
    }
    placeHorizontal(lowerLimit_, lower);
    placeHorizontal(upperLimit_, upper);
    limits_ = std::pair{lower, upper};
}

void LivePlot::clearLimitLines() {
    if (lowerLimit_ != nullptr) {
        plot_->removeItem(lowerLimit_);
        plot_->removeItem(upperLimit_);
        lowerLimit_ = upperLimit_ = nullptr;
    }
    limits_.reset();
}

void LivePlot::showTimeRange(double t0S, double t1S) {
    settingRange_ = true;
    plot_->xAxis->setRange(t0S, t1S);
    settingRange_ = false;
    // One column per pixel of the plot area (its width before the first layout: the widget's).
    const int columns =
        std::max(plot_->axisRect()->width() > 1 ? plot_->axisRect()->width() : plot_->width(), 1);
    QVector<double> keys;
    QVector<double> values;
    for (Channel& channel : channels_) {
        decimatedLine(store_.decimate(channel.storeChannel, t0S, t1S, columns), keys, values);
        channel.graph->setData(keys, values, true);
    }
    fitValueAxes();
    plot_->replot(QCustomPlot::rpImmediateRefresh);
}

void LivePlot::fitValueAxes() {
    for (const ValueAxis axis : {ValueAxis::Left, ValueAxis::Right}) {
        double low = std::numeric_limits<double>::infinity();
        double high = -low;
        for (const Channel& channel : channels_) {
            if (channel.axis != axis) {
                continue;
            }
            bool found = false;
            const QCPRange range = channel.graph->getValueRange(found);
            if (found) {
                low = std::min(low, range.lower);
                high = std::max(high, range.upper);
            }
        }
        if (axis == ValueAxis::Left && limits_) {
            low = std::min(low, limits_->first);
            high = std::max(high, limits_->second);
        }
        if (!std::isfinite(low) || !std::isfinite(high)) {
            continue;  // nothing to show: the axis stays as it was
        }
        // A flat line still gets an axis of some height; 5 % of room above and below.
        const double span = high - low;
        const double pad = span > 0.0 ? 0.05 * span : std::max(std::abs(high) * 0.05, 1e-3);
        QCPAxis* valueAxis = axis == ValueAxis::Left ? plot_->yAxis : plot_->yAxis2;
        valueAxis->setRange(low - pad, high + pad);
    }
}

int LivePlot::plotWidthPx() const {
    // Before the first layout the plot area has no width yet: the widget's then.
    const int width = plot_->axisRect()->width() > 1 ? plot_->axisRect()->width() : plot_->width();
    return std::max(width, 1);
}

std::pair<double, double> LivePlot::timeRange() const {
    return {plot_->xAxis->range().lower, plot_->xAxis->range().upper};
}

int LivePlot::drawnPointCount(std::size_t index) const {
    return channels_.at(index).graph->dataCount();
}

void LivePlot::onTimeAxisChanged(const QCPRange& range) {
    if (!settingRange_) {
        emit timeRangeChosen(range.lower, range.upper);
    }
}

}  // namespace m3::ui
