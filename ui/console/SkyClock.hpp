#pragma once
// UTC and local apparent sidereal time, from the machine's snapshot (the simulated UTC when
// rehearsing: the clock the machine runs on, not the wall's).
#include <QLabel>

#include "core/service/MachineLink.hpp"

namespace m3::ui {

class SkyClock : public QLabel {
    Q_OBJECT
  public:
    explicit SkyClock(QWidget* parent = nullptr);
    void showTime(const service::ServiceSnapshot& snapshot);
};

/// "14:03:27" from degrees of hour angle (0..360).
QString formatSiderealTime(double degrees);

}  // namespace m3::ui
