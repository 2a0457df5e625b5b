// m3ctl simulate: a scenario of issue 4 run headless on the simulated world — the paper's arc
// and line, or station keeping — with its summary, its SQLite record and plots in the manner
// of the paper's Figs. 6-8.
//
// The outputs (issue 8): the run holds its --out directory's lock from start to end, refuses
// a directory that holds a record unless --overwrite, writes everything in a private folder
// there and moves it into place at the end (records::RecordDirectory); SIGINT and SIGTERM
// stop the machine, close the record and write the summary before the tool exits 128 + N.
#include <signal.h>

#include <atomic>
#include <filesystem>

#include "app/m3ctl/Command.hpp"
#include "app/plots/PngPlot.hpp"
#include "app/session/SimSession.hpp"
#include "core/config/NumberText.hpp"
#include "core/records/OutputFiles.hpp"
#include "drivers/sim/SimSettingsLoader.hpp"

namespace m3::cli {
namespace {

// What a record directory holds, in the order it is moved into place: summary.json last, as
// the sign that the record is whole.
const std::vector<std::string> kRecordNames = {
    "run.sqlite",       "run.sqlite-wal", "run.sqlite-shm",    "run.sqlite-journal",
    "cables_theta.png", "errors.png",     "preadjustment.png", "summary.json"};

// The handler only stores the signal's number; SimSession::run() looks at it each cycle.
std::atomic<int> gStopSignal{0};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only touch this");

void onStopSignal(int signal) {
    gStopSignal.store(signal, std::memory_order_relaxed);
}

/// SIGINT and SIGTERM set gStopSignal while the run goes; the earlier handlers come back after.
class StopOnSignals {
  public:
    StopOnSignals() {
        struct sigaction action {};
        action.sa_handler = onStopSignal;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART;
        for (int k = 0; k < 2; ++k) ::sigaction(kSignals[k], &action, &previous_[k]);
    }
    ~StopOnSignals() {
        for (int k = 0; k < 2; ++k) ::sigaction(kSignals[k], &previous_[k], nullptr);
    }
    StopOnSignals(const StopOnSignals&) = delete;
    StopOnSignals& operator=(const StopOnSignals&) = delete;

