// Configuration loader: the shipped files against DESIGN §1, derived fields against hand
// geometry, every class of bad input located to its true line, all-or-nothing, and the
// configToYaml round trip.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/config/ConfigLoader.hpp"
#include "core/config/ConfigToYaml.hpp"
#include "core/stewart/StewartGeometry.hpp"

namespace m3 {
namespace {

const std::string kFast50mPath = std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml";
const std::string kFastFullPath = std::string(M3_SOURCE_DIR) + "/resources/config/fast-full.yaml";
const std::string kSource = "resources/config/fast50m.yaml";  // name given to edited texts

std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::stringstream stream(text);
    std::string line;
    while (std::getline(stream, line)) lines.push_back(line);
    return lines;
}

std::string joinLines(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& line : lines) out += line + "\n";
    return out;
}

/// 1-based number of the first line starting with `prefix` (searched from line `from`).
int lineStarting(const std::string& text, const std::string& prefix, int from = 1) {
    const std::vector<std::string> lines = splitLines(text);
    for (std::size_t i = static_cast<std::size_t>(from - 1); i < lines.size(); ++i) {
        if (lines[i].rfind(prefix, 0) == 0) return static_cast<int>(i + 1);
    }
    ADD_FAILURE() << "no line starts with '" << prefix << "'";
    return 0;
}

/// The text with one line replaced (or removed when `replacement` is nullopt), and which line.
struct Edit {
    std::string text;
    int line = 0;
};

Edit editLine(const std::string& text, const std::string& prefix,
              const std::optional<std::string>& replacement, int from = 1) {
    Edit edit;
    edit.line = lineStarting(text, prefix, from);
    std::vector<std::string> lines = splitLines(text);
    if (edit.line == 0) return {text, 0};
    const auto index = static_cast<std::size_t>(edit.line - 1);
    if (replacement) {
        lines[index] = *replacement;
    } else {
        lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(index));
    }
    edit.text = joinLines(lines);
    return edit;
}

Edit replaceLine(const std::string& text, const std::string& prefix, const std::string& with,
                 int from = 1) {
    return editLine(text, prefix, with, from);
}

/// The ConfigError the text must raise (a default one, after a test failure, if none).
ConfigError errorOf(const std::string& text, const std::string& source = kSource) {
    try {
        loadConfigFromString(text, source);
    } catch (const ConfigError& e) {
        return e;
    }
    ADD_FAILURE() << "the text was accepted";
    return ConfigError("", -1, "", "");
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

void expectSameConfig(const Config& a, const Config& b) {
#define M3_SAME(field) EXPECT_EQ(a.field, b.field) << #field
    M3_SAME(name);
    M3_SAME(gravityMPerS2);
    M3_SAME(towers.circleDiameterM);
    M3_SAME(towers.heightM);
    M3_SAME(towers.firstAzimuthDeg);
    for (int i = 0; i < kCableCount; ++i) M3_SAME(towers.topsM[i]);
    M3_SAME(cable.radiusM);
    M3_SAME(cable.massPerLengthKgPerM);
    M3_SAME(cable.axialStiffnessN);
    M3_SAME(cable.minTensionN);
    M3_SAME(cable.maxTensionN);
    M3_SAME(cabin.diameterM);
    M3_SAME(cabin.massKg);
    M3_SAME(cabin.cogM);
    for (int i = 0; i < kCableCount; ++i) M3_SAME(cabin.anchorsM[i]);
    M3_SAME(stewart.totalMassKg);
    M3_SAME(stewart.movingMassKg);
    M3_SAME(stewart.movingInertiaKgM2);
    M3_SAME(stewart.movingCogM);
    M3_SAME(stewart.legMassKg);
    M3_SAME(stewart.fixedCogM);
    M3_SAME(stewart.baseJointCircleDiameterM);
    M3_SAME(stewart.platformJointCircleDiameterM);
    M3_SAME(stewart.basePairSeparationDeg);
    M3_SAME(stewart.platformPairSeparationDeg);
    M3_SAME(stewart.basePairAzimuthDeg);
    M3_SAME(stewart.baseOriginInCabinM);
    M3_SAME(stewart.baseJointZM);
    M3_SAME(stewart.platformJointZM);
    M3_SAME(stewart.actuatorBasicLengthM);
    M3_SAME(stewart.strokeM);
    M3_SAME(stewart.legMinM);
    M3_SAME(stewart.legMaxM);
    M3_SAME(stewart.homePose);
    M3_SAME(stewart.taskSphereRadiusM);
    M3_SAME(stewart.legMaxSpeedMPerS);
    M3_SAME(stewart.legMaxAccelMPerS2);
    M3_SAME(stewart.legMaxForceN);
    M3_SAME(stewart.maxJointAngleDeg);
    M3_SAME(stewart.encoderCountsPerM);
    M3_SAME(stewart.repeatabilityM);
    M3_SAME(stewart.calibrationGiven);
    M3_SAME(stewart.baseJointCorrectionM);
    M3_SAME(stewart.platformJointCorrectionM);
    M3_SAME(winch.drumDiameterM);
    M3_SAME(winch.gearRatio);
    M3_SAME(winch.encoderPulsesPerRev);
    M3_SAME(winch.maxMotorRpm);
    M3_SAME(winch.ratedTorqueNm);
    M3_SAME(winch.ratedPowerW);
    M3_SAME(winch.maxDrumTurns);
    M3_SAME(tracker.rateHz);
    M3_SAME(tracker.positionAccuracyM);
    M3_SAME(tracker.orientationAccuracyArcsec);
    M3_SAME(reflector.radiusM);
    M3_SAME(reflector.focalRatio);
    M3_SAME(reflector.centreM);
    M3_SAME(reflector.maxZenithDeg);
    M3_SAME(site.latitudeDeg);
    M3_SAME(site.longitudeDeg);
    M3_SAME(site.heightM);
    M3_SAME(site.source);
    M3_SAME(site.xAxisAzimuthDeg);
    M3_SAME(sky.dut1S);
    M3_SAME(sky.polarMotionXArcsec);
    M3_SAME(sky.polarMotionYArcsec);
    M3_SAME(sky.earthOrientationSource);
    M3_SAME(sky.weatherGiven);
    M3_SAME(sky.pressureHpa);
    M3_SAME(sky.temperatureC);
    M3_SAME(sky.relativeHumidity);
    M3_SAME(sky.wavelengthM);
    M3_SAME(sky.minSunSeparationDeg);
    M3_SAME(observing.slewSpeedMPerS);
    M3_SAME(observing.slewAccelMPerS2);
    M3_SAME(observing.checkSpacingM);
    M3_SAME(planner.thetaMinDeg);
    M3_SAME(planner.thetaMaxDeg);
    M3_SAME(planner.maxThetaStepDeg);
    M3_SAME(planner.scanStepDeg);
    M3_SAME(planner.toleranceDeg);
    M3_SAME(planner.enumerationStepDeg);
    M3_SAME(planner.maxConditionNumber);
    M3_SAME(planner.cabinTiltFraction);
#undef M3_SAME
}

/// Joint-to-joint leg length at home from DESIGN §3.4's layout, computed here by hand:
/// base joint at azimuth 33/2 deg on the base circle, platform joint at 60 - 31/2 deg on the
/// platform circle (the nearest joint of the neighbouring pair), platform at home below.
double homeLegLengthM(const StewartConfig& s) {
    const double baseAzimuth = degToRad(s.basePairAzimuthDeg + s.basePairSeparationDeg / 2);
    const double platformAzimuth =
        degToRad(s.basePairAzimuthDeg + 60.0 - s.platformPairSeparationDeg / 2);
    const Vec3 base(s.baseJointCircleDiameterM / 2 * std::cos(baseAzimuth),
                    s.baseJointCircleDiameterM / 2 * std::sin(baseAzimuth), s.baseJointZM);
    const Vec3 platform(s.platformJointCircleDiameterM / 2 * std::cos(platformAzimuth),
                        s.platformJointCircleDiameterM / 2 * std::sin(platformAzimuth),
                        s.homePose[2] + s.platformJointZM);
    return (platform - base).norm();
}

// ---------------------------------------------------------------- the shipped files

TEST(ShippedConfig, Fast50mCarriesTheValuesOfDesignTable) {
    const Config c = loadConfig(kFast50mPath);
    EXPECT_EQ(c.name, "fast50m");
    EXPECT_EQ(c.sourcePath, kFast50mPath);
    // DESIGN §1, the 1:10 field model.
    EXPECT_EQ(c.towers.circleDiameterM, 50.0);
    EXPECT_EQ(c.towers.heightM, 21.0);
    EXPECT_EQ(c.cable.radiusM, 0.00521);
    EXPECT_EQ(c.cable.massPerLengthKgPerM, 0.14);
    EXPECT_EQ(c.cabin.diameterM, 1.0);
    EXPECT_EQ(c.cabin.massKg, 120.0);
    EXPECT_EQ(c.cabin.cogM, Vec3(0.0, 0.0, 0.049));
    EXPECT_EQ(c.stewart.totalMassKg, 37.3);
    EXPECT_EQ(c.stewart.baseJointCircleDiameterM, 0.720);
    EXPECT_EQ(c.stewart.platformJointCircleDiameterM, 0.280);
    EXPECT_EQ(c.stewart.taskSphereRadiusM, 0.075);
    EXPECT_EQ(c.stewart.homePose[2], -0.630);
    EXPECT_EQ(c.stewart.actuatorBasicLengthM, 0.1461);
    EXPECT_EQ(c.stewart.strokeM, 0.254);
    EXPECT_EQ(c.stewart.legMaxSpeedMPerS, 0.305);
    EXPECT_EQ(c.stewart.legMaxAccelMPerS2, 7.7);
    EXPECT_EQ(c.stewart.legMaxForceN, 2670.0);
    EXPECT_DOUBLE_EQ(c.stewart.encoderCountsPerM * 0.005, 8192.0);
    EXPECT_EQ(c.stewart.repeatabilityM, 0.013e-3);
    EXPECT_EQ(c.winch.drumDiameterM, 0.4);
    EXPECT_EQ(c.winch.gearRatio, 60.0);
    EXPECT_EQ(c.winch.encoderPulsesPerRev, 2500.0);
    EXPECT_EQ(c.winch.maxMotorRpm, 2000.0);
    EXPECT_EQ(c.winch.ratedTorqueNm, 23.8);
    EXPECT_EQ(c.winch.ratedPowerW, 5000.0);
    EXPECT_EQ(c.winch.maxDrumTurns, 20.0);
    EXPECT_EQ(c.tracker.rateHz, 330.0);
    EXPECT_EQ(c.tracker.positionAccuracyM, 5e-6);
    EXPECT_EQ(c.tracker.orientationAccuracyArcsec, 3.0);
    // FAST's R = 300 m scaled 1:10, F = 0.466 R, 40 deg zenith limit; the model's own site,
    // Xidian University in Xi'an (an estimate, said so).
    EXPECT_EQ(c.reflector.radiusM, 30.0);
    EXPECT_EQ(c.reflector.focalRatio, 0.466);
    EXPECT_EQ(c.reflector.maxZenithDeg, 40.0);
    EXPECT_NEAR(c.site.latitudeDeg, 34.12, 0.05);
    EXPECT_NEAR(c.site.longitudeDeg, 108.84, 0.05);
    EXPECT_TRUE(contains(c.site.source, "Xidian")) << c.site.source;
    EXPECT_TRUE(contains(c.site.source, "estimate")) << c.site.source;
    EXPECT_EQ(c.site.xAxisAzimuthDeg, 90.0);
    // No weather in the shipped file: no refraction; the radio wavelength.
    EXPECT_FALSE(c.sky.weatherGiven);
    EXPECT_EQ(c.sky.wavelengthM, 0.21);
    EXPECT_EQ(c.observing.slewSpeedMPerS, 0.02);
    EXPECT_EQ(c.observing.slewAccelMPerS2, 0.005);
    EXPECT_EQ(c.observing.checkSpacingM, 0.05);
    // Cabin plus platform: 120 kg + 37.3 kg.
    EXPECT_DOUBLE_EQ(c.suspendedMassKg(), 157.3);
}

TEST(ShippedConfig, Fast50mTowerTopsFormTheHexagonOnTheCircle) {
    const Config c = loadConfig(kFast50mPath);
    // Tower 1 on X; by hand: 25 (cos 60k, sin 60k); sin 60 = sqrt(3)/2.
    const double s60 = std::sqrt(3.0) / 2;
    const std::array<Vec3, 6> expected{
        Vec3(25, 0, 21),  Vec3(12.5, 25 * s60, 21),   Vec3(-12.5, 25 * s60, 21),
        Vec3(-25, 0, 21), Vec3(-12.5, -25 * s60, 21), Vec3(12.5, -25 * s60, 21)};
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_LT((c.towers.topsM[i] - expected[i]).norm(), 1e-12) << "tower " << i;
        // A regular hexagon's side equals its circumradius.
        const Vec3& next = c.towers.topsM[(i + 1) % 6];
        EXPECT_NEAR((next - c.towers.topsM[i]).norm(), 25.0, 1e-12);
    }
}

