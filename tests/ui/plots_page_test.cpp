// The live plots page offscreen (QT_QPA_PLATFORM=offscreen): the window shows the last 10 s of
// a minute at 330 Hz, pause freezes the range while the data accumulate and resume catches up,
// a zoom holds, the CSV holds exactly the window's samples, the PNG is the page with its lines
// and limit lines, and the cost of appending and redrawing over a whole run (a figure, printed
// and recorded, not a pass/fail).
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <string>
#include <vector>

#include "ui/plots/LivePlot.hpp"
#include "ui/plots/PlotFrameChannels.hpp"
#include "ui/plots/PlotsPage.hpp"

#include <qcustomplot.h>

namespace m3::ui {
namespace {

constexpr double kRateHz = 330.0;

PlotFrame frameAt(int i) {
    PlotFrame f;
    f.timeS = i / kRateHz;
    const auto t = static_cast<float>(f.timeS);
    for (std::size_t a = 0; a < 3; ++a) {
        f.cabinErrorMm[a] = std::sin(t + static_cast<float>(a)) * (1.0F + static_cast<float>(a));
        f.feedErrorMm[a] = 0.01F * std::cos(3.0F * t + static_cast<float>(a));
    }
    f.orientationErrorArcmin = 0.2F + 0.1F * std::sin(t);
    for (std::size_t c = 0; c < 6; ++c) {
        f.tensionsN[c] = 2000.0F + 300.0F * static_cast<float>(c) + 200.0F * std::sin(t);
        f.legStrokesM[c] = 0.02F * std::sin(t + static_cast<float>(c));
    }
    f.thetaDeg = 0.001F * static_cast<float>(i);
    f.plannerMs = 1.5F + 0.5F * std::sin(7.0F * t);
    return f;
}

std::vector<PlotFrame> frames(int first, int count) {
    std::vector<PlotFrame> result;
    result.reserve(static_cast<std::size_t>(count));
    for (int i = first; i < first + count; ++i) {
        result.push_back(frameAt(i));
    }
    return result;
}

void processEventsFor(int ms) {
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < ms) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    }
}

void expectRange(const PlotsPage& page, double t0S, double t1S) {
    for (std::size_t c = 0; c < PlotsPage::kChartCount; ++c) {
        const auto [shown0S, shown1S] = page.chart(static_cast<PlotsPage::Chart>(c))->timeRange();
        EXPECT_NEAR(shown0S, t0S, 1e-9) << c;
        EXPECT_NEAR(shown1S, t1S, 1e-9) << c;
    }
}

struct PlotsPageTest : ::testing::Test {
    PlotsPage page;
    PlotsPageTest() {
        page.resize(1400, 900);
        page.show();
        QCoreApplication::processEvents();
    }
};

TEST_F(PlotsPageTest, TenSecondWindowShowsTheLastTenSecondsOfAMinute) {
    const auto minute = frames(0, 330 * 60);
    page.appendMany(minute);
    page.setWindowSeconds(10.0);
    const std::size_t before = page.redrawCount();
    processEventsFor(150);  // the timer redraws: no redrawNow()
    EXPECT_GT(page.redrawCount(), before);
    EXPECT_LE(page.redrawCount() - before, 2U);  // new data once: one redraw, not one per tick
    const double lastS = minute.back().timeS;
    expectRange(page, lastS - 10.0, lastS);
    // Decimated: at most 4 points per pixel column, never the 3300 samples (the columns are
    // the plot area's width at the last replot; the tick labels' width moves it by a few px).
    LivePlot* cabin = page.chart(PlotsPage::Chart::CabinError);
    EXPECT_GT(cabin->drawnPointCount(0), 100);
    EXPECT_LE(cabin->drawnPointCount(0), 4 * (cabin->customPlot()->axisRect()->width() + 10));

    page.setWindowSeconds(PlotsPage::kWholeRun);
    page.redrawNow();
    expectRange(page, 0.0, lastS);
}

