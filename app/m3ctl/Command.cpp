#include "app/m3ctl/Command.hpp"

#include <charconv>
#include <cmath>
#include <iostream>
#include <optional>
#include <string_view>
#include <system_error>

#include "core/config/NumberText.hpp"

namespace m3::cli {

namespace {

/// The text as a message quotes it: at most 40 bytes, control characters shown as '?'.
std::string shown(std::string_view text) {
    constexpr std::size_t kShown = 40;
    std::string out = "'";
    for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        out += c < 0x20 || c == 0x7f ? '?' : text[i];
    }
    if (text.size() > kShown) out += "...";
    return out + "'";
}

std::string allowedText(const std::string& what) {
    return " (allowed: " + what + ")";
}

std::string numberProblemIn(std::string_view text, const NumberRange& range, double& value) {
    const std::string allowed = allowedText(range.describe());
    if (text.empty()) return "a number is missing" + allowed;
    const std::optional<double> parsed = parseNumber(text);
    if (!parsed) return shown(text) + " is not a number" + allowed;
    if (!std::isfinite(*parsed)) return shown(text) + " is not a finite number" + allowed;
    if (!range.contains(*parsed)) return shown(text) + " is out of range" + allowed;
    value = *parsed;
    return "";
}

std::string_view trimmed(std::string_view text) {
    const std::size_t first = text.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    const std::size_t last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

/// "" when `text` holds exactly ranges.size() numbers, each in its range (into `values`).
std::string listProblem(std::string_view text, const std::vector<NumberRange>& ranges,
                        const std::vector<std::string>& names, std::vector<double>& values) {
    const std::size_t count = ranges.size();
    std::string expected = std::to_string(count) + " comma-separated numbers";
    if (!names.empty()) {
        expected += " ";
        for (std::size_t k = 0; k < names.size(); ++k) expected += (k ? "," : "") + names[k];
    }
    // Split by hand: std::getline drops a trailing empty item, which would let "1,2," pass.
    std::vector<std::string_view> items;
    for (std::size_t start = 0;;) {
        const std::size_t comma = text.find(',', start);
        items.push_back(
            text.substr(start, comma == std::string_view::npos ? comma : comma - start));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    for (std::size_t k = 0; k < items.size(); ++k) {
        if (trimmed(items[k]).empty())
            return shown(text) + ": number " + std::to_string(k + 1) + " is empty" +
                   (k + 1 == items.size() && k > 0 ? " (a trailing comma?)" : "") +
                   allowedText(expected);
    }
    if (items.size() != count)
        return shown(text) + " holds " + std::to_string(items.size()) + " numbers" +
               allowedText(expected);
    values.assign(count, 0.0);
    for (std::size_t k = 0; k < count; ++k) {
        const std::string problem = numberProblemIn(trimmed(items[k]), ranges[k], values[k]);
        if (!problem.empty())
            return shown(text) + ": " +
                   (k < names.size() ? names[k] : "number " + std::to_string(k + 1)) + " " +
                   problem;
    }
    return "";
}

}  // namespace

std::string numberProblem(const std::string& text, const NumberRange& range, double& value) {
    return numberProblemIn(text, range, value);
}

CLI::Validator finiteIn(const NumberRange& range) {
    return CLI::Validator(
        [range](std::string& text) {
            double value = 0.0;
            return numberProblem(text, range, value);
        },
        range.describe(), "FINITE");
}

CLI::Validator numberList(const std::vector<NumberRange>& ranges,
                          const std::vector<std::string>& names) {
    std::string description;
    for (const std::string& name : names) description += (description.empty() ? "" : ",") + name;
    return CLI::Validator(
        [ranges, names](std::string& text) {
            std::vector<double> values;
            return listProblem(text, ranges, names, values);
        },
        description, "NUMBERS");
}

std::vector<NumberRange> poseRanges() {
    return {kPositionM, kPositionM, kPositionM, kAngleDeg, kAngleDeg, kAngleDeg};
}

std::vector<std::string> poseNames() {
    return {"x", "y", "z", "a", "b", "c"};
}

CLI::Validator seedNumber() {
    const std::string range =
        "a whole number 0 ... " + std::to_string(std::numeric_limits<std::uint64_t>::max());
    return CLI::Validator(
        [range](std::string& text) -> std::string {
            const bool digits =
                !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
            if (!digits) return shown(text) + " is not a whole number ≥ 0" + allowedText(range);
            std::uint64_t value = 0;
            const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
            if (result.ec == std::errc::result_out_of_range)
                return shown(text) + " is beyond 2^64 - 1" + allowedText(range);
            // CLI11 reads integers with base 0, which would take "010" for octal 8.
            text = std::to_string(value);
            return "";
        },
        range, "SEED");
}

std::vector<double> parseNumberList(const std::string& text, std::size_t count,
                                    const std::string& argName,
                                    const std::vector<NumberRange>& ranges) {
    std::vector<NumberRange> each = ranges;
    each.resize(count, anyFinite());
    std::vector<double> values;
    const std::string problem = listProblem(text, each, {}, values);
    if (!problem.empty()) throw UsageError(argName + ": " + problem);
    return values;
}

double requireFinite(double value, const std::string& argName) {
    return requireInRange(value, argName, anyFinite());
}

double requireInRange(double value, const std::string& argName, const NumberRange& range,
                      const std::string& why) {
    const std::string allowed =
        allowedText(range.describe() + (why.empty() ? std::string() : ", " + why));
    if (!std::isfinite(value))
        throw UsageError(argName + ": " + formatNumber(value) + " is not a finite number" +
                         allowed);
    if (!range.contains(value))
        throw UsageError(argName + ": " + formatNumber(value) + " is out of range" + allowed);
    return value;
}

Json toJson(const Vec3& v) {
    return Json::array({v.x(), v.y(), v.z()});
}

Json toJson(const Vec6& v) {
    Json out = Json::array();
    for (int i = 0; i < 6; ++i) out.push_back(v[i]);
    return out;
}

Json poseToJsonDeg(const Vec6& pose) {
    return Json::array(
        {pose[0], pose[1], pose[2], radToDeg(pose[3]), radToDeg(pose[4]), radToDeg(pose[5])});
}

Vec6 poseFromDeg(const std::vector<double>& v) {
    Vec6 pose;
    pose << v.at(0), v.at(1), v.at(2), degToRad(v.at(3)), degToRad(v.at(4)), degToRad(v.at(5));
    return pose;
}

namespace {
std::vector<CommandRegistrar>& registry() {
    static std::vector<CommandRegistrar> commands;
    return commands;
}

/// JSON pointer escaping of one key (RFC 6901).
std::string pointerToken(const std::string& key) {
    std::string out;
    for (char c : key) {
        if (c == '~') {
            out += "~0";
        } else if (c == '/') {
            out += "~1";
        } else {
            out += c;
        }
    }
    return out;
}

bool findNonFinite(const Json& json, std::string& path) {
    if (json.is_number_float()) return !std::isfinite(json.get<double>());
    if (json.is_array()) {
        for (std::size_t i = 0; i < json.size(); ++i) {
            if (findNonFinite(json[i], path)) {
                path = "/" + std::to_string(i) + path;
                return true;
            }
        }
    } else if (json.is_object()) {
        for (const auto& [key, value] : json.items()) {
            if (findNonFinite(value, path)) {
                path = "/" + pointerToken(key) + path;
                return true;
            }
        }
    }
    return false;
}
}  // namespace

void registerCommand(CommandRegistrar registrar) {
    registry().push_back(registrar);
}
const std::vector<CommandRegistrar>& registeredCommands() {
    return registry();
}

std::optional<std::string> firstNonFinite(const Json& json) {
    std::string path;
    if (!findNonFinite(json, path)) return std::nullopt;
    return path;
}

void requireFiniteResult(const Json& json) {
    const std::optional<std::string> path = firstNonFinite(json);
    if (!path) return;
    throw RefusedError("the result is not finite at " + (path->empty() ? "its top" : *path) +
                       " (the computation overflowed for these arguments); nothing is printed");
}

void printJson(const Json& json) {
    requireFiniteResult(json);
    std::cout << json.dump(2) << '\n';
}

int wholeNumber(double value, const char* name) {
    if (value != std::floor(value))
        throw UsageError(std::string(name) + ": " + formatNumber(value) +
                         " is not a whole number (allowed: a whole number >= 1)");
    return static_cast<int>(value);
}

}  // namespace m3::cli
