#include "app/plots/PngPlot.hpp"

#include <QFont>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <memory>

namespace m3::plots {

namespace {

const QColor kColours[] = {QColor(31, 119, 180), QColor(214, 39, 40),   QColor(44, 160, 44),
                           QColor(255, 127, 14), QColor(148, 103, 189), QColor(140, 86, 75)};

// A "nice" tick step (1, 2 or 5 times a power of ten) for about `count` ticks over `span`.
double tickStep(double span, int count) {
    const double raw = span / std::max(1, count);
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * power >= raw) return m * power;
    return 10.0 * power;
}

void drawChart(QPainter& p, const Chart& chart, const QRectF& area) {
    const QRectF plot = area.adjusted(80, 34, -20, -46);
    double xMin = INFINITY, xMax = -INFINITY, yMin = INFINITY, yMax = -INFINITY;
    for (const Series& s : chart.series)
        for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
            if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
            xMin = std::min(xMin, s.x[i]);
            xMax = std::max(xMax, s.x[i]);
            yMin = std::min(yMin, s.y[i]);
            yMax = std::max(yMax, s.y[i]);
        }
    if (!(xMax > xMin)) {
        xMin = 0.0;
        xMax = 1.0;
    }
    if (!(yMax > yMin)) {
        yMin -= 1.0;
        yMax += 1.0;
    }
    const double yPad = 0.05 * (yMax - yMin);
    yMin -= yPad;
    yMax += yPad;
    const auto mapX = [&](double x) {
        return plot.left() + (x - xMin) / (xMax - xMin) * plot.width();
    };
    const auto mapY = [&](double y) {
        return plot.bottom() - (y - yMin) / (yMax - yMin) * plot.height();
    };

    p.setPen(Qt::black);
    QFont title = p.font();
    title.setPointSize(11);
    title.setBold(true);
    p.setFont(title);
    p.drawText(QRectF(area.left(), area.top() + 6, area.width(), 22), Qt::AlignHCenter,
               QString::fromStdString(chart.title));
    QFont normal = title;
    normal.setBold(false);
    normal.setPointSize(9);
    p.setFont(normal);

    // Grid and tick labels.
    p.setPen(QPen(QColor(225, 225, 225), 1));
    const double xs = tickStep(xMax - xMin, 8);
    const double ys = tickStep(yMax - yMin, 6);
    for (double x = std::ceil(xMin / xs) * xs; x <= xMax + 1e-12; x += xs) {
        p.setPen(QPen(QColor(225, 225, 225), 1));
        p.drawLine(QPointF(mapX(x), plot.top()), QPointF(mapX(x), plot.bottom()));
        p.setPen(Qt::black);
        p.drawText(QRectF(mapX(x) - 40, plot.bottom() + 4, 80, 16), Qt::AlignHCenter,
                   QString::number(x, 'g', 4));
    }
    for (double y = std::ceil(yMin / ys) * ys; y <= yMax + 1e-12; y += ys) {
        p.setPen(QPen(QColor(225, 225, 225), 1));
        p.drawLine(QPointF(plot.left(), mapY(y)), QPointF(plot.right(), mapY(y)));
        p.setPen(Qt::black);
        p.drawText(QRectF(plot.left() - 76, mapY(y) - 8, 70, 16), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(std::abs(y) < 1e-12 * ys ? 0.0 : y, 'g', 4));
    }
    p.setPen(QPen(Qt::black, 1));
    p.drawRect(plot);
    p.drawText(QRectF(plot.left(), plot.bottom() + 22, plot.width(), 18), Qt::AlignHCenter,
               QString::fromStdString(chart.xLabel));
    p.save();
    p.translate(area.left() + 14, plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-plot.height() / 2, -10, plot.height(), 18), Qt::AlignHCenter,
               QString::fromStdString(chart.yLabel));
    p.restore();

    // Series and legend.
    p.setClipRect(plot);
    for (std::size_t k = 0; k < chart.series.size(); ++k) {
        const Series& s = chart.series[k];
        QPainterPath path;
        bool started = false;
        for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
            if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
                started = false;
                continue;
            }
            const QPointF pt(mapX(s.x[i]), mapY(s.y[i]));
            if (started)
                path.lineTo(pt);
            else
                path.moveTo(pt);
            started = true;
        }
        p.setPen(QPen(kColours[k % std::size(kColours)], 1.4));
        p.drawPath(path);
    }
    p.setClipping(false);
    double legendX = plot.left() + 8;
    for (std::size_t k = 0; k < chart.series.size(); ++k) {
        const QString name = QString::fromStdString(chart.series[k].name);
        p.setPen(QPen(kColours[k % std::size(kColours)], 3));
        p.drawLine(QPointF(legendX, plot.top() + 12), QPointF(legendX + 18, plot.top() + 12));
        p.setPen(Qt::black);
        const double w = p.fontMetrics().horizontalAdvance(name);
        p.drawText(QPointF(legendX + 22, plot.top() + 16), name);
        legendX += 34 + w;
    }
}

}  // namespace

void ensureGuiApplication() {
    if (QGuiApplication::instance() != nullptr) return;
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "m3ctl";
    static char* argv[] = {name, nullptr};
    static auto app = std::make_unique<QGuiApplication>(argc, argv);
}

bool writePng(const std::string& path, const std::vector<Chart>& charts, std::string& error,
              int width, int chartHeight) {
    ensureGuiApplication();
    QImage image(width, chartHeight * std::max<int>(1, static_cast<int>(charts.size())),
                 QImage::Format_RGB32);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        for (std::size_t i = 0; i < charts.size(); ++i)
            drawChart(painter, charts[i],
                      QRectF(0, static_cast<double>(i) * chartHeight, width, chartHeight));
    }
    if (!image.save(QString::fromStdString(path), "PNG")) {
        error = "cannot write " + path;
        return false;
    }
    return true;
}

}  // namespace m3::plots
