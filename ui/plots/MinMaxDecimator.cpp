#include "ui/plots/MinMaxDecimator.hpp"

#include <algorithm>
#include <cmath>

namespace m3::ui {

MinMaxDecimator::MinMaxDecimator(double t0S, double t1S, int columns)
    : t0S_(t0S),
      t1S_(t1S),
      columnCount_(t1S > t0S ? std::max(columns, 0) : 0),
      columnsPerS_(t1S > t0S ? static_cast<double>(columnCount_) / (t1S - t0S) : 0.0) {
    extents_.reserve(static_cast<std::size_t>(columnCount_));
}

int MinMaxDecimator::columnOf(double timeS) const {
    const auto column = static_cast<int>(std::floor((timeS - t0S_) * columnsPerS_));
    // t1 itself belongs to the last column, not to one past it.
    return std::clamp(column, 0, columnCount_ - 1);
}

ColumnExtent& MinMaxDecimator::extentFor(int column, double timeS, float value) {
    if (extents_.empty() || extents_.back().column != column) {
        extents_.push_back(
            ColumnExtent{column, timeS, timeS, timeS, timeS, value, value, value, value});
    }
    return extents_.back();
}

void MinMaxDecimator::add(double timeS, float value) {
    if (columnCount_ == 0 || std::isnan(value) || !(timeS >= t0S_ && timeS <= t1S_)) {
        return;
    }
    ColumnExtent& extent = extentFor(columnOf(timeS), timeS, value);
    if (value < extent.min) {
        extent.min = value;
        extent.minTimeS = timeS;
    }
    if (value > extent.max) {
        extent.max = value;
        extent.maxTimeS = timeS;
    }
    extent.last = value;
    extent.lastTimeS = timeS;
}

void MinMaxDecimator::addReduced(double firstTimeS, double lastTimeS, float min, float max,
                                 float first, float last) {
    if (columnCount_ == 0 || std::isnan(min) || std::isnan(max) || lastTimeS < t0S_ ||
        firstTimeS > t1S_) {
        return;
    }
    const double startS = std::max(firstTimeS, t0S_);
    const double endS = std::min(lastTimeS, t1S_);
    const double middleS = 0.5 * (startS + endS);
    const bool isNew = extents_.empty() || extents_.back().column != columnOf(startS);
    ColumnExtent& extent = extentFor(columnOf(startS), startS, std::isnan(first) ? min : first);
    if (isNew || min < extent.min) {
        extent.min = min;
        extent.minTimeS = middleS;
    }
    if (isNew || max > extent.max) {
        extent.max = max;
        extent.maxTimeS = middleS;
    }
    extent.last = std::isnan(last) ? max : last;
    extent.lastTimeS = endS;
}

}  // namespace m3::ui
