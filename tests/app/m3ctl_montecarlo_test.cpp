// m3ctl montecarlo end to end (the real executable, its runs as child processes): the
// distribution in montecarlo.json equals what the per-run summaries give by the stated
// definitions (recomputed here independently), nulls are counted, failed runs are reported
// as failed (not dropped), a stop writes what finished, and bad input is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <thread>

#include "tests/app/M3ctlProcess.hpp"

namespace {

namespace fs = std::filesystem;
using m3::test::Exit;
using m3::test::M3ctl;
using m3::test::ScratchFiles;
using nlohmann::json;

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new ScratchFiles("m3ctl-montecarlo"));

// Station keeping for 5 s: about 1 s of wall time a run. Its tracking never passes the 20 s
// mark, so feed_peak_steady_mm is null in every run: a null figure to count.
std::vector<std::string> shortHold(const fs::path& out, int runs, int jobs) {
    return {"montecarlo",         "--scenario", "hold",
            "--hold-duration",    "5",          "--runs",
            std::to_string(runs), "--jobs",     std::to_string(jobs),
            "--first-seed",       "11",         "--out",
            out.string()};
}

json readJson(const fs::path& file) {
    std::ifstream in(file);
    return json::parse(in);
}

// The test's own flattening: numeric leaves by dotted key, nulls kept, arrays and the window
// descriptions left out.
void leaves(const json& node, const std::string& key,
            std::map<std::string, std::optional<double>>& out) {
    if (node.is_object()) {
        for (auto it = node.begin(); it != node.end(); ++it) {
            if (key.empty() && (it.key() == "windows" || it.key() == "figure_windows")) continue;
            leaves(*it, key.empty() ? it.key() : key + "." + it.key(), out);
        }
    } else if (node.is_null()) {
        out[key] = std::nullopt;
    } else if (node.is_number()) {
        out[key] = node.get<double>();
    }
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double p95(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(v.size()))) - 1];
}

TEST(M3ctlMonteCarlo, TheDistributionIsThatOfTheRunsSummaries) {
    const fs::path out = ScratchFiles::freshDir("montecarlo-hold");
    const Exit e = M3ctl(shortHold(out, 3, 2)).wait(240.0);
    // 4 when a plant fails its start (today seed 13: the tracker's cabin 6.2 deg from the
    // encoders' at the start command): its summary still counts, its figures mostly null.
    ASSERT_TRUE(e.code == 0 || e.code == 4) << e.err;
    const json mc = readJson(out / "montecarlo.json");
    EXPECT_EQ(mc, e.json());  // what it printed is what it wrote
    EXPECT_TRUE(fs::is_regular_file(out / "montecarlo.png"));
    EXPECT_GT(fs::file_size(out / "montecarlo.png"), 10000u);
    EXPECT_EQ(mc.at("summaries"), 3);
    EXPECT_EQ(mc.at("counts").at("completed").get<int>() + mc.at("counts").at("failed").get<int>(),
              3);
    EXPECT_GE(mc.at("counts").at("completed"), 2);

    // The three plants: seeds 11, 12, 13, each with its own summary (different plants).
    std::vector<std::map<std::string, std::optional<double>>> runs;
    for (int k = 0; k < 3; ++k) {
        const json& r = mc.at("run_list").at(k);
        EXPECT_EQ(r.at("seed"), 11 + k);
        const json summary = readJson(out / r.at("summary").get<std::string>());
        EXPECT_EQ(r.at("status"), summary.at("completed").get<bool>() ? "completed" : "failed");
        runs.emplace_back();
        leaves(summary, "", runs.back());
    }
    ASSERT_NE(runs[0].at("cabin_error_mm.x.mean"), runs[1].at("cabin_error_mm.x.mean"));

    const json& figures = mc.at("figures");
    std::map<std::string, int> keys;  // a figure absent from a summary is null there
    for (const auto& r : runs)
        for (const auto& [key, value] : r) ++keys[key];
    EXPECT_EQ(figures.size(), keys.size());
    int withValues = 0, withNulls = 0;
    for (const auto& [key, unused] : keys) {
        (void)unused;
        ASSERT_TRUE(figures.contains(key)) << key;
        const json& f = figures.at(key);
        std::vector<double> v;
        for (const auto& r : runs)
            if (r.count(key) != 0 && r.at(key)) v.push_back(*r.at(key));
        EXPECT_EQ(f.at("n"), static_cast<int>(v.size())) << key;
        EXPECT_EQ(f.at("nulls"), 3 - static_cast<int>(v.size())) << key;
        if (v.empty()) {
            for (const char* s : {"median", "p95", "worst", "min", "max"})
                EXPECT_TRUE(f.at(s).is_null()) << key << " " << s;
            ++withNulls;
            continue;
        }
        const double lo = *std::min_element(v.begin(), v.end());
        const double hi = *std::max_element(v.begin(), v.end());
        EXPECT_EQ(f.at("median").get<double>(), median(v)) << key;
        EXPECT_EQ(f.at("p95").get<double>(), p95(v)) << key;
        const bool reduction = key.find("reduction") != std::string::npos;
        EXPECT_EQ(f.at("worst").get<double>(), reduction ? lo : hi) << key;
        ++withValues;
    }
    EXPECT_GE(withValues, 60);
    // Null in every run: a tracking of 5 s has no cycle after the 20 s mark; no real-time loop.
    for (const char* key : {"feed_peak_steady_mm", "loop_timing.jitter_ms_max"}) {
        EXPECT_EQ(figures.at(key).at("nulls"), 3) << key;
        EXPECT_EQ(figures.at(key).at("n"), 0) << key;
    }
    EXPECT_GE(withNulls, 2);
    // Of three, the median is the middle one and p95 (nearest rank ceil(2.85) = 3) the largest.
    const json& peak = figures.at("feed_error_mm.y.peak");
    EXPECT_EQ(peak.at("p95"), peak.at("max"));
    EXPECT_LE(peak.at("min").get<double>(), peak.at("median").get<double>());
    EXPECT_LE(peak.at("median").get<double>(), peak.at("max").get<double>());
}

