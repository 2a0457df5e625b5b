#pragma once
// The observations page's computations off the GUI thread (Qt's worker pattern: an object on a
// QThread of the page's, requests and results as queued signals). The sky model is thread-safe
// and the configuration immutable while the link lives.
#include <QObject>
#include <vector>

#include "core/observations/Observation.hpp"
#include "core/sky/Sky.hpp"
#include "ui/observations/ObservationsCompute.hpp"

namespace m3::ui {

using FeedPoints = std::vector<Vec3>;

class ObservationsWorker : public QObject {
    Q_OBJECT
  public:
    ObservationsWorker(const Config& config, const sky::SkyModel& sky)
        : config_(config), sky_(sky) {}

  public slots:
    void computeVisibility(quint64 request, const m3::sky::SourceCoordinates& source,
                           double nowUnixS);
    void computePreview(quint64 request, const m3::obs::Observation& observation, double nowUnixS);

  signals:
    void visibilityReady(quint64 request, const m3::ui::VisibilityCurve& curve);
    void previewReady(quint64 request, const m3::ui::PathPreview& preview);

  private:
    const Config& config_;
    const sky::SkyModel& sky_;
};

}  // namespace m3::ui

Q_DECLARE_METATYPE(m3::sky::SourceCoordinates)
Q_DECLARE_METATYPE(m3::obs::Observation)
Q_DECLARE_METATYPE(m3::ui::VisibilityCurve)
Q_DECLARE_METATYPE(m3::ui::PathPreview)
Q_DECLARE_METATYPE(m3::ui::FeedPoints)
