#pragma once
// The strict YAML reading every loader of a configuration file shares — the core's
// (ConfigLoader) and the simulated world's (drivers/sim) — so that all refuse the same bad
// input with the same "file:line: field: problem (allowed: ...)" (ConfigError).
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <string_view>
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

/// Largest configuration text accepted, 4 MiB. The shipped files are about 15 KiB, and
/// yaml-cpp holds a node tree many times the size of its text: a file named by mistake (a log,
/// a record, an image) would otherwise be read whole and parsed before any field could refuse
/// it. 4 MiB leaves hundreds of times the room a real machine needs and parses in well under a
/// second.
inline constexpr std::size_t kMaxConfigTextBytes = std::size_t{4} << 20;

/// Where a text stops being what a configuration may hold: valid UTF-8 (no overlong forms, no
/// surrogates, nothing beyond U+10FFFF) without control characters other than tab, line feed
/// and carriage return (YAML's printable set). Line and column are 1-based, the column counted
/// in bytes from the start of the line; offset counts bytes from the start of the text.
struct TextFault {
    std::size_t offset = 0;
    int line = 1;
    std::size_t column = 1;
    std::string problem;  ///< e.g. "byte 0xff cannot start a UTF-8 character"
};
/// The first fault of `text`, or an empty problem when there is none.
TextFault firstTextFault(std::string_view text);

/// Refuses (ConfigError) a text longer than kMaxConfigTextBytes, or with a TextFault, naming
/// the line, the column and the byte offset.
void checkConfigText(std::string_view text, const std::string& sourceName);

/// The one YAML document of a configuration text; throws ConfigError on a text that
/// checkConfigText refuses, on a syntax error, on no document and on more than one.
YAML::Node loadSingleDocument(const std::string& yamlText, const std::string& sourceName);

/// The file's text; throws ConfigError when it is missing, not a file, unreadable or larger
/// than kMaxConfigTextBytes (the size is checked before reading, and at most one byte more
/// than the limit is ever read). `kind` names the file in errors ("configuration file").
std::string readConfigFile(const std::string& path, const std::string& kind = "configuration file");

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