TEST(ShippedConfig, TowerTopsFollowTheFirstAzimuth) {
    const std::string text = readText(kFast50mPath);
    const Config c = loadConfigFromString(
        replaceLine(text, "  first_azimuth_deg:", "  first_azimuth_deg: 30").text, kSource);
    for (int i = 0; i < 6; ++i) {
        const double a = degToRad(30.0 + 60.0 * i);
        EXPECT_LT((c.towers.topsM[i] - Vec3(25 * std::cos(a), 25 * std::sin(a), 21)).norm(), 1e-12);
    }
}

TEST(ShippedConfig, Fast50mLegLimitsDerivedFromTheActuator) {
    const Config c = loadConfig(kFast50mPath);
    // Not in the file: basic length + stroke = 146.1 + 254 mm, plus one more stroke.
    EXPECT_NEAR(c.stewart.legMinM, 0.4001, 1e-12);
    EXPECT_NEAR(c.stewart.legMaxM, 0.6541, 1e-12);
}

TEST(ShippedConfig, GivenLegLimitsOverrideTheDerivation) {
    std::string text = readText(kFast50mPath);
    text =
        replaceLine(text, "  stroke_m:", "  stroke_m: 0.254\n  leg_min_m: 0.41\n  leg_max_m: 0.66")
            .text;
    const Config c = loadConfigFromString(text, kSource);
    EXPECT_EQ(c.stewart.legMinM, 0.41);
    EXPECT_EQ(c.stewart.legMaxM, 0.66);
}

TEST(ShippedConfig, Fast50mAnchorsFollowTheStudiedLayout) {
    // fast50m.yaml: neighbouring cables in pairs, one above the other at azimuths 30, 150 and
    // 270 deg on the 1 m hemisphere, even cables at z = 0.45 m, odd ones at z = 0.05 m.
    const Config c = loadConfig(kFast50mPath);
    for (std::size_t k = 0; k < 6; ++k) {
        const Vec3& a = c.cabin.anchorsM[k];
        EXPECT_NEAR(a.norm(), 0.5, 1e-6) << "anchor " << k << " on the 1 m hemisphere";
        EXPECT_EQ(a.z(), k % 2 == 0 ? 0.45 : 0.05);
        double azimuthDeg = radToDeg(std::atan2(a.y(), a.x()));
        if (azimuthDeg < -1e-9) azimuthDeg += 360.0;
        EXPECT_NEAR(azimuthDeg, 30.0 + 120.0 * static_cast<double>(k / 2), 1e-3)
            << k;  // 6 decimals
    }
}

TEST(ShippedConfig, Fast50mHomePutsTheLegsAtMidStroke) {
    const Config c = loadConfig(kFast50mPath);
    // DESIGN §3.4: home at mid-stroke; base_joint_z_m is written with 6 decimals.
    EXPECT_NEAR(homeLegLengthM(c.stewart), (c.stewart.legMinM + c.stewart.legMaxM) / 2, 2e-6);
}

TEST(ShippedConfig, FastFullCarriesThePublishedFigures) {
    const Config c = loadConfig(kFastFullPath);
    EXPECT_EQ(c.name, "fast-full");
    EXPECT_EQ(c.towers.circleDiameterM, 600.0);
    EXPECT_GT(c.towers.heightM, 100.0);
    EXPECT_EQ(c.reflector.radiusM, 300.0);
    EXPECT_EQ(c.reflector.focalRatio, 0.4611);              // FAST's published f = 0.4611 R
    EXPECT_NEAR(c.reflector.focalRadiusM(), 161.67, 1e-9);  // 300 x (1 - 0.4611)
    EXPECT_EQ(c.reflector.maxZenithDeg, 40.0);
    EXPECT_EQ(c.cabin.diameterM, 13.0);
    EXPECT_NEAR(c.suspendedMassKg(), 30000.0, 3000.0);  // "about 30 t"
    // FAST's site, 25°39′11″ N 106°51′24″ E.
    EXPECT_NEAR(c.site.latitudeDeg, 25.0 + 39.0 / 60 + 11.0 / 3600, 1e-7);
    EXPECT_NEAR(c.site.longitudeDeg, 106.0 + 51.0 / 60 + 24.0 / 3600, 1e-7);
    EXPECT_EQ(c.observing.slewSpeedMPerS, 0.1);
    EXPECT_EQ(c.observing.slewAccelMPerS2, 0.01);
    EXPECT_EQ(c.observing.checkSpacingM, 0.5);
}

