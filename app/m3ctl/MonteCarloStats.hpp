#pragma once
// The distribution of a Monte Carlo's summary figures over its runs (m3ctl montecarlo): every
// numeric leaf of summary.json by its dotted key, null-aware.
#include <optional>
#include <string>
#include <vector>

#include "app/m3ctl/Command.hpp"

namespace m3::cli {

/// The definitions, as montecarlo.json states them.
Json monteCarloDefinitions();

/// Every numeric figure of a summary by dotted key ("feed_error_mm.x.peak"); a null figure
/// as an empty value. Arrays, texts, booleans and the window descriptions are left out.
std::vector<std::pair<std::string, std::optional<double>>> summaryFigures(const Json& summary);

/// n, nulls, min, median, p95, max, worst of each figure over `summaries` (a figure absent
/// from a summary counts as null there).
Json figureDistribution(const std::vector<Json>& summaries);

/// Median: the middle value, the mean of the two middle ones for an even count. p95: the
/// nearest rank, the ceil(0.95 n)-th smallest. Empty for no values.
std::optional<double> medianOf(std::vector<double> values);
std::optional<double> p95Of(std::vector<double> values);
/// Reductions are better when larger: their worst is the smallest value.
bool largerIsBetter(const std::string& key);

}  // namespace m3::cli
