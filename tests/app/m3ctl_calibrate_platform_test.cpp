// m3ctl calibrate-platform end to end (the real executable): the configuration it writes is
// the source file with stewart.calibration put in (every other line kept, in order), loads
// back with the corrections its JSON reports, replaces an earlier calibration rather than
// adding a second; simulate --calibrate-platform reports its calibration; bad input is refused
// and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/config/ConfigLoader.hpp"
#include "tests/app/M3ctlProcess.hpp"

namespace {

namespace fs = std::filesystem;
using m3::test::Exit;
using m3::test::M3ctl;
using m3::test::ScratchFiles;
using nlohmann::json;

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new ScratchFiles("m3ctl-calibrate-platform"));

const std::string kShipped = std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml";

std::vector<std::string> lines(const fs::path& file) {
    std::ifstream in(file);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

int count(const std::vector<std::string>& text, const std::string& prefix) {
    int n = 0;
    for (const std::string& line : text) n += line.rfind(prefix, 0) == 0 ? 1 : 0;
    return n;
}

TEST(M3ctlCalibratePlatform, WritesTheSourceWithTheCalibrationThatLoadsBack) {
    const fs::path dir = ScratchFiles::freshDir("written");
    const fs::path out = dir / "calibrated.yaml";
    const Exit e = M3ctl({"calibrate-platform", "--seed", "3", "--out", out.string()}).wait();
    ASSERT_EQ(e.code, 0) << e.err;
    const json j = e.json();
    const json& c = j.at("platform_calibration");
    ASSERT_TRUE(c.at("ok").get<bool>()) << c.dump();
    EXPECT_EQ(c.at("poses"), 48);
    EXPECT_EQ(j.at("out"), out.string());
    EXPECT_LT(c.at("residual_um").at("calibrated_rms").get<double>(),
              0.2 * c.at("residual_um").at("layout_rms").get<double>());

    // Every line of the source, in order, and the four of the calibration after "stewart:".
    const std::vector<std::string> source = lines(kShipped), written = lines(out);
    ASSERT_EQ(written.size(), source.size() + 4);
    std::size_t k = 0;
    for (const std::string& line : written)
        if (k < source.size() && line == source[k]) ++k;
    EXPECT_EQ(k, source.size());
    EXPECT_EQ(count(written, "  calibration:"), 1);

    const m3::Config loaded = m3::loadConfig(out.string());
    ASSERT_TRUE(loaded.stewart.calibrationGiven);
    for (int i = 0; i < m3::kLegCount; ++i) {
        for (int a = 0; a < 3; ++a) {
            EXPECT_NEAR(1e3 * loaded.stewart.baseJointCorrectionM[i][a],
                        c.at("base_joint_corrections_mm")[i][a].get<double>(), 1e-12);
            EXPECT_NEAR(1e3 * loaded.stewart.platformJointCorrectionM[i][a],
                        c.at("platform_joint_corrections_mm")[i][a].get<double>(), 1e-12);
        }
    }

    // Calibrated again from the calibrated file: the block is replaced, not repeated.
    const fs::path again = dir / "again.yaml";
    const Exit e2 = M3ctl({"--config", out.string(), "calibrate-platform", "--seed", "3", "--poses",
                           "24", "--out", again.string()})
                        .wait();
    ASSERT_EQ(e2.code, 0) << e2.err;
    const std::vector<std::string> rewritten = lines(again);
    EXPECT_EQ(rewritten.size(), written.size());
    EXPECT_EQ(count(rewritten, "  calibration:"), 1);
    EXPECT_EQ(count(rewritten, "    base_joint_corrections_m:"), 1);
    EXPECT_TRUE(m3::loadConfig(again.string()).stewart.calibrationGiven);
}

TEST(M3ctlCalibratePlatform, SimulateCommissionsFirstAndSaysSo) {
    const fs::path dir = ScratchFiles::freshDir("simulate");
    const Exit e = M3ctl({"simulate", "--scenario", "hold", "--hold-duration", "5", "--seed", "3",
                          "--calibrate-platform", "--out", (dir / "run").string()})
                       .wait(200.0);
    ASSERT_EQ(e.code, 0) << e.err;
    const json j = e.json();
    EXPECT_TRUE(j.at("platform_calibration").at("ok").get<bool>());
    EXPECT_EQ(j.at("platform_calibration").at("poses"), 48);
    // Without the flag the summary says there was none.
    const Exit plain = M3ctl({"simulate", "--scenario", "hold", "--hold-duration", "5", "--seed",
                              "3", "--out", (dir / "plain").string()})
                           .wait(200.0);
    ASSERT_EQ(plain.code, 0) << plain.err;
    EXPECT_TRUE(plain.json().at("platform_calibration").is_null());
}

TEST(M3ctlCalibratePlatform, BadInputIsRefusedAndWritesNothing) {
    const fs::path dir = ScratchFiles::freshDir("refused");
    const fs::path out = dir / "never.yaml";
    const Exit few = M3ctl({"calibrate-platform", "--poses", "3", "--out", out.string()}).wait();
    EXPECT_EQ(few.code, 2);
    EXPECT_NE(few.err.find("--poses"), std::string::npos) << few.err;
    EXPECT_NE(few.err.find("≥ 7 and ≤ 400"), std::string::npos) << few.err;
    const Exit half = M3ctl({"calibrate-platform", "--poses", "7.5", "--out", out.string()}).wait();
    EXPECT_EQ(half.code, 2);
    EXPECT_NE(half.err.find("not a whole number"), std::string::npos) << half.err;
    const Exit nan = M3ctl({"calibrate-platform", "--wind", "nan", "--out", out.string()}).wait();
    EXPECT_EQ(nan.code, 2);
    const Exit missing = M3ctl({"calibrate-platform"}).wait();
    EXPECT_EQ(missing.code, 2);
    EXPECT_NE(missing.err.find("--out"), std::string::npos) << missing.err;
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace
