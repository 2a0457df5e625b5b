#pragma once
// Line charts rendered to PNG (QImage + QPainter, no window): the run plots of
// `m3ctl simulate` in the manner of the paper's Figs. 6-8.
#include <string>
#include <vector>

namespace m3::plots {

struct Series {
    std::string name;
    std::vector<double> x;
    std::vector<double> y;
};

struct Chart {
    std::string title;
    std::string xLabel;
    std::string yLabel;
    std::vector<Series> series;
};

/// Writes the charts stacked vertically into one PNG of `width` x (`chartHeight` per chart).
/// Returns false with `error` set when the file cannot be written. Needs a QGuiApplication
/// (ensureGuiApplication() makes an offscreen one when there is none).
bool writePng(const std::string& path, const std::vector<Chart>& charts, std::string& error,
              int width = 1000, int chartHeight = 320);

/// Creates a QGuiApplication on the offscreen platform if the process has none yet.
void ensureGuiApplication();

}  // namespace m3::plots