  private:
    static constexpr int kSignals[2] = {SIGINT, SIGTERM};
    struct sigaction previous_[2]{};
};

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
};

Json axes(const std::array<app::AxisStats, 3>& a) {
    Json j;
    const char* names[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) j[names[k]] = {{"rms", a[k].rms}, {"peak", a[k].peak}};
    return j;
}

Json summaryJson(const app::RunSummary& r) {
    return {
        {"scenario", r.scenario},
        {"completed", r.completed},
        {"stop_reason", r.stopReason.empty() ? Json(nullptr) : Json(r.stopReason)},
        {"outer_loop", r.outerLoop},
        {"ramp_s", r.rampS},
        {"final_state", r.finalState},
        {"cabin_error_mm", axes(r.cabinErrorMm)},
        {"feed_error_mm", axes(r.feedErrorMm)},
        {"feed_orientation_error_arcmin",
         {{"rms", r.feedOrientationErrorArcmin.rms}, {"peak", r.feedOrientationErrorArcmin.peak}}},
        {"cabin_error_reduction_percent", r.cabinReductionPercent},
        {"waits", {{"count", r.waitCount}, {"total_s", r.waitTotalS}}},
        {"planner_ms",
         {{"median", r.plannerMsMedian}, {"p99", r.plannerMsP99}, {"max", r.plannerMsMax}}},
        {"loop_us", {{"median", r.loopUsMedian}, {"p99", r.loopUsP99}, {"max", r.loopUsMax}}},
        {"max_feed_step_mm", r.maxFeedStepMm},
        {"cabin_peak_to_peak_first_20s_mm", r.cabinPeakToPeakFirst20sMm},
        {"feed_peak_initial_mm", r.feedPeakInitialMm},
        {"feed_peak_steady_mm", r.feedPeakSteadyMm},
        {"tracker_deviation_max_mm", r.trackerDeviationMaxMm},
        {"tracker_deviation_change_max_mm", r.trackerDeviationChangeMaxMm},
        {"preadjust_from", poseToJsonDeg(r.preadjustFrom)},
        {"preadjust_to", poseToJsonDeg(r.preadjustTo)},
        {"alarms", r.alarms},
        {"loop_timing",
         {{"cycles", r.loopTiming.cycles},
          {"period_ms_median", r.loopTiming.periodMsMedian},
          {"jitter_ms_p99", r.loopTiming.jitterMsP99},
          {"jitter_ms_max", r.loopTiming.jitterMsMax},
          {"overruns", r.loopTiming.overruns}}},
        {"sim_time_s", r.simTimeS},
        {"wall_s", r.wallS}};
}

plots::Series seriesOf(const std::string& name, const std::vector<double>& t,
                       const std::vector<double>& y) {
    return {name, t, y};
}

std::vector<double> column(const std::vector<std::array<double, 3>>& v, int k) {
    std::vector<double> out;
    out.reserve(v.size());
    for (const auto& a : v) out.push_back(a[k]);
    return out;
}

/// Figs. 6-7 of `r`; Fig. 8 when both preadjustment variants were run.
void writePlots(const std::filesystem::path& dir, const app::RunSummary& r,
                const app::RunSummary* with, const app::RunSummary* without) {
    const auto& s = r.series;
    std::string error;
    // Fig. 6: cable lengths and theta.
    plots::Chart lengths{"Unstretched cable lengths", "time (s)", "L0 (m)", {}};
    for (int i = 0; i < kCableCount; ++i) {
        std::vector<double> y;
        for (const auto& l : s.unstretchedLengthsM) y.push_back(l[i]);
        lengths.series.push_back(seriesOf("cable " + std::to_string(i + 1), s.timeS, y));
    }
    plots::Chart theta{"Cabin rotation theta (eq. 2)",
                       "time (s)",
                       "theta (deg)",
                       {seriesOf("theta", s.timeS, s.thetaDeg)}};
    if (!plots::writePng((dir / "cables_theta.png").string(), {lengths, theta}, error))
        throw RefusedError(error);
    // Fig. 7: cabin against feed error per axis.
    std::vector<plots::Chart> errors;
    const char* names[] = {"X", "Y", "Z"};
    for (int k = 0; k < 3; ++k)
        errors.push_back({std::string("Position error in ") + names[k],
                          "time (s)",
                          "error (mm)",
                          {seriesOf("cabin", s.timeS, column(s.cabinErrorMm, k)),
                           seriesOf("feed", s.timeS, column(s.feedErrorMm, k))}});
    if (!plots::writePng((dir / "errors.png").string(), errors, error)) throw RefusedError(error);
    // Fig. 8: with and without preadjustment.
    if (with != nullptr && without != nullptr) {
        std::vector<plots::Chart> compare;
        for (int k = 0; k < 2; ++k)
            compare.push_back(
                {std::string("Errors with and without preadjustment, ") + names[k],
                 "time since start (s)",
                 "error (mm)",
                 {seriesOf("cabin, with", with->series.timeS, column(with->series.cabinErrorMm, k)),
                  seriesOf("feed, with", with->series.timeS, column(with->series.feedErrorMm, k)),
                  seriesOf("cabin, without", without->series.timeS,
                           column(without->series.cabinErrorMm, k)),
                  seriesOf("feed, without", without->series.timeS,
                           column(without->series.feedErrorMm, k))}});
        if (!plots::writePng((dir / "preadjustment.png").string(), compare, error))
            throw RefusedError(error);
    }
}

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
        gStopSignal.store(0, std::memory_order_relaxed);
        const StopOnSignals stopOnSignals;
        const Config& config = context.config();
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
        const std::filesystem::path dir(args->outDir);
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec) throw UsageError("--out: cannot create " + args->outDir + ": " + ec.message());
        std::unique_ptr<records::RecordDirectory> out;
        try {
            out = std::make_unique<records::RecordDirectory>(dir, kRecordNames, args->overwrite);
        } catch (const records::OutputRefused& e) {
            if (e.why == records::OutputRefused::Why::HoldsRecord)
                throw RefusedError(std::string("--out: ") + e.what() +
                                   " (--overwrite replaces it)");
            throw RefusedError(std::string("--out: ") + e.what());
        }
        options.recordPath = out->staged("run.sqlite").string();
        options.stopSignal = &gStopSignal;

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
        json["record_rate_hz"] =
            options.recordRateHz > 0.0 ? Json(options.recordRateHz) : Json(nullptr);
        json["record_bytes"] = std::filesystem::file_size(out->staged("run.sqlite"));
        if (other) json["other_preadjust_variant"] = summaryJson(*other);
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
            throw StoppedError(gStopSignal.load(), signalled->stopReason +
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