TEST(M3ctlMonteCarlo, FailedRunsAreReportedNotDropped) {
    // A tracker beam broken from 31 s for 30 s: each run holds until the headless run gives up
    // (heldRunEndS), and simulate exits 4 with its summary.
    const fs::path out = ScratchFiles::freshDir("montecarlo-failed");
    const fs::path config = out.parent_path() / "montecarlo-faulty.yaml";
    {
        std::ifstream in(std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml");
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::string none = "\n  faults: []";
        const auto at = text.find(none);
        ASSERT_NE(at, std::string::npos);
        text.replace(at, none.size(),
                     "\n  faults:\n    - {device: pose_tracker, mode: beam_break, start_s: 31.0, "
                     "duration_s: 30.0}");
        std::ofstream(config) << text;
    }
    std::vector<std::string> args = {"--config", config.string()};
    for (const std::string& a : shortHold(out, 2, 2)) args.push_back(a);
    const Exit e = M3ctl(args).wait(240.0);
    EXPECT_EQ(e.code, 4) << e.err;
    EXPECT_NE(e.err.find("2 of 2 runs did not complete"), std::string::npos) << e.err;
    const json mc = readJson(out / "montecarlo.json");
    EXPECT_EQ(mc.at("counts").at("failed"), 2);
    EXPECT_EQ(mc.at("counts").at("completed"), 0);
    EXPECT_EQ(mc.at("summaries"), 2);
    for (const json& r : mc.at("run_list")) {
        EXPECT_EQ(r.at("status"), "failed");
        EXPECT_EQ(r.at("exit_code"), 4);
        EXPECT_NE(r.at("reason").get<std::string>().find("tracker lock lost"), std::string::npos)
            << r;
        EXPECT_FALSE(r.at("summary").is_null());
    }
    // Their figures still count: both tracked until the beam broke.
    EXPECT_EQ(mc.at("figures").at("feed_error_mm.x.peak").at("n"), 2);
    EXPECT_FALSE(mc.at("figures").contains("completed"));  // booleans are not figures
}

TEST(M3ctlMonteCarlo, AStopEndsTheRunsAndWritesWhatFinished) {
    const fs::path out = ScratchFiles::freshDir("montecarlo-stop");
    std::vector<std::string> args = shortHold(out, 3, 1);
    args[4] = "600";  // 10 minutes of station keeping: still running when the stop comes
    M3ctl run(args);
    const fs::path firstLog = out / "logs" / "seed-11.err.txt";
    for (int k = 0; k < 400 && !fs::exists(firstLog); ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    run.signal(SIGTERM);
    const Exit e = run.wait(120.0);
    EXPECT_EQ(e.code, 128 + SIGTERM) << e.err;
    const json mc = readJson(out / "montecarlo.json");
    EXPECT_TRUE(mc.at("stopped").get<bool>());
    EXPECT_EQ(mc.at("run_list").at(0).at("status"), "stopped");
    EXPECT_EQ(mc.at("run_list").at(0).at("exit_code"), 128 + SIGTERM);
    // The stopped run closed its record and wrote its summary.
    EXPECT_FALSE(mc.at("run_list").at(0).at("summary").is_null());
    EXPECT_EQ(mc.at("run_list").at(1).at("status"), "not run");
    EXPECT_EQ(mc.at("run_list").at(2).at("status"), "not run");
    EXPECT_EQ(mc.at("counts").at("not run"), 2);
}

TEST(M3ctlMonteCarlo, BadInputIsRefused) {
    const fs::path out = ScratchFiles::freshDir("montecarlo-bad");
    const struct {
        std::vector<std::string> args;
        int code;
        const char* message;
    } cases[] = {
        {{"montecarlo", "--scenario", "hold", "--runs", "0", "--out", out.string()}, 2, "--runs"},
        {{"montecarlo", "--scenario", "hold", "--runs", "2", "--jobs", "0", "--out", out.string()},
         2,
         "--jobs"},
        {{"montecarlo", "--scenario", "hold", "--runs", "1.5", "--out", out.string()},
         2,
         "not a whole number"},
        {{"montecarlo", "--scenario", "orbit", "--runs", "2", "--out", out.string()},
         2,
         "--scenario"},
        {{"montecarlo", "--scenario", "hold", "--runs", "2", "--out", "/proc/no-such/dir"},
         2,
         "cannot create"},
    };
    for (const auto& c : cases) {
        const Exit e = M3ctl(c.args).wait(60.0);
        EXPECT_EQ(e.code, c.code) << e.err;
        EXPECT_NE(e.err.find(c.message), std::string::npos) << e.err;
    }
    EXPECT_FALSE(fs::exists(out / "montecarlo.json"));
    EXPECT_FALSE(fs::exists(out / "runs" / "seed-1"));
}

}  // namespace
