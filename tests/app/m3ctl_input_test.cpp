// m3ctl's refusals of bad input, as a user meets them: the real executable, exit codes
// (2 bad argument, 3 configuration refused, 4 request refused), messages that name the option,
// the value and what is allowed, and nothing on stdout when it refuses.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/app/RunProcess.hpp"

namespace {

using m3::test::ProcessRun;

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

std::vector<std::string> words(const std::string& line) {
    std::vector<std::string> out;
    std::string word;
    for (char c : line) {
        if (c == ' ') {
            if (!word.empty()) out.push_back(word);
            word.clear();
        } else {
            word += c;
        }
    }
    if (!word.empty()) out.push_back(word);
    return out;
}

/// m3ctl with the words of `line`, and `value` in place of the word "{}" (a value may be
/// empty or hold blanks: it stays one argument).
ProcessRun m3ctl(const std::string& line, const std::string& value = "", double timeoutS = 60.0) {
    std::vector<std::string> args;
    for (const std::string& w : words(line)) {
        const std::size_t at = w.find("{}");
        args.push_back(at == std::string::npos ? w : w.substr(0, at) + value + w.substr(at + 2));
    }
    return m3::test::runProcess(M3CTL_PATH, args, ::testing::TempDir(), timeoutS);
}

std::string outDir(const std::string& name) {
    return ::testing::TempDir() + "m3ctl_input_" + name + "_" + std::to_string(getpid());
}

/// Every number option of every command, as a command line with "{}" where the value goes
/// (inside a list for the list options). The other arguments are valid, so that the value is
/// the only thing wrong.
struct NumberOption {
    const char* option;
    std::string line;
};

std::vector<NumberOption> numberOptions() {
    const std::string out = outDir("opts");
    return {
        {"--span", "catenary --span {} --rise 7 --length 26.5"},
        {"--rise", "catenary --span 25 --rise {} --length 26.5"},
        {"--length", "catenary --span 25 --rise 7 --length {}"},
        {"--horizontal-tension", "catenary --span 25 --rise 7 --horizontal-tension {}"},
        {"--ea", "catenary --span 25 --rise 7 --length 26.5 --ea {}"},
        {"--weight", "catenary --span 25 --rise 7 --length 26.5 --weight {}"},
        {"--spacing", "demo --spacing {}"},
        {"--cabin-pose", "feed-frame --cabin-pose 0,0,{},0,0,0 --feed-position 0,0,14"},
        {"--feed-position", "feed-frame --cabin-pose 0,0,14.6,0,0,0 --feed-position 0,{},14"},
        {"--target", "plan-theta --target 0,0,14.6,{},0"},
        {"--seed-theta", "plan-theta --target 0,0,14.6,0,0 --seed-theta {}"},
        {"--duration", "plant --duration {} --out " + out + ".csv"},
        {"--wind", "plant --duration 1 --wind {} --out " + out + ".csv"},
        {"--wind-azimuth", "plant --duration 1 --wind-azimuth {} --out " + out + ".csv"},
        {"--seed", "plant --duration 1 --seed {} --out " + out + ".csv"},
        {"--step-cable", "plant --duration 2 --step-cable 1,{} --out " + out + ".csv"},
        {"--rate", "plant --duration 1 --rate {} --out " + out + ".csv"},
        {"--from",
         "preadjust --from 0,0,{},0,0,0 --to 1,1,1,1,1,1 --duration 10 --lambda1 0.5 "
         "--lambda2 0.5"},
        {"--to",
         "preadjust --from 0,0,0,0,0,0 --to {},1,1,1,1,1 --duration 10 --lambda1 0.5 "
         "--lambda2 0.5"},
        {"--duration",
         "preadjust --from 0,0,0,0,0,0 --to 1,1,1,1,1,1 --duration {} --lambda1 0.5 "
         "--lambda2 0.5"},
        {"--lambda1",
         "preadjust --from 0,0,0,0,0,0 --to 1,1,1,1,1,1 --duration 10 --lambda1 {} "
         "--lambda2 0.5"},
        {"--lambda2",
         "preadjust --from 0,0,0,0,0,0 --to 1,1,1,1,1,1 --duration 10 --lambda1 0.5 "
         "--lambda2 {}"},
        {"--dt",
         "preadjust --from 0,0,0,0,0,0 --to 1,1,1,1,1,1 --duration 10 --lambda1 0.5 "
         "--lambda2 0.5 --dt {}"},
        {"--pose", "statics --pose 0,0,14.6,0,0,{}"},
        {"--pose", "stewart-ik --pose {},0,-0.63,0,0,0"},
        {"--legs", "stewart-fk --legs 1,1,1,{},1,1"},
        {"--zenith-step", "workspace --zenith-step {}"},
        {"--azimuth-step", "workspace --azimuth-step {}"},
        {"--path-spacing", "workspace --path-spacing {}"},
        {"--wind", "simulate --scenario hold --wind {} --out " + out},
        {"--seed", "simulate --scenario hold --seed {} --out " + out},
        {"--planner-delay", "simulate --scenario hold --planner-delay {},1 --out " + out},
        {"--ramp", "simulate --scenario hold --ramp {} --out " + out},
        {"--hold-duration", "simulate --scenario hold --hold-duration {} --out " + out},
    };
}

void expectRefusedArgument(const ProcessRun& run, const std::string& option,
                           const std::string& value, const std::string& line) {
    const std::string what = line + " with " + value + ": " + run.err;
    EXPECT_EQ(run.signal, 0) << what;
    EXPECT_EQ(run.exitCode, 2) << what;
    EXPECT_TRUE(run.out.empty()) << what << "\nstdout: " << run.out.substr(0, 300);
    EXPECT_TRUE(contains(run.err, option)) << what;
    if (!value.empty()) {
        EXPECT_TRUE(contains(run.err, value)) << what;
    }
    EXPECT_TRUE(contains(run.err, "allowed")) << what;
}

// ---------------------------------------------------------------- numbers

TEST(M3ctlInput, NotFiniteNumbersAreRefusedByEveryNumberOption) {
    // Before, a NaN passed every CLI11 range check (comparisons with NaN are false): demo,
    // workspace and simulate ran on it and reported "all feasible".
    for (const NumberOption& o : numberOptions())
        for (const char* value : {"nan", "NaN", "-nan", ".nan", "inf", "-inf", "Infinity", "1e999"})
            expectRefusedArgument(m3ctl(o.line, value, 30.0), o.option, value, o.line);
}

TEST(M3ctlInput, HexAndTrailingTextAreNotNumbers) {
    for (const NumberOption& o : numberOptions())
        for (const char* value : {"0x10", "0x1p-3", "1_000", "12abc", "1e"})
            expectRefusedArgument(m3ctl(o.line, value, 30.0), o.option, value, o.line);
}

TEST(M3ctlInput, OutOfRangeNamesTheRange) {
    const ProcessRun run = m3ctl("demo --spacing {}", "2");
    expectRefusedArgument(run, "--spacing", "2", "demo");
    EXPECT_TRUE(contains(run.err, "≥ 0.001 and ≤ 1")) << run.err;
    const ProcessRun step = m3ctl("workspace --zenith-step {}", "0.5");
    expectRefusedArgument(step, "--zenith-step", "0.5", "workspace");
    EXPECT_TRUE(contains(step.err, "≥ 1 and ≤ 40")) << step.err;
}

TEST(M3ctlInput, ListsRefuseTrailingCommasEmptyItemsAndHex) {
    const struct {
        const char* option;
        const char* line;
    } lists[] = {
        {"--pose", "statics --pose {}"},
        {"--pose", "stewart-ik --pose {}"},
        {"--legs", "stewart-fk --legs {}"},
        {"--cabin-pose", "feed-frame --cabin-pose {} --feed-position 0,0,14"},
        {"--from", "preadjust --from {} --to 1,1,1,1,1,1 --duration 10 --lambda1 .5 --lambda2 .5"},
    };
    for (const auto& list : lists) {
        for (const char* value :
             {"1,1,1,1,1,1,", ",1,1,1,1,1,1", "1,1,,1,1,1", "1,1,1,1,1", "1,1,1,1,1,1,1",
              "0x1,1,1,1,1,1", "1,1,1,1,1,0x1p0", "1;1;1;1;1;1"})
            expectRefusedArgument(m3ctl(list.line, value), list.option, value, list.line);
    }
    // Both ends of the planner delay and the step of a cable.
    const std::string out = outDir("lists");
    expectRefusedArgument(
        m3ctl("simulate --scenario hold --planner-delay {} --out " + out, "0.1,0.2,"),
        "--planner-delay", "0.1,0.2,", "simulate");
    expectRefusedArgument(
        m3ctl("simulate --scenario hold --planner-delay {} --out " + out, "0x0,0x1"),
        "--planner-delay", "0x0,0x1", "simulate");
    expectRefusedArgument(m3ctl("plant --duration 2 --step-cable {} --out " + out, "1,0.1,"),
                          "--step-cable", "1,0.1,", "plant");
    // Blanks around a number are allowed, as in a YAML list.
    const ProcessRun spaced = m3ctl("statics --pose {}", "0, 0, 14.6, 0, 0, 0");
    EXPECT_EQ(spaced.exitCode, 0) << spaced.err;
}

TEST(M3ctlInput, SeedsAreWholeNumbersWithinSixtyFourBits) {
    const std::string out = outDir("seed");
    for (const char* line : {"plant --duration 0.01 --seed {} --out OUT.csv",
                             "simulate --scenario hold --seed {} --out OUT"}) {
        std::string command = line;
        command.replace(command.find("OUT"), 3, out);
        for (const char* value : {"-1", "18446744073709551616", "99999999999999999999999", "1.5",
                                  "1e3", "0x10", "+1", " 1", ""}) {
            const ProcessRun run = m3ctl(command, value);
            expectRefusedArgument(run, "--seed", value, command);
            EXPECT_TRUE(contains(run.err, "18446744073709551615")) << run.err;
        }
    }
    // The largest seed is taken as it is (not wrapped, not saturated), and "010" is ten.
    for (const auto& [text, value] :
         {std::pair<const char*, std::uint64_t>{"18446744073709551615", 18446744073709551615u},
          {"010", 10u}}) {
        const ProcessRun run = m3ctl("plant --duration 0.01 --seed {} --out " + out + ".csv", text);
        ASSERT_EQ(run.exitCode, 0) << run.err;
        EXPECT_EQ(nlohmann::json::parse(run.out)["seed"].get<std::uint64_t>(), value) << text;
    }
}

TEST(M3ctlInput, SeedThetaOutsideThePlannersBracketIsRefusedNotClamped) {
    // fast50m.yaml: planner.theta_min_deg -30, theta_max_deg 30.
    for (const char* value : {"30.5", "-31", "90"}) {
        const ProcessRun run = m3ctl("plan-theta --target 0,0,14.6,0,0 --seed-theta {}", value);
        expectRefusedArgument(run, "--seed-theta", value, "plan-theta");
        EXPECT_TRUE(contains(run.err, "≥ -30 and ≤ 30")) << run.err;
        EXPECT_TRUE(contains(run.err, "theta_min_deg")) << run.err;
    }
    const ProcessRun inside = m3ctl("plan-theta --target 0,0,14.6,0,0 --seed-theta {}", "30");
    EXPECT_EQ(inside.exitCode, 0) << inside.err;
}

TEST(M3ctlInput, RangesKnownFromTheConfigurationAreCheckedToo) {
    const std::string out = outDir("rate");
    const ProcessRun rate = m3ctl("plant --duration 1 --rate {} --out " + out + ".csv", "1e9");
    expectRefusedArgument(rate, "--rate", "1e+09", "plant");
    EXPECT_TRUE(contains(rate.err, "the plant steps every")) << rate.err;
    const ProcessRun delay =
        m3ctl("simulate --scenario hold --planner-delay {} --out " + out, "2,1");
    EXPECT_EQ(delay.exitCode, 2) << delay.err;
    EXPECT_TRUE(contains(delay.err, "--planner-delay")) << delay.err;
    const ProcessRun index = m3ctl("plant --duration 2 --step-cable {} --out " + out, "1.5,0.1");
    EXPECT_EQ(index.exitCode, 2) << index.err;
    EXPECT_TRUE(contains(index.err, "--step-cable")) << index.err;
}

// ---------------------------------------------------------------- results

TEST(M3ctlInput, AResultThatOverflowsIsRefusedNotPrintedAsNull) {
    // A duration of 1e-300 s is a valid positive number; the speeds and accelerations of the
    // move are not representable.
    const ProcessRun run = m3ctl(
        "preadjust --from 0,0,0,0,0,0 --to 1,1,1,1,1,1 --duration 1e-300 --lambda1 0.5 "
        "--lambda2 0.5");
    EXPECT_EQ(run.exitCode, 4) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out.substr(0, 300);
    EXPECT_TRUE(contains(run.err, "not finite")) << run.err;
    EXPECT_TRUE(contains(run.err, "/a0/")) << run.err;  // where in the result
}

TEST(M3ctlInput, ANumberTheModelFindsNoSolutionForIsRefusedNotAnInternalError) {
    // Valid numbers at the ends of their ranges: the solvers give up, which is a refusal of the
    // request (4), not an internal error (1, as the catenary and stewart-fk reported before).
    for (const char* line : {"catenary --span 25 --rise 7 --length 26.5 --weight 1e-300",
                             "catenary --span 25 --rise 7 --length 26.5 --ea 1e-300",
                             "catenary --span 1e-300 --rise 1000 --length 10000",
                             "stewart-fk --legs 0.5,0.5,0.5,300,300,300"}) {
        const ProcessRun run = m3ctl(line);
        EXPECT_EQ(run.exitCode, 4) << line << ": " << run.err;
        EXPECT_TRUE(contains(run.err, "refused")) << run.err;
    }
}

// ---------------------------------------------------------------- commands

TEST(M3ctlInput, AnUnknownCommandNamesItselfAndTheCommands) {
    for (const char* line : {"bogus", "--config resources/config/fast50m.yaml bogus", "Geometry"}) {
        const ProcessRun run = m3ctl(line);
        EXPECT_EQ(run.exitCode, 2) << line;
        const std::string word = words(line).back();
        EXPECT_TRUE(contains(run.err, "unknown command '" + word + "'")) << run.err;
        for (const char* command :
             {"catenary", "demo", "feed-frame", "geometry", "plan-theta", "plant", "preadjust",
              "simulate", "statics", "stewart-ik", "stewart-fk", "workspace"})
            EXPECT_TRUE(contains(run.err, command)) << command << ": " << run.err;
        EXPECT_TRUE(run.out.empty());
    }
    const ProcessRun none = m3ctl("");
    EXPECT_EQ(none.exitCode, 2);
    EXPECT_TRUE(contains(none.err, "no command given")) << none.err;
    // A missing value is not a missing command.
    const ProcessRun noValue = m3ctl("--config");
    EXPECT_EQ(noValue.exitCode, 2);
    EXPECT_TRUE(contains(noValue.err, "--config")) << noValue.err;
    EXPECT_FALSE(contains(noValue.err, "no command given")) << noValue.err;
}

// ---------------------------------------------------------------- configuration text

TEST(M3ctlInput, AConfigurationThatIsNotUtf8IsRefusedWithLineAndColumn) {
    std::ifstream in(std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml",
                     std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t at = text.find("name: fast50m");
    ASSERT_NE(at, std::string::npos);
    text.insert(text.begin() + static_cast<std::ptrdiff_t>(at + 6), '\xff');  // after "name: "
    int line = 1;
    for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
    const std::string path = outDir("latin1") + ".yaml";
    std::ofstream(path, std::ios::binary) << text;
    const ProcessRun run = m3ctl("--config " + path + " geometry");
    EXPECT_EQ(run.exitCode, 3) << run.err;
    EXPECT_TRUE(run.out.empty());
    EXPECT_TRUE(contains(run.err, path + ":" + std::to_string(line) + ":")) << run.err;
    EXPECT_TRUE(contains(run.err, "column 7")) << run.err;
    EXPECT_TRUE(contains(run.err, "byte offset " + std::to_string(at + 6))) << run.err;
    EXPECT_TRUE(contains(run.err, "0xff")) << run.err;
}

TEST(M3ctlInput, AHugeConfigurationIsRefusedBeforeItIsRead) {
    // 600 MB, sparse: the size alone refuses it (it was read whole before).
    const std::string path = outDir("huge") + ".yaml";
    {
        std::FILE* f = std::fopen(path.c_str(), "w");
        ASSERT_NE(f, nullptr);
        std::fputs("name: huge\n", f);
        std::fclose(f);
        ASSERT_EQ(truncate(path.c_str(), 600l * 1000 * 1000), 0);
    }
    const auto start = std::chrono::steady_clock::now();
    const ProcessRun run = m3ctl("--config " + path + " geometry");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::remove(path.c_str());
    EXPECT_EQ(run.exitCode, 3) << run.err;
    EXPECT_TRUE(run.out.empty());
    EXPECT_TRUE(contains(run.err, path)) << run.err;
    EXPECT_TRUE(contains(run.err, "600000000 bytes")) << run.err;
    EXPECT_TRUE(contains(run.err, "4 MiB")) << run.err;
    EXPECT_LT(seconds, 5.0);
}

}  // namespace