TEST_F(PlotsPageTest, PauseFreezesTheRangeWhileAppendsContinueAndResumeCatchesUp) {
    page.appendMany(frames(0, 330 * 60));
    page.setWindowSeconds(10.0);
    page.redrawNow();
    const auto shown = page.chart(PlotsPage::Chart::Tensions)->timeRange();

    page.setPaused(true);
    page.appendMany(frames(330 * 60, 330 * 5));
    processEventsFor(120);
    expectRange(page, shown.first, shown.second);
    EXPECT_NEAR(page.store().lastTimeS(), (330 * 65 - 1) / kRateHz, 1e-9);  // still recorded

    page.setPaused(false);
    processEventsFor(120);
    const double lastS = page.store().lastTimeS();
    expectRange(page, lastS - 10.0, lastS);
}

TEST_F(PlotsPageTest, AZoomHoldsUntilReset) {
    page.appendMany(frames(0, 330 * 60));
    page.setWindowSeconds(30.0);
    page.redrawNow();
    // As a wheel turn or a rubber band would: the time axis of one chart moves.
    page.chart(PlotsPage::Chart::FeedError)->customPlot()->xAxis->setRange(12.0, 18.0);
    EXPECT_TRUE(page.isZoomed());
    page.appendMany(frames(330 * 60, 330));
    processEventsFor(100);
    expectRange(page, 12.0, 18.0);
    page.resetZoom();
    processEventsFor(100);
    const double lastS = page.store().lastTimeS();
    expectRange(page, lastS - 30.0, lastS);
}

TEST_F(PlotsPageTest, WheelAndRubberBandZoomTheTimeAxisOfEveryChart) {
    page.appendMany(frames(0, 330 * 60));
    page.setWindowSeconds(60.0);
    page.redrawNow();
    QCustomPlot* plot = page.chart(PlotsPage::Chart::Tensions)->customPlot();
    const QPointF centre = plot->axisRect()->rect().center();
    QWheelEvent wheel(centre, plot->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(plot, &wheel);
    ASSERT_TRUE(page.isZoomed());
    const auto [wheel0S, wheel1S] = page.displayedRange();
    EXPECT_LT(wheel1S - wheel0S, 59.0);  // zoomed in
    EXPECT_GT(wheel0S, 0.0);
    processEventsFor(80);
    expectRange(page, wheel0S, wheel1S);  // every chart follows

    // A rectangle dragged over the middle fifth of the plot area zooms the time axis to it.
    page.resetZoom();
    page.redrawNow();
    const QRect area = plot->axisRect()->rect();
    const QPointF from(area.left() + 0.4 * area.width(), area.top() + 10);
    const QPointF to(area.left() + 0.6 * area.width(), area.bottom() - 10);
    const double expected0S = plot->xAxis->pixelToCoord(from.x());
    const double expected1S = plot->xAxis->pixelToCoord(to.x());
    QMouseEvent press(QEvent::MouseButtonPress, from, plot->mapToGlobal(from), Qt::LeftButton,
                      Qt::LeftButton, Qt::NoModifier);
    QMouseEvent move(QEvent::MouseMove, to, plot->mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QMouseEvent release(QEvent::MouseButtonRelease, to, plot->mapToGlobal(to), Qt::LeftButton,
                        Qt::NoButton, Qt::NoModifier);
    QCoreApplication::sendEvent(plot, &press);
    QCoreApplication::sendEvent(plot, &move);
    QCoreApplication::sendEvent(plot, &release);
    ASSERT_TRUE(page.isZoomed());
    processEventsFor(80);
    const auto [band0S, band1S] = page.displayedRange();
    EXPECT_NEAR(band0S, expected0S, 0.2);
    EXPECT_NEAR(band1S, expected1S, 0.2);
    expectRange(page, band0S, band1S);
}

std::vector<std::string> splitFields(const std::string& line) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        fields.push_back(line.substr(start, comma - start));
        if (comma == std::string::npos) {
            return fields;
        }
        start = comma + 1;
    }
}

