#include "core/config/ConfigLoader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "core/config/ConfigSchema.hpp"
#include "core/config/NumberText.hpp"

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

/// 1-based line of a node; yaml-cpp marks are 0-based and -1 for nodes without a position.
int lineOf(const YAML::Node& node, int fallback) {
    const YAML::Mark mark = node.Mark();
    return mark.line >= 0 ? mark.line + 1 : fallback;
}

const char* typeName(const YAML::Node& node) {
    switch (node.Type()) {
        case YAML::NodeType::Null:
            return "nothing";
        case YAML::NodeType::Scalar:
            return "a single value";
        case YAML::NodeType::Sequence:
            return "a list";
        case YAML::NodeType::Map:
            return "a map";
        case YAML::NodeType::Undefined:
            break;
    }
    return "nothing";
}

std::string joined(const std::vector<std::string>& words) {
    std::string out;
    for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
    return out;
}

/// Levenshtein distance, for "did you mean" on unknown keys.
std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string allowedText(const FieldSpec& spec) {
    const std::string each = spec.range.describe();
    switch (spec.access.index()) {
        case 0:
            return (spec.wholeNumber ? "a whole number " : "") + each;
        case 1:
            return "[x, y, z], each " + each;
        case 2:
            return std::to_string(kCableCount) + " triples [x, y, z], each component " + each;
        default:
            return "a non-empty name without control characters";
    }
}

std::string allowed(const std::string& what) {
    return " (allowed: " + what + ")";
}

struct MapEntry {
    std::string key;
    int keyLine;
    YAML::Node value;
};

class Parser {
  public:
    explicit Parser(std::string source) : source_(std::move(source)) {}

    Config parse(const YAML::Node& root) {
        if (!root.IsMap()) {
            fail(lineOf(root, 0), "",
                 std::string("the top level is ") + typeName(root) +
                     allowed("a map of sections: " + joined(rootKeys())));
        }
        const int rootLine = lineOf(root, 1);
        const std::vector<MapEntry> rootEntries = entries(root, "", rootKeys());
        Config config;  // defaults of Config.hpp stand for the optional fields left out
        for (const SectionSpec& section : configSchema()) {
            if (section.key[0] == '\0') {
                for (const FieldSpec& field : section.fields) {
                    readField(rootEntries, rootLine, "", field, config);
                }
                continue;
            }
            const MapEntry* entry = find(rootEntries, section.key);
            const std::vector<std::string> keys = fieldKeys(section);
            if (entry == nullptr) {
                if (section.required()) {
                    fail(rootLine, section.key,
                         "required section is missing" + allowed("a map of " + joined(keys)));
                }
                lines_[section.key] = rootLine;
                for (const FieldSpec& field : section.fields) {
                    lines_[std::string(section.key) + "." + field.key] = rootLine;
                }
                continue;
            }
            if (!entry->value.IsMap()) {
                fail(entry->keyLine, section.key,
                     std::string("expected a map of fields, got ") + typeName(entry->value) +
                         allowed("a map of " + joined(keys)));
            }
            lines_[section.key] = entry->keyLine;
            const std::vector<MapEntry> sectionEntries = entries(entry->value, section.key, keys);
            for (const FieldSpec& field : section.fields) {
                readField(sectionEntries, entry->keyLine, section.key, field, config);
            }
        }
        derive(config);
        crossCheck(config);
        return config;
    }

  private:
    [[noreturn]] void fail(int line, const std::string& field, const std::string& problem) const {
        throw ConfigError(source_, line, field, problem);
    }

    static std::vector<std::string> rootKeys() {
        std::vector<std::string> keys;
        for (const SectionSpec& section : configSchema()) {
            if (section.key[0] == '\0') {
                for (const FieldSpec& field : section.fields) keys.emplace_back(field.key);
            } else {
                keys.emplace_back(section.key);
            }
        }
        return keys;
    }

    static std::vector<std::string> fieldKeys(const SectionSpec& section) {
        std::vector<std::string> keys;
        for (const FieldSpec& field : section.fields) keys.emplace_back(field.key);
        return keys;
    }

    static std::string join(const std::string& section, const std::string& key) {
        return section.empty() ? key : section + "." + key;
    }

    static const MapEntry* find(const std::vector<MapEntry>& list, const std::string& key) {
        const auto it =
            std::find_if(list.begin(), list.end(), [&](const MapEntry& e) { return e.key == key; });
        return it == list.end() ? nullptr : &*it;
    }

