#include "ui/observations/VisibilityPlot.hpp"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "core/sky/UtcTime.hpp"

namespace m3::ui {

VisibilityPlot::VisibilityPlot(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("visibilityPlot"));
    setAccessibleName(tr("Visibility plot"));
    setToolTip(
        tr("Elevation of the selected source against UTC; the dashed line is the "
           "zenith-angle limit, shaded spans are too close to the Sun, green bars the "
           "windows it may be observed in, the vertical line now"));
    setMinimumSize(minimumSizeHint());
    message_ = tr("Select a source to see its visibility");
}

void VisibilityPlot::setCurve(const VisibilityCurve& curve) {
    curve_ = curve;
    nowUnixS_ = curve.nowUnixS;
    message_ = curve.error.empty() ? QString() : QString::fromStdString(curve.error);
    setAccessibleDescription(tr("%1: %2 windows, zenith-angle limit %3 deg")
                                 .arg(QString::fromStdString(curve.source.name))
                                 .arg(curve.windows.size())
                                 .arg(curve.maxZenithDeg));
    update();
}

void VisibilityPlot::clearCurve(const QString& message) {
    curve_ = VisibilityCurve{};
    message_ = message;
    update();
}

void VisibilityPlot::setNow(double utcUnixS) {
    if (std::abs(utcUnixS - nowUnixS_) < 1.0) return;
    nowUnixS_ = utcUnixS;
    update();
}

void VisibilityPlot::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const QRectF area = QRectF(rect()).adjusted(44, 10, -12, -28);
    p.setPen(palette().text().color());
    if (curve_.timesUnixS.size() < 2) {
        p.drawText(rect(), Qt::AlignCenter, message_);
        return;
    }
    const double t0 = curve_.fromUnixS, t1 = curve_.toUnixS;
    const double elLo =
        std::max(-90.0, std::floor(std::min(0.0, *std::min_element(curve_.elevationDeg.begin(),
                                                                   curve_.elevationDeg.end())) /
                                   30.0) *
                            30.0);
    const double elHi = 90.0;
    const auto x = [&](double t) { return area.left() + (t - t0) / (t1 - t0) * area.width(); };
    const auto y = [&](double el) {
        return area.bottom() - (el - elLo) / (elHi - elLo) * area.height();
    };

    // Too close to the Sun: shaded.
    const QColor sunShade(255, 200, 80, 70);
    for (std::size_t k = 0; k + 1 < curve_.timesUnixS.size(); ++k)
        if (curve_.sunSeparationDeg[k] < curve_.minSunSeparationDeg)
            p.fillRect(QRectF(QPointF(x(curve_.timesUnixS[k]), area.top()),
                              QPointF(x(curve_.timesUnixS[k + 1]), area.bottom())),
                       sunShade);
    // Windows: green bars under the plot.
    for (const sky::VisibilityWindow& w : curve_.windows)
        p.fillRect(QRectF(QPointF(x(w.startUnixS), area.bottom() + 2),
                          QPointF(x(w.endUnixS), area.bottom() + 7)),
                   QColor(40, 160, 60));

    // Axes and grid: every 30 deg, every 2 h.
    QPen grid(palette().mid().color(), 0.5, Qt::DotLine);
    p.setPen(grid);
    for (double el = elLo; el <= elHi + 1e-9; el += 30.0) {
        p.setPen(grid);
        p.drawLine(QPointF(area.left(), y(el)), QPointF(area.right(), y(el)));
        p.setPen(palette().text().color());
        p.drawText(QRectF(0, y(el) - 8, area.left() - 4, 16), Qt::AlignRight | Qt::AlignVCenter,
                   QStringLiteral("%1°").arg(el, 0, 'f', 0));
    }
    const double firstHour = std::ceil(t0 / 7200.0) * 7200.0;
    for (double t = firstHour; t <= t1; t += 7200.0) {
        p.setPen(grid);
        p.drawLine(QPointF(x(t), area.top()), QPointF(x(t), area.bottom()));
        p.setPen(palette().text().color());
        p.drawText(QRectF(x(t) - 30, area.bottom() + 8, 60, 16), Qt::AlignCenter,
                   QString::fromStdString(sky::formatClockUtc(t)).left(5));
    }
    p.setPen(palette().text().color());
    p.drawRect(area);

    // The zenith-angle limit.
    QPen limit(QColor(200, 40, 40), 1.5, Qt::DashLine);
    p.setPen(limit);
    p.drawLine(QPointF(area.left(), y(curve_.limitElevationDeg)),
               QPointF(area.right(), y(curve_.limitElevationDeg)));
    p.drawText(QPointF(area.left() + 4, y(curve_.limitElevationDeg) - 3),
               tr("zenith-angle limit %1°").arg(curve_.maxZenithDeg, 0, 'f', 1));

    // The curve.
    QPainterPath path;
    for (std::size_t k = 0; k < curve_.timesUnixS.size(); ++k) {
        const QPointF pt(x(curve_.timesUnixS[k]), y(curve_.elevationDeg[k]));
        if (k == 0)
            path.moveTo(pt);
        else
            path.lineTo(pt);
    }
    p.setPen(QPen(palette().highlight().color(), 2.0));
    p.drawPath(path);

    // Now.
    if (nowUnixS_ >= t0 && nowUnixS_ <= t1) {
        p.setPen(QPen(QColor(30, 30, 200), 1.5));
        p.drawLine(QPointF(x(nowUnixS_), area.top()), QPointF(x(nowUnixS_), area.bottom()));
        p.drawText(QPointF(x(nowUnixS_) + 3, area.top() + 12), tr("now"));
    }
    p.setPen(palette().text().color());
    p.drawText(QRectF(area.left(), area.top(), area.width() - 4, 16), Qt::AlignRight,
               QString::fromStdString(curve_.source.name));
}

}  // namespace m3::ui
