#include "ui/console/SkyClock.hpp"

#include <cmath>

#include "core/sky/UtcTime.hpp"

namespace m3::ui {

QString formatSiderealTime(double degrees) {
    double hours = std::fmod(degrees / 15.0, 24.0);
    if (hours < 0) hours += 24.0;
    const int totalS = static_cast<int>(std::floor(hours * 3600.0)) % 86400;
    return QStringLiteral("%1:%2:%3")
        .arg(totalS / 3600, 2, 10, QLatin1Char('0'))
        .arg((totalS / 60) % 60, 2, 10, QLatin1Char('0'))
        .arg(totalS % 60, 2, 10, QLatin1Char('0'));
}

SkyClock::SkyClock(QWidget* parent) : QLabel(parent) {
    setObjectName(QStringLiteral("skyClock"));
    setAccessibleName(tr("UTC and local sidereal time"));
    setToolTip(tr("The machine's clock: the simulated UTC when rehearsing"));
    QFont f = font();
    f.setFamily(QStringLiteral("DejaVu Sans Mono"));
    f.setPointSize(f.pointSize() + 2);
    setFont(f);
    // A fixed width: the text changes every second, and a label that changes its size hint
    // makes the whole window lay out and repaint again.
    setMinimumWidth(
        fontMetrics().horizontalAdvance(QStringLiteral("UTC 0000-00-00 00:00:00Z   LST 00:00:00")) +
        8);
    setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Preferred);
}

void SkyClock::showTime(const service::ServiceSnapshot& s) {
    if (s.sequence == 0) {
        setText(tr("UTC —  LST —"));
        return;
    }
    const QString utc = QString::fromStdString(sky::formatIso8601(s.utcUnixS))
                            .replace(QLatin1Char('T'), QLatin1Char(' '));
    setText(tr("UTC %1   LST %2").arg(utc, formatSiderealTime(s.localSiderealDeg)));
}

}  // namespace m3::ui
