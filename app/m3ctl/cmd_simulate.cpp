// m3ctl simulate: a scenario of issue 4 run headless on the simulated world — the paper's arc
// and line, or station keeping — with its summary, its SQLite record and plots in the manner
// of the paper's Figs. 6-8.
//
// The outputs (issue 8): the run holds its --out directory's lock from start to end, refuses
// a directory that holds a record unless --overwrite, writes everything in a private folder
// there and moves it into place at the end (records::RecordDirectory); SIGINT and SIGTERM
// stop the machine, close the record and write the summary before the tool exits 128 + N.
#include <filesystem>
#include <optional>

#include "app/m3ctl/Command.hpp"
#include "app/m3ctl/RunOutputs.hpp"
#include "app/session/PlatformCommissioning.hpp"
#include "app/session/SimSession.hpp"
#include "core/config/NumberText.hpp"
#include "core/records/OutputFiles.hpp"
#include "drivers/sim/SimSettingsLoader.hpp"

namespace m3::cli {
namespace {

struct SimulateArgs {
    std::string scenario;
    double windMPerS = 0.0;
    std::uint64_t seed = 1;
    bool noPreadjust = false;
    bool realTime = false;
    bool outerLoop = false;
    double holdS = 120.0;
    double rampS = ViaPointConfig{}.rampS;
    std::string plannerDelay;
    std::string outDir;
    bool overwrite = false;
    double recordRateHz = 0.0;
    bool calibratePlatform = false;
};

const std::vector<NumberRange> kDelayRanges(2, closedRange(0.0, 60.0));

void addSimulateCommand(CLI::App& app, Context& context) {
    auto args = std::make_shared<SimulateArgs>();
    CLI::App* cmd = app.add_subcommand(
        "simulate", "run a scenario headless on the simulated world (summary, record, plots)");
    cmd->add_option("--scenario", args->scenario, "paper-arc, paper-line or hold")
        ->required()
        ->check(CLI::IsMember({"paper-arc", "paper-line", "hold"}));
    CLI::Option* wind = cmd->add_option("--wind", args->windMPerS, "mean wind speed (m/s)")
                            ->check(finiteIn(closedRange(0.0, 30.0)));
    cmd->add_option("--seed", args->seed, "seed of the plant's differences and noise")
        ->transform(seedNumber())
        ->capture_default_str();
    cmd->add_flag("--no-preadjust", args->noPreadjust, "start tracking without the preadjustment");
    cmd->add_option("--planner-delay", args->plannerDelay,
                    "MIN_S,MAX_S: delay each coarse step's planning at random, "
                    "0 <= MIN <= MAX <= 60 s")
        ->check(numberList(kDelayRanges, {"MIN_S", "MAX_S"}));
    cmd->add_option("--out", args->outDir,
                    "output directory (run.sqlite, summary.json, plots); one run at a time, and "
                    "one that holds a record is refused")
        ->required();
    cmd->add_flag("--overwrite", args->overwrite,
                  "replace the record --out holds (moved aside, removed once the new one is in)");
    CLI::Option* recordRate =
        cmd->add_option("--record-rate", args->recordRateHz,
                        "HZ: record measurements, errors and leg setpoints at this rate "
                        "(default: every cycle); winch orders, plans and events stay in full")
            ->check(finiteIn(closedRange(0.01, 100000.0)));
    cmd->add_flag("--outer-loop", args->outerLoop,
                  "beyond the paper: correct the cable lengths from the tracker (off: open loop)");
    cmd->add_flag("--calibrate-platform", args->calibratePlatform,
                  "commission first: calibrate the platform's joints on this seed's machine (m3ctl "
                  "calibrate-platform) and run with the corrections");
    cmd->add_flag("--real-time", args->realTime,
                  "pace the world to the wall clock from the start; measure the loop's timing");
    cmd->add_option("--ramp", args->rampS,
                    "smooth start and stop: seconds over which the feed reaches its speed "
                    "(0: the paper's start at full speed)")
        ->check(finiteIn(closedRange(0.0, 60.0)))
        ->capture_default_str();
    cmd->add_option("--hold-duration", args->holdS, "hold scenario: how long to keep station (s)")
        ->check(finiteIn(closedRange(1.0, 86400.0)))
        ->capture_default_str();
    cmd->callback([args, wind, recordRate, &context] {
        // From here on SIGINT and SIGTERM only ask the run to stop (the run looks at the flag
        // from its start), so that its record is closed and its outputs written.
        const StopOnSignals stopOnSignals;
        Config config = context.config();
        const sim::SimSettings settings = sim::loadSimSettings(config.sourcePath);
        app::ScenarioOptions options;
        app::parseScenario(args->scenario, options.scenario);
        if (wind->count() > 0) {
            options.hasWind = true;
            options.windMPerS = args->windMPerS;
        }
        options.seed = args->seed;
        options.preadjust = !args->noPreadjust;
        options.realTime = args->realTime;
        options.outerLoop = args->outerLoop;
        options.holdDurationS = args->holdS;
        options.rampS = args->rampS;
        if (!args->plannerDelay.empty()) {
            const std::vector<double> d =
                parseNumberList(args->plannerDelay, 2, "--planner-delay", kDelayRanges);
            if (d[1] < d[0])
                throw UsageError("--planner-delay: MAX " + formatNumber(d[1]) + " is below MIN " +
                                 formatNumber(d[0]) + " (allowed: 0 <= MIN <= MAX <= 60 s)");
            options.plannerDelayMinS = d[0];
            options.plannerDelayMaxS = d[1];
        }
        if (recordRate->count() > 0)
            options.recordRateHz = requireFinite(args->recordRateHz, "--record-rate");
        const std::unique_ptr<records::RecordDirectory> out =
            openRecordDirectory(args->outDir, args->overwrite);
        options.recordPath = out->staged("run.sqlite").string();
        options.stopSignal = &stopSignal();

        std::optional<PlatformCalibrationReport> calibration;
        if (args->calibratePlatform) {
            const app::PlatformCommissioning commissioning =
                app::commissionPlatform(config, settings, options, PlatformCalibrationOptions{});
            calibration = commissioning.report;
            if (!commissioning.report.ok) {
                printJson({{"platform_calibration", platformCalibrationJson(*calibration)}});
                throw RefusedError("platform calibration failed: " + commissioning.report.reason);
            }
            config = commissioning.calibrated;
        }

        app::RunSummary summary;
        {
            app::SimSession session(config, settings, options);
            summary = session.run();
        }  // closes the record: end time, totals, the WAL folded in
        std::unique_ptr<app::RunSummary> other;
        if (options.scenario == app::Scenario::PaperLine && summary.stopSignal == 0) {
            // Fig. 8 compares the line with and without the preadjustment: run the other one.
            app::ScenarioOptions otherOptions = options;
            otherOptions.preadjust = !options.preadjust;
            otherOptions.recordPath.clear();
            app::SimSession otherSession(config, settings, otherOptions);
            other = std::make_unique<app::RunSummary>(otherSession.run());
        }
        Json json = summaryJson(summary);
        // The rate the record's full-rate streams were kept at: every cycle unless asked.
        json["record_rate_hz"] =
            options.recordRateHz > 0.0 ? options.recordRateHz : summary.sampleRateHz;
        json["record_every_cycle"] = !(options.recordRateHz > 0.0);
        json["record_bytes"] = std::filesystem::file_size(out->staged("run.sqlite"));
        if (other) json["other_preadjust_variant"] = summaryJson(*other);
        json["platform_calibration"] =
            calibration ? platformCalibrationJson(*calibration) : Json(nullptr);
        requireFiniteResult(json);  // before anything is written
        const app::RunSummary* with = options.preadjust ? &summary : other.get();
        const app::RunSummary* without = options.preadjust ? other.get() : &summary;
        writePlots(out->stagingDir(), summary, with, without);
        records::writeFileAtomically(out->staged("summary.json"), json.dump(2) + '\n');
        out->publish();
        printJson(json);
        const app::RunSummary* signalled =
            summary.stopSignal != 0 ? &summary
                                    : (other && other->stopSignal != 0 ? other.get() : nullptr);
        if (signalled != nullptr)
            throw StoppedError(stopSignal().load(), signalled->stopReason +
                                                        ": the machine e-stopped, the record "
                                                        "closed in " +
                                                        args->outDir);
        if (!summary.completed)
            throw RefusedError("scenario did not complete: final state " + summary.finalState +
                               ": " + summary.stopReason);
    });
}

}  // namespace
M3_COMMAND(addSimulateCommand)
}  // namespace m3::cli
