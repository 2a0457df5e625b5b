// PNG run plots: the file is written at the requested size and the series is drawn where its
// values say (a rising line leaves its colour low on the left and high on the right).
#include <gtest/gtest.h>

#include <unistd.h>
#include <QImage>

#include "app/plots/PngPlot.hpp"

namespace m3::plots {
namespace {

int colouredRowInColumn(const QImage& image, int column, int top, int bottom) {
    for (int y = top; y < bottom; ++y) {
        const QColor c = image.pixelColor(column, y);
        if (c.blue() > 150 && c.red() < 120 && c.green() < 170) return y;  // the first series' blue
    }
    return -1;
}

TEST(PngPlot, RisingSeriesIsDrawnRising) {
    Chart chart{"rising", "t (s)", "y (mm)", {{"y", {}, {}}}};
    for (int i = 0; i <= 100; ++i) {
        chart.series[0].x.push_back(i);
        chart.series[0].y.push_back(i);
    }
    const std::string path = ::testing::TempDir() + "plot_" + std::to_string(getpid()) + ".png";
    std::string error;
    ASSERT_TRUE(writePng(path, {chart, chart}, error, 800, 300)) << error;
    QImage image(QString::fromStdString(path));
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(image.width(), 800);
    EXPECT_EQ(image.height(), 600);  // two charts stacked
    // Inside the first chart's plot area (legend rows skipped): low on the left, high on the right.
    const int left = colouredRowInColumn(image, 120, 60, 250);
    const int right = colouredRowInColumn(image, 740, 40, 250);
    ASSERT_GE(left, 0);
    ASSERT_GE(right, 0);
    EXPECT_GT(left, right + 100);
}

TEST(PngPlot, UnwritablePathIsAnError) {
    std::string error;
    EXPECT_FALSE(writePng("/nonexistent-dir/x.png", {Chart{}}, error));
    EXPECT_NE(error.find("/nonexistent-dir/x.png"), std::string::npos);
}

}  // namespace
}  // namespace m3::plots
