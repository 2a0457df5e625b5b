#pragma once
// "SIMULATION" across the window whenever any device is simulated (INDI's and EPICS's
// simulation markers): nobody mistakes a rehearsal for the machine, or the machine for one.
#include <QLabel>

namespace m3::ui {

class SimulationBanner : public QLabel {
    Q_OBJECT
  public:
    explicit SimulationBanner(QWidget* parent = nullptr);
    /// Shown while simulated; the text says what is simulated and which UTC it runs at.
    void setSimulated(bool simulated, const QString& detail);
};

}  // namespace m3::ui
