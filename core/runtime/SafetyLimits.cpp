#include "core/runtime/SafetyLimits.hpp"

#include <algorithm>
#include <cmath>

namespace m3 {

SafetyLimits SafetyLimits::fromConfig(const Config& config) {
    SafetyLimits limits;
    limits.minTensionN = config.cable.minTensionN;
    limits.maxTensionN = config.cable.maxTensionN;
    limits.legGeometry = StewartGeometry::fromConfig(config.stewart);
    limits.legFollowingErrorLimitM = 0.5 * config.devices.stewartController.followingErrorLimitM;
    limits.supervision = config.supervision;
    limits.trackerMaxAgeS = config.devices.poseTracker.watchdogS;
    limits.drivesWatchdogS = config.devices.cableDrives.watchdogS;
    limits.legsWatchdogS = config.devices.stewartController.watchdogS;
    const double motorPulseHz = config.winch.maxMotorRpm / 60.0 * config.winch.encoderPulsesPerRev;
    limits.winchMaxPulseHz =
        std::min(motorPulseHz, config.devices.cableDrives.channelMaxFrequencyHz);
    return limits;
}

bool SafetyLimits::validate(SafetyText& reason) const {
    const auto positive = [&](double value, const char* name) {
        if (std::isfinite(value) && value > 0.0) return true;
        reason.format("safety limit %s = %g must be finite and positive", name, value);
        return false;
    };
    if (!(std::isfinite(minTensionN) && minTensionN >= 0.0 && maxTensionN > minTensionN &&
          std::isfinite(maxTensionN))) {
        reason.format("tension window [%g, %g] N is empty or not finite", minTensionN, maxTensionN);
        return false;
    }
    const StewartGeometry& g = legGeometry;
    if (!(std::isfinite(legCommandMarginM) && legCommandMarginM >= 0.0 &&
          std::isfinite(g.legMinM) && std::isfinite(g.legMaxM) &&
          g.legMinM + 2.0 * legCommandMarginM < g.legMaxM)) {
        reason.format("leg stroke [%g, %g] m with command margin %g m is empty", g.legMinM,
                      g.legMaxM, legCommandMarginM);
        return false;
    }
    if (!positive(legCommandMaxJumpM, "leg command max jump")) return false;
    if (!positive(g.legMaxSpeedMPerS, "leg max speed")) return false;
    if (!positive(g.legMaxAccelMPerS2, "leg max acceleration")) return false;
    if (!positive(g.maxJointAngleRad, "joint cone")) return false;
    if (!positive(g.taskSphereRadiusM, "task sphere radius")) return false;
    if (!(std::isfinite(measuredRateFactor) && measuredRateFactor >= 1.0)) {
        reason.format("measured rate factor %g must be at least 1", measuredRateFactor);
        return false;
    }
    const SupervisionConfig& sv = supervision;
    if (!positive(sv.winchFollowingErrorLimitM, "winch following error")) return false;
    if (!positive(legFollowingErrorLimitM, "leg following error")) return false;
    if (!positive(trackerMaxAgeS, "tracker max age")) return false;
    if (!positive(drivesWatchdogS, "cable drives watchdog")) return false;
    if (!positive(legsWatchdogS, "motion controller watchdog")) return false;
    if (!positive(sv.trackerJumpLimitM, "tracker jump limit")) return false;
    if (!positive(sv.cabinMaxAccelMPerS2, "cabin max acceleration")) return false;
    if (!positive(sv.trackerMaxDeviationM, "tracker max deviation")) return false;
    if (!positive(sv.trackerMaxDeviationRad, "tracker max rotation deviation")) return false;
    if (!positive(sv.trackerMaxDeviationRateMPerS, "tracker max deviation rate")) return false;
    if (!positive(sv.trackerDeviationWindowS, "tracker deviation window")) return false;
    if (trackerFrozenSamples < 2) {
        reason.format("tracker frozen samples %d must be at least 2", trackerFrozenSamples);
        return false;
    }
    if (!positive(winchMaxPulseHz, "winch max pulse frequency")) return false;
    reason.clear();
    return true;
}

}  // namespace m3