TEST_F(PlotsPageTest, CsvHoldsExactlyTheWindowsSamplesAtFullRate) {
    auto minute = frames(0, 330 * 60);
    minute[19500].tensionsN[2] = std::numeric_limits<float>::quiet_NaN();  // in the window
    page.appendMany(minute);
    page.setWindowSeconds(10.0);
    const auto [t0S, t1S] = page.displayedRange();

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("window.csv"));
    QString error;
    ASSERT_TRUE(page.exportCsv(path, &error)) << error.toStdString();
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const std::string text = file.readAll().toStdString();

    std::vector<std::string> lines;
    for (std::size_t start = 0; start < text.size();) {
        const std::size_t end = text.find('\n', start);
        lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    std::string header;
    for (const auto& column : kCsvColumns) {
        if (!header.empty()) {
            header.push_back(',');
        }
        header.append(column);
    }
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines[0], header);
    EXPECT_EQ(lines[0].substr(0, 24), "time_s,cabin_error_x_mm,");
    EXPECT_NE(lines[0].find(",tension_1_N,"), std::string::npos);
    EXPECT_NE(lines[0].find(",leg_stroke_6_m,theta_deg,planner_ms"), std::string::npos);

    std::vector<const PlotFrame*> inside;
    for (const PlotFrame& f : minute) {
        if (f.timeS >= t0S && f.timeS <= t1S) {
            inside.push_back(&f);
        }
    }
    ASSERT_EQ(inside.size(), 3301U);  // 10 s at 330 Hz, both ends
    ASSERT_EQ(lines.size(), inside.size() + 1);
    for (std::size_t r = 0; r < inside.size(); ++r) {
        const auto fields = splitFields(lines[r + 1]);
        ASSERT_EQ(fields.size(), kCsvColumns.size()) << r;
        double timeS = 0.0;
        std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), timeS);
        EXPECT_EQ(timeS, inside[r]->timeS) << r;
        const auto expected = channelValues(*inside[r]);
        for (std::size_t c = 0; c < channel::kCount; ++c) {
            const std::string& field = fields[c + 1];
            if (std::isnan(expected[c])) {
                EXPECT_TRUE(field.empty()) << r << " " << c;
                continue;
            }
            float value = 0.0F;
            std::from_chars(field.data(), field.data() + field.size(), value);
            EXPECT_EQ(value, expected[c]) << r << " " << c << " " << field;
        }
    }
}

TEST(PlotsPageHistory, CsvOfAWindowReachingIntoTheHistoryHoldsItsFullRatePartOnly) {
    // Full rate for the last 20 s only: the whole run's CSV starts there (the older samples
    // exist as min/max buckets, drawn but not exported). A frame back in time is refused.
    PlotsPage page(SeriesStore::Options{20.0, 1.0});
    page.appendMany(frames(0, 330 * 60));
    page.append(frameAt(100));
    EXPECT_EQ(page.store().rejectedCount(), 1U);
    page.setWindowSeconds(PlotsPage::kWholeRun);
    EXPECT_DOUBLE_EQ(page.displayedRange().first, 0.0);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("whole.csv"));
    ASSERT_TRUE(page.exportCsv(path));
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = file.readAll().split('\n');
    // Header, the samples of the last 20 s (20 * 330 + 1), and the empty piece after the last \n.
    EXPECT_NEAR(static_cast<double>(lines.size()), 1 + 20 * 330 + 1 + 1, 1.0);
    EXPECT_NEAR(lines[1].split(',')[0].toDouble(), page.store().lastTimeS() - 20.0, 0.01);
}

int pixelsOf(const QImage& image, const QColor& colour) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            if (image.pixelColor(x, y).rgb() == colour.rgb()) {
                ++count;
            }
        }
    }
    return count;
}