TEST(ShippedConfig, FastFullIsTheFiftyMetreLayoutScaledUp) {
    const Config full = loadConfig(kFastFullPath);
    const Config model = loadConfig(kFast50mPath);
    for (std::size_t k = 0; k < 6; ++k) {
        EXPECT_LT((full.cabin.anchorsM[k] - 13.0 * model.cabin.anchorsM[k]).norm(), 1e-5);
    }
    EXPECT_NEAR(homeLegLengthM(full.stewart), (full.stewart.legMinM + full.stewart.legMaxM) / 2,
                2e-5);
    // Highest feed position at the 40 deg limit: 300 - 161.67 cos 40 = 176.15 m; the cabin
    // frame is 8.19 m above the feed and the high anchors 3.9 m above that.
    const double feedTopM = 300.0 - full.reflector.focalRadiusM() * std::cos(degToRad(40.0));
    EXPECT_GT(full.towers.heightM, feedTopM + 8.19 + 3.9 + 20.0);
    // The winch holds T_max: 2400 N·m x 500 / 1 m.
    EXPECT_LE(full.cable.maxTensionN, 1.2e6);
}

TEST(ShippedConfig, OptionalFieldsTakeTheDefaultsOfConfigHpp) {
    std::string text = readText(kFast50mPath);
    text = editLine(text, "gravity_m_s2:", std::nullopt).text;
    text = text.substr(0, text.find("\nplanner:") + 1);  // the planner section is last
    const Config c = loadConfigFromString(text, kSource);
    const Config defaults;
    EXPECT_EQ(c.gravityMPerS2, 9.80665);
    EXPECT_EQ(c.planner.thetaMinDeg, defaults.planner.thetaMinDeg);
    EXPECT_EQ(c.planner.thetaMaxDeg, defaults.planner.thetaMaxDeg);
    EXPECT_EQ(c.planner.maxThetaStepDeg, defaults.planner.maxThetaStepDeg);
    EXPECT_EQ(c.planner.scanStepDeg, defaults.planner.scanStepDeg);
    EXPECT_EQ(c.planner.toleranceDeg, defaults.planner.toleranceDeg);
    EXPECT_EQ(c.planner.enumerationStepDeg, defaults.planner.enumerationStepDeg);
    EXPECT_EQ(c.planner.maxConditionNumber, defaults.planner.maxConditionNumber);
    EXPECT_EQ(c.planner.cabinTiltFraction, defaults.planner.cabinTiltFraction);
}

// ---------------------------------------------------------------- every field is checked

/// (section, key, line, value text) of each "  key: value" line of the file's sections.
struct FieldLine {
    std::string section;
    std::string key;
    int line;
    std::string value;
};

std::vector<FieldLine> fieldLines(const std::string& text) {
    std::vector<FieldLine> out;
    std::string section;
    const std::vector<std::string> lines = splitLines(text);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string& l = lines[i];
        if (l.empty() || l[0] == '#') continue;
        const std::size_t colon = l.find(':');
        if (l[0] != ' ') {  // a section header, or a top-level field when it has a value
            section = l.substr(0, colon);
            std::string value = l.substr(colon + 1);
            value = value.substr(0, value.find('#'));
            value.erase(0, value.find_first_not_of(' '));
            if (!value.empty()) {
                out.push_back({"", section, static_cast<int>(i + 1), value});
                section.clear();
            }
            continue;
        }
        if (l.rfind("  ", 0) != 0 || l[2] == ' ' || l[2] == '#' || colon == std::string::npos)
            continue;
        // Maps inside maps (devices) and the simulated world's section (plant, not read by the
        // core) have their own tests (DeviceConfig, PlantSection below).
        if (section == "devices" || section == "plant") continue;
        std::string value = l.substr(colon + 1);
        value = value.substr(0, value.find('#'));
        value.erase(0, value.find_first_not_of(' '));
        out.push_back({section, l.substr(2, colon - 2), static_cast<int>(i + 1), value});
    }
    return out;
}

TEST(ConfigValidation, EveryPhysicalFieldOfTheDefaultFileIsRequired) {
    const std::string text = readText(kFast50mPath);
    const std::vector<FieldLine> fields = fieldLines(text);
    ASSERT_GT(fields.size(), 60u);
    int checked = 0;
    for (const FieldLine& f : fields) {
        // Documented as optional in the file's header; anchors_m's value is a block list.
        if (f.section == "planner" || f.section == "supervision" || f.section == "sky" ||
            f.section == "jog" || f.section == "observing" || f.section == "compensation" ||
            f.key == "gravity_m_s2" || f.key == "anchors_m" || f.key == "x_axis_azimuth_deg")
            continue;
        const std::string path = f.section.empty() ? f.key : f.section + "." + f.key;
        std::vector<std::string> lines = splitLines(text);
        lines.erase(lines.begin() + f.line - 1);
        const ConfigError e = errorOf(joinLines(lines));
        EXPECT_EQ(e.field(), path);
        EXPECT_TRUE(contains(e.problem(), "required field is missing")) << e.what();
        EXPECT_TRUE(contains(e.problem(), "(allowed: ")) << e.what();
        // The line of the parent map's key ("cable:"), the first line for top-level fields.
        const int parentLine =
            f.section.empty() ? lineStarting(text, "name:") : lineStarting(text, f.section + ":");
        EXPECT_EQ(e.line(), parentLine) << path;
        ++checked;
    }
    EXPECT_GE(checked, 50);  // the loop did run over the file
}

TEST(ConfigValidation, EveryNumberHasABoundedRange) {
    const std::string text = readText(kFast50mPath);
    int checked = 0;
    for (const FieldLine& f : fieldLines(text)) {
        if (f.key == "name" || f.key == "anchors_m" || f.key == "source" ||
            f.key == "earth_orientation_source" || f.value.empty())
            continue;
        const bool isList = f.value[0] == '[';
        const std::string path =
            (f.section.empty() ? f.key : f.section + "." + f.key) + (isList ? "[0]" : "");
        for (const std::string bad : {"1e30", "-1e30"}) {
            std::vector<std::string> lines = splitLines(text);
            lines[static_cast<std::size_t>(f.line - 1)] = (f.section.empty() ? "" : "  ") + f.key +
                                                          ": " +
                                                          (isList ? "[" + bad + ", 0, 0]" : bad);
            const ConfigError e = errorOf(joinLines(lines));
            EXPECT_EQ(e.field(), path);
            EXPECT_EQ(e.line(), f.line) << path;
            EXPECT_TRUE(contains(e.problem(), bad + " is out of range (allowed: ")) << e.what();
        }
        ++checked;
    }
    EXPECT_GT(checked, 60);
}

// ---------------------------------------------------------------- each class of bad input

TEST(ConfigErrors, OutOfRangeReadsAsDocumented) {
    const Edit edit = replaceLine(
        readText(kFast50mPath), "  mass_per_length_kg_per_m:", "  mass_per_length_kg_per_m: -0.14");
    const ConfigError e = errorOf(edit.text);
    EXPECT_EQ(e.file(), kSource);
    EXPECT_EQ(e.line(), edit.line);
    EXPECT_EQ(e.field(), "cable.mass_per_length_kg_per_m");
    EXPECT_EQ(std::string(e.what()), kSource + ":" + std::to_string(edit.line) +
                                         ": cable.mass_per_length_kg_per_m: -0.14 is out of "
                                         "range (allowed: > 0 and ≤ 100)");
}

TEST(ConfigErrors, SyntaxErrorGivesFileAndLine) {
    const Edit edit = replaceLine(readText(kFast50mPath), "  radius_m:", "  radius_m: 0.00521: 3");
    const ConfigError e = errorOf(edit.text);
    EXPECT_EQ(e.file(), kSource);
    EXPECT_EQ(e.line(), edit.line);
    EXPECT_EQ(e.field(), "");
    EXPECT_TRUE(contains(e.problem(), "YAML syntax error")) << e.what();
}

TEST(ConfigErrors, TabIndentationIsASyntaxError) {
    const Edit edit = replaceLine(readText(kFast50mPath), "  height_m:", "\theight_m: 21.0");
    const ConfigError e = errorOf(edit.text);
    EXPECT_EQ(e.line(), edit.line);
    EXPECT_TRUE(contains(e.problem(), "YAML syntax error")) << e.what();
}

TEST(ConfigErrors, UnknownKeyIsNamedWithItsLineAndTheAllowedKeys) {
    const Edit edit = replaceLine(readText(kFast50mPath), "  height_m:", "  heigth_m: 21.0");
    const ConfigError e = errorOf(edit.text);
    EXPECT_EQ(e.line(), edit.line);
    EXPECT_EQ(e.field(), "towers.heigth_m");
    EXPECT_TRUE(contains(e.problem(), "unknown key")) << e.what();
    EXPECT_TRUE(contains(e.problem(), "did you mean 'height_m'")) << e.what();
    EXPECT_TRUE(contains(e.problem(), "(allowed: circle_diameter_m, height_m, first_azimuth_deg)"))
        << e.what();
}

