#include "core/config/ConfigToYaml.hpp"

#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/config/ConfigSchema.hpp"
#include "core/config/NumberText.hpp"

namespace m3 {

namespace {

using namespace config_schema;

// Built with += only: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string temporaries.
std::string vec3Text(const Vec3& v) {
    std::string out = "[";
    out += formatNumber(v.x());
    out += ", ";
    out += formatNumber(v.y());
    out += ", ";
    out += formatNumber(v.z());
    out += "]";
    return out;
}

/// YAML double-quoted scalar; the loader refuses control characters, so only \ and " need care.
std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    out += '"';
    return out;
}

/// A comment must stay on its line.
std::string oneLine(std::string text) {
    for (char& c : text) {
        if (c == '\n' || c == '\r') c = ' ';
    }
    return text;
}

std::string valueText(const FieldSpec& field, const Config& config, const std::string& indent) {
    return std::visit(
        [&](const auto& access) {
            using T = std::decay_t<decltype(access.get(config))>;
            const T value = access.get(config);
            std::string out;
            if constexpr (std::is_same_v<T, double>) {
                out += ' ';
                out += formatNumber(value);
            } else if constexpr (std::is_same_v<T, Vec3>) {
                out += ' ';
                out += vec3Text(value);
            } else if constexpr (std::is_same_v<T, NumberList>) {
                out += " [";
                for (std::size_t i = 0; i < value.size(); ++i) {
                    if (i > 0) out += ", ";
                    out += formatNumber(value[i]);
                }
                out += "]";
            } else if constexpr (std::is_same_v<T, Triples>) {
                for (const Vec3& v : value) {
                    out += '\n';
                    out += indent;
                    out += "  - ";
                    out += vec3Text(v);
                }
            } else {
                out += ' ';
                out += quoted(value);
            }
            out += '\n';
            return out;
        },
        field.access);
}

}  // namespace

std::string configToYaml(const Config& config) {
    std::string out = "# Machine configuration snapshot (configToYaml)";
    if (!config.sourcePath.empty()) {
        out += ", loaded from ";
        out += oneLine(config.sourcePath);
    }
    out += ".\n# SI units unless the key names another; derived leg limits written out.\n";
    // Sections inside other maps ("devices.cable_drives") open their parents' headers first;
    // opaque sections (the simulated world's) are not in Config and not written.
    std::vector<std::string> open;  // the map path the previous section left open
    for (const SectionSpec& section : configSchema()) {
        if (section.opaque) continue;
        if (section.given != nullptr && !section.given(config)) continue;
        std::vector<std::string> path;
        for (std::string rest = section.key; !rest.empty();) {
            const std::size_t dot = rest.find('.');
            path.push_back(rest.substr(0, dot));
            rest = dot == std::string::npos ? std::string() : rest.substr(dot + 1);
        }
        std::size_t shared = 0;
        while (shared < path.size() && shared < open.size() && path[shared] == open[shared])
            ++shared;
        for (std::size_t depth = shared; depth < path.size(); ++depth) {
            out += std::string(2 * depth, ' ');
            out += path[depth];
            out += ":\n";
        }
        open = path;
        const std::string indent(2 * path.size(), ' ');
        for (const FieldSpec& field : section.fields) {
            out += indent;
            out += field.key;
            out += ':';
            out += valueText(field, config, indent);
        }
    }
    return out;
}

}  // namespace m3
