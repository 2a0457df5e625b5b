#pragma once
// Loads the default configuration and its simulated world for scenario tests.
#include <gtest/gtest.h>

#include "app/session/SimSession.hpp"
#include "core/config/ConfigLoader.hpp"
#include "drivers/sim/SimSettingsLoader.hpp"

namespace m3::test {

inline const std::string& defaultConfigPath() {
    static const std::string path = std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml";
    return path;
}

inline app::RunSummary runScenario(const app::ScenarioOptions& options) {
    const Config config = loadConfig(defaultConfigPath());
    app::SimSession session(config, sim::loadSimSettings(defaultConfigPath()), options);
    return session.run();
}

inline double worstAxis(const std::array<app::AxisStats, 3>& a, bool peak) {
    double worst = 0.0;
    for (const auto& s : a) worst = std::max(worst, peak ? s.peak : s.rms);
    return worst;
}

}  // namespace m3::test