TEST_F(PlotsPageTest, PngIsThePageWithItsLinesAndLimitLines) {
    page.appendMany(frames(0, 330 * 60));
    page.setWindowSeconds(30.0);
    page.setTensionLimits(500.0, 4500.0);
    page.setStrokeLimits(-0.05, 0.05);

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("page.png"));
    QString error;
    ASSERT_TRUE(page.exportPng(path, &error)) << error.toStdString();
    const QImage image(path);
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(image.size(), page.size() * page.devicePixelRatio());
    const QColor first = page.chart(PlotsPage::Chart::CabinError)->channelColour(0);
    EXPECT_GT(pixelsOf(image, first), 500);
    EXPECT_GT(pixelsOf(image, LivePlot::limitColour()), 500);

    // Per chart: the limit lines are on the tension and stroke charts only.
    const QString tensionsPath = dir.filePath(QStringLiteral("tensions.png"));
    ASSERT_TRUE(page.exportChartPng(PlotsPage::Chart::Tensions, tensionsPath));
    const QImage tensions(tensionsPath);
    EXPECT_EQ(tensions.size(), page.chart(PlotsPage::Chart::Tensions)->size());
    EXPECT_GT(pixelsOf(tensions, LivePlot::limitColour()), 300);
    for (std::size_t c = 0; c < 6; ++c) {
        EXPECT_GT(pixelsOf(tensions, page.chart(PlotsPage::Chart::Tensions)->channelColour(c)), 100)
            << c;
    }
    const QString cabinPath = dir.filePath(QStringLiteral("cabin.png"));
    ASSERT_TRUE(page.exportChartPng(PlotsPage::Chart::CabinError, cabinPath));
    EXPECT_EQ(pixelsOf(QImage(cabinPath), LivePlot::limitColour()), 0);
    // The tension chart's value axis holds both limits and the data.
    const QCPRange tensionAxis =
        page.chart(PlotsPage::Chart::Tensions)->customPlot()->yAxis->range();
    EXPECT_LT(tensionAxis.lower, 500.0);
    EXPECT_GT(tensionAxis.upper, 4500.0);
    image.save(QStringLiteral(M3_ARTEFACT_DIR "/plots_page.png"));
}