TEST(ConfigErrors, UnknownSectionIsRefused) {
    const std::string text = readText(kFast50mPath) + "cables:\n  radius_m: 0.005\n";
    const ConfigError e = errorOf(text);
    EXPECT_EQ(e.field(), "cables");
    EXPECT_EQ(e.line(), static_cast<int>(splitLines(text).size()) - 1);
    EXPECT_TRUE(contains(e.problem(), "did you mean 'cable'")) << e.what();
}

TEST(ConfigErrors, DuplicateKeyIsRefused) {
    const std::string text = readText(kFast50mPath);
    const int first = lineStarting(text, "  mass_kg:");
    const Edit edit = replaceLine(text, "  mass_kg:", "  mass_kg: 120.0\n  mass_kg: 12.0");
    const ConfigError e = errorOf(edit.text);
    EXPECT_EQ(e.line(), first + 1);
    EXPECT_EQ(e.field(), "cabin.mass_kg");
    EXPECT_TRUE(
        contains(e.problem(), "duplicate key (first given on line " + std::to_string(first) + ")"))
        << e.what();
}

TEST(ConfigErrors, MissingFieldGivesTheLineOfItsSection) {
    const std::string text = readText(kFast50mPath);
    const Edit edit = editLine(text, "  mass_kg:", std::nullopt);
    const ConfigError e = errorOf(edit.text);
    EXPECT_EQ(e.line(), lineStarting(edit.text, "cabin:"));
    EXPECT_EQ(e.field(), "cabin.mass_kg");
    EXPECT_TRUE(contains(e.problem(), "required field is missing (allowed: > 0 and ≤ 1e+06)"))
        << e.what();
}

TEST(ConfigErrors, MissingSectionIsNamed) {
    const std::string text = readText(kFast50mPath);
    std::vector<std::string> lines = splitLines(text);
    const int at = lineStarting(text, "tracker:");
    lines.erase(lines.begin() + at - 1, lines.begin() + at + 3);  // header + three fields
    const ConfigError e = errorOf(joinLines(lines));
    EXPECT_EQ(e.field(), "tracker");
    EXPECT_EQ(e.line(), lineStarting(text, "name:"));
    EXPECT_TRUE(contains(e.problem(), "required section is missing (allowed: a map of rate_hz"))
        << e.what();
}

TEST(ConfigErrors, NotFiniteNumbersAreRefused) {
    for (const std::string bad :
         {".nan", ".NaN", "nan", ".inf", "-.inf", "+.Inf", "inf", "1e999"}) {
        const Edit edit = replaceLine(readText(kFast50mPath), "  radius_m:", "  radius_m: " + bad);
        const ConfigError e = errorOf(edit.text);
        EXPECT_EQ(e.line(), edit.line) << bad;
        EXPECT_EQ(e.field(), "cable.radius_m");
        EXPECT_TRUE(contains(e.problem(), bad + " is not a finite number (allowed: > 0 and ≤ 0.5)"))
            << e.what();
    }
}

TEST(ConfigErrors, WrongTypesAreRefused) {
    const std::string text = readText(kFast50mPath);
    const std::string range = "(allowed: > 0 and ≤ 1000)";
    struct Case {
        std::string value;
        std::string problem;
    };
    for (const Case& c : {Case{"tall", "'tall' is not a number " + range},
                          Case{"\"21\"", "\"21\" is quoted text, expected a number " + range},
                          Case{"'21'", "\"21\" is quoted text, expected a number " + range},
                          Case{"21 m", "'21 m' is not a number " + range},
                          Case{"0x15", "'0x15' is not a number " + range},
                          Case{"[21]", "expected a number, got a list " + range},
                          Case{"{m: 21}", "expected a number, got a map " + range},
                          Case{"", "expected a number, got nothing " + range},
                          Case{"!!str 21", "tag tag:yaml.org,2002:str is not a number " + range}}) {
        const Edit edit = replaceLine(text, "  height_m:", "  height_m: " + c.value);
        const ConfigError e = errorOf(edit.text);
        EXPECT_EQ(e.line(), edit.line) << c.value;
        EXPECT_EQ(e.field(), "towers.height_m");
        EXPECT_EQ(e.problem(), c.problem);
    }
    // Plain YAML number forms are accepted.
    for (const std::string good : {"21", "21.0", "+21", "2.1e1", "2.1E+1"}) {
        const Config c = loadConfigFromString(
            replaceLine(text, "  height_m:", "  height_m: " + good).text, kSource);
        EXPECT_EQ(c.towers.heightM, 21.0) << good;
    }
}

TEST(ConfigErrors, WholeNumberFieldRefusesFractions) {
    const Edit edit = replaceLine(readText(kFast50mPath),
                                  "  encoder_pulses_per_rev:", "  encoder_pulses_per_rev: 2500.5");
    const ConfigError e = errorOf(edit.text);
    EXPECT_EQ(e.line(), edit.line);
    EXPECT_EQ(e.field(), "winch.encoder_pulses_per_rev");
    EXPECT_EQ(e.problem(),
              "2500.5 is not a whole number (allowed: a whole number ≥ 1 and ≤ 1e+09)");
}

TEST(ConfigErrors, AnchorsMustBeSixTriples) {
    const std::string text = readText(kFast50mPath);
    const int anchorsLine = lineStarting(text, "  anchors_m:");
    {  // five entries
        const Edit edit = editLine(text, "    - [", std::nullopt, anchorsLine);
        const ConfigError e = errorOf(edit.text);
        EXPECT_EQ(e.line(), anchorsLine);
        EXPECT_EQ(e.field(), "cabin.anchors_m");
        EXPECT_TRUE(contains(e.problem(), "expected 6 triples [x, y, z], got 5 entries (allowed: "))
            << e.what();
    }
    {  // seven entries
        const Edit edit =
            replaceLine(text, "    - [", "    - [0, 0, 0]\n    - [0, 0, 0]", anchorsLine);
        const ConfigError e = errorOf(edit.text);
        EXPECT_EQ(e.line(), anchorsLine);
        EXPECT_TRUE(contains(e.problem(), "got 7 entries")) << e.what();
    }
    {  // a pair in place of the third triple
        const Edit edit = replaceLine(text, "    - [", "    - [0.1, 0.2]", anchorsLine + 3);
        const ConfigError e = errorOf(edit.text);
        EXPECT_EQ(e.line(), edit.line);
        EXPECT_EQ(e.field(), "cabin.anchors_m[2]");
        EXPECT_EQ(e.problem(),
                  "expected [x, y, z], got 2 numbers (allowed: [x, y, z], each ≥ -100 and ≤ 100)");
    }
    {  // a component given in millimetres
        const Edit edit = replaceLine(text, "    - [", "    - [0.4, 0.0, 300]", anchorsLine);
        const ConfigError e = errorOf(edit.text);
        EXPECT_EQ(e.line(), edit.line);
        EXPECT_EQ(e.field(), "cabin.anchors_m[0][2]");
        EXPECT_EQ(e.problem(), "300 is out of range (allowed: ≥ -100 and ≤ 100)");
    }
    {  // in range, but outside the 1 m cabin
        const Edit edit = replaceLine(text, "    - [", "    - [0.4, 0.0, 3.0]", anchorsLine + 2);
        const ConfigError e = errorOf(edit.text);
        EXPECT_EQ(e.line(), edit.line);
        EXPECT_EQ(e.field(), "cabin.anchors_m[1]");
        EXPECT_TRUE(contains(e.problem(), "(allowed: ≤ cabin.diameter_m")) << e.what();
    }
}

TEST(ConfigErrors, VectorsMustHaveThreeComponents) {
    const Edit edit =
        replaceLine(readText(kFast50mPath), "  cog_m:", "  cog_m: [0.0, 0.0, 0.049, 1.0]");
    const ConfigError e = errorOf(edit.text);
    EXPECT_EQ(e.line(), edit.line);
    EXPECT_EQ(e.field(), "cabin.cog_m");
    EXPECT_EQ(e.problem(),
              "expected [x, y, z], got 4 numbers (allowed: [x, y, z], each ≥ -100 and ≤ 100)");
}

TEST(ConfigErrors, MinimumTensionMustBeBelowMaximum) {
    const std::string text = readText(kFast50mPath);
    for (const std::string tMin : {"5000.0", "6000"}) {
        const Edit edit = replaceLine(text, "  min_tension_N:", "  min_tension_N: " + tMin);
        const ConfigError e = errorOf(edit.text);
        EXPECT_EQ(e.line(), edit.line);
        EXPECT_EQ(e.field(), "cable.min_tension_N");
        EXPECT_TRUE(contains(e.problem(),
                             "is not less than cable.max_tension_N = 5000 "
                             "(allowed: < cable.max_tension_N)"))
            << e.what();
    }
}

