#include "core/config/ConfigLoader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "core/config/ConfigSchema.hpp"
#include "core/config/NumberText.hpp"
#include "core/config/StrictYaml.hpp"

namespace m3 {

namespace {

std::string composeMessage(const std::string& file, int line, const std::string& field,
                           const std::string& problem) {
    std::string message = file;
    if (line > 0) message += ":" + std::to_string(line);
    message += ": ";
    if (!field.empty()) message += field + ": ";
    return message + problem;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, std::string field, std::string problem)
    : std::runtime_error(composeMessage(file, line, field, problem)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      problem_(std::move(problem)) {}

namespace {

using namespace config_schema;
using strict_yaml::allowed;
using strict_yaml::joined;
using strict_yaml::lineOf;
using strict_yaml::MapEntry;
using strict_yaml::typeName;

std::string allowedText(const FieldSpec& spec) {
    const std::string each = spec.range.describe();
    switch (spec.access.index()) {
        case 0:
            return (spec.wholeNumber ? "a whole number " : "") + each;
        case 1:
            return "[x, y, z], each " + each;
        case 2:
            return std::to_string(kCableCount) + " triples [x, y, z], each component " + each;
        case 4:
            return "a list of 1 to " + std::to_string(kMaxListLength) +
                   " ascending numbers, each " + each;
        default:
            if (!spec.choices.empty()) return "one of " + joined(spec.choices);
            return "a non-empty name without control characters";
    }
}

/// "devices" of "devices.cable_drives", "" of "cable".
std::string parentOf(const std::string& path) {
    const std::size_t dot = path.rfind('.');
    return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

std::string lastKeyOf(const std::string& path) {
    const std::size_t dot = path.rfind('.');
    return dot == std::string::npos ? path : path.substr(dot + 1);
}

/// The keys allowed in the map at `path` ("" the top level): its fields, then the next
/// component of every section below it, in schema order, each once.
std::vector<std::string> childKeys(const std::string& path) {
    std::vector<std::string> keys;
    const auto add = [&keys](const std::string& key) {
        if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    };
    for (const SectionSpec& section : configSchema()) {
        const std::string key = section.key;
        if (key == path && !section.opaque) {
            for (const FieldSpec& field : section.fields) add(field.key);
            continue;
        }
        const std::string prefix = path.empty() ? std::string() : path + ".";
        if (key.empty() || key.size() <= prefix.size() ||
            key.compare(0, prefix.size(), prefix) != 0)
            continue;
        const std::string rest = key.substr(prefix.size());
        add(rest.substr(0, rest.find('.')));
    }
    return keys;
}

/// A map of the file that has been checked against its allowed keys.
struct OpenMap {
    int line;  ///< of its key (the first line for the top level)
    std::vector<MapEntry> entries;
};

class Parser {
  public:
    explicit Parser(std::string source) : reader_(std::move(source)) {}

    Config parse(const YAML::Node& root) {
        if (!root.IsMap()) {
            fail(lineOf(root, 0), "",
                 std::string("the top level is ") + typeName(root) +
                     allowed("a map of sections: " + joined(childKeys(""))));
        }
        maps_.emplace("", OpenMap{lineOf(root, 1), reader_.entries(root, "", childKeys(""))});
        Config config;  // defaults of Config.hpp stand for the optional fields left out
        for (const SectionSpec& section : configSchema()) {
            const std::string key = section.key;
            if (section.opaque) continue;  // another loader reads it (see SectionSpec::opaque)
            const OpenMap* map = open(key);
            if (map == nullptr) {
                const int line = lineOfNearestOpen(key);
                if (section.required()) {
                    fail(line, key,
                         "required section is missing" +
                             allowed("a map of " + joined(childKeys(key))));
                }
                lines_[key] = line;
                for (const FieldSpec& field : section.fields) {
                    lines_[strict_yaml::Reader::join(key, field.key)] = line;
                }
                continue;
            }
            for (const FieldSpec& field : section.fields) {
                readField(map->entries, map->line, key, field, config);
            }
            if (section.markGiven != nullptr) section.markGiven(config);
        }
        derive(config);
        crossCheck(config);
        return config;
    }

  private:
    [[noreturn]] void fail(int line, const std::string& field, const std::string& problem) const {
        reader_.fail(line, field, problem);
    }

    /// The checked map at `path`, or nullptr when the file leaves it (or a parent) out.
    const OpenMap* open(const std::string& path) {
        const auto known = maps_.find(path);
        if (known != maps_.end()) return &known->second;
        const OpenMap* parent = open(parentOf(path));
        if (parent == nullptr) return nullptr;
        const MapEntry* entry = strict_yaml::Reader::find(parent->entries, lastKeyOf(path));
        if (entry == nullptr) return nullptr;
        const std::vector<std::string> keys = childKeys(path);
        if (!entry->value.IsMap()) {
            fail(entry->keyLine, path,
                 std::string("expected a map of fields, got ") + typeName(entry->value) +
                     allowed("a map of " + joined(keys)));
        }
        lines_[path] = entry->keyLine;
        const auto placed =
            maps_.emplace(path, OpenMap{entry->keyLine, reader_.entries(entry->value, path, keys)});
        return &placed.first->second;
    }

    /// Line of the innermost map on the way to `path` that the file has.
    int lineOfNearestOpen(const std::string& path) const {
        for (std::string p = parentOf(path);; p = parentOf(p)) {
            const auto it = maps_.find(p);
            if (it != maps_.end()) return it->second.line;
            if (p.empty()) return 0;
        }
    }

    void readField(const std::vector<MapEntry>& list, int parentLine, const std::string& section,
                   const FieldSpec& spec, Config& config) {
        const std::string path = strict_yaml::Reader::join(section, spec.key);
        const MapEntry* entry = strict_yaml::Reader::find(list, spec.key);
        if (entry == nullptr) {
            if (spec.presence == Presence::Required) {
                fail(parentLine, path, "required field is missing" + allowed(allowedText(spec)));
            }
            lines_[path] = parentLine;
            return;
        }
        lines_[path] = entry->keyLine;
        given_.insert(path);
        std::visit(
            [&](const auto& access) {
                using T = std::decay_t<decltype(access.get(config))>;
                if constexpr (std::is_same_v<T, double>) {
                    access.set(config, readNumber(entry->value, entry->keyLine, path, spec));
                } else if constexpr (std::is_same_v<T, Vec3>) {
                    access.set(config, readVec3(entry->value, entry->keyLine, path, spec));
                } else if constexpr (std::is_same_v<T, Triples>) {
                    access.set(config, readTriples(entry->value, entry->keyLine, path, spec));
                } else if constexpr (std::is_same_v<T, NumberList>) {
                    access.set(config, readList(entry->value, entry->keyLine, path, spec));
                } else if (spec.choices.empty()) {
                    access.set(config,
                               reader_.text(entry->value, entry->keyLine, path, allowedText(spec)));
                } else {
                    access.set(config,
                               reader_.choice(entry->value, entry->keyLine, path, spec.choices));
                }
            },
            spec.access);
    }

    double readNumber(const YAML::Node& node, int line, const std::string& path,
                      const FieldSpec& spec) const {
        return reader_.number(node, line, path, spec.range, spec.wholeNumber, allowedText(spec));
    }

    Vec3 readVec3(const YAML::Node& node, int line, const std::string& path,
                  const FieldSpec& spec) {
        if (!node.IsSequence() || node.size() != 3) {
            const std::string got = node.IsSequence() ? std::to_string(node.size()) + " numbers"
                                                      : std::string(typeName(node));
            fail(line, path, "expected [x, y, z], got " + got + allowed(allowedText(spec)));
        }
        FieldSpec component = spec;
        component.access = Access<double>{};
        Vec3 v;
        for (std::size_t i = 0; i < 3; ++i) {
            const std::string elementPath = path + "[" + std::to_string(i) + "]";
            v[static_cast<Eigen::Index>(i)] =
                readNumber(node[i], lineOf(node[i], line), elementPath, component);
        }
        return v;
    }

    NumberList readList(const YAML::Node& node, int line, const std::string& path,
                        const FieldSpec& spec) {
        if (!node.IsSequence() || node.size() == 0 || node.size() > kMaxListLength) {
            const std::string got = node.IsSequence() ? std::to_string(node.size()) + " numbers"
                                                      : std::string(typeName(node));
            fail(line, path, "expected a list of numbers, got " + got + allowed(allowedText(spec)));
        }
        FieldSpec component = spec;
        component.access = Access<double>{};
        NumberList out;
        for (std::size_t i = 0; i < node.size(); ++i) {
            const std::string elementPath = path + "[" + std::to_string(i) + "]";
            const int elementLine = lineOf(node[i], line);
            const double v = readNumber(node[i], elementLine, elementPath, component);
            if (!out.empty() && !(v > out.back()))
                fail(elementLine, elementPath,
                     "not above the previous entry " + formatNumber(out.back()) +
                         allowed(allowedText(spec)));
            out.push_back(v);
        }
        return out;
    }

    Triples readTriples(const YAML::Node& node, int line, const std::string& path,
                        const FieldSpec& spec) {
        if (!node.IsSequence() || node.size() != static_cast<std::size_t>(kCableCount)) {
            const std::string got = node.IsSequence() ? std::to_string(node.size()) + " entries"
                                                      : std::string(typeName(node));
            fail(line, path,
                 "expected " + std::to_string(kCableCount) + " triples [x, y, z], got " + got +
                     allowed(allowedText(spec)));
        }
        FieldSpec triple = spec;
        triple.access = Access<Vec3>{};
        Triples out;
        for (std::size_t k = 0; k < out.size(); ++k) {
            const std::string elementPath = path + "[" + std::to_string(k) + "]";
            const int elementLine = lineOf(node[k], line);
            lines_[elementPath] = elementLine;
            out[k] = readVec3(node[k], elementLine, elementPath, triple);
        }
        return out;
    }

    int lineOfField(const std::string& path) const {
        const auto it = lines_.find(path);
        return it == lines_.end() ? 0 : it->second;
    }

    void derive(Config& config) const {
        // The rope winds on its centre line: one turn pays out pi (drum + rope diameter).
        if (given_.count("winch.winding_diameter_m") == 0)
            config.winch.windingDiameterM = config.winch.drumDiameterM + 2.0 * config.cable.radiusM;
        const double radiusM = config.towers.circleDiameterM / 2.0;
        for (int i = 0; i < kCableCount; ++i) {
            const double azimuthRad = degToRad(config.towers.firstAzimuthDeg + 60.0 * i);
            config.towers.topsM[static_cast<std::size_t>(i)] =
                Vec3(radiusM * std::cos(azimuthRad), radiusM * std::sin(azimuthRad),
                     config.towers.heightM);
        }
        StewartConfig& s = config.stewart;
        const bool minGiven = given_.count("stewart.leg_min_m") != 0;
        const bool maxGiven = given_.count("stewart.leg_max_m") != 0;
        if (minGiven != maxGiven) {
            const std::string path = minGiven ? "stewart.leg_min_m" : "stewart.leg_max_m";
            fail(lineOfField(path), path,
                 "given without its partner; leg limits are derived only together" +
                     allowed("both leg_min_m and leg_max_m, or neither"));
        }
        if (!minGiven) {
            // Joint to joint, an electric cylinder is at least its body plus the retracted rod.
            s.legMinM = s.actuatorBasicLengthM + s.strokeM;
            s.legMaxM = s.legMinM + s.strokeM;
        }
    }

    /// value < limit (or ≤ with orEqual), else refuse the field at `path`.
    void requireBelow(double value, const std::string& path, double limit,
                      const std::string& limitName, bool orEqual = false) const {
        if (orEqual ? value <= limit : value < limit) return;
        fail(lineOfField(path), path,
             formatNumber(value) + (orEqual ? " exceeds " : " is not less than ") + limitName +
                 " = " + formatNumber(limit) + allowed((orEqual ? "≤ " : "< ") + limitName));
    }

    void crossCheck(const Config& config) const {
        const CableConfig& cable = config.cable;
        requireBelow(cable.minTensionN, "cable.min_tension_N", cable.maxTensionN,
                     "cable.max_tension_N");

        // The winch must hold T_max: rated torque through the reducer at the drum radius.
        const WinchConfig& winch = config.winch;
        const double winchForceN =
            winch.ratedTorqueNm * winch.gearRatio / (winch.payOutDiameterM() / 2);
        if (cable.maxTensionN > winchForceN) {
            fail(lineOfField("cable.max_tension_N"), "cable.max_tension_N",
                 formatNumber(cable.maxTensionN) +
                     " exceeds the winch's holding force, rated_torque_Nm x gear_ratio / "
                     "(winding_diameter_m / 2) = " +
                     formatNumber(winchForceN) + allowed("≤ " + formatNumber(winchForceN)));
        }

        const StewartConfig& s = config.stewart;
        requireBelow(s.movingMassKg, "stewart.moving_mass_kg", s.totalMassKg,
                     "stewart.total_mass_kg");
        requireBelow(s.legMinM, "stewart.leg_min_m", s.legMaxM, "stewart.leg_max_m");
        const Vec3& inertia = s.movingInertiaKgM2;
        for (int i = 0; i < 3; ++i) {
            const double others = inertia.sum() - inertia[i];
            if (inertia[i] > others) {
                fail(lineOfField("stewart.moving_inertia_kg_m2"), "stewart.moving_inertia_kg_m2",
                     "principal moment " + formatNumber(inertia[i]) +
                         " exceeds the sum of the other two, which no rigid body has" +
                         allowed("each moment ≤ the sum of the other two"));
            }
        }

        // Anchors and centre of gravity belong to the cabin: catches mm-for-m slips.
        const CabinConfig& cabin = config.cabin;
        for (std::size_t k = 0; k < cabin.anchorsM.size(); ++k) {
            requireBelow(cabin.anchorsM[k].norm(), "cabin.anchors_m[" + std::to_string(k) + "]",
                         cabin.diameterM, "cabin.diameter_m (distance from the cabin origin)",
                         true);
        }
        requireBelow(cabin.cogM.norm(), "cabin.cog_m", cabin.diameterM,
                     "cabin.diameter_m (distance from the cabin origin)", true);

        // The focal surface must lie inside the tower hexagon and below the tower tops.
        const ReflectorConfig& reflector = config.reflector;
        const double zenithRad = degToRad(reflector.maxZenithDeg);
        const double focalTopZM =
            reflector.centreM.z() - reflector.focalRadiusM() * std::cos(zenithRad);
        const double focalRimRadiusM = reflector.focalRadiusM() * std::sin(zenithRad);
        if (!(config.towers.heightM > focalTopZM)) {
            fail(lineOfField("towers.height_m"), "towers.height_m",
                 formatNumber(config.towers.heightM) +
                     " is not above the highest feed position on the focal surface, z = " +
                     formatNumber(focalTopZM) + allowed("> " + formatNumber(focalTopZM)));
        }
        if (!(config.towers.circleDiameterM / 2 > focalRimRadiusM)) {
            fail(lineOfField("towers.circle_diameter_m"), "towers.circle_diameter_m",
                 formatNumber(config.towers.circleDiameterM) +
                     " does not enclose the focal surface, whose rim radius is " +
                     formatNumber(focalRimRadiusM) +
                     allowed("> " + formatNumber(2 * focalRimRadiusM)));
        }

        const PlannerConfig& p = config.planner;
        requireBelow(p.thetaMinDeg, "planner.theta_min_deg", p.thetaMaxDeg,
                     "planner.theta_max_deg");
        const double spanDeg = p.thetaMaxDeg - p.thetaMinDeg;
        const std::string spanName = "the theta bracket theta_max_deg - theta_min_deg";
        requireBelow(p.maxThetaStepDeg, "planner.max_theta_step_deg", spanDeg, spanName, true);
        requireBelow(p.scanStepDeg, "planner.scan_step_deg", spanDeg, spanName, true);
        requireBelow(p.enumerationStepDeg, "planner.enumeration_step_deg", spanDeg, spanName, true);
        requireBelow(p.toleranceDeg, "planner.tolerance_deg", p.scanStepDeg,
                     "planner.scan_step_deg");

        // Below 100 µm ERFA's refraction is the optical model, whose humidity term is wrong for
        // radio waves by orders of magnitude (DESIGN §3.6).
        if (!(config.sky.wavelengthM > 1e-4)) {
            fail(lineOfField("sky.wavelength_m"), "sky.wavelength_m",
                 formatNumber(config.sky.wavelengthM) +
                     " is not a radio wavelength: at or below 100 µm ERFA applies its optical "
                     "refraction model, and this controller models radio refraction only" +
                     allowed("> 0.0001 and ≤ 100"));
        }

        // Homing moves the legs; a setpoint stream must be given at least one update to arrive.
        const StewartControllerConfig& controller = config.devices.stewartController;
        requireBelow(controller.homingSpeedMPerS, "devices.stewart_controller.homing_speed_m_per_s",
                     s.legMaxSpeedMPerS, "stewart.leg_max_speed_m_per_s", true);
        const double updatePeriodS = 1.0 / controller.updateRateHz;
        if (controller.streamTimeoutS < updatePeriodS) {
            const std::string path = "devices.stewart_controller.stream_timeout_s";
            fail(lineOfField(path), path,
                 formatNumber(controller.streamTimeoutS) +
                     " is shorter than one update, 1 / update_rate_hz = " +
                     formatNumber(updatePeriodS) + allowed("≥ " + formatNumber(updatePeriodS)));
        }

        // Jogs: the legs' speed and acceleration within the actuators', the winches' within the
        // motor's, a tension window left inside the margins, the deadman above two cycles.
        const JogConfig& jog = config.jog;
        requireBelow(jog.legMaxSpeedMPerS, "jog.leg_max_speed_m_per_s", s.legMaxSpeedMPerS,
                     "stewart.leg_max_speed_m_per_s", true);
        requireBelow(jog.platformMaxSpeedMPerS, "jog.platform_max_speed_m_per_s",
                     s.legMaxSpeedMPerS, "stewart.leg_max_speed_m_per_s", true);
        requireBelow(jog.legAccelMPerS2, "jog.leg_accel_m_per_s2", s.legMaxAccelMPerS2,
                     "stewart.leg_max_accel_m_per_s2", true);
        requireBelow(jog.platformAccelMPerS2, "jog.platform_accel_m_per_s2", s.legMaxAccelMPerS2,
                     "stewart.leg_max_accel_m_per_s2", true);
        const double winchMaxSpeedMPerS =
            winch.maxMotorRpm / 60.0 / winch.gearRatio * kPi * winch.payOutDiameterM();
        if (jog.cableMaxSpeedMPerS > winchMaxSpeedMPerS ||
            jog.cabinMaxSpeedMPerS > winchMaxSpeedMPerS) {
            const std::string path = jog.cableMaxSpeedMPerS > winchMaxSpeedMPerS
                                         ? "jog.cable_max_speed_m_per_s"
                                         : "jog.cabin_max_speed_m_per_s";
            fail(lineOfField(path), path,
                 "exceeds the winch's cable speed, max_motor_rpm / 60 / gear_ratio x pi x "
                 "drum_diameter_m = " +
                     formatNumber(winchMaxSpeedMPerS) +
                     allowed("≤ " + formatNumber(winchMaxSpeedMPerS)));
        }
        if (cable.minTensionN + 2.0 * jog.tensionMarginN >= cable.maxTensionN) {
            const std::string path = "jog.tension_margin_n";
            fail(lineOfField(path), path,
                 formatNumber(jog.tensionMarginN) +
                     " leaves no tension window: min_tension_N + 2 x margin >= max_tension_N" +
                     allowed("< " + formatNumber(0.5 * (cable.maxTensionN - cable.minTensionN))));
        }
        if (2.0 * jog.legMarginM >= s.legMaxM - s.legMinM) {
            const std::string path = "jog.leg_margin_mm";
            fail(lineOfField(path), path,
                 formatNumber(1e3 * jog.legMarginM) + " mm leaves no stroke" +
                     allowed("< " + formatNumber(0.5e3 * (s.legMaxM - s.legMinM))));
        }
        if (jog.platformMarginM >= s.taskSphereRadiusM) {
            const std::string path = "jog.platform_margin_mm";
            fail(lineOfField(path), path,
                 formatNumber(1e3 * jog.platformMarginM) + " mm leaves no task sphere" +
                     allowed("< " + formatNumber(1e3 * s.taskSphereRadiusM)));
        }

        // A watchdog shorter than two control cycles would trip on one late answer.
        const double cycleS = 1.0 / config.tracker.rateHz;
        const struct {
            const char* path;
            double value;
        } watchdogs[] = {{"devices.cable_drives.watchdog_s", config.devices.cableDrives.watchdogS},
                         {"devices.stewart_controller.watchdog_s", controller.watchdogS},
                         {"devices.pose_tracker.watchdog_s", config.devices.poseTracker.watchdogS}};
        if (jog.deadmanS < 2.0 * cycleS) {
            fail(lineOfField("jog.deadman_s"), "jog.deadman_s",
                 formatNumber(jog.deadmanS) +
                     " is shorter than two control cycles, 2 / rate_hz = " +
                     formatNumber(2.0 * cycleS) + allowed("≥ " + formatNumber(2.0 * cycleS)));
        }
        for (const auto& w : watchdogs) {
            if (w.value < 2.0 * cycleS) {
                fail(lineOfField(w.path), w.path,
                     formatNumber(w.value) + " is shorter than two control cycles, 2 / rate_hz = " +
                         formatNumber(2.0 * cycleS) + allowed("≥ " + formatNumber(2.0 * cycleS)));
            }
        }
    }

    strict_yaml::Reader reader_;
    std::map<std::string, OpenMap> maps_;  ///< checked maps by path ("" the top level)
    std::map<std::string, int> lines_;     ///< field path -> line of its key (parent's if absent)
    std::set<std::string> given_;          ///< field paths present in the file
};

}  // namespace

Config loadConfigFromString(const std::string& yamlText, const std::string& sourceName) {
    const YAML::Node document = strict_yaml::loadSingleDocument(yamlText, sourceName);
    Config config = Parser(sourceName).parse(document);
    config.sourcePath = sourceName;
    return config;
}

Config loadConfig(const std::string& path) {
    return loadConfigFromString(strict_yaml::readConfigFile(path), path);
}

}  // namespace m3
