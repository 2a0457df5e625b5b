#pragma once
// Loads and validates a YAML machine configuration. All-or-nothing: either every field is
// present (or defaulted), typed and in range, or a ConfigError names the first bad field.
#include <stdexcept>
#include <string>

#include "core/config/Config.hpp"

namespace m3 {

class ConfigError : public std::runtime_error {
public:
    /// line is 1-based, 0 when unknown; message reads "file:line: field: problem (allowed range)".
    ConfigError(std::string file, int line, std::string field, std::string problem);
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& field() const { return field_; }
    const std::string& problem() const { return problem_; }

private:
    std::string file_;
    int line_;
    std::string field_;
    std::string problem_;
};

/// Parse and validate; throws ConfigError. Derived quantities (tower tops, leg limits,
/// base joint height) are filled in.
Config loadConfig(const std::string& path);

/// Same, from YAML text; `sourceName` is used in error messages.
Config loadConfigFromString(const std::string& yamlText, const std::string& sourceName);

}  // namespace m3
