// The live plots' library choice (ui/plots/LivePlot.hpp): one chart of 3 channels, 800 x 300 px,
// redrawn into a QImage offscreen for the last 10 s and for the whole of a 30 min run at 330 Hz
// (594 000 samples per channel, all at full rate: the store's worst case), with Qt Charts
// (QLineSeries::replace with the decimated points), QCustomPlot (QCPGraph::setData with the same
// points, drawn by toPainter) and a plain QPainter polyline. Every redraw decimates afresh (min,
// max, first, last per pixel column); `Decimate` alone is that share. Side by side in one run.
#include <benchmark/benchmark.h>

#include <qcustomplot.h>
#include <QApplication>
#include <QGraphicsScene>
#include <QImage>
#include <QPainter>
#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <array>
#include <cmath>

#include "ui/plots/SeriesStore.hpp"

namespace m3::ui {
namespace {

constexpr int kWidthPx = 800;
constexpr int kHeightPx = 300;
constexpr int kPlotColumns = 720;  // the plot area inside the axes
constexpr double kRunS = 1800.0;
constexpr double kRateHz = 330.0;
constexpr int kChannels = 3;

const SeriesStore& thirtyMinuteRun() {
    static const SeriesStore store = [] {
        SeriesStore s(kChannels, SeriesStore::Options{kRunS + 1.0, 1.0});
        const auto count = static_cast<int>(kRunS * kRateHz);
        for (int i = 0; i < count; ++i) {
            const double t = i / kRateHz;
            const std::array<float, kChannels> v{static_cast<float>(std::sin(t)),
                                                 static_cast<float>(0.5 * std::cos(3.0 * t)),
                                                 static_cast<float>(0.1 * std::sin(40.0 * t))};
            s.append(t, v);
        }
        return s;
    }();
    return store;
}

struct Window {
    double t0S;
    double t1S;
};
Window windowOf(const benchmark::State& state) {
    const double lastS = thirtyMinuteRun().lastTimeS();
    return {lastS - static_cast<double>(state.range(0)), lastS};
}

// The decimated line of one channel as (time, value) points in time order.
template <typename AddPoint>
void decimatedLine(std::size_t channel, Window w, AddPoint&& addPoint) {
    for (const ColumnExtent& c : thirtyMinuteRun().decimate(channel, w.t0S, w.t1S, kPlotColumns)) {
        addPoint(c.firstTimeS, c.first);
        if (c.minTimeS <= c.maxTimeS) {
            addPoint(c.minTimeS, c.min);
            addPoint(c.maxTimeS, c.max);
        } else {
            addPoint(c.maxTimeS, c.max);
            addPoint(c.minTimeS, c.min);
        }
        addPoint(c.lastTimeS, c.last);
    }
}

void Decimate(benchmark::State& state) {
    const Window w = windowOf(state);
    for (auto _ : state) {
        std::size_t points = 0;
        for (std::size_t c = 0; c < kChannels; ++c) {
            decimatedLine(c, w, [&](double, float) { ++points; });
        }
        benchmark::DoNotOptimize(points);
    }
}

void QtCharts(benchmark::State& state) {
    const Window w = windowOf(state);
    QGraphicsScene scene;
    auto* chart = new QChart;
    scene.addItem(chart);
    chart->resize(kWidthPx, kHeightPx);
    chart->legend()->hide();
    chart->setAnimationOptions(QChart::NoAnimation);
    auto* xAxis = new QValueAxis;
    auto* yAxis = new QValueAxis;
    chart->addAxis(xAxis, Qt::AlignBottom);
    chart->addAxis(yAxis, Qt::AlignLeft);
    std::array<QLineSeries*, kChannels> series{};
    for (auto& s : series) {
        s = new QLineSeries;
        chart->addSeries(s);
        s->attachAxis(xAxis);
        s->attachAxis(yAxis);
    }
    QImage image(kWidthPx, kHeightPx, QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state) {
        for (std::size_t c = 0; c < kChannels; ++c) {
            QList<QPointF> points;
            points.reserve(4 * kPlotColumns);
            decimatedLine(c, w, [&](double t, float v) { points.append(QPointF(t, v)); });
            series[c]->replace(points);
        }
        xAxis->setRange(w.t0S, w.t1S);
        yAxis->setRange(-1.1, 1.1);
        QCoreApplication::processEvents();
        image.fill(Qt::white);
        QPainter painter(&image);
        scene.render(&painter);
        painter.end();
        benchmark::DoNotOptimize(image.constBits());
    }
}

// QCustomPlot as it comes (antialiased graphs), and with its fast polylines and no antialiasing
// (what LivePlot uses: the decimated line is dense vertical strokes, antialiasing buys nothing).
void qCustomPlotRedraws(benchmark::State& state, bool fast) {
    const Window w = windowOf(state);
    QCustomPlot plot;
    plot.resize(kWidthPx, kHeightPx);
    if (fast) {
        plot.setPlottingHints(QCP::phFastPolylines | QCP::phCacheLabels);
        plot.setNotAntialiasedElements(QCP::aeAll);
    }
    std::array<QCPGraph*, kChannels> graphs{};
    for (auto& g : graphs) {
        g = plot.addGraph();
        g->setAdaptiveSampling(false);  // already decimated
    }
    QImage image(kWidthPx, kHeightPx, QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state) {
        for (std::size_t c = 0; c < kChannels; ++c) {
            QVector<double> keys;
            QVector<double> values;
            keys.reserve(4 * kPlotColumns);
            values.reserve(4 * kPlotColumns);
            decimatedLine(c, w, [&](double t, float v) {
                keys.append(t);
                values.append(v);
            });
            graphs[c]->setData(keys, values, true);
        }
        plot.xAxis->setRange(w.t0S, w.t1S);
        plot.yAxis->setRange(-1.1, 1.1);
        image.fill(Qt::white);
        QCPPainter painter(&image);
        plot.toPainter(&painter, kWidthPx, kHeightPx);
        painter.end();
        benchmark::DoNotOptimize(image.constBits());
    }
}

void QCustomPlotDefault(benchmark::State& state) {
    qCustomPlotRedraws(state, false);
}
void QCustomPlotFast(benchmark::State& state) {
    qCustomPlotRedraws(state, true);
}

void PlainQPainter(benchmark::State& state) {
    const Window w = windowOf(state);
    QImage image(kWidthPx, kHeightPx, QImage::Format_ARGB32_Premultiplied);
    const double xScale = kPlotColumns / (w.t1S - w.t0S);
    for (auto _ : state) {
        image.fill(Qt::white);
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing, false);
        painter.drawRect(60, 10, kPlotColumns, kHeightPx - 40);
        for (std::size_t c = 0; c < kChannels; ++c) {
            QList<QPointF> points;
            points.reserve(4 * kPlotColumns);
            decimatedLine(c, w, [&](double t, float v) {
                points.append(QPointF(60.0 + (t - w.t0S) * xScale, 140.0 - 120.0 * v));
            });
            painter.setPen(
                QPen(QColor::fromHsv(static_cast<int>(c) * 120, 255, 200), 0));  // cosmetic
            painter.drawPolyline(points.constData(), static_cast<int>(points.size()));
        }
        painter.end();
        benchmark::DoNotOptimize(image.constBits());
    }
}

// Windows in seconds: the last 10 s, and the whole run.
BENCHMARK(Decimate)->Arg(10)->Arg(1799)->Unit(benchmark::kMillisecond);
BENCHMARK(QtCharts)->Arg(10)->Arg(1799)->Unit(benchmark::kMillisecond);
BENCHMARK(QCustomPlotDefault)->Arg(10)->Arg(1799)->Unit(benchmark::kMillisecond);
BENCHMARK(QCustomPlotFast)->Arg(10)->Arg(1799)->Unit(benchmark::kMillisecond);
BENCHMARK(PlainQPainter)->Arg(10)->Arg(1799)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace m3::ui

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    m3::ui::thirtyMinuteRun();  // built once, outside the timings
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