TEST(ConfigErrors, CrossFieldChecks) {
    const std::string text = readText(kFast50mPath);
    struct Case {
        std::string prefix;       ///< line to replace
        std::string replacement;  ///< may add lines
        std::string field;        ///< expected field
        std::string fieldLine;    ///< start of the line the error must point at
        std::string allowed;      ///< expected part of the problem
    };
    const std::vector<Case> cases{
        {"  theta_min_deg:", "  theta_min_deg: 30", "planner.theta_min_deg",
         "  theta_min_deg:", "(allowed: < planner.theta_max_deg)"},
        {"  moving_mass_kg:", "  moving_mass_kg: 40", "stewart.moving_mass_kg",
         "  moving_mass_kg:", "(allowed: < stewart.total_mass_kg)"},
        // 23.8 N·m x 60 / 0.20521 m (the rope's pitch radius) = 6958.7 N is all the winch holds.
        {"  max_tension_N:", "  max_tension_N: 7200", "cable.max_tension_N",
         "  max_tension_N:", "= 6958.7"},
        // Highest feed point 30 - 16.02 cos 40 = 17.73 m.
        {"  height_m:", "  height_m: 17", "towers.height_m", "  height_m:", "(allowed: > 17.72"},
        // Focal rim radius 16.02 sin 40 = 10.30 m.
        {"  circle_diameter_m:", "  circle_diameter_m: 20", "towers.circle_diameter_m",
         "  circle_diameter_m:", "(allowed: > 20.59"},
        {"  moving_inertia_kg_m2:", "  moving_inertia_kg_m2: [0.1, 0.1, 0.5]",
         "stewart.moving_inertia_kg_m2",
         "  moving_inertia_kg_m2:", "(allowed: each moment ≤ the sum of the other two)"},
        {"  tolerance_deg:", "  tolerance_deg: 1.0", "planner.tolerance_deg",
         "  tolerance_deg:", "(allowed: < planner.scan_step_deg)"},
        {"  stroke_m:", "  stroke_m: 0.254\n  leg_max_m: 0.7", "stewart.leg_max_m",
         "  leg_max_m:", "(allowed: both leg_min_m and leg_max_m, or neither)"},
        {"  stroke_m:", "  stroke_m: 0.254\n  leg_min_m: 0.7\n  leg_max_m: 0.6",
         "stewart.leg_min_m", "  leg_min_m:", "(allowed: < stewart.leg_max_m)"},
        {"  focal_ratio:", "  focal_ratio: 1.0", "reflector.focal_ratio",
         "  focal_ratio:", "(allowed: > 0 and < 1)"},
        {"  max_zenith_deg:", "  max_zenith_deg: 90", "reflector.max_zenith_deg",
         "  max_zenith_deg:", "(allowed: > 0 and < 90)"},
        {"gravity_m_s2:", "gravity_m_s2: 98.0665", "gravity_m_s2",
         "gravity_m_s2:", "(allowed: ≥ 9.7 and ≤ 9.9)"},
    };
    for (const Case& c : cases) {
        const Edit edit = replaceLine(text, c.prefix, c.replacement);
        const ConfigError e = errorOf(edit.text);
        EXPECT_EQ(e.field(), c.field) << c.replacement;
        EXPECT_EQ(e.line(), lineStarting(edit.text, c.fieldLine)) << c.replacement;
        EXPECT_TRUE(contains(e.problem(), c.allowed)) << e.what();
    }
}

TEST(ConfigErrors, DocumentShapeIsChecked) {
    {
        const ConfigError e = errorOf("");
        EXPECT_EQ(e.line(), 0);
        EXPECT_TRUE(contains(e.problem(), "no YAML document")) << e.what();
    }
    {
        const ConfigError e = errorOf("# comment\n- a\n- b\n");
        EXPECT_EQ(e.line(), 2);
        EXPECT_TRUE(contains(e.problem(),
                             "the top level is a list (allowed: a map of sections: "
                             "name, gravity_m_s2, towers"))
            << e.what();
    }
    {
        const std::string text = readText(kFast50mPath) + "---\nname: second\n";
        const ConfigError e = errorOf(text);
        EXPECT_EQ(e.line(), static_cast<int>(splitLines(text).size()));
        EXPECT_TRUE(contains(e.problem(), "more than one YAML document")) << e.what();
    }
    {
        // The tracker's three fields given as a list instead of a map.
        const std::string text = readText(kFast50mPath);
        std::vector<std::string> lines = splitLines(text);
        const int at = lineStarting(text, "tracker:");
        lines.erase(lines.begin() + at - 1, lines.begin() + at + 3);
        lines.insert(lines.begin() + at - 1, "tracker: [330.0, 5.0e-6, 3.0]");
        const ConfigError e = errorOf(joinLines(lines));
        EXPECT_EQ(e.field(), "tracker");
        EXPECT_EQ(e.line(), at);
        EXPECT_TRUE(contains(e.problem(),
                             "expected a map of fields, got a list (allowed: a map of "
                             "rate_hz, position_accuracy_m, orientation_accuracy_arcsec)"))
            << e.what();
    }
}

TEST(ConfigErrors, MissingFileIsNamedWithLineZero) {
    const std::string path = std::string(M3_SOURCE_DIR) + "/resources/config/no-such-file.yaml";
    try {
        loadConfig(path);
        FAIL() << "a missing file was accepted";
    } catch (const ConfigError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.line(), 0);
        EXPECT_EQ(e.field(), "");
        EXPECT_EQ(std::string(e.what()), path + ": configuration file not found");
    }
}

TEST(ConfigErrors, MessageComposition) {
    EXPECT_STREQ(ConfigError("a.yaml", 3, "cable.radius_m", "bad").what(),
                 "a.yaml:3: cable.radius_m: bad");
    EXPECT_STREQ(ConfigError("a.yaml", 0, "", "not found").what(), "a.yaml: not found");
}

// ---------------------------------------------------------------- all-or-nothing

TEST(ConfigAtomicity, BadFileLeavesTheHeldConfigUntouched) {
    Config held = loadConfig(kFast50mPath);
    const Config before = held;
    const std::string text = readText(kFast50mPath);
    // Errors early (towers), in the middle (stewart) and in the very last field (planner): the
    // sections before the error parse fine, yet nothing reaches the caller.
    for (const auto& [prefix, line] : std::vector<std::pair<std::string, std::string>>{
             {"  height_m:", "  height_m: -21"},
             {"  stroke_m:", "  stroke_m: .nan"},
             {"  cabin_tilt_fraction:", "  cabin_tilt_fraction: 2"}}) {
        EXPECT_THROW(held = loadConfigFromString(replaceLine(text, prefix, line).text, kSource),
                     ConfigError);
        expectSameConfig(held, before);
        EXPECT_EQ(held.sourcePath, before.sourcePath);
    }
}

// ---------------------------------------------------------------- configToYaml round trip

TEST(ConfigRoundTrip, ShippedFilesRoundTripExactly) {
    for (const std::string& path : {kFast50mPath, kFastFullPath}) {
        const Config original = loadConfig(path);
        const std::string yaml = configToYaml(original);
        const Config again = loadConfigFromString(yaml, "snapshot");
        expectSameConfig(original, again);
        EXPECT_EQ(again.sourcePath, "snapshot");
        // The text is a fixed point: writing the reloaded config gives the same text.
        EXPECT_EQ(configToYaml(loadConfigFromString(configToYaml(again), "snapshot")),
                  configToYaml(again));
    }
}

