// The jog: section of the configuration (steps, speeds, deadman, soft-limit margins): the
// shipped files, the strict loader's errors (file, line, field, allowed range) and the round
// trip through configToYaml.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/config/ConfigLoader.hpp"
#include "core/config/ConfigToYaml.hpp"

namespace m3 {
namespace {

const std::string kPath = std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml";
const std::string kFullPath = std::string(M3_SOURCE_DIR) + "/resources/config/fast-full.yaml";

std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

/// The shipped text with the line that starts with `prefix` (inside jog:) replaced; `line`
/// receives its 1-based number.
std::string withJogLine(const std::string& prefix, const std::string& replacement, int& line) {
    std::istringstream in(readText(kPath));
    std::string out, text;
    bool inJog = false;
    line = 0;
    int n = 0;
    while (std::getline(in, text)) {
        ++n;
        if (text.rfind("jog:", 0) == 0) inJog = true;
        if (inJog && line == 0 && text.rfind(prefix, 0) == 0) {
            out += replacement + "\n";
            line = n;
            continue;
        }
        out += text + "\n";
    }
    EXPECT_GT(line, 0) << prefix;
    return out;
}

ConfigError errorOf(const std::string& text) {
    try {
        loadConfigFromString(text, "fast50m.yaml");
    } catch (const ConfigError& e) {
        return e;
    }
    ADD_FAILURE() << "accepted";
    return ConfigError("", -1, "", "");
}

TEST(JogConfig, TheShippedFilesGiveTheirJogSections) {
    const Config c = loadConfig(kPath);
    ASSERT_EQ(c.jog.legStepsM.size(), 4u);
    EXPECT_DOUBLE_EQ(c.jog.legStepsM[0], 0.01e-3);
    EXPECT_DOUBLE_EQ(c.jog.legStepsM[3], 10e-3);
    EXPECT_DOUBLE_EQ(c.jog.cabinStepsM[3], 50e-3);
    EXPECT_DOUBLE_EQ(c.jog.deadmanS, 0.3);
    EXPECT_DOUBLE_EQ(c.jog.legMarginM, 0.002);
    EXPECT_DOUBLE_EQ(c.jog.tensionMarginN, 50.0);
    const Config full = loadConfig(kFullPath);
    EXPECT_DOUBLE_EQ(full.jog.cabinStepsM[3], 0.5);
    EXPECT_DOUBLE_EQ(full.jog.tensionMarginN, 10000.0);
}

TEST(JogConfig, BadEntriesAreRefusedWithFileLineFieldAndRange) {
    int line = 0;
    {
        const ConfigError e =
            errorOf(withJogLine("  leg_steps_mm:", "  leg_steps_mm: [1, 0.1]", line));
        EXPECT_EQ(e.line(), line);
        EXPECT_EQ(e.field(), "jog.leg_steps_mm[1]");
        EXPECT_NE(std::string(e.what()).find("not above the previous entry 1"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("ascending"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("fast50m.yaml:"), std::string::npos) << e.what();
    }
    {
        const ConfigError e =
            errorOf(withJogLine("  cable_steps_mm:", "  cable_steps_mm: []", line));
        EXPECT_EQ(e.line(), line);
        EXPECT_EQ(e.field(), "jog.cable_steps_mm");
    }
    {
        const ConfigError e =
            errorOf(withJogLine("  cabin_steps_mm:", "  cabin_steps_mm: [0.1, .nan]", line));
        EXPECT_EQ(e.field(), "jog.cabin_steps_mm[1]");
        EXPECT_EQ(e.line(), line);
    }
    {
        const ConfigError e = errorOf(withJogLine("  deadman_s:", "  deadman_s: 0", line));
        EXPECT_EQ(e.field(), "jog.deadman_s");
        EXPECT_EQ(e.line(), line);
        EXPECT_NE(std::string(e.what()).find("≥ 0.02 and ≤ 5"), std::string::npos) << e.what();
    }
    {
        const ConfigError e =
            errorOf(withJogLine("  leg_max_speed_m_per_s:", "  leg_max_speed_m_per_s: 0.5", line));
        EXPECT_EQ(e.field(), "jog.leg_max_speed_m_per_s");
        EXPECT_EQ(e.line(), line);
        EXPECT_NE(std::string(e.what()).find("stewart.leg_max_speed_m_per_s"), std::string::npos);
    }
    {
        const ConfigError e =
            errorOf(withJogLine("  tension_margin_n:", "  tension_margin_n: 3000", line));
        EXPECT_EQ(e.field(), "jog.tension_margin_n");
        EXPECT_EQ(e.line(), line);
        EXPECT_NE(std::string(e.what()).find("no tension window"), std::string::npos) << e.what();
    }
    {
        const ConfigError e =
            errorOf(withJogLine("  platform_margin_mm:", "  platform_margin_mm: 80", line));
        EXPECT_EQ(e.field(), "jog.platform_margin_mm");
    }
    {
        const ConfigError e = errorOf(withJogLine("  deadman_s:", "  deadmn_s: 0.3", line));
        EXPECT_EQ(e.line(), line);
        EXPECT_NE(std::string(e.what()).find("deadman_s"), std::string::npos) << e.what();
    }
}

TEST(JogConfig, TheSectionRoundTripsThroughConfigToYaml) {
    Config c = loadConfig(kPath);
    c.jog.platformStepsM = {0.00002, 0.003};
    c.jog.deadmanS = 0.25;
    const Config back = loadConfigFromString(configToYaml(c), "snapshot.yaml");
    ASSERT_EQ(back.jog.platformStepsM.size(), 2u);
    EXPECT_NEAR(back.jog.platformStepsM[0], 0.00002, 1e-15);
    EXPECT_NEAR(back.jog.platformStepsM[1], 0.003, 1e-15);
    EXPECT_DOUBLE_EQ(back.jog.deadmanS, 0.25);
    EXPECT_EQ(back.jog.cableStepsM.size(), c.jog.cableStepsM.size());
}

}  // namespace
}  // namespace m3
