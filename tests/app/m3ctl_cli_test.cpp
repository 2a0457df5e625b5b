// m3ctl as a user runs it: the real executable, its JSON contract, its refusals.
#include <gtest/gtest.h>

#include <unistd.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct CliRun {
    int exitCode = -1;
    std::string out;
    std::string err;
    nlohmann::json json() const { return nlohmann::json::parse(out); }
};

CliRun m3ctl(const std::string& args) {
    // ctest runs the tests in parallel: one stderr file per process.
    const std::string errFile =
        ::testing::TempDir() + "m3ctl_stderr_" + std::to_string(getpid()) + ".txt";
    const std::string command = std::string(M3CTL_PATH) + " " + args + " 2>" + errFile;
    CliRun run;
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) return run;
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
    const int status = pclose(pipe);
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (FILE* f = fopen(errFile.c_str(), "r")) {
        while ((n = fread(buffer.data(), 1, buffer.size(), f)) > 0)
            run.err.append(buffer.data(), n);
        fclose(f);
    }
    return run;
}

TEST(M3ctl, HelpDocumentsEveryCommand) {
    const CliRun run = m3ctl("--help");
    EXPECT_EQ(run.exitCode, 0);
    for (const char* command :
         {"geometry", "catenary", "statics", "plan-theta", "stewart-ik", "stewart-fk", "feed-frame",
          "preadjust", "workspace", "calibrate-platform"})
        EXPECT_NE(run.out.find(command), std::string::npos) << command;
}

TEST(M3ctl, PlantRunsTheConfigurationsOwnWorld) {
    // The configuration's plant section, its 1.2 m/s wind included, unless --wind says else;
    // the wind moves the cabin off its rest.
    const std::string csv = ::testing::TempDir() + "plant_" + std::to_string(getpid()) + ".csv";
    const CliRun given = m3ctl("plant --duration 2 --out " + csv);
    ASSERT_EQ(given.exitCode, 0) << given.err;
    EXPECT_EQ(given.json()["wind_m_per_s"].get<double>(), 1.2);
    const CliRun calm = m3ctl("plant --duration 2 --wind 0 --out " + csv);
    ASSERT_EQ(calm.exitCode, 0) << calm.err;
    EXPECT_EQ(calm.json()["wind_m_per_s"].get<double>(), 0.0);
    const auto moved = [](const nlohmann::json& j) {
        double sum = 0.0;
        for (int k = 0; k < 3; ++k) {
            const double d =
                j["final_pose_m_deg"][k].get<double>() - j["settled_pose_m_deg"][k].get<double>();
            sum += d * d;
        }
        return std::sqrt(sum);
    };
    EXPECT_GT(moved(given.json()), 3.0 * moved(calm.json()));
    std::remove(csv.c_str());
}

