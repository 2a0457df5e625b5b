// m3ctl calibrate-platform: commissioning on the simulated world. With the machine of --seed
// brought up and Homed and the commissioning target on the feed platform, the legs are jogged
// through the calibration's poses (core/runtime/PlatformCalibrationRun), the joints fitted
// (core/stewart/StewartCalibration), and the configuration written to --out with its
// stewart.calibration section: the source file's text with that section put in (replaced when
// it is there), so every comment and the simulated world's sections stay. The file written is
// checked by loading it back before it replaces anything.
#include <fstream>
#include <sstream>

#include "app/m3ctl/Command.hpp"
#include "app/m3ctl/RunOutputs.hpp"
#include "app/session/PlatformCommissioning.hpp"
#include "core/config/ConfigLoader.hpp"
#include "core/config/NumberText.hpp"
#include "core/records/OutputFiles.hpp"
#include "drivers/sim/SimSettingsLoader.hpp"

namespace m3::cli {
namespace {

struct CalibrateArgs {
    std::uint64_t seed = 1;
    double poses = PlatformCalibrationOptions{}.poses;
    double windMPerS = 0.0;
    std::string out;
};

/// How the comment this command writes above the block begins (and is found again by).
constexpr const char* kCommentStart = "# m3ctl calibrate-platform,";

bool isTopLevelKey(const std::string& line) {
    return !line.empty() && line[0] != ' ' && line[0] != '#' && line[0] != '-';
}

std::string triplesYaml(const std::array<Vec3, kLegCount>& v) {
    std::string s = "[";
    for (int i = 0; i < kLegCount; ++i) {
        s += (i ? ", [" : "[") + formatNumber(v[i].x()) + ", " + formatNumber(v[i].y()) + ", " +
             formatNumber(v[i].z()) + "]";
    }
    return s + "]";
}

/// `yaml` with stewart.calibration set to the corrections (after the line "stewart:"; an
/// existing "  calibration:" block of the stewart section and this command's comment on it
/// are taken out first).
std::string withCalibration(const std::string& yaml, const StewartConfig& s,
                            const std::string& comment) {
    std::vector<std::string> lines;
    std::istringstream in(yaml);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    std::vector<std::string> out;
    bool inStewart = false, inOldCalibration = false, inserted = false;
    for (const std::string& line : lines) {
        if (isTopLevelKey(line)) {
            inStewart = line.rfind("stewart:", 0) == 0;
            inOldCalibration = false;
        } else if (inStewart && line.rfind("  calibration:", 0) == 0) {
            inOldCalibration = true;
            continue;
        } else if (inStewart && line.rfind("  " + std::string(kCommentStart), 0) == 0) {
            continue;  // the earlier calibration's own comment
        } else if (inOldCalibration) {
            const bool deeper =
                line.rfind("   ", 0) == 0 || line.find_first_not_of(' ') == std::string::npos;
            if (deeper) continue;
            inOldCalibration = false;
        }
        out.push_back(line);
        if (inStewart && !inserted && line.rfind("stewart:", 0) == 0) {
            out.push_back("  " + comment);
            out.push_back("  calibration:");
            out.push_back("    base_joint_corrections_m: " + triplesYaml(s.baseJointCorrectionM));
            out.push_back("    platform_joint_corrections_m: " +
                          triplesYaml(s.platformJointCorrectionM));
            inserted = true;
        }
    }
    if (!inserted) throw RefusedError("the configuration has no top-level 'stewart:' line");
    std::string text;
    for (const std::string& line : out) text += line + '\n';
    return text;
}

void addCalibratePlatformCommand(CLI::App& app, Context& context) {
    auto args = std::make_shared<CalibrateArgs>();
    CLI::App* cmd = app.add_subcommand(
        "calibrate-platform",
        "commissioning: calibrate the Stewart platform's joints on the simulated machine of "
        "--seed and write the configuration with them");
    cmd->add_option("--seed", args->seed, "the simulated machine (plant seed)")
        ->transform(seedNumber())
        ->capture_default_str();
    cmd->add_option("--poses", args->poses, "poses measured, 7 ... 400")
        ->check(finiteIn(closedRange(7.0, 400.0)))
        ->capture_default_str();
    CLI::Option* wind = cmd->add_option("--wind", args->windMPerS, "mean wind speed (m/s)")
                            ->check(finiteIn(closedRange(0.0, 30.0)));
    cmd->add_option("--out", args->out,
                    "FILE.yaml: the configuration with stewart.calibration (replaced atomically)")
        ->required();
    cmd->callback([args, wind, &context] {
        const Config& config = context.config();
        const sim::SimSettings settings = sim::loadSimSettings(config.sourcePath);
        app::ScenarioOptions scenario;
        scenario.scenario = app::Scenario::Hold;
        scenario.seed = args->seed;
        if (wind->count() > 0) {
            scenario.hasWind = true;
            scenario.windMPerS = args->windMPerS;
        }
        PlatformCalibrationOptions options;
        options.poses = wholeNumber(args->poses, "--poses");
        const app::PlatformCommissioning c =
            app::commissionPlatform(config, settings, scenario, options);
        Json json = {{"config", config.sourcePath},
                     {"seed", args->seed},
                     {"platform_calibration", platformCalibrationJson(c.report)},
                     {"out", nullptr}};
        if (!c.report.ok) {
            printJson(json);
            throw RefusedError("platform calibration failed: " + c.report.reason);
        }
        std::ifstream source(config.sourcePath);
        std::stringstream text;
        text << source.rdbuf();
        if (!source) throw UsageError("cannot read " + config.sourcePath);
        char comment[200];
        std::snprintf(comment, sizeof comment,
                      "%s seed %llu, %d poses: residual %.1f um RMS (layout %.1f um), %.1f um "
                      "on %d held-out poses",
                      kCommentStart, static_cast<unsigned long long>(args->seed),
                      c.report.fit.poses, 1e6 * c.report.fit.residualRmsAfterM,
                      1e6 * c.report.fit.residualRmsBeforeM, 1e6 * c.report.fit.validationRmsM,
                      c.report.fit.validationPoses);
        const std::string written = withCalibration(text.str(), c.calibrated.stewart, comment);
        // Loaded back as the loader will read it: the corrections must come back exactly.
        const Config back = loadConfigFromString(written, args->out);
        for (int i = 0; i < kLegCount; ++i) {
            if (back.stewart.baseJointCorrectionM[i] !=
                    c.calibrated.stewart.baseJointCorrectionM[i] ||
                back.stewart.platformJointCorrectionM[i] !=
                    c.calibrated.stewart.platformJointCorrectionM[i])
                throw RefusedError("the written configuration does not read back the corrections");
        }
        records::writeFileAtomically(args->out, written);
        json["out"] = args->out;
        printJson(json);
    });
}

}  // namespace
M3_COMMAND(addCalibratePlatformCommand)
}  // namespace m3::cli