TEST(ConfigRoundTrip, EveryFieldSurvivesWithNonDefaultValues) {
    // Every field away from the shipped and the Config.hpp values, awkward numbers included,
    // so that a field the writer forgot would come back as its default (or be refused).
    Config c = loadConfig(kFast50mPath);
    c.name = "test \"quoted\" \\ name: #1";
    c.gravityMPerS2 = 9.79;
    c.towers.circleDiameterM = 49.9;
    c.towers.heightM = 21.1;
    c.towers.firstAzimuthDeg = 15.0;
    c.cable = {0.0052, 0.141, 8.4e6, 210.0, 4900.0};
    c.cabin.diameterM = 1.01;
    c.cabin.massKg = 121.0;
    c.cabin.cogM = Vec3(0.001, -0.002, 0.05);
    for (std::size_t k = 0; k < 6; ++k) {
        const double kd = static_cast<double>(k);
        c.cabin.anchorsM[k] = Vec3(0.1 * kd, -0.01 * kd, 1.0 / 3.0);
    }
    StewartConfig& s = c.stewart;
    s.totalMassKg = 37.4;
    s.movingMassKg = 12.1;
    s.movingInertiaKgM2 = Vec3(0.31, 0.32, 0.51);
    s.movingCogM = Vec3(0.001, 0.002, -0.051);
    s.legMassKg = 5.6;
    s.fixedCogM = Vec3(0.003, 0.004, -0.11);
    s.baseJointCircleDiameterM = 0.73;
    s.platformJointCircleDiameterM = 0.29;
    s.basePairSeparationDeg = 33.5;
    s.platformPairSeparationDeg = 31.5;
    s.basePairAzimuthDeg = 5.0;
    s.baseOriginInCabinM = Vec3(0.01, 0.02, -0.03);
    s.baseJointZM = -0.17;
    s.platformJointZM = 0.01;
    s.actuatorBasicLengthM = 0.15;
    s.strokeM = 0.26;
    s.legMinM = 0.41;
    s.legMaxM = 0.67;
    s.homePose << 0.001, -0.002, -0.631, 0.1, -0.2, 1.0 / 3.0;  // radians: not round in degrees
    s.taskSphereRadiusM = 0.076;
    s.legMaxSpeedMPerS = 0.3;
    s.legMaxAccelMPerS2 = 7.6;
    s.legMaxForceN = 2600.0;
    s.maxJointAngleDeg = 41.0;
    s.encoderCountsPerM = 8192.0 / 0.004;
    s.repeatabilityM = 1.4e-5;
    c.winch = {0.41, 61.0, 4096.0, 1900.0, 24.0, 4900.0, 21.0, 0.4205};
    c.compensation = {4.5, 0.45, DeviationFilterKind::RampFollowing, 0.0081};
    c.tracker = {331.0, 6e-6, 2.5};
    c.reflector.radiusM = 30.1;
    c.reflector.focalRatio = 0.467;
    c.reflector.centreM = Vec3(0.1, -0.1, 30.1);
    c.reflector.maxZenithDeg = 39.0;
    c.site.latitudeDeg = 25.0 + 1.0 / 7.0;
    c.site.longitudeDeg = 106.0 + 1.0 / 9.0;
    c.site.heightM = 999.5;
    c.site.source = "survey \"2026\" #3";
    c.site.xAxisAzimuthDeg = 91.5;
    c.sky.dut1S = -0.1234567;
    c.sky.polarMotionXArcsec = 0.1 / 3.0;
    c.sky.polarMotionYArcsec = -0.4;
    c.sky.earthOrientationSource = "IERS Bulletin A vol. XXXIX";
    c.sky.weatherGiven = true;
    c.sky.pressureHpa = 901.25;
    c.sky.temperatureC = -3.5;
    c.sky.relativeHumidity = 0.77;
    c.sky.wavelengthM = 0.06;
    c.sky.minSunSeparationDeg = 12.5;
    c.observing.slewSpeedMPerS = 0.03;
    c.observing.slewAccelMPerS2 = 0.004;
    c.observing.checkSpacingM = 0.07;
    c.planner = {-29.0, 31.0, 2.5, 0.9, 2e-4, 0.02, 2e4, 0.4};
    const Config again = loadConfigFromString(configToYaml(c), "snapshot");
    // Tower tops are derived from the new tower fields; compare against a fresh derivation.
    Config expected = c;
    for (int i = 0; i < 6; ++i) {
        const double a = degToRad(15.0 + 60.0 * i);
        expected.towers.topsM[i] = again.towers.topsM[i];
        EXPECT_LT(
            (again.towers.topsM[i] - Vec3(24.95 * std::cos(a), 24.95 * std::sin(a), 21.1)).norm(),
            1e-12);
    }
    expectSameConfig(expected, again);
}

// ---------------------------------------------------------------- devices and plant sections

/// (path, line, value) of every "    key: value" line of the devices section (two levels deep).
std::vector<FieldLine> deviceFieldLines(const std::string& text) {
    std::vector<FieldLine> out;
    const std::vector<std::string> lines = splitLines(text);
    const int start = lineStarting(text, "devices:");
    std::string device;
    for (std::size_t i = static_cast<std::size_t>(start); i < lines.size(); ++i) {
        const std::string& l = lines[i];
        if (!l.empty() && l[0] != ' ' && l[0] != '#') break;  // the next section
        const std::size_t colon = l.find(':');
        if (colon == std::string::npos || l.find_first_not_of(' ') >= l.size() ||
            l[l.find_first_not_of(' ')] == '#')
            continue;
        if (l.rfind("  ", 0) == 0 && l[2] != ' ') {
            device = l.substr(2, colon - 2);
            continue;
        }
        if (l.rfind("    ", 0) != 0 || l[4] == ' ') continue;
        std::string value = l.substr(colon + 1);
        value = value.substr(0, value.find('#'));
        value.erase(0, value.find_first_not_of(' '));
        out.push_back(
            {"devices." + device, l.substr(4, colon - 4), static_cast<int>(i + 1), value});
    }
    return out;
}

TEST(DeviceConfig, ShippedFilesChooseTheSimulators) {
    for (const std::string& path : {kFast50mPath, kFastFullPath}) {
        const Config c = loadConfig(path);
        EXPECT_EQ(c.devices.cableDrives.implementation, DeviceImplementation::Simulator);
        EXPECT_EQ(c.devices.stewartController.implementation, DeviceImplementation::Simulator);
        EXPECT_EQ(c.devices.poseTracker.implementation, DeviceImplementation::Simulator);
        EXPECT_EQ(c.devices.cableDrives.channelMaxFrequencyHz, 500000.0);
        EXPECT_EQ(c.devices.stewartController.updateRateHz, 1000.0);
        EXPECT_EQ(c.devices.poseTracker.port, 700);
        // The card outruns the motor: 2000 rpm x 2500 pulses / 60 s = 83.3 kHz.
        EXPECT_GT(c.devices.cableDrives.channelMaxFrequencyHz,
                  c.winch.maxMotorRpm / 60.0 * c.winch.encoderPulsesPerRev);
    }
    const Config c = loadConfig(kFast50mPath);
    EXPECT_EQ(c.devices.cableDrives.followingErrorLimitPulses, 12500.0);
    EXPECT_EQ(c.devices.cableDrives.overloadFactor, 1.5);
    EXPECT_EQ(c.devices.stewartController.followingErrorLimitM, 0.002);
    EXPECT_EQ(c.devices.stewartController.streamTimeoutS, 0.05);
    EXPECT_EQ(c.devices.stewartController.homingSpeedMPerS, 0.02);
    EXPECT_EQ(c.devices.stewartController.address, "192.168.10.20");
    EXPECT_EQ(c.devices.stewartController.port, 5001);
    EXPECT_EQ(c.devices.poseTracker.latencyS, 0.004);
    EXPECT_EQ(c.devices.poseTracker.address, "192.168.10.30");
}

TEST(DeviceConfig, TheSectionAndEachFieldMayBeLeftOut) {
    const std::string text = readText(kFast50mPath);
    const Config defaults;
    {  // no devices section at all
        std::vector<std::string> lines = splitLines(text);
        const int from = lineStarting(text, "devices:");
        const int to = lineStarting(text, "plant:");
        lines.erase(lines.begin() + from - 1, lines.begin() + to - 1);
        const Config c = loadConfigFromString(joinLines(lines), kSource);
        EXPECT_EQ(c.devices.cableDrives.implementation, DeviceImplementation::Simulator);
        EXPECT_EQ(c.devices.stewartController.followingErrorLimitM,
                  defaults.devices.stewartController.followingErrorLimitM);
        EXPECT_EQ(c.devices.poseTracker.address, defaults.devices.poseTracker.address);
    }
    int checked = 0;
    for (const FieldLine& f : deviceFieldLines(text)) {
        if (f.key == "faults") continue;
        std::vector<std::string> lines = splitLines(text);
        lines.erase(lines.begin() + f.line - 1);
        EXPECT_NO_THROW(loadConfigFromString(joinLines(lines), kSource))
            << f.section << "." << f.key;
        ++checked;
    }
    EXPECT_EQ(checked, 21);
}

TEST(DeviceConfig, EveryDeviceNumberHasABoundedRange) {
    const std::string text = readText(kFast50mPath);
    int checked = 0;
    for (const FieldLine& f : deviceFieldLines(text)) {
        if (f.key == "implementation" || f.key == "address" || f.key == "faults") continue;
        const std::string path = f.section + "." + f.key;
        for (const std::string bad : {"1e30", "-1e30"}) {
            std::vector<std::string> lines = splitLines(text);
            lines[static_cast<std::size_t>(f.line - 1)] = "    " + f.key + ": " + bad;
            const ConfigError e = errorOf(joinLines(lines));
            EXPECT_EQ(e.field(), path);
            EXPECT_EQ(e.line(), f.line) << path;
            EXPECT_TRUE(contains(e.problem(), bad + " is out of range (allowed: ")) << e.what();
        }
        ++checked;
    }
    EXPECT_EQ(checked, 16);
}

TEST(DeviceConfig, AWatchdogShorterThanTwoControlCyclesIsRefusedWithItsLine) {
    const std::string text = readText(kFast50mPath);
    // Two 330 Hz cycles are 6.06 ms.
    const Edit edit = replaceLine(text, "    watchdog_s: 0.01 ", "    watchdog_s: 0.005");
    const ConfigError e = errorOf(edit.text);
    EXPECT_EQ(e.field(), "devices.cable_drives.watchdog_s");
    EXPECT_EQ(e.line(), edit.line);
    EXPECT_TRUE(contains(e.problem(), "shorter than two control cycles")) << e.what();
}

