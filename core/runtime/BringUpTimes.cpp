#include "core/runtime/BringUpTimes.hpp"

#include "core/runtime/PositioningMove.hpp"

namespace m3 {

double homingTimeBoundS(const Config& config) {
    return config.stewart.strokeM / config.devices.stewartController.homingSpeedMPerS +
           kBringUpAllowanceS;
}

double positioningTimeBoundS(const Config& config) {
    PositioningMove move;
    move.plan(Vec6::Zero(), Vec6::Constant(config.stewart.strokeM), kPositioningSpeedMPerS,
              kPositioningAccelMPerS2, 0.0);
    return move.durationS() + kBringUpAllowanceS;
}

}  // namespace m3
