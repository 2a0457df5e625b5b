#pragma once
// Numbers as configuration text: shortest round-trip formatting and strict YAML-style parsing.
#include <optional>
#include <string>
#include <string_view>

namespace m3 {

/// Shortest decimal text that reads back to exactly `value` ("0.00521", "8.5e+06", "-0").
std::string formatNumber(double value);

/// Parses a plain YAML number: optional sign, decimal or exponent form; ".nan"/".inf" (any
/// YAML spelling) and "nan"/"inf" give NaN/infinity, which the caller refuses. Magnitudes beyond
/// the double range give +-infinity. Anything else (hex, "1_000", trailing text) gives nullopt.
std::optional<double> parseNumber(std::string_view text);

}  // namespace m3
