#include "core/config/StrictYaml.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/config/NumberText.hpp"

namespace m3::strict_yaml {

int lineOf(const YAML::Node& node, int fallback) {
    // yaml-cpp marks are 0-based and -1 for nodes without a position.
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

std::string allowed(const std::string& what) {
    return " (allowed: " + what + ")";
}

namespace {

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

}  // namespace

YAML::Node loadSingleDocument(const std::string& yamlText, const std::string& sourceName) {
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
    return documents.front();
}

std::string readConfigFile(const std::string& path) {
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
    return text.str();
}

void Reader::fail(int line, const std::string& field, const std::string& problem) const {
    throw ConfigError(source_, line, field, problem);
}

const MapEntry* Reader::find(const std::vector<MapEntry>& list, const std::string& key) {
    const auto it =
        std::find_if(list.begin(), list.end(), [&](const MapEntry& e) { return e.key == key; });
    return it == list.end() ? nullptr : &*it;
}

std::vector<MapEntry> Reader::entries(const YAML::Node& map, const std::string& path,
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

double Reader::number(const YAML::Node& node, int line, const std::string& path,
                      const config_schema::Range& range, bool wholeNumber,
                      const std::string& allowedText) const {
    const std::string allowedRange = allowed(allowedText);
    if (!node.IsScalar()) {
        fail(line, path, std::string("expected a number, got ") + typeName(node) + allowedRange);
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
    if (!std::isfinite(value)) fail(line, path, text + " is not a finite number" + allowedRange);
    if (wholeNumber && value != std::floor(value)) {
        fail(line, path, text + " is not a whole number" + allowedRange);
    }
    if (!range.contains(value)) fail(line, path, text + " is out of range" + allowedRange);
    return value;
}

std::string Reader::text(const YAML::Node& node, int line, const std::string& path,
                         const std::string& allowedText) const {
    if (!node.IsScalar() || node.Scalar().empty()) {
        fail(line, path,
             std::string("expected a name, got ") +
                 (node.IsScalar() ? "an empty text" : typeName(node)) + allowed(allowedText));
    }
    const std::string& text = node.Scalar();
    if (std::any_of(text.begin(), text.end(),
                    [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; })) {
        fail(line, path, "contains control characters" + allowed(allowedText));
    }
    return text;
}

std::string Reader::choice(const YAML::Node& node, int line, const std::string& path,
                           const std::vector<std::string>& choices) const {
    const std::string allowedText = "one of " + joined(choices);
    if (!node.IsScalar() || node.Scalar().empty()) {
        fail(line, path,
             std::string("expected a name, got ") +
                 (node.IsScalar() ? "an empty text" : typeName(node)) + allowed(allowedText));
    }
    const std::string& text = node.Scalar();
    if (std::find(choices.begin(), choices.end(), text) == choices.end()) {
        fail(line, path, "'" + text + "' is not a choice" + allowed(allowedText));
    }
    return text;
}

}  // namespace m3::strict_yaml
