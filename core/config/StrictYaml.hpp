#pragma once
// The strict YAML reading every loader of a configuration file shares — the core's
// (ConfigLoader) and the simulated world's (drivers/sim) — so that all refuse the same bad
// input with the same "file:line: field: problem (allowed: ...)" (ConfigError).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/config/ConfigLoader.hpp"
#include "core/config/ConfigSchema.hpp"

namespace m3::strict_yaml {

/// 1-based line of a node; `fallback` for nodes without a position.
int lineOf(const YAML::Node& node, int fallback);
/// "a list", "a map", "a single value", "nothing".
const char* typeName(const YAML::Node& node);
std::string joined(const std::vector<std::string>& words);
/// " (allowed: what)".
std::string allowed(const std::string& what);

struct MapEntry {
    std::string key;
    int keyLine;
    YAML::Node value;
};

/// The one YAML document of a configuration text; throws ConfigError on a syntax error, on
/// no document and on more than one.
YAML::Node loadSingleDocument(const std::string& yamlText, const std::string& sourceName);

/// The file's text; throws ConfigError when it is missing, not a file or unreadable.
std::string readConfigFile(const std::string& path);

class Reader {
  public:
    explicit Reader(std::string source) : source_(std::move(source)) {}
    const std::string& source() const { return source_; }

    [[noreturn]] void fail(int line, const std::string& field, const std::string& problem) const;

    /// The map's entries, refusing unknown (with a "did you mean"), duplicate and non-name keys.
    std::vector<MapEntry> entries(const YAML::Node& map, const std::string& path,
                                  const std::vector<std::string>& allowedKeys) const;
    static const MapEntry* find(const std::vector<MapEntry>& list, const std::string& key);

    /// A plain, finite YAML number in `range` (whole when asked); `allowedText` describes it.
    double number(const YAML::Node& node, int line, const std::string& path,
                  const config_schema::Range& range, bool wholeNumber,
                  const std::string& allowedText) const;
    /// A non-empty name without control characters.
    std::string text(const YAML::Node& node, int line, const std::string& path,
                     const std::string& allowedText) const;
    /// One of `choices` (exact spelling).
    std::string choice(const YAML::Node& node, int line, const std::string& path,
                       const std::vector<std::string>& choices) const;

    static std::string join(const std::string& section, const std::string& key) {
        return section.empty() ? key : section + "." + key;
    }

  private:
    std::string source_;
};

}  // namespace m3::strict_yaml
