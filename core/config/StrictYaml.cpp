#include "core/config/StrictYaml.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>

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

namespace {

std::string hexByte(unsigned char byte) {
    static const char* const kDigits = "0123456789abcdef";
    return std::string("0x") + kDigits[byte >> 4] + kDigits[byte & 0xf];
}

/// The problem of the character starting at text[i] ("" when it is good) and its length.
std::string characterProblem(std::string_view text, std::size_t i, std::size_t& length) {
    const auto at = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = at(i);
    length = 1;
    if (lead < 0x80) {
        if ((lead < 0x20 && lead != '\t' && lead != '\n' && lead != '\r') || lead == 0x7f) {
            return "control character " + hexByte(lead) +
                   " (only tab, line feed and carriage return may appear)";
        }
        return "";
    }
    // Unicode 15, table 3-7: the well-formed byte sequences. `lo`..`hi` bound the second byte
    // (the leads E0, ED, F0, F4 narrow it against overlong forms, surrogates and > U+10FFFF).
    std::size_t size = 0;
    unsigned char lo = 0x80;
    unsigned char hi = 0xbf;
    if (lead >= 0xc2 && lead <= 0xdf) {
        size = 2;
    } else if (lead >= 0xe0 && lead <= 0xef) {
        size = 3;
        if (lead == 0xe0) lo = 0xa0;
        if (lead == 0xed) hi = 0x9f;
    } else if (lead >= 0xf0 && lead <= 0xf4) {
        size = 4;
        if (lead == 0xf0) lo = 0x90;
        if (lead == 0xf4) hi = 0x8f;
    } else if (lead >= 0x80 && lead <= 0xbf) {
        return "byte " + hexByte(lead) + " continues a UTF-8 character that did not start";
    } else {
        return "byte " + hexByte(lead) + " never occurs in UTF-8";
    }
    for (std::size_t k = 1; k < size; ++k) {
        if (i + k >= text.size()) {
            return "the UTF-8 character starting with byte " + hexByte(lead) +
                   " is cut off by the end of the text";
        }
        const unsigned char next = at(i + k);
        const unsigned char min = k == 1 ? lo : 0x80;
        const unsigned char max = k == 1 ? hi : 0xbf;
        if (next < min || next > max) {
            const bool continuation = next >= 0x80 && next <= 0xbf;
            return "byte " + hexByte(next) + " after " + hexByte(lead) +
                   (continuation && k == 1 ? " makes an overlong form, a surrogate or a code "
                                             "point beyond U+10FFFF"
                                           : " does not continue the UTF-8 character");
        }
    }
    length = size;
    return "";
}

}  // namespace

TextFault firstTextFault(std::string_view text) {
    TextFault fault;
    std::size_t lineStart = 0;
    for (std::size_t i = 0; i < text.size();) {
        std::size_t length = 1;
        std::string problem = characterProblem(text, i, length);
        if (!problem.empty()) {
            fault.offset = i;
            fault.column = i - lineStart + 1;
            fault.problem = std::move(problem);
            return fault;
        }
        if (text[i] == '\n') {
            ++fault.line;
            lineStart = i + 1;
        }
        i += length;
    }
    fault.line = 0;
    return fault;
}

void checkConfigText(std::string_view text, const std::string& sourceName) {
    if (text.size() > kMaxConfigTextBytes) {
        throw ConfigError(
            sourceName, 0, "",
            "the text is " + std::to_string(text.size()) +
                " bytes, more than a configuration may be" +
                allowed("at most 4 MiB, " + std::to_string(kMaxConfigTextBytes) + " bytes"));
    }
    const TextFault fault = firstTextFault(text);
    if (fault.problem.empty()) return;
    throw ConfigError(sourceName, fault.line, "",
                      "not valid text at column " + std::to_string(fault.column) +
                          " (byte offset " + std::to_string(fault.offset) + "): " + fault.problem +
                          allowed("UTF-8 text"));
}

YAML::Node loadSingleDocument(const std::string& yamlText, const std::string& sourceName) {
    checkConfigText(yamlText, sourceName);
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

std::string readConfigFile(const std::string& path, const std::string& kind) {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (!std::filesystem::exists(status)) {
        throw ConfigError(path, 0, "", kind + " not found");
    }
    if (!std::filesystem::is_regular_file(status)) {
        throw ConfigError(path, 0, "", "is not a regular file");
    }
    const std::string limit =
        allowed("at most 4 MiB, " + std::to_string(kMaxConfigTextBytes) + " bytes");
    // The size first, so that a huge file is refused without reading it.
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error) throw ConfigError(path, 0, "", kind + " size cannot be read: " + error.message());
    if (size > kMaxConfigTextBytes) {
        throw ConfigError(path, 0, "",
                          kind + " is " + std::to_string(size) + " bytes, too large" + limit);
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ConfigError(path, 0, "", kind + " cannot be opened for reading");
    // At most one byte beyond the limit, in case the file grew since its size was taken (or a
    // file system reports no size, as /proc does).
    std::string text;
    std::array<char, 64 * 1024> chunk{};
    while (text.size() <= kMaxConfigTextBytes && in) {
        const std::size_t want = std::min(chunk.size(), kMaxConfigTextBytes + 1 - text.size());
        in.read(chunk.data(), static_cast<std::streamsize>(want));
        text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad()) throw ConfigError(path, 0, "", kind + " cannot be read");
    if (text.size() > kMaxConfigTextBytes) {
        throw ConfigError(path, 0, "",
                          kind + " is larger than the limit (it grew while it was read)" + limit);
    }
    return text;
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