TEST(M3ctl, PlanThetaContract) {
    const CliRun run = m3ctl("plan-theta --target 0,0,14.6,0,0");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto j = run.json();
    for (const char* key : {"theta_deg", "theta_bounds_deg", "spread_N", "cables", "iterations",
                            "evaluations", "time_us", "feasible"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_TRUE(j["feasible"].get<bool>());
    EXPECT_EQ(j["cables"].size(), 6u);
    // The zenith pose of a mirror-symmetric layout is symmetric: theta = 0 is optimal or the
    // optimum comes as a +-theta pair with equal spread.
    const CliRun mirrored = m3ctl("plan-theta --target 0,0,14.6,0,0 --method enumerate");
    ASSERT_EQ(mirrored.exitCode, 0) << mirrored.err;
    EXPECT_LE(j["spread_N"].get<double>(), mirrored.json()["spread_N"].get<double>() + 0.1);
}

TEST(M3ctl, PlanThetaRefusesAnInfeasibleTargetWithAReason) {
    const CliRun run = m3ctl("plan-theta --target 40,0,14,0,0");
    EXPECT_NE(run.exitCode, 0);
    const auto j = run.json();
    EXPECT_FALSE(j["feasible"].get<bool>());
    EXPECT_FALSE(j["reason"].get<std::string>().empty());
}

TEST(M3ctl, StaticsAndStewartRefuseOutsideTheWorkspace) {
    const CliRun statics = m3ctl("statics --pose 30,0,14.6,0,0,5");
    EXPECT_EQ(statics.exitCode, 4);
    EXPECT_FALSE(statics.json()["feasible"].get<bool>());
    EXPECT_NE(statics.err.find("infeasible"), std::string::npos) << statics.err;
    const CliRun inside = m3ctl("stewart-ik --pose 0.01,0,-0.63,2,0,0");
    EXPECT_EQ(inside.exitCode, 0) << inside.err;
    EXPECT_TRUE(inside.json()["within_limits"].get<bool>());
    const CliRun outside = m3ctl("stewart-ik --pose 0,0,-0.5,0,0,0");  // 130 mm from home
    EXPECT_EQ(outside.exitCode, 4);
    EXPECT_FALSE(outside.json()["within_limits"].get<bool>());
    EXPECT_NE(outside.err.find("task sphere"), std::string::npos) << outside.err;
}

TEST(M3ctl, CatenaryRefusesACableThatCannotReach) {
    const CliRun run = m3ctl("catenary --span 25 --rise 7 --length 10 --ea 8.5e6 --weight 1.373");
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.err.find("--length"), std::string::npos) << run.err;
    const CliRun ok = m3ctl("catenary --span 25 --rise 7 --length 26.5 --ea 8.5e6 --weight 1.373");
    ASSERT_EQ(ok.exitCode, 0) << ok.err;
    const auto j = ok.json();
    // Invariant of the elastic catenary: V_top - V_bottom = w L0.
    EXPECT_NEAR(j["V_top_N"].get<double>() - j["V_bottom_N"].get<double>(), 1.373 * 26.5, 1e-6);
}

TEST(M3ctl, SimulateWritesSummaryRecordAndPlots) {
    const std::string dir = ::testing::TempDir() + "sim_" + std::to_string(getpid());
    // --overwrite: a directory left by an earlier test run with the same pid is refused.
    const CliRun run = m3ctl("simulate --scenario hold --hold-duration 5 --overwrite --out " + dir);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto j = run.json();
    for (const char* key : {"cabin_error_mm", "feed_error_mm", "feed_orientation_error_arcmin",
                            "waits", "planner_ms", "loop_us", "sim_time_s", "wall_s"})
        EXPECT_TRUE(j.contains(key)) << key;
    for (const char* axis : {"x", "y", "z"}) {
        EXPECT_TRUE(j["feed_error_mm"][axis].contains("rms"));
        EXPECT_TRUE(j["feed_error_mm"][axis].contains("peak"));
    }
    EXPECT_TRUE(j["completed"].get<bool>());
    for (const char* file : {"summary.json", "run.sqlite", "errors.png", "cables_theta.png"}) {
        FILE* f = fopen((dir + "/" + file).c_str(), "r");
        EXPECT_NE(f, nullptr) << file;
        if (f != nullptr) fclose(f);
    }
}

// The ramp's effect on the machine is tested where it shows (smooth_start_test,
// PaperScenarios.ThePapersAbruptStartKicksTheCabin): on `hold` the feed does not move, and
// ramp_s in the summary is only the option echoed back.
TEST(M3ctl, SimulateRefusesANegativeRamp) {
    const std::string dir = ::testing::TempDir() + "ramp_" + std::to_string(getpid());
    const CliRun bad = m3ctl("simulate --scenario hold --ramp -1 --out " + dir);
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--ramp"), std::string::npos) << bad.err;
}

TEST(M3ctl, SimulateRefusesHardwareItCannotDrive) {
    const std::string path = ::testing::TempDir() + "hw_" + std::to_string(getpid()) + ".yaml";
    const std::string command = "sed 's/implementation: simulator/implementation: hardware/' " +
                                std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml > " +
                                path;
    ASSERT_EQ(std::system(command.c_str()), 0);
    const CliRun run = m3ctl("--config " + path + " simulate --scenario hold --out " +
                             ::testing::TempDir() + "hw_out");
    EXPECT_NE(run.exitCode, 0);
    EXPECT_NE(run.err.find("hardware"), std::string::npos) << run.err;
}

TEST(M3ctl, BadNumbersNameTheArgument) {
    for (const char* args : {"plan-theta --target 0,0,nan,0,0", "plan-theta --target 0,0,14",
                             "plan-theta --target a,b,c,d,e"}) {
        const CliRun run = m3ctl(args);
        EXPECT_EQ(run.exitCode, 2) << args;
        EXPECT_NE(run.err.find("--target"), std::string::npos) << args << ": " << run.err;
    }
}

TEST(M3ctl, MalformedConfigurationIsRefusedWithFileAndLine) {
    const std::string path = ::testing::TempDir() + "broken_" + std::to_string(getpid()) + ".yaml";
    FILE* f = fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    fputs("name: broken\ngravity_m_s2: [1, 2\n", f);
    fclose(f);
    const CliRun run = m3ctl("--config " + path + " geometry");
    EXPECT_NE(run.exitCode, 0);
    EXPECT_NE(run.err.find(path), std::string::npos) << run.err;
    EXPECT_TRUE(run.out.empty());
}

}  // namespace
