#pragma once
// Elevation against UTC for one source (a plain QPainter widget): the curve, the zenith-angle
// limit as a line, the spans too close to the Sun shaded, the visibility windows along the
// bottom, and the present marked.
#include <QWidget>

#include "ui/observations/ObservationsCompute.hpp"

namespace m3::ui {

class VisibilityPlot : public QWidget {
    Q_OBJECT
  public:
    explicit VisibilityPlot(QWidget* parent = nullptr);
    void setCurve(const VisibilityCurve& curve);
    void clearCurve(const QString& message);
    /// Moves the present's mark (the snapshot's UTC).
    void setNow(double utcUnixS);
    const VisibilityCurve& curve() const { return curve_; }
    bool hasCurve() const { return !curve_.timesUnixS.empty(); }
    QSize sizeHint() const override { return {520, 220}; }
    QSize minimumSizeHint() const override { return {260, 140}; }

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    VisibilityCurve curve_;
    QString message_;
    double nowUnixS_ = 0.0;
};

}  // namespace m3::ui
