#include "app/m3ctl/Command.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

namespace m3::cli {

std::vector<double> parseNumberList(const std::string& text, std::size_t count,
                                    const std::string& argName) {
    std::vector<double> values;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ',')) {
        std::size_t used = 0;
        double value = 0.0;
        try {
            value = std::stod(item, &used);
        } catch (const std::exception&) {
            throw UsageError(argName + ": '" + item + "' is not a number");
        }
        if (used != item.size() && item.find_first_not_of(" \t", used) != std::string::npos)
            throw UsageError(argName + ": '" + item + "' is not a number");
        if (!std::isfinite(value)) throw UsageError(argName + ": '" + item + "' is not finite");
        values.push_back(value);
    }
    if (values.size() != count)
        throw UsageError(argName + ": expected " + std::to_string(count) +
                         " comma-separated numbers, got " + std::to_string(values.size()));
    return values;
}

double requireFinite(double value, const std::string& argName) {
    if (!std::isfinite(value)) throw UsageError(argName + ": value is not finite");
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
}  // namespace

void registerCommand(CommandRegistrar registrar) {
    registry().push_back(registrar);
}
const std::vector<CommandRegistrar>& registeredCommands() {
    return registry();
}

void printJson(const Json& json) {
    std::cout << json.dump(2) << '\n';
}

}  // namespace m3::cli
