#include "ui/observations/ObservationsWorker.hpp"

namespace m3::ui {

void ObservationsWorker::computeVisibility(quint64 request, const sky::SourceCoordinates& source,
                                           double nowUnixS) {
    emit visibilityReady(request, ui::computeVisibility(sky_, source, nowUnixS));
}

void ObservationsWorker::computePreview(quint64 request, const obs::Observation& observation,
                                        double nowUnixS) {
    emit previewReady(request, computePathPreview(config_, sky_, observation, nowUnixS));
}

}  // namespace m3::ui
