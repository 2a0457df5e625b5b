#pragma once
// Shared by the replay tests: one short real run of `m3ctl simulate` (the executable of this
// build, as a child process) and the figures of its summary.json by key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "tests/app/M3ctlProcess.hpp"
#include "tests/core/ScratchFiles.hpp"

namespace m3::ui::test {

/// Station keeping for 25 s (about 2 s of wall time) with planner delays (a judge-and-wait
/// pause), wind and a seed of its own: every figure the record can give is non-trivial, and
/// the tracking covers both sides of the summary's 20 s mark.
inline std::filesystem::path simulateShortRun(const std::string& name) {
    const std::filesystem::path dir = m3::test::ScratchFiles::freshDir(name);
    m3::test::Exit exit = m3::test::M3ctl({"simulate", "--scenario", "hold", "--hold-duration",
                                           "25", "--planner-delay", "0.2,0.6", "--wind", "3",
                                           "--seed", "7", "--out", dir.string()})
                              .wait(180.0);
    EXPECT_EQ(exit.code, 0) << exit.err;
    return dir;
}

inline nlohmann::json readSummary(const std::filesystem::path& dir) {
    std::ifstream in(dir / "summary.json");
    return nlohmann::json::parse(in);
}

/// summary.json's value at a dotted key ("cabin_error_mm.x.rms"); an array gives its length.
/// Empty when the key is absent or null.
inline std::optional<double> summaryValue(const nlohmann::json& summary, const std::string& key) {
    const nlohmann::json* node = &summary;
    std::stringstream parts(key);
    std::string part;
    while (std::getline(parts, part, '.')) {
        if (!node->is_object() || !node->contains(part)) return std::nullopt;
        node = &(*node)[part];
    }
    if (node->is_array()) return static_cast<double>(node->size());
    if (!node->is_number()) return std::nullopt;
    return node->get<double>();
}

/// The key is in summary.json (with a value or null).
inline bool summaryHas(const nlohmann::json& summary, const std::string& key) {
    const nlohmann::json* node = &summary;
    std::stringstream parts(key);
    std::string part;
    while (std::getline(parts, part, '.')) {
        if (!node->is_object() || !node->contains(part)) return false;
        node = &(*node)[part];
    }
    return true;
}

}  // namespace m3::ui::test
