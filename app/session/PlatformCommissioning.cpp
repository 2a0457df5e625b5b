#include "app/session/PlatformCommissioning.hpp"

namespace m3::app {

PlatformCommissioning commissionPlatform(const Config& config, const sim::SimSettings& settings,
                                         const ScenarioOptions& scenario,
                                         const PlatformCalibrationOptions& options) {
    PlatformCommissioning out;
    out.calibrated = config;
    ScenarioOptions quiet = scenario;
    quiet.recordPath.clear();
    quiet.realTime = false;
    SimSession session(config, settings, quiet);
    std::string reason;
    if (!session.bringUp(reason)) {
        out.report.reason = "bring-up: " + reason;
        return out;
    }
    out.report = session.calibratePlatform(options);
    if (!out.report.ok) return out;
    out.calibrated.stewart.setCalibration(out.report.fit.baseJointCorrectionM,
                                          out.report.fit.platformJointCorrectionM);
    return out;
}

}  // namespace m3::app
