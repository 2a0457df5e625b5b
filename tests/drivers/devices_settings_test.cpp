// The simulated world's settings (plant: and devices.faults) read by drivers/sim's strict
// loader: the shipped files carry PlantSettings' documented values, every field is checked
// against its range and located to its line, faults must fit their device, and the core's
// loader neither reads nor needs these sections.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/config/ConfigLoader.hpp"
#include "drivers/sim/SimSettingsLoader.hpp"

namespace m3::sim {
namespace {

const std::string kFast50mPath = std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml";
const std::string kFastFullPath = std::string(M3_SOURCE_DIR) + "/resources/config/fast-full.yaml";

std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

/// 1-based line of the first line starting with `prefix` at or after line `from`.
int lineOf(const std::string& text, const std::string& prefix, int from = 1) {
    std::istringstream in(text);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        if (n >= from && line.rfind(prefix, 0) == 0) return n;
    }
    ADD_FAILURE() << "no line starts with '" << prefix << "'";
    return 0;
}

std::string replaceLine(const std::string& text, int number, const std::string& with) {
    std::istringstream in(text);
    std::string line, out;
    for (int n = 1; std::getline(in, line); ++n) out += (n == number ? with : line) + "\n";
    return out;
}

ConfigError errorOf(const std::string& text) {
    try {
        loadSimSettingsFromString(text, "sim.yaml");
    } catch (const ConfigError& e) {
        return e;
    }
    ADD_FAILURE() << "accepted";
    return ConfigError("", -1, "", "");
}

TEST(SimSettingsLoader, ShippedFiftyMetreFileCarriesTheDocumentedValues) {
    const SimSettings s = loadSimSettings(kFast50mPath);
    const PlantSettings defaults;
    EXPECT_EQ(s.seed, 1u);
    // The file writes out PlantSettings' defaults, except the paper's 1.2 m/s wind.
    EXPECT_EQ(s.plant.errors.cableWeightSigmaFraction, defaults.errors.cableWeightSigmaFraction);
    EXPECT_EQ(s.plant.errors.legZeroOffsetSigmaM, defaults.errors.legZeroOffsetSigmaM);
    EXPECT_EQ(s.plant.wind.meanSpeedMPerS, 1.2);
    EXPECT_EQ(s.plant.wind.integralLengthScaleM, defaults.wind.integralLengthScaleM);
    EXPECT_EQ(s.plant.damping.cableChordNsPerM, defaults.damping.cableChordNsPerM);
    EXPECT_EQ(s.plant.winchServo.inertiaAtMotorKgM2, defaults.winchServo.inertiaAtMotorKgM2);
    EXPECT_EQ(s.plant.legServo.naturalFrequencyHz, defaults.legServo.naturalFrequencyHz);
    EXPECT_EQ(s.plant.timing.stepS, 0.001);
    EXPECT_EQ(s.plant.timing.substeps, 2);
    // The tracker's truth: DESIGN §1's 5 µm and 3″.
    EXPECT_EQ(s.tracker.positionNoiseM, 5e-6);
    EXPECT_EQ(s.tracker.orientationNoiseArcsec, 3.0);
    EXPECT_EQ(s.tracker.latencyS, 0.004);
    EXPECT_TRUE(s.faults.empty());
    EXPECT_EQ(s.plant.validate(), "");
}

TEST(SimSettingsLoader, ShippedFullScaleFileLoads) {
    const SimSettings s = loadSimSettings(kFastFullPath);
    EXPECT_EQ(s.plant.wind.meanSpeedMPerS, 4.0);  // DESIGN §3.10: 4-8 m/s at the site
    EXPECT_EQ(s.tracker.positionNoiseM, 1e-3);
    EXPECT_EQ(s.plant.validate(), "");
}

TEST(SimSettingsLoader, EverythingMayBeLeftOut) {
    const SimSettings s = loadSimSettingsFromString("name: x\n", "sim.yaml");
    const SimSettings defaults;
    EXPECT_EQ(s.seed, defaults.seed);
    EXPECT_EQ(s.plant.timing.stepS, defaults.plant.timing.stepS);
    EXPECT_EQ(s.tracker.dropoutProbability, defaults.tracker.dropoutProbability);
    const SimSettings partial =
        loadSimSettingsFromString("plant:\n  wind:\n    mean_speed_m_per_s: 3.5\n", "sim.yaml");
    EXPECT_EQ(partial.plant.wind.meanSpeedMPerS, 3.5);
    EXPECT_EQ(partial.plant.wind.turbulenceIntensity, defaults.plant.wind.turbulenceIntensity);
}

TEST(SimSettingsLoader, EveryPlantNumberIsRangeChecked) {
    const std::string text = readText(kFast50mPath);
    const int plantLine = lineOf(text, "plant:");
    std::istringstream in(text);
    std::string line, group;
    int checked = 0;
    for (int n = 1; std::getline(in, line); ++n) {
        if (n <= plantLine || line.empty() || line[0] == '#') continue;
        const std::size_t colon = line.find(':');
        // Comment lines at any depth (the estimates' reasoning) are not keys.
        const std::size_t first = line.find_first_not_of(' ');
        if (line.rfind("  ", 0) != 0 || colon == std::string::npos || first == std::string::npos ||
            line[first] == '#')
            continue;
        const bool leaf = line.rfind("    ", 0) == 0;
        const std::string key =
            line.substr(line.find_first_not_of(' '), colon - line.find_first_not_of(' '));
        std::string value = line.substr(colon + 1);
        value = value.substr(0, value.find('#'));
        if (value.find_first_not_of(' ') == std::string::npos) {  // a group header
            group = key;
            continue;
        }
        const std::string path = leaf ? "plant." + group + "." + key : "plant." + key;
        const std::string indent = leaf ? "    " : "  ";
        for (const std::string bad : {"1e30", "-1e30"}) {
            const ConfigError e = errorOf(replaceLine(text, n, indent + key + ": " + bad));
            EXPECT_EQ(e.field(), path);
            EXPECT_EQ(e.line(), n) << path;
            EXPECT_NE(e.problem().find(bad + " is out of range (allowed: "), std::string::npos)
                << e.what();
        }
        ++checked;
    }
    // seed + 46 plant fields (27 + 12 of the machine's own build + wind.gust_spectrum,
    // 3 cables, 3 towers) + 19 tracker fields
    EXPECT_EQ(checked, 66);
}

TEST(SimSettingsLoader, ErrorsReadLikeTheCoreLoaders) {
    const std::string text = readText(kFast50mPath);
    {
        const int n = lineOf(text, "    step_s:");
        const ConfigError e = errorOf(replaceLine(text, n, "    step_s: 0.05"));
        EXPECT_EQ(std::string(e.what()),
                  "sim.yaml:" + std::to_string(n) +
                      ": plant.timing.step_s: 0.05 is out of range (allowed: ≥ 1e-05 and ≤ 0.01)");
    }
    {
        const int n = lineOf(text, "    substeps:");
        const ConfigError e = errorOf(replaceLine(text, n, "    substeps: 2.5"));
        EXPECT_EQ(e.problem(), "2.5 is not a whole number (allowed: a whole number ≥ 1 and ≤ 64)");
    }
    {
        const int n = lineOf(text, "    mean_speed_m_per_s:");
        const ConfigError e = errorOf(replaceLine(text, n, "    mean_sped_m_per_s: 1.2"));
        EXPECT_EQ(e.line(), n);
        EXPECT_EQ(e.field(), "plant.wind.mean_sped_m_per_s");
        EXPECT_NE(e.problem().find("unknown key; did you mean 'mean_speed_m_per_s'?"),
                  std::string::npos)
            << e.what();
    }
    {
        const int n = lineOf(text, "  tracker:", lineOf(text, "plant:"));
        const ConfigError e = errorOf(replaceLine(text, n, "  trackr:"));
        EXPECT_EQ(e.field(), "plant.trackr");
        EXPECT_NE(e.problem().find("did you mean 'tracker'?"), std::string::npos) << e.what();
    }
    {
        const int n = lineOf(text, "    latency_s:", lineOf(text, "plant:"));
        const ConfigError e = errorOf(replaceLine(text, n, "    latency_s: \"0.004\""));
        EXPECT_EQ(e.problem(),
                  "\"0.004\" is quoted text, expected a number (allowed: ≥ 0 and ≤ 0.5)");
    }
    {
        const ConfigError e = errorOf("plant: 3\n");
        EXPECT_EQ(e.field(), "plant");
        EXPECT_NE(
            e.problem().find(
                "expected a map of fields, got a single value (allowed: a map of seed, errors"),
            std::string::npos)
            << e.what();
    }
    {  // the plant's own cross-check: omega_n x step of the leg servo
        const ConfigError e = errorOf(
            "plant:\n  leg_servo:\n    natural_frequency_hz: 100\n  timing:\n    step_s: 0.002\n");
        EXPECT_EQ(e.field(), "plant.timing.step_s");
        EXPECT_EQ(e.line(), 5);
        EXPECT_NE(e.problem().find("exceeds 0.5 (allowed: ≤ 0.00079577471"), std::string::npos)
            << e.what();
    }
}

TEST(SimSettingsLoader, FaultsAreReadWithTheirParameters) {
    const SimSettings s = loadSimSettingsFromString(
        "devices:\n"
        "  faults:\n"
        "    - {device: cable_drives, channel: 2, mode: wrong, start_s: 5, bias: 100, drift_per_s: "
        "-2}\n"
        "    - {device: pose_tracker, mode: delayed, delay_s: 0.05, start_s: 1, duration_s: 3}\n"
        "    - {device: stewart_controller, mode: intermittent, drop_fraction: 0.1}\n"
        "    - {device: pose_tracker, mode: garbage, garbage: out_of_range}\n"
        "    - {device: stewart_controller, channel: 4, mode: leg_overload, force_N: 4000}\n",
        "sim.yaml");
    ASSERT_EQ(s.faults.size(), 5u);
    EXPECT_EQ(s.faults[0].device, FaultDevice::CableDrives);
    EXPECT_EQ(s.faults[0].mode, FaultMode::Wrong);
    EXPECT_EQ(s.faults[0].channel, 2);
    EXPECT_EQ(s.faults[0].startS, 5.0);
    EXPECT_EQ(s.faults[0].durationS, kUntilCleared);
    EXPECT_EQ(s.faults[0].bias, 100.0);
    EXPECT_EQ(s.faults[0].driftPerS, -2.0);
    EXPECT_EQ(s.faults[1].delayS, 0.05);
    EXPECT_EQ(s.faults[1].durationS, 3.0);
    EXPECT_EQ(s.faults[1].channel, kAllChannels);
    EXPECT_EQ(s.faults[2].dropFraction, 0.1);
    EXPECT_EQ(s.faults[3].garbage, GarbageKind::OutOfRange);
    EXPECT_EQ(s.faults[4].forceN, 4000.0);
    EXPECT_EQ(s.faults[4].mode, FaultMode::LegOverload);
}

TEST(SimSettingsLoader, FaultsThatDoNotFitAreRefused) {
    struct Case {
        std::string entry;
        std::string field;
        std::string problem;
    };
    const std::vector<Case> cases{
        {"{device: pose_tracker, mode: winch_fault}", "devices.faults[0].mode",
         "'winch_fault' is not a mode of pose_tracker (allowed: off, stuck, garbage, wrong, "
         "delayed, intermittent, beam_break)"},
        {"{device: cable_drive, mode: off}", "devices.faults[0].device",
         "'cable_drive' is not a choice (allowed: one of cable_drives, stewart_controller, "
         "pose_tracker)"},
        {"{device: cable_drives, mode: off, channel: 2}", "devices.faults[0].channel",
         "channel 2: off on cable_drives acts on the whole device (leave channel out) (allowed: "
         "no channel for off on cable_drives)"},
        {"{device: cable_drives, mode: stuck, channel: 6}", "devices.faults[0].channel",
         "6 is out of range (allowed: a whole number ≥ 0 and ≤ 5)"},
        {"{device: cable_drives, mode: stuck, bias: 3}", "devices.faults[0].bias",
         "does not apply to mode stuck (allowed: no parameters for stuck)"},
        {"{device: cable_drives, mode: delayed}", "devices.faults[0].delay_s",
         "required for mode delayed (allowed: > 0 and ≤ 1)"},
        {"{device: pose_tracker, mode: intermittent, drop_fraction: 1.5}",
         "devices.faults[0].drop_fraction", "1.5 is out of range (allowed: > 0 and ≤ 1)"},
        {"{device: pose_tracker, mode: off, duration_s: 0}", "devices.faults[0].duration_s",
         "0 is out of range (allowed: > 0 and ≤ 1e+09)"},
        {"{mode: off}", "devices.faults[0].device",
         "required field is missing (allowed: one of cable_drives, stewart_controller, "
         "pose_tracker)"},
        {"{device: pose_tracker, mode: off, strat_s: 1}", "devices.faults[0].strat_s",
         "unknown key; did you mean 'start_s'? (allowed: device, mode, channel, start_s, "
         "duration_s, garbage, bias, drift_per_s, delay_s, drop_fraction, force_N)"},
        {"{device: pose_tracker, mode: garbage, garbage: zero}", "devices.faults[0].garbage",
         "'zero' is not a choice (allowed: one of nan, out_of_range)"},
    };
    for (const Case& c : cases) {
        const ConfigError e = errorOf("devices:\n  faults:\n    - " + c.entry + "\n");
        EXPECT_EQ(e.field(), c.field) << c.entry;
        EXPECT_EQ(e.line(), 3) << c.entry;
        EXPECT_EQ(e.problem(), c.problem) << c.entry;
    }
    const ConfigError e = errorOf("devices:\n  faults: {device: pose_tracker}\n");
    EXPECT_EQ(e.field(), "devices.faults");
    EXPECT_NE(e.problem().find("expected a list of faults, got a map"), std::string::npos)
        << e.what();
}

TEST(SimSettingsLoader, TheCoreLoaderSkipsWhatItDoesNotOwn) {
    // A fault list and a plant section the core cannot read are fine for the core...
    std::string text = readText(kFast50mPath);
    const int faults = lineOf(text, "  faults:");
    text = replaceLine(text, faults,
                       "  faults:\n    - {device: pose_tracker, mode: beam_break, start_s: 2}");
    EXPECT_NO_THROW(loadConfigFromString(text, "sim.yaml"));
    const SimSettings s = loadSimSettingsFromString(text, "sim.yaml");
    ASSERT_EQ(s.faults.size(), 1u);
    EXPECT_EQ(s.faults[0].mode, FaultMode::BeamBreak);
    // ...and this loader refuses a broken plant section the core lets through.
    const int step = lineOf(text, "    step_s:");
    const std::string broken = replaceLine(text, step, "    step_s: fast");
    EXPECT_NO_THROW(loadConfigFromString(broken, "sim.yaml"));
    EXPECT_EQ(errorOf(broken).field(), "plant.timing.step_s");
}

}  // namespace
}  // namespace m3::sim
