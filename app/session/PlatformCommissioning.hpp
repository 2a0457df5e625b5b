#pragma once
// Commissioning before a simulated run: the platform's kinematic calibration on the machine of
// the run's seed (a world of its own, brought up, calibrated, put away), and the configuration
// with its corrections, which the run's controller then uses. The plant is the same machine
// either way: its draw ignores the configuration's calibration (PlantParameters::draw).
#include <string>

#include "app/session/SimSession.hpp"

namespace m3::app {

struct PlatformCommissioning {
    PlatformCalibrationReport report;
    Config calibrated;  ///< the configuration with stewart.calibration (when report.ok)
};

/// Throws what SimSession's constructor throws; a failed bring-up or fit is in report.reason.
PlatformCommissioning commissionPlatform(const Config& config, const sim::SimSettings& settings,
                                         const ScenarioOptions& scenario,
                                         const PlatformCalibrationOptions& options);

}  // namespace m3::app
