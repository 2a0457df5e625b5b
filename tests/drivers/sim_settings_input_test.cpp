// The simulated world's loader (plant: and devices.faults of the same file) on configuration
// text that may be anything: the same size and UTF-8 rules as the core's loader, and a seeded
// fuzz loop on mutations of fast50m.yaml (with a few faults scheduled) that must end in a
// ConfigError or in settings the plant and the fault checks accept, every number finite.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "core/config/ConfigLoader.hpp"
#include "core/config/StrictYaml.hpp"
#include "drivers/sim/SimSettingsLoader.hpp"
#include "tests/core/ConfigMutator.hpp"

namespace m3::sim {
namespace {

std::string fast50mWithFaults() {
    std::ifstream in(std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml",
                     std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    std::string text = out.str();
    const std::string none = "  faults: []\n";
    const std::size_t at = text.find(none);
    if (at == std::string::npos) return text;
    text.replace(at, none.size(),
                 "  faults:\n"
                 "    - {device: pose_tracker, mode: beam_break, start_s: 30.0, duration_s: 2.0}\n"
                 "    - {device: cable_drives, channel: 2, mode: stuck, start_s: 60.0}\n"
                 "    - {device: cable_drives, mode: wrong, bias: 12.5, drift_per_s: 0.5}\n"
                 "    - {device: pose_tracker, mode: delayed, delay_s: 0.2, start_s: 5}\n"
                 "    - {device: stewart_controller, channel: 1, mode: leg_overload, "
                 "force_N: 500}\n");
    return text;
}

/// "" when the settings are what the simulators can run: every number finite (a fault's
/// duration may be "until cleared"), the plant's own check and every fault's check passed.
std::string settingsProblem(const SimSettings& s) {
    const std::string plant = s.plant.validate();
    if (!plant.empty()) return "plant: " + plant;
    const SimTrackerSettings& t = s.tracker;
    for (double v : {t.positionNoiseM, t.orientationNoiseArcsec, t.latencyS, t.dropoutProbability,
                     t.beamBreakRatePerS, t.beamBreakDurationS, t.reacquireS})
        if (!std::isfinite(v)) return "tracker: a number is not finite";
    for (const FaultSpec& f : s.faults) {
        if (!validate(f).ok()) return std::string("fault: ") + validate(f).reason.c_str();
        for (double v : {f.startS, f.bias, f.driftPerS, f.delayS, f.dropFraction, f.forceN})
            if (!std::isfinite(v)) return "fault: a number is not finite";
        if (!std::isfinite(f.durationS) && f.durationS != kUntilCleared)
            return "fault: duration is not finite";
    }
    return "";
}

TEST(SimSettingsInput, InvalidUtf8IsRefusedWithLineAndColumn) {
    std::string text = fast50mWithFaults();
    const std::size_t at = text.find("plant:");
    ASSERT_NE(at, std::string::npos);
    text.insert(text.begin() + static_cast<std::ptrdiff_t>(at), '\xc0');
    try {
        loadSimSettingsFromString(text, "edited.yaml");
        FAIL() << "accepted";
    } catch (const ConfigError& e) {
        EXPECT_GT(e.line(), 1);
        EXPECT_NE(e.problem().find("column 1 (byte offset " + std::to_string(at) + ")"),
                  std::string::npos)
            << e.what();
    }
}

TEST(SimSettingsFuzz, MutatedConfigurationsAreRefusedOrRunnable) {
    const std::string original = fast50mWithFaults();
    ASSERT_TRUE(settingsProblem(loadSimSettingsFromString(original, "base.yaml")).empty());
    ASSERT_EQ(loadSimSettingsFromString(original, "base.yaml").faults.size(), 5u);
    constexpr std::uint64_t kSeed = 20240609;
    constexpr int kIterations = 3000;
    test::ConfigMutator mutator(original, kSeed);
    int accepted = 0;
    int refused = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < kIterations; ++i) {
        std::string what;
        const std::string text = mutator.next(what);
        const std::string context =
            "iteration " + std::to_string(i) + " (seed " + std::to_string(kSeed) + "): " + what;
        try {
            const SimSettings settings = loadSimSettingsFromString(text, "fuzz.yaml");
            ++accepted;
            const std::string problem = settingsProblem(settings);
            ASSERT_TRUE(problem.empty()) << problem << ", " << context;
        } catch (const ConfigError& e) {
            ++refused;
            ASSERT_EQ(e.file(), "fuzz.yaml") << context;
        } catch (const std::exception& e) {
            FAIL() << "not a ConfigError: " << e.what() << ", " << context;
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "[ fuzz     ] simulated-world loader: " << kIterations << " mutations ("
              << accepted << " accepted, " << refused << " refused) in " << seconds << " s\n";
    EXPECT_GT(accepted, kIterations / 50);
    EXPECT_GT(refused, kIterations / 4);  // it reads the plant and the faults, not the rest
}

}  // namespace
}  // namespace m3::sim