TEST(SupervisionConfig, TheSectionIsOptionalAndEveryNumberBounded) {
    const std::string text = readText(kFast50mPath);
    const SupervisionConfig defaults;
    std::vector<std::string> lines = splitLines(text);
    const int from = lineStarting(text, "supervision:");
    const int to = lineStarting(text, "# Optional section: which implementation");
    ASSERT_GT(to, from);
    lines.erase(lines.begin() + from - 1, lines.begin() + to - 1);
    const Config c = loadConfigFromString(joinLines(lines), kSource);
    EXPECT_EQ(c.supervision.trackerJumpLimitM, defaults.trackerJumpLimitM);
    EXPECT_EQ(c.supervision.trackerMaxDeviationM, defaults.trackerMaxDeviationM);
    int checked = 0;
    for (const FieldLine& f : fieldLines(text)) {
        if (f.section != "supervision") continue;
        for (const std::string bad : {"1e30", "-1e30", "0", ".nan"}) {
            std::vector<std::string> edited = splitLines(text);
            edited[static_cast<std::size_t>(f.line - 1)] = "  " + f.key + ": " + bad;
            const ConfigError e = errorOf(joinLines(edited));
            EXPECT_EQ(e.field(), "supervision." + f.key) << bad;
            EXPECT_EQ(e.line(), f.line) << f.key;
        }
        ++checked;
    }
    EXPECT_EQ(checked, 7);
}

TEST(DeviceConfig, ImplementationIsAChoice) {
    const std::string text = readText(kFast50mPath);
    const int devices = lineStarting(text, "devices:");
    const int line =
        lineStarting(text, "    implementation:", lineStarting(text, "  pose_tracker:", devices));
    std::vector<std::string> lines = splitLines(text);
    lines[static_cast<std::size_t>(line - 1)] = "    implementation: hardware";
    EXPECT_EQ(loadConfigFromString(joinLines(lines), kSource).devices.poseTracker.implementation,
              DeviceImplementation::Hardware);
    lines[static_cast<std::size_t>(line - 1)] = "    implementation: simulater";
    const ConfigError e = errorOf(joinLines(lines));
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.field(), "devices.pose_tracker.implementation");
    EXPECT_EQ(e.problem(), "'simulater' is not a choice (allowed: one of simulator, hardware)");
}

TEST(DeviceConfig, ErrorsAreLocated) {
    const std::string text = readText(kFast50mPath);
    const int devices = lineStarting(text, "devices:");
    {
        const Edit edit = replaceLine(text, "  pose_tracker:", "  pose_traker:", devices);
        const ConfigError e = errorOf(edit.text);
        EXPECT_EQ(e.line(), edit.line);
        EXPECT_EQ(e.field(), "devices.pose_traker");
        EXPECT_EQ(e.problem(),
                  "unknown key; did you mean 'pose_tracker'? (allowed: cable_drives, "
                  "stewart_controller, pose_tracker, faults)");
    }
    {
        const Edit edit = replaceLine(text, "    port:", "    port: 5001.5", devices);
        const ConfigError e = errorOf(edit.text);
        EXPECT_EQ(e.line(), edit.line);
        EXPECT_EQ(e.field(), "devices.stewart_controller.port");
        EXPECT_EQ(e.problem(),
                  "5001.5 is not a whole number (allowed: a whole number ≥ 1 and ≤ 65535)");
    }
    {
        const Edit edit = replaceLine(text, "    address:", "    address: [1, 2]", devices);
        const ConfigError e = errorOf(edit.text);
        EXPECT_EQ(e.field(), "devices.stewart_controller.address");
        EXPECT_EQ(
            e.problem(),
            "expected a name, got a list (allowed: a non-empty name without control characters)");
    }
    {
        std::vector<std::string> lines = splitLines(text);
        const int to = lineStarting(text, "plant:");
        lines.erase(lines.begin() + devices - 1, lines.begin() + to - 1);
        lines.insert(lines.begin() + devices - 1, "devices: simulator");
        const ConfigError e = errorOf(joinLines(lines));
        EXPECT_EQ(e.line(), devices);
        EXPECT_EQ(e.field(), "devices");
        EXPECT_EQ(e.problem(),
                  "expected a map of fields, got a single value (allowed: a map of cable_drives, "
                  "stewart_controller, pose_tracker, faults)");
    }
    {
        const Edit edit = replaceLine(
            text, "    homing_speed_m_per_s:", "    homing_speed_m_per_s: 0.4", devices);
        const ConfigError e = errorOf(edit.text);
        EXPECT_EQ(e.line(), edit.line);
        EXPECT_EQ(e.field(), "devices.stewart_controller.homing_speed_m_per_s");
        EXPECT_TRUE(contains(e.problem(), "(allowed: ≤ stewart.leg_max_speed_m_per_s)"))
            << e.what();
    }
    {  // 1 kHz updates: a timeout shorter than 1 ms could never be met
        const Edit edit =
            replaceLine(text, "    stream_timeout_s:", "    stream_timeout_s: 0.0005", devices);
        const ConfigError e = errorOf(edit.text);
        EXPECT_EQ(e.line(), edit.line);
        EXPECT_EQ(e.field(), "devices.stewart_controller.stream_timeout_s");
        EXPECT_EQ(
            e.problem(),
            "5e-04 is shorter than one update, 1 / update_rate_hz = 0.001 (allowed: ≥ 0.001)");
    }
}

TEST(DeviceConfig, ThePlantSectionAndTheFaultListAreNotTheCoresToRead) {
    // The core accepts whatever the simulated world's sections hold (drivers/sim reads them)
    // and keeps none of it: the controller must never see the plant's truth.
    std::string text = readText(kFast50mPath);
    const std::string withPlant = text.substr(0, text.find("\nplant:") + 1) +
                                  "plant:\n  anything: [1, {b: 2}]\n  seed: not a number\n";
    EXPECT_NO_THROW(loadConfigFromString(withPlant, kSource));
    const Edit faults = replaceLine(text, "  faults:", "  faults: {whatever: 1}");
    EXPECT_NO_THROW(loadConfigFromString(faults.text, kSource));
    const std::string yaml = configToYaml(loadConfig(kFast50mPath));
    EXPECT_FALSE(contains(yaml, "plant"));
    EXPECT_FALSE(contains(yaml, "faults"));
    EXPECT_TRUE(contains(yaml, "devices:\n  cable_drives:\n    implementation: \"simulator\"\n"));
    // The top level still refuses what nobody owns.
    const ConfigError e = errorOf(text + "plnat:\n  seed: 1\n");
    EXPECT_EQ(e.field(), "plnat");
    EXPECT_TRUE(contains(e.problem(), "did you mean 'plant'")) << e.what();
}

TEST(DeviceConfig, EveryDeviceFieldRoundTrips) {
    Config c = loadConfig(kFast50mPath);
    c.devices.cableDrives = {DeviceImplementation::Hardware, 250000.0, 9999.0, 2.5, 0.25};
    c.devices.stewartController = {DeviceImplementation::Hardware,
                                   2000.0,
                                   0.0015,
                                   1.2,
                                   0.2,
                                   0.02,
                                   0.01,
                                   "controller.local",
                                   6001};
    c.devices.poseTracker = {DeviceImplementation::Hardware, 1.0 / 300.0, "10.0.0.7", 7000};
    const Config again = loadConfigFromString(configToYaml(c), "snapshot");
    const DevicesConfig& a = again.devices;
    EXPECT_EQ(a.cableDrives.implementation, DeviceImplementation::Hardware);
    EXPECT_EQ(a.cableDrives.channelMaxFrequencyHz, 250000.0);
    EXPECT_EQ(a.cableDrives.followingErrorLimitPulses, 9999.0);
    EXPECT_EQ(a.cableDrives.overloadFactor, 2.5);
    EXPECT_EQ(a.cableDrives.overloadTimeS, 0.25);
    EXPECT_EQ(a.stewartController.implementation, DeviceImplementation::Hardware);
    EXPECT_EQ(a.stewartController.updateRateHz, 2000.0);
    EXPECT_EQ(a.stewartController.followingErrorLimitM, 0.0015);
    EXPECT_EQ(a.stewartController.overloadFactor, 1.2);
    EXPECT_EQ(a.stewartController.overloadTimeS, 0.2);
    EXPECT_EQ(a.stewartController.streamTimeoutS, 0.02);
    EXPECT_EQ(a.stewartController.homingSpeedMPerS, 0.01);
    EXPECT_EQ(a.stewartController.address, "controller.local");
    EXPECT_EQ(a.stewartController.port, 6001);
    EXPECT_EQ(a.poseTracker.implementation, DeviceImplementation::Hardware);
    EXPECT_EQ(a.poseTracker.latencyS, 1.0 / 300.0);
    EXPECT_EQ(a.poseTracker.address, "10.0.0.7");
    EXPECT_EQ(a.poseTracker.port, 7000);
    expectSameConfig(c, again);
}

