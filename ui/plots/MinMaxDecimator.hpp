#pragma once
// Reduces samples to one extent per pixel column of a time window: min and max (so that a
// single-sample spike is never lost, whatever the zoom) and the first and last samples (so that
// consecutive columns join into a continuous line). Plain C++, no Qt.
#include <cstddef>
#include <vector>

namespace m3::ui {

/// What one pixel column holds; the times say where to put each value on the time axis, in the
/// order first <= (min, max in the order they occurred) <= last.
struct ColumnExtent {
    int column = 0;
    double firstTimeS = 0.0;
    double minTimeS = 0.0;
    double maxTimeS = 0.0;
    double lastTimeS = 0.0;
    float first = 0.0F;
    float min = 0.0F;
    float max = 0.0F;
    float last = 0.0F;
};

class MinMaxDecimator {
  public:
    /// The window [t0S, t1S] split into `columns` columns of equal duration. An empty window
    /// (t1S <= t0S) or no columns takes nothing.
    MinMaxDecimator(double t0S, double t1S, int columns);

    /// One sample; outside the window or NaN (a channel with no value this cycle): skipped.
    /// Samples must come in increasing time.
    void add(double timeS, float value);

    /// A span already reduced to min/max/first/last (the store's older history); placed in the
    /// column of its first time, its min and max at its middle.
    void addReduced(double firstTimeS, double lastTimeS, float min, float max, float first,
                    float last);

    /// The columns that received at least one sample, in column order.
    const std::vector<ColumnExtent>& columns() const { return extents_; }
    std::vector<ColumnExtent> take() { return std::move(extents_); }

    int columnOf(double timeS) const;

  private:
    ColumnExtent& extentFor(int column, double timeS, float value);

    double t0S_;
    double t1S_;
    int columnCount_;
    double columnsPerS_;
    std::vector<ColumnExtent> extents_;
};

}  // namespace m3::ui
