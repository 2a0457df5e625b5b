#include "app/m3ctl/MonteCarloStats.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace m3::cli {
namespace {

void flatten(const Json& node, const std::string& key,
             std::vector<std::pair<std::string, std::optional<double>>>& out) {
    if (node.is_object()) {
        for (auto it = node.begin(); it != node.end(); ++it)
            flatten(*it, key.empty() ? it.key() : key + "." + it.key(), out);
    } else if (node.is_null()) {
        out.emplace_back(key, std::nullopt);
    } else if (node.is_number()) {
        out.emplace_back(key, node.get<double>());
    }
}

}  // namespace

Json monteCarloDefinitions() {
    return {{"n", "runs whose summary gives the figure a value"},
            {"nulls", "runs whose summary leaves it null or without it (no sample in its window)"},
            {"median", "the middle value; the mean of the two middle ones for an even n"},
            {"p95", "nearest rank: the ceil(0.95 n)-th smallest value"},
            {"worst", "the largest value; for reductions (larger is better) the smallest"},
            {"over",
             "the runs that left a summary.json (completed or not); crashed and "
             "stopped runs without one are listed in runs only"}};
}

std::vector<std::pair<std::string, std::optional<double>>> summaryFigures(const Json& summary) {
    std::vector<std::pair<std::string, std::optional<double>>> out;
    for (auto it = summary.begin(); it != summary.end(); ++it) {
        if (it.key() == "windows" || it.key() == "figure_windows") continue;
        flatten(*it, it.key(), out);
    }
    return out;
}

std::optional<double> medianOf(std::vector<double> v) {
    if (v.empty()) return std::nullopt;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::optional<double> p95Of(std::vector<double> v) {
    if (v.empty()) return std::nullopt;
    std::sort(v.begin(), v.end());
    const auto rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(v.size())));
    return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

bool largerIsBetter(const std::string& key) {
    return key.find("reduction") != std::string::npos;
}

Json figureDistribution(const std::vector<Json>& summaries) {
    std::map<std::string, std::vector<double>> values;
    std::map<std::string, int> present;
    for (const Json& s : summaries)
        for (const auto& [key, value] : summaryFigures(s)) {
            ++present[key];
            if (value) values[key].push_back(*value);
        }
    Json out = Json::object();
    const auto orNull = [](const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); };
    for (const auto& [key, count] : present) {
        (void)count;
        const std::vector<double>& v = values[key];
        const int n = static_cast<int>(v.size());
        Json f = {{"n", n}, {"nulls", static_cast<int>(summaries.size()) - n}};
        std::optional<double> lo, hi;
        if (!v.empty()) {
            lo = *std::min_element(v.begin(), v.end());
            hi = *std::max_element(v.begin(), v.end());
        }
        f["min"] = orNull(lo);
        f["median"] = orNull(medianOf(v));
        f["p95"] = orNull(p95Of(v));
        f["max"] = orNull(hi);
        f["worst"] = orNull(largerIsBetter(key) ? lo : hi);
        out[key] = f;
    }
    return out;
}

}  // namespace m3::cli
