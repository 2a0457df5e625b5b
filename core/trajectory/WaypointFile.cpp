#include "core/trajectory/WaypointFile.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string_view>

#include "core/config/ConfigLoader.hpp"
#include "core/config/ConfigSchema.hpp"
#include "core/config/NumberText.hpp"
#include "core/config/StrictYaml.hpp"

namespace m3 {

namespace {

constexpr const char* kAxisNames[3] = {"x", "y", "z"};

std::string_view trimmed(std::string_view text) {
    const auto first = text.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) return {};
    const auto last = text.find_last_not_of(" \t\r");
    return text.substr(first, last - first + 1);
}

/// Common checks of a point list: repeats with their lines, and the count (reported at
/// `lastLine`, the last point's line or the list's).
void checkPoints(const std::vector<Vec3>& points, const std::vector<int>& lines,
                 const std::string& source, int lastLine) {
    for (std::size_t k = 1; k < points.size(); ++k)
        if (points[k] == points[k - 1])
            throw ConfigError(source, lines[k], "point " + std::to_string(k + 1),
                              "repeats the point before it (a segment of no length)");
    if (points.size() < 2)
        throw ConfigError(source, lastLine, "",
                          "needs at least 2 points, found " + std::to_string(points.size()));
}

bool isHeader(std::string_view line) {
    std::string compact;
    for (char c : line)
        if (c != ' ' && c != '\t') compact += c;
    return compact == "x,y,z" || compact == "x_m,y_m,z_m";
}

}  // namespace

std::vector<Vec3> parseWaypointCsv(const std::string& text, const std::string& sourceName) {
    std::vector<Vec3> points;
    std::vector<int> lines;
    bool headerAllowed = true;
    int lineNumber = 0;
    std::size_t begin = 0;
    while (begin <= text.size()) {
        const std::size_t end = std::min(text.find('\n', begin), text.size());
        const std::string_view line = trimmed(std::string_view(text).substr(begin, end - begin));
        ++lineNumber;
        begin = end + 1;
        if (end == text.size() && line.empty()) break;
        if (line.empty() || line.front() == '#') continue;
        if (headerAllowed && isHeader(line)) {
            headerAllowed = false;
            continue;
        }
        headerAllowed = false;
        const std::string pointName = "point " + std::to_string(points.size() + 1);
        std::array<std::string_view, 4> fields{};
        std::size_t count = 0;
        std::size_t start = 0;
        while (true) {
            const std::size_t comma = line.find(',', start);
            if (count < fields.size())
                fields[count] = trimmed(line.substr(start, comma == std::string_view::npos
                                                               ? std::string_view::npos
                                                               : comma - start));
            ++count;
            if (comma == std::string_view::npos) break;
            start = comma + 1;
        }
        if (count != 3)
            throw ConfigError(sourceName, lineNumber, pointName,
                              "expected 3 comma-separated values (x,y,z in metres), found " +
                                  std::to_string(count));
        Vec3 p;
        for (int axis = 0; axis < 3; ++axis) {
            const std::string_view field = fields[static_cast<std::size_t>(axis)];
            const std::string axisField = pointName + "." + kAxisNames[axis];
            if (field.empty())
                throw ConfigError(sourceName, lineNumber, axisField, "value is missing");
            const std::optional<double> value = parseNumber(field);
            if (!value)
                throw ConfigError(sourceName, lineNumber, axisField,
                                  "'" + std::string(field) + "' is not a number");
            if (!std::isfinite(*value))
                throw ConfigError(sourceName, lineNumber, axisField,
                                  std::string(field) + " is not a finite number");
            p[axis] = *value;
        }
        points.push_back(p);
        lines.push_back(lineNumber);
    }
    checkPoints(points, lines, sourceName, lines.empty() ? 0 : lines.back());
    return points;
}

std::vector<Vec3> parseWaypointYaml(const std::string& text, const std::string& sourceName) {
    const YAML::Node root = strict_yaml::loadSingleDocument(text, sourceName);
    const strict_yaml::Reader reader(sourceName);
    const std::string key = "points_m";
    if (!root.IsMap())
        reader.fail(strict_yaml::lineOf(root, 1), "",
                    std::string("the document is ") + strict_yaml::typeName(root) +
                        strict_yaml::allowed("a map with the key points_m"));
    const std::vector<strict_yaml::MapEntry> entries = reader.entries(root, "", {key});
    const strict_yaml::MapEntry* list = strict_yaml::Reader::find(entries, key);
    if (!list) reader.fail(strict_yaml::lineOf(root, 1), key, "is missing");
    if (!list->value.IsSequence())
        reader.fail(
            strict_yaml::lineOf(list->value, list->keyLine), key,
            std::string("expected a list of [x, y, z], got ") + strict_yaml::typeName(list->value));
    const config_schema::Range anyValue{
        -std::numeric_limits<double>::infinity(), config_schema::Bound::Inclusive,
        std::numeric_limits<double>::infinity(), config_schema::Bound::Inclusive};
    std::vector<Vec3> points;
    std::vector<int> lines;
    int lastLine = list->keyLine;
    for (std::size_t k = 0; k < list->value.size(); ++k) {
        const YAML::Node point = list->value[k];
        const int line = strict_yaml::lineOf(point, lastLine);
        lastLine = line;
        const std::string field = key + "[" + std::to_string(k) + "]";
        if (!point.IsSequence() || point.size() != 3)
            reader.fail(line, field,
                        std::string("expected [x, y, z] (3 numbers in metres), got ") +
                            (point.IsSequence() ? std::to_string(point.size()) + " values"
                                                : strict_yaml::typeName(point)));
        Vec3 p;
        for (std::size_t axis = 0; axis < 3; ++axis)
            p[static_cast<int>(axis)] = reader.number(
                point[axis], strict_yaml::lineOf(point[axis], line), field + "." + kAxisNames[axis],
                anyValue, false, "a finite position in metres");
        points.push_back(p);
        lines.push_back(line);
    }
    try {
        checkPoints(points, lines, sourceName, lastLine);
    } catch (const ConfigError& e) {
        // Name the YAML field rather than the point's ordinal.
        if (e.field().rfind("point ", 0) != 0) throw;
        const std::size_t k = std::stoul(e.field().substr(6)) - 1;
        throw ConfigError(sourceName, e.line(), key + "[" + std::to_string(k) + "]", e.problem());
    }
    return points;
}

std::vector<Vec3> loadWaypointFile(const std::string& path) {
    const std::filesystem::path file(path);
    const std::string extension = file.extension().string();
    const bool csv = extension == ".csv";
    const bool yaml = extension == ".yaml" || extension == ".yml";
    if (!csv && !yaml)
        throw ConfigError(
            path, 0, "",
            "unknown waypoint file type '" + extension + "' (allowed: .csv, .yaml, .yml)");
    // Bounded like a configuration file (size checked before reading), and the same text rules.
    const std::string text = strict_yaml::readConfigFile(path, "waypoint file");
    if (csv) strict_yaml::checkConfigText(text, path);
    return csv ? parseWaypointCsv(text, path) : parseWaypointYaml(text, path);
}

WaypointFeedPath loadWaypointFeedPath(const ReflectorConfig& reflector, const std::string& path) {
    std::vector<Vec3> points = loadWaypointFile(path);
    try {
        return WaypointFeedPath(reflector, std::move(points));
    } catch (const std::invalid_argument& e) {
        throw ConfigError(path, 0, "", e.what());
    }
}

}  // namespace m3
