#include "core/config/NumberText.hpp"

#include <array>
#include <charconv>
#include <cstdlib>
#include <limits>
#include <system_error>

namespace m3 {

std::string formatNumber(double value) {
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return {buffer.data(), result.ptr};
}

std::optional<double> parseNumber(std::string_view text) {
    double sign = 1.0;
    std::string_view body = text;
    if (!body.empty() && (body.front() == '+' || body.front() == '-')) {
        if (body.front() == '-') sign = -1.0;
        body.remove_prefix(1);
    }
    if (body.empty()) return std::nullopt;
    // YAML's own spellings of the non-finite values (from_chars does not know the leading dot).
    if (body == ".nan" || body == ".NaN" || body == ".NAN") {
        return std::numeric_limits<double>::quiet_NaN();
    }
    if (body == ".inf" || body == ".Inf" || body == ".INF") {
        return sign * std::numeric_limits<double>::infinity();
    }
    // from_chars accepts a leading '-' but not a second sign; the sign was taken above.
    if (body.front() == '+' || body.front() == '-') return std::nullopt;
    double value = 0.0;
    const auto result = std::from_chars(body.data(), body.data() + body.size(), value);
    if (result.ptr != body.data() + body.size()) return std::nullopt;
    if (result.ec == std::errc::result_out_of_range) {
        // from_chars leaves `value` untouched here; strtod tells overflow (HUGE_VAL, which is
        // infinity) from underflow (a denormal or zero). The text is known to be a number.
        const std::string copy(body);
        return sign * std::strtod(copy.c_str(), nullptr);
    }
    if (result.ec != std::errc{}) return std::nullopt;
    return sign * value;
}

}  // namespace m3