// This thread's CPU time: the figure that the shared machine's load does not inflate.
double threadCpuMs() {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

TEST_F(PlotsPageTest, NewDataRedrawAboutOncePerPixelColumnAtMost30Hz) {
    page.appendMany(frames(0, 330 * 60));
    page.setWindowSeconds(10.0);
    processEventsFor(100);
    // 1 s of the live stream in 30 Hz batches: with 10 s over some 650 px a column is 15 ms, so
    // the timer's 30 Hz bounds the redraws.
    const auto countRedrawsOverOneSecond = [&](int firstFrame) {
        const std::size_t before = page.redrawCount();
        QElapsedTimer clock;
        clock.start();
        int next = firstFrame;
        while (clock.elapsed() < 1000) {
            page.appendMany(frames(next, 11));
            next += 11;
            processEventsFor(33);
        }
        return std::pair{page.redrawCount() - before, next};
    };
    auto [liveRedraws, next] = countRedrawsOverOneSecond(330 * 60);
    EXPECT_LE(liveRedraws, 31U);
    EXPECT_GE(liveRedraws, 5U);  // a loaded machine may skip ticks
    // The whole run (61 s over some 650 px: 94 ms a column): about 10 a second.
    page.setWindowSeconds(PlotsPage::kWholeRun);
    processEventsFor(50);
    const auto [wholeRedraws, unused] = countRedrawsOverOneSecond(next);
    EXPECT_LE(wholeRedraws, 12U);
    EXPECT_GE(wholeRedraws, 2U);
    std::printf("redraws in 1 s of 330 Hz data: %zu with the 10 s window, %zu with the whole run\n",
                liveRedraws, wholeRedraws);
}

TEST_F(PlotsPageTest, EveryControlHasAnAccessibleNameAndATooltipNamingItsShortcut) {
    int controls = 0;
    for (QWidget* w : page.findChildren<QWidget*>()) {
        if (qobject_cast<QAbstractButton*>(w) == nullptr &&
            qobject_cast<QComboBox*>(w) == nullptr) {
            continue;
        }
        ++controls;
        EXPECT_FALSE(w->accessibleName().isEmpty()) << w->metaObject()->className();
        EXPECT_TRUE(w->toolTip().contains(QLatin1Char('('))) << w->accessibleName().toStdString();
    }
    EXPECT_EQ(controls, 5);  // window, pause, reset zoom, PNG, CSV
    for (std::size_t c = 0; c < PlotsPage::kChartCount; ++c) {
        EXPECT_FALSE(page.chart(static_cast<PlotsPage::Chart>(c))->accessibleName().isEmpty());
    }
}

double medianOf(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

// A 30 min run at 330 Hz arriving as the console gets it (11 frames per 30 Hz tick), redrawn
// every simulated 5 s, with the 10 s window and with the whole run. The figures go to the
// README's note; no bound is asserted (a shared machine).
TEST_F(PlotsPageTest, MeasuredAppendAndRedrawCostOverAWholeRun) {
    using Clock = std::chrono::steady_clock;
    const int total = static_cast<int>(1800 * kRateHz);
    const int chunk = 11;
    std::vector<double> liveMs;
    std::vector<double> wholeMs;
    std::vector<double> liveCpuMs;
    std::vector<double> wholeCpuMs;
    double appendS = 0.0;
    for (int i = 0; i < total; i += chunk) {
        const auto batch = frames(i, std::min(chunk, total - i));
        const auto a0 = Clock::now();
        page.appendMany(batch);
        appendS += std::chrono::duration<double>(Clock::now() - a0).count();
        if ((i / chunk) % 150 == 0) {  // every 5 s of the run
            for (const double windowS : {10.0, PlotsPage::kWholeRun}) {
                page.setWindowSeconds(windowS);
                const auto r0 = Clock::now();
                const double cpu0Ms = threadCpuMs();
                page.redrawNow();
                const double ms =
                    std::chrono::duration<double, std::milli>(Clock::now() - r0).count();
                (windowS == 10.0 ? liveMs : wholeMs).push_back(ms);
                (windowS == 10.0 ? liveCpuMs : wholeCpuMs).push_back(threadCpuMs() - cpu0Ms);
            }
        }
    }
    const double appendNsPerFrame = appendS * 1e9 / total;
    std::printf(
        "plots: %d frames; append %.0f ns a frame; page redraw (6 charts, 1400x900), "
        "median wall / CPU: 10 s window %.2f / %.2f ms, whole run %.2f / %.2f ms (the "
        "last, at 30 min: %.2f / %.2f ms); store %.1f MB\n",
        total, appendNsPerFrame, medianOf(liveMs), medianOf(liveCpuMs), medianOf(wholeMs),
        medianOf(wholeCpuMs), wholeMs.back(), wholeCpuMs.back(),
        static_cast<double>(page.store().memoryBytes()) / 1e6);
    RecordProperty("append_ns_per_frame", std::to_string(appendNsPerFrame));
    RecordProperty("redraw_10s_median_ms", std::to_string(medianOf(liveMs)));
    RecordProperty("redraw_whole_run_median_ms", std::to_string(medianOf(wholeMs)));
    RecordProperty("redraw_10s_median_cpu_ms", std::to_string(medianOf(liveCpuMs)));
    RecordProperty("redraw_whole_run_median_cpu_ms", std::to_string(medianOf(wholeCpuMs)));
    EXPECT_EQ(page.store().lastTimeS(), (total - 1) / kRateHz);
}

}  // namespace
}  // namespace m3::ui
