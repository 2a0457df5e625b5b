#pragma once
// Seeded mutations of a configuration text for fuzzing its loaders: byte flips, truncation,
// non-finite, huge, tiny and malformed numbers spliced into the numeric fields, invalid UTF-8
// and control bytes, and line edits. Deterministic for a seed whatever the standard library
// (only the engine's raw output is used).
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace m3::test {

class ConfigMutator {
  public:
    ConfigMutator(std::string original, std::uint64_t seed)
        : original_(std::move(original)), engine_(seed), numbers_(numberSpans(original_)) {}

    /// Where the original holds a number in a value (not in a comment).
    struct Span {
        std::size_t offset;
        std::size_t length;
    };
    const std::vector<Span>& numbers() const { return numbers_; }

    /// One mutated text; `what` says what was done (for a failure message).
    std::string next(std::string& what) {
        std::string text = original_;
        what.clear();
        // Splices first: their offsets are the original's.
        const std::size_t splices = below(3);
        std::vector<Span> chosen;
        for (std::size_t i = 0; i < splices && !numbers_.empty(); ++i)
            chosen.push_back(numbers_[below(numbers_.size())]);
        // Back to front, so that earlier offsets stay valid.
        std::sort(chosen.begin(), chosen.end(),
                  [](const Span& a, const Span& b) { return a.offset > b.offset; });
        std::size_t last = std::string::npos;
        for (const Span& s : chosen) {
            if (s.offset == last) continue;
            last = s.offset;
            const std::string& value = pick(kNumbers);
            what += "number@" + std::to_string(s.offset) + "=" + value + " ";
            text.replace(s.offset, s.length, value);
        }
        const std::size_t edits = splices == 0 ? 1 + below(3) : below(2);
        for (std::size_t i = 0; i < edits; ++i) edit(text, what);
        return text;
    }

  private:
    static inline const std::vector<std::string> kNumbers{".nan",
                                                          ".NaN",
                                                          "nan",
                                                          "NaN",
                                                          ".inf",
                                                          "-.inf",
                                                          "+.Inf",
                                                          "inf",
                                                          "-inf",
                                                          "1e309",
                                                          "-1e309",
                                                          "1e308",
                                                          "-1e308",
                                                          "1.7976931348623157e308",
                                                          "4.9e-324",
                                                          "-4.9e-324",
                                                          "1e-320",
                                                          "0",
                                                          "-0",
                                                          "1",
                                                          "-1",
                                                          "1e30",
                                                          "-1e30",
                                                          "0x1A",
                                                          "0x1p3",
                                                          "1_000",
                                                          "+-1",
                                                          "",
                                                          "1e",
                                                          "e3",
                                                          "1..2",
                                                          "'1'",
                                                          "\"2\"",
                                                          "[1, 2]",
                                                          "{a: 1}",
                                                          "~",
                                                          "null",
                                                          "true",
                                                          "9007199254740993",
                                                          "18446744073709551616",
                                                          "1e-400",
                                                          "0.1e1",
                                                          "00012",
                                                          "+12"};
    static inline const std::vector<std::string> kBadBytes{"\xff",
                                                           "\xfe\xff",
                                                           "\xc0\xaf",
                                                           "\xe0\x80\xaf",
                                                           "\xed\xa0\x80",
                                                           "\xf4\x90\x80\x80",
                                                           "\xf8\x88\x80\x80\x80",
                                                           "\xe2\x82",
                                                           "\xc3",
                                                           "\x80",
                                                           std::string(1, '\0'),
                                                           "\x01",
                                                           "\x1b[0m",
                                                           "\x7f",
                                                           "\xef\xbb\xbf"};

    std::size_t below(std::size_t n) { return static_cast<std::size_t>(engine_() % n); }
    const std::string& pick(const std::vector<std::string>& v) { return v[below(v.size())]; }

    void edit(std::string& text, std::string& what) {
        if (text.empty()) return;
        const std::size_t at = below(text.size());
        switch (below(8)) {
            case 0: {  // flip one bit
                const auto bit = static_cast<unsigned>(below(8));
                text[at] = static_cast<char>(static_cast<unsigned char>(text[at]) ^ (1u << bit));
                what += "flip@" + std::to_string(at) + "." + std::to_string(bit) + " ";
                break;
            }
            case 1: {  // any byte
                const auto byte = static_cast<char>(below(256));
                text[at] = byte;
                what += "byte@" + std::to_string(at) + "=" + std::to_string(byte & 0xff) + " ";
                break;
            }
            case 2:  // truncation
                text.resize(at);
                what += "cut@" + std::to_string(at) + " ";
                break;
            case 3: {  // invalid UTF-8, control bytes, a BOM in the middle
                const std::string& bad = pick(kBadBytes);
                text.insert(at, bad);
                what += "bytes@" + std::to_string(at) + " ";
                break;
            }
            case 4: {  // a line removed
                const std::size_t start = text.rfind('\n', at);
                const std::size_t from = start == std::string::npos ? 0 : start + 1;
                const std::size_t end = text.find('\n', at);
                text.erase(from, end == std::string::npos ? std::string::npos : end - from + 1);
                what += "drop-line@" + std::to_string(from) + " ";
                break;
            }
            case 5: {  // a line repeated
                const std::size_t start = text.rfind('\n', at);
                const std::size_t from = start == std::string::npos ? 0 : start + 1;
                const std::size_t end = text.find('\n', at);
                const std::string line =
                    text.substr(from, end == std::string::npos ? std::string::npos : end - from);
                text.insert(from, line + "\n");
                what += "repeat-line@" + std::to_string(from) + " ";
                break;
            }
            case 6: {  // deep nesting (yaml-cpp recurses on it)
                const std::size_t depth = 100 + below(20000);
                text.insert(at, std::string(depth, below(2) ? '[' : '{'));
                what += "nest@" + std::to_string(at) + "x" + std::to_string(depth) + " ";
                break;
            }
            default: {  // YAML punctuation
                static const std::vector<std::string> marks{":",   "- ", "[",      "]",  "{", "}",
                                                            "&a ", "*a", "!!str ", "? ", "|", "\t",
                                                            "  ",  "#",  "'",      "\""};
                text.insert(at, pick(marks));
                what += "mark@" + std::to_string(at) + " ";
                break;
            }
        }
    }

    static bool numberChar(char c) {
        return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.' ||
               c == 'e' || c == 'E';
    }

    static std::vector<Span> numberSpans(const std::string& text) {
        std::vector<Span> spans;
        std::size_t lineStart = 0;
        while (lineStart < text.size()) {
            std::size_t lineEnd = text.find('\n', lineStart);
            if (lineEnd == std::string::npos) lineEnd = text.size();
            const std::size_t comment = text.find('#', lineStart);
            const std::size_t stop = std::min(lineEnd, comment);
            // Numbers follow a key's colon, or a list item's dash.
            const std::size_t colon = text.find(':', lineStart);
            const std::size_t dash = text.find("- ", lineStart);
            std::size_t i = stop;
            if (colon < stop) i = colon + 1;
            if (dash < i) i = dash + 1;
            while (i < stop) {
                if (numberChar(text[i]) && (text[i - 1] == ' ' || text[i - 1] == '[')) {
                    std::size_t j = i;
                    while (j < stop && numberChar(text[j])) ++j;
                    bool digit = false;
                    for (std::size_t k = i; k < j; ++k)
                        digit = digit || std::isdigit(static_cast<unsigned char>(text[k]));
                    if (digit && (j == stop || text[j] == ',' || text[j] == ']' || text[j] == ' '))
                        spans.push_back({i, j - i});
                    i = j;
                } else {
                    ++i;
                }
            }
            lineStart = lineEnd + 1;
        }
        return spans;
    }

    std::string original_;
    std::mt19937_64 engine_;
    std::vector<Span> numbers_;
};

}  // namespace m3::test