    /// The map's entries, refusing unknown, duplicate and non-name keys (typos must not pass).
    std::vector<MapEntry> entries(const YAML::Node& map, const std::string& path,
                                  const std::vector<std::string>& allowedKeys) const {
        std::vector<MapEntry> list;
        for (auto it = map.begin(); it != map.end(); ++it) {
            // Copies: the iterator's pair is a temporary proxy.
            const YAML::Node keyNode = it->first;
            const YAML::Node valueNode = it->second;
            const int keyLine = lineOf(keyNode, lineOf(map, 0));
            if (!keyNode.IsScalar()) {
                fail(keyLine, path,
                     std::string("a key is ") + typeName(keyNode) + allowed(joined(allowedKeys)));
            }
            const std::string& key = keyNode.Scalar();
            const std::string field = join(path, key);
            if (std::find(allowedKeys.begin(), allowedKeys.end(), key) == allowedKeys.end()) {
                std::string hint;
                std::size_t bestDistance = 3;  // suggest only near misses
                for (const std::string& candidate : allowedKeys) {
                    const std::size_t d = editDistance(key, candidate);
                    if (d < bestDistance) {
                        bestDistance = d;
                        hint = "; did you mean '" + candidate + "'?";
                    }
                }
                fail(keyLine, field, "unknown key" + hint + allowed(joined(allowedKeys)));
            }
            if (const MapEntry* first = find(list, key)) {
                fail(keyLine, field,
                     "duplicate key (first given on line " + std::to_string(first->keyLine) + ")" +
                         allowed("each key once"));
            }
            list.push_back({key, keyLine, valueNode});
        }
        return list;
    }

    void readField(const std::vector<MapEntry>& list, int parentLine, const std::string& section,
                   const FieldSpec& spec, Config& config) {
        const std::string path = join(section, spec.key);
        const MapEntry* entry = find(list, spec.key);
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
                } else {
                    access.set(config, readText(entry->value, entry->keyLine, path, spec));
                }
            },
            spec.access);
    }

    double readNumber(const YAML::Node& node, int line, const std::string& path,
                      const FieldSpec& spec) const {
        const std::string allowedRange = allowed(allowedText(spec));
        if (!node.IsScalar()) {
            fail(line, path,
                 std::string("expected a number, got ") + typeName(node) + allowedRange);
        }
        const std::string& text = node.Scalar();
        // yaml-cpp tags quoted scalars "!": "21" is text, not a number, in a strict file.
        const std::string& tag = node.Tag();
        if (tag == "!") {
            fail(line, path, "\"" + text + "\" is quoted text, expected a number" + allowedRange);
        }
        if (tag != "?" && tag != "tag:yaml.org,2002:float" && tag != "tag:yaml.org,2002:int") {
            fail(line, path, "tag " + tag + " is not a number" + allowedRange);
        }
        const std::optional<double> parsed = parseNumber(text);
        if (!parsed) fail(line, path, "'" + text + "' is not a number" + allowedRange);
        const double value = *parsed;
        if (!std::isfinite(value))
            fail(line, path, text + " is not a finite number" + allowedRange);
        if (spec.wholeNumber && value != std::floor(value)) {
            fail(line, path, text + " is not a whole number" + allowedRange);
        }
        if (!spec.range.contains(value)) fail(line, path, text + " is out of range" + allowedRange);
        return value;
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

    std::string readText(const YAML::Node& node, int line, const std::string& path,
                         const FieldSpec& spec) const {
        if (!node.IsScalar() || node.Scalar().empty()) {
            fail(line, path,
                 std::string("expected a name, got ") +
                     (node.IsScalar() ? "an empty text" : typeName(node)) +
                     allowed(allowedText(spec)));
        }
        const std::string& text = node.Scalar();
        if (std::any_of(text.begin(), text.end(),
                        [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; })) {
            fail(line, path, "contains control characters" + allowed(allowedText(spec)));
        }
        return text;
    }

    int lineOfField(const std::string& path) const {
        const auto it = lines_.find(path);
        return it == lines_.end() ? 0 : it->second;
    }

    void derive(Config& config) const {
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
            winch.ratedTorqueNm * winch.gearRatio / (winch.drumDiameterM / 2);
        if (cable.maxTensionN > winchForceN) {
            fail(lineOfField("cable.max_tension_N"), "cable.max_tension_N",
                 formatNumber(cable.maxTensionN) +
                     " exceeds the winch's holding force, rated_torque_Nm x gear_ratio / "
                     "(drum_diameter_m / 2) = " +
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
    }

    std::string source_;
    std::map<std::string, int> lines_;  ///< field path -> line of its key (parent's if absent)
    std::set<std::string> given_;       ///< field paths present in the file
};

}  // namespace

Config loadConfigFromString(const std::string& yamlText, const std::string& sourceName) {
    std::vector<YAML::Node> documents;
    try {
        documents = YAML::LoadAll(yamlText);
    } catch (const YAML::Exception& e) {
        throw ConfigError(sourceName, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                          "YAML syntax error: " + e.msg);
    }
    if (documents.empty()) {
        throw ConfigError(sourceName, 0, "",
                          "contains no YAML document (allowed: a map of sections)");
    }
    if (documents.size() > 1) {
        throw ConfigError(sourceName, lineOf(documents[1], 0), "",
                          "holds more than one YAML document (allowed: exactly one)");
    }
    Config config = Parser(sourceName).parse(documents.front());
    config.sourcePath = sourceName;
    return config;
}

Config loadConfig(const std::string& path) {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (!std::filesystem::exists(status)) {
        throw ConfigError(path, 0, "", "configuration file not found");
    }
    if (!std::filesystem::is_regular_file(status)) {
        throw ConfigError(path, 0, "", "is not a regular file");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ConfigError(path, 0, "", "configuration file cannot be opened for reading");
    std::ostringstream text;
    text << in.rdbuf();
    return loadConfigFromString(text.str(), path);
}

}  // namespace m3
