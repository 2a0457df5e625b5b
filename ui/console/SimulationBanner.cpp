#include "ui/console/SimulationBanner.hpp"

namespace m3::ui {

SimulationBanner::SimulationBanner(QWidget* parent) : QLabel(parent) {
    setObjectName(QStringLiteral("simulationBanner"));
    setAlignment(Qt::AlignCenter);
    setStyleSheet(
        QStringLiteral("QLabel#simulationBanner { background: #e0a000; color: black;"
                       " font-weight: bold; font-size: 12pt; padding: 3px; }"));
    setAccessibleName(tr("Simulation mode"));
    // Its text changes every second (the simulated UTC): never let that relayout the window.
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    hide();
}

void SimulationBanner::setSimulated(bool simulated, const QString& detail) {
    setVisible(simulated);
    const QString text = tr("SIMULATION — %1").arg(detail);
    if (this->text() != text) setText(text);
    setAccessibleDescription(text);
}

}  // namespace m3::ui
