#pragma once
// Waypoint files: a list of feed positions in metres (global frame), parsed strictly. Every
// refusal is a ConfigError "file:line: field: problem".
//
// CSV (".csv"): one point per line, "x,y,z" in metres. Blank lines and lines starting with '#'
// are skipped; the first other line may be the header "x,y,z" or "x_m,y_m,z_m". Exactly three
// plain numbers per line (spaces around them allowed), finite.
//
// YAML (".yaml", ".yml"): one document, a map with the single key `points_m`, a list of
// [x, y, z] lists of plain finite numbers.
//
// Both: at least 2 points, no point repeating the one before it (a segment of no length).
#include <string>
#include <vector>

#include "core/config/Config.hpp"
#include "core/trajectory/WaypointFeedPath.hpp"

namespace m3 {

std::vector<Vec3> parseWaypointCsv(const std::string& text, const std::string& sourceName);
std::vector<Vec3> parseWaypointYaml(const std::string& text, const std::string& sourceName);

/// Reads the file and parses it by its extension (.csv, .yaml, .yml; anything else refused).
std::vector<Vec3> loadWaypointFile(const std::string& path);

/// loadWaypointFile, then the path through the points.
WaypointFeedPath loadWaypointFeedPath(const ReflectorConfig& reflector, const std::string& path);

}  // namespace m3