// ---------------------------------------------------------------- the platform's calibration

/// The shipped file with a stewart.calibration block after its "stewart:" line.
std::string withCalibration(const std::string& base, const std::optional<std::string>& platform) {
    std::string text = readText(kFast50mPath);
    std::string block = "  calibration:\n    base_joint_corrections_m: " + base + "\n";
    if (platform) block += "    platform_joint_corrections_m: " + *platform + "\n";
    const std::string anchor = "\nstewart:\n";
    text.insert(text.find(anchor) + anchor.size(), block);
    return text;
}

const std::string kSixSmall =
    "[[1.0e-4, 0, 0], [0, -2.0e-4, 0], [0, 0, 3.0e-4], [0, 0, 0], [0, 0, 0], [5.0e-5, 5.0e-5, 0]]";

TEST(StewartCalibrationConfig, GivenWholeItMovesTheControllersJoints) {
    const Config none = loadConfig(kFast50mPath);
    EXPECT_FALSE(none.stewart.calibrationGiven);
    const Config given = loadConfigFromString(withCalibration(kSixSmall, kSixSmall), kSource);
    EXPECT_TRUE(given.stewart.calibrationGiven);
    EXPECT_EQ(given.stewart.baseJointCorrectionM[1], Vec3(0.0, -2e-4, 0.0));
    EXPECT_EQ(given.stewart.platformJointCorrectionM[5], Vec3(5e-5, 5e-5, 0.0));
    const StewartGeometry a = StewartGeometry::fromConfig(none.stewart);
    const StewartGeometry b = StewartGeometry::fromConfig(given.stewart);
    EXPECT_LT((b.baseJointsM[2] - a.baseJointsM[2] - Vec3(0.0, 0.0, 3e-4)).norm(), 1e-16);
    EXPECT_LT((b.platformJointsM[0] - a.platformJointsM[0] - Vec3(1e-4, 0.0, 0.0)).norm(), 1e-16);
    // The snapshot keeps it exactly, and leaves it out when there is none.
    const Config back = loadConfigFromString(configToYaml(given), kSource);
    EXPECT_EQ(back.stewart.baseJointCorrectionM, given.stewart.baseJointCorrectionM);
    EXPECT_EQ(back.stewart.platformJointCorrectionM, given.stewart.platformJointCorrectionM);
    EXPECT_FALSE(contains(configToYaml(none), "calibration:"));
}

TEST(StewartCalibrationConfig, HalfACalibrationOrAnOutOfRangeCorrectionIsRefused) {
    const std::string partial = withCalibration(kSixSmall, std::nullopt);
    const ConfigError e = errorOf(partial);
    EXPECT_EQ(e.field(), "stewart.calibration.platform_joint_corrections_m");
    EXPECT_EQ(e.line(), lineStarting(partial, "  calibration:"));
    EXPECT_TRUE(contains(e.problem(), "required field is missing")) << e.what();
    const std::string far =
        "[[0, 0, 0], [0, 0, 0], [0, 0, 0.006], [0, 0, 0], [0, 0, 0], [0, 0, 0]]";
    const std::string text = withCalibration(kSixSmall, far);
    const ConfigError range = errorOf(text);
    EXPECT_EQ(range.field(), "stewart.calibration.platform_joint_corrections_m[2][2]");
    EXPECT_EQ(range.line(), lineStarting(text, "    platform_joint_corrections_m:"));
    EXPECT_TRUE(contains(range.problem(), "≥ -0.005 and ≤ 0.005")) << range.what();
    const ConfigError five = errorOf(withCalibration("[[0, 0, 0]]", kSixSmall));
    EXPECT_EQ(five.field(), "stewart.calibration.base_joint_corrections_m");
}

// ---------------------------------------------------------------- site, sky and observing

/// The shipped file with the weather block of its comment given (indented under sky:).
std::string withWeather(const std::string& pressure, const std::string& temperature,
                        const std::optional<std::string>& humidity) {
    std::string text = readText(kFast50mPath);
    const std::string anchor = "  min_sun_separation_deg: 10.0\n";
    std::string block =
        "  weather:\n    pressure_hpa: " + pressure + "\n    temperature_c: " + temperature + "\n";
    if (humidity) block += "    relative_humidity: " + *humidity + "\n";
    text.insert(text.find(anchor) + anchor.size(), block);
    return text;
}

TEST(SkyConfig, WeatherIsAllOrNothingAndMarksRefraction) {
    const Config none = loadConfig(kFast50mPath);
    EXPECT_FALSE(none.sky.weatherGiven);
    const Config given = loadConfigFromString(withWeather("901.5", "12.0", "0.65"), kSource);
    EXPECT_TRUE(given.sky.weatherGiven);
    EXPECT_EQ(given.sky.pressureHpa, 901.5);
    EXPECT_EQ(given.sky.temperatureC, 12.0);
    EXPECT_EQ(given.sky.relativeHumidity, 0.65);
    // The snapshot keeps the weather, and leaves it out when there is none.
    EXPECT_TRUE(contains(configToYaml(given), "  weather:\n    pressure_hpa: 901.5"));
    EXPECT_FALSE(contains(configToYaml(none), "weather:"));
    const std::string partial = withWeather("901.5", "12.0", std::nullopt);
    const ConfigError e = errorOf(partial);
    EXPECT_EQ(e.field(), "sky.weather.relative_humidity");
    EXPECT_EQ(e.line(), lineStarting(partial, "  weather:"));
    EXPECT_TRUE(contains(e.problem(), "required field is missing")) << e.what();
    const ConfigError humid = errorOf(withWeather("901.5", "12.0", std::string("65")));
    EXPECT_EQ(humid.field(), "sky.weather.relative_humidity");
    EXPECT_TRUE(contains(humid.problem(), "≥ 0 and ≤ 1")) << humid.what();
    const ConfigError hpa = errorOf(withWeather("90150", "12.0", std::string("0.6")));
    EXPECT_EQ(hpa.field(), "sky.weather.pressure_hpa");
}

TEST(SkyConfig, AnOpticalWavelengthIsRefusedWithTheReason) {
    const std::string text = readText(kFast50mPath);
    const Edit edit = replaceLine(text, "  wavelength_m:", "  wavelength_m: 5.0e-7");
    const ConfigError e = errorOf(edit.text);
    EXPECT_EQ(e.field(), "sky.wavelength_m");
    EXPECT_EQ(e.line(), edit.line);
    EXPECT_TRUE(contains(e.problem(), "optical refraction")) << e.what();
    EXPECT_TRUE(contains(e.problem(), "> 0.0001")) << e.what();
    // 1 mm is a radio wavelength.
    EXPECT_NO_THROW(loadConfigFromString(
        replaceLine(text, "  wavelength_m:", "  wavelength_m: 0.001").text, kSource));
}

TEST(SkyConfig, EarthOrientationIsBoundedAndTheSectionsOptional) {
    const std::string text = readText(kFast50mPath);
    const ConfigError dut1 = errorOf(replaceLine(text, "  dut1_s:", "  dut1_s: 0.95").text);
    EXPECT_EQ(dut1.field(), "sky.dut1_s");
    EXPECT_TRUE(contains(dut1.problem(), "≥ -0.9 and ≤ 0.9")) << dut1.what();
    const ConfigError pole =
        errorOf(replaceLine(text, "  polar_motion_y_arcsec:", "  polar_motion_y_arcsec: 300").text);
    EXPECT_EQ(pole.field(), "sky.polar_motion_y_arcsec");
    // Without the sky: and observing: sections the defaults of Config.hpp hold.
    std::vector<std::string> lines = splitLines(text);
    const int from = lineStarting(text, "sky:");
    const int to = lineStarting(text, "# Optional section: which implementation");
    lines.erase(lines.begin() + from - 1, lines.begin() + to - 1);
    const Config c = loadConfigFromString(joinLines(lines), kSource);
    const Config defaults;
    EXPECT_EQ(c.sky.dut1S, 0.0);
    EXPECT_EQ(c.sky.wavelengthM, defaults.sky.wavelengthM);
    EXPECT_EQ(c.sky.minSunSeparationDeg, defaults.sky.minSunSeparationDeg);
    EXPECT_EQ(c.observing.checkSpacingM, defaults.observing.checkSpacingM);
    // The site is required, its source text too.
    const Edit noSource = editLine(text, "  source:", std::nullopt);
    const ConfigError e = errorOf(noSource.text);
    EXPECT_EQ(e.field(), "site.source");
    EXPECT_EQ(e.line(), lineStarting(text, "site:"));
}

}  // namespace
}  // namespace m3
