// m3ctl montecarlo: one scenario over many plants (seeds S..S+N-1), J at a time, each run a
// separate `m3ctl simulate` process (a crash or a hang of one run is that run's, reported as
// such, never dropped). Each run keeps its outputs in DIR/runs/seed-K/ (its summary.json,
// its record at --record-rate), its stdout and stderr in DIR/logs/; DIR/montecarlo.json gives
// the distribution of every numeric summary figure (MonteCarloStats) and montecarlo.png the
// main error figures over the seeds. SIGINT and SIGTERM stop the running children (each closes
// its record and writes its summary) and write what finished.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "app/m3ctl/Command.hpp"
#include "app/m3ctl/MonteCarloStats.hpp"
#include "app/m3ctl/RunOutputs.hpp"
#include "app/plots/PngPlot.hpp"
#include "core/config/NumberText.hpp"
#include "core/records/OutputFiles.hpp"

namespace m3::cli {
namespace {

namespace fs = std::filesystem;

struct MonteCarloArgs {
    std::string scenario;
    double runs = 0.0;
    double jobs = 1.0;
    std::uint64_t firstSeed = 1;
    std::string outDir;
    bool overwrite = false;
    // Passed through to simulate.
    double windMPerS = 0.0;
    bool noPreadjust = false;
    bool outerLoop = false;
    bool calibratePlatform = false;
    double holdS = 120.0;
    double rampS = ViaPointConfig{}.rampS;
    std::string plannerDelay;
    double recordRateHz = 10.0;
};

struct RunSlot {
    std::uint64_t seed = 0;
    pid_t pid = -1;
    std::string status = "not run";  ///< completed, failed, crashed, stopped, not run
    int exitCode = -1;
    int signal = 0;
    std::string reason;
    bool haveSummary = false;
    Json summary;
};

std::string lastLine(const fs::path& file) {
    std::ifstream in(file);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    return last;
}

/// This program, which must be m3ctl: the runs are its `simulate`.
std::string selfExecutable() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec || self.filename() != "m3ctl")
        throw RefusedError("montecarlo runs `m3ctl simulate` as child processes: this program (" +
                           self.string() + ") is not m3ctl");
    return self.string();
}

pid_t spawn(const std::string& exe, const std::vector<std::string>& args, const fs::path& out,
            const fs::path& err) {
    std::vector<std::string> argv{exe};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (std::string& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (o >= 0) ::dup2(o, 1);
        if (e >= 0) ::dup2(e, 2);
        ::execv(exe.c_str(), cargv.data());
        ::_exit(127);
    }
    return pid;
}

void finish(RunSlot& run, int status, bool stopAsked, const fs::path& runDir,
            const fs::path& errLog) {
    run.pid = -1;
    if (WIFEXITED(status)) run.exitCode = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
    std::error_code ec;
    if (fs::exists(runDir / "summary.json", ec)) {
        try {
            std::ifstream in(runDir / "summary.json");
            run.summary = Json::parse(in);
            run.haveSummary = true;
        } catch (const std::exception& e) {
            run.reason = std::string("summary.json unreadable: ") + e.what();
        }
    }
    if (run.signal != 0) {
        run.status = "crashed";
        run.reason = "ended by signal " + std::to_string(run.signal);
    } else if (run.exitCode == 0) {
        run.status = "completed";
    } else if (run.exitCode > 128 && stopAsked) {
        run.status = "stopped";
        run.reason = lastLine(errLog);
    } else if (run.exitCode == 4 && run.haveSummary) {
        run.status = "failed";
        run.reason = lastLine(errLog);
    } else {
        run.status = "crashed";
        run.reason = "exit code " + std::to_string(run.exitCode) + ": " + lastLine(errLog);
    }
}

std::optional<double> figureAt(const Json& summary, const std::string& key) {
    const Json* node = &summary;
    std::size_t from = 0;
    while (from <= key.size()) {
        const std::size_t dot = key.find('.', from);
        const std::string part = key.substr(from, dot == std::string::npos ? dot : dot - from);
        if (!node->is_object() || !node->contains(part)) return std::nullopt;
        node = &(*node)[part];
        if (dot == std::string::npos) break;
        from = dot + 1;
    }
    if (!node->is_number()) return std::nullopt;
    return node->get<double>();
}

void writeMonteCarloPlot(const fs::path& file, const std::vector<RunSlot>& runs) {
    const struct {
        const char* title;
        const char* figure;
    } charts[] = {{"Feed error peak, true (mm)", "feed_error_mm"},
                  {"Feed error peak, the paper's measure (mm)", "feed_error_paper_mm"},
                  {"Cabin error peak (mm)", "cabin_error_mm"}};
    std::vector<plots::Chart> out;
    for (const auto& c : charts) {
        plots::Chart chart{c.title, "plant seed", "peak (mm)", {}};
        for (const char* axis : {"x", "y", "z"}) {
            plots::Series s{std::string(axis), {}, {}};
            for (const RunSlot& r : runs) {
                if (!r.haveSummary) continue;
                const auto v = figureAt(r.summary, std::string(c.figure) + "." + axis + ".peak");
                if (!v) continue;
                s.x.push_back(static_cast<double>(r.seed));
                s.y.push_back(*v);
            }
            chart.series.push_back(std::move(s));
        }
        out.push_back(std::move(chart));
    }
    std::string error;
    if (!plots::writePng(file.string(), out, error)) throw RefusedError(error);
}

void addMonteCarloCommand(CLI::App& app, Context& context) {
    auto args = std::make_shared<MonteCarloArgs>();
    CLI::App* cmd =
        app.add_subcommand("montecarlo",
                           "run a scenario over many plants (seeds) in parallel processes and give "
                           "the distribution of its summary figures (montecarlo.json, a plot)");
    cmd->add_option("--scenario", args->scenario, "paper-arc, paper-line or hold")
        ->required()
        ->check(CLI::IsMember({"paper-arc", "paper-line", "hold"}));
    cmd->add_option("--runs", args->runs, "N: how many plants (seeds S ... S+N-1), 1 ... 10000")
        ->required()
        ->check(finiteIn(closedRange(1.0, 10000.0)));
    cmd->add_option("--jobs", args->jobs, "J: runs at a time (separate processes), 1 ... 64")
        ->check(finiteIn(closedRange(1.0, 64.0)))
        ->capture_default_str();
    cmd->add_option("--first-seed", args->firstSeed, "S: the first plant's seed")
        ->transform(seedNumber())
        ->capture_default_str();
    cmd->add_option("--out", args->outDir,
                    "output directory: montecarlo.json, montecarlo.png, runs/seed-K/, logs/")
        ->required();
    cmd->add_flag("--overwrite", args->overwrite, "replace the outputs --out holds");
    CLI::Option* wind = cmd->add_option("--wind", args->windMPerS, "mean wind speed (m/s)")
                            ->check(finiteIn(closedRange(0.0, 30.0)));
    cmd->add_flag("--no-preadjust", args->noPreadjust, "start tracking without the preadjustment");
    cmd->add_flag("--outer-loop", args->outerLoop, "beyond the paper: see simulate");
    cmd->add_flag("--calibrate-platform", args->calibratePlatform,
                  "calibrate each seed's platform before its run: see simulate");
    CLI::Option* hold =
        cmd->add_option("--hold-duration", args->holdS, "hold scenario: how long (s)")
            ->check(finiteIn(closedRange(1.0, 86400.0)));
    CLI::Option* ramp = cmd->add_option("--ramp", args->rampS, "smooth start and stop (s)")
                            ->check(finiteIn(closedRange(0.0, 60.0)));
    cmd->add_option("--planner-delay", args->plannerDelay, "MIN_S,MAX_S: see simulate")
        ->check(
            numberList(std::vector<NumberRange>(2, closedRange(0.0, 60.0)), {"MIN_S", "MAX_S"}));
    cmd->add_option("--record-rate", args->recordRateHz,
                    "HZ: each run's record at this rate (the summaries take every cycle)")
        ->check(finiteIn(closedRange(0.01, 100000.0)))
        ->capture_default_str();
    cmd->callback([args, wind, hold, ramp, &context] {
        const int runs = wholeNumber(args->runs, "--runs");
        const int jobs = wholeNumber(args->jobs, "--jobs");
        // The runs' options, checked as simulate checks them (a bad one fails here, once).
        std::vector<std::string> common;
        if (context.configPath != M3_DEFAULT_CONFIG) common = {"--config", context.configPath};
        (void)context.config();  // refuses a bad configuration before any run
        common.insert(common.end(), {"simulate", "--scenario", args->scenario, "--record-rate",
                                     formatNumber(args->recordRateHz)});
        if (wind->count() > 0)
            common.insert(common.end(), {"--wind", formatNumber(args->windMPerS)});
        if (args->noPreadjust) common.push_back("--no-preadjust");
        if (args->outerLoop) common.push_back("--outer-loop");
        if (args->calibratePlatform) common.push_back("--calibrate-platform");
        if (hold->count() > 0)
            common.insert(common.end(), {"--hold-duration", formatNumber(args->holdS)});
        if (ramp->count() > 0) common.insert(common.end(), {"--ramp", formatNumber(args->rampS)});
        if (!args->plannerDelay.empty())
            common.insert(common.end(), {"--planner-delay", args->plannerDelay});
        if (args->overwrite) common.push_back("--overwrite");
        const std::string exe = selfExecutable();

        const fs::path dir(args->outDir);
        std::error_code ec;
        fs::create_directories(dir / "runs", ec);
        if (!ec) fs::create_directories(dir / "logs", ec);
        if (ec) throw UsageError("--out: cannot create " + args->outDir + ": " + ec.message());
        {
            const fs::path probe = dir / ".montecarlo-probe";
            std::ofstream test(probe);
            if (!test) throw UsageError("--out: cannot write in " + args->outDir);
            test.close();
            fs::remove(probe, ec);
        }
        if (fs::exists(dir / "montecarlo.json") && !args->overwrite)
            throw RefusedError("--out: " + args->outDir +
                               " holds a Monte Carlo (montecarlo.json; --overwrite replaces it)");

        const StopOnSignals stopOnSignals;
        std::vector<RunSlot> slots(static_cast<std::size_t>(runs));
        for (int k = 0; k < runs; ++k)
            slots[k].seed = args->firstSeed + static_cast<std::uint64_t>(k);
        const auto runDir = [&](const RunSlot& r) {
            return dir / "runs" / ("seed-" + std::to_string(r.seed));
        };
        const auto logOf = [&](const RunSlot& r, const char* ext) {
            return dir / "logs" / ("seed-" + std::to_string(r.seed) + ext);
        };
        std::map<pid_t, std::size_t> running;
        std::size_t next = 0;
        bool stopAsked = false;
        while (true) {
            if (!stopAsked && stopSignal().load() != 0) {
                stopAsked = true;
                for (const auto& [pid, k] : running) ::kill(pid, SIGTERM);
            }
            while (!stopAsked && next < slots.size() && static_cast<int>(running.size()) < jobs) {
                RunSlot& r = slots[next];
                std::vector<std::string> a = common;
                a.insert(a.end(), {"--seed", std::to_string(r.seed), "--out", runDir(r).string()});
                r.pid = spawn(exe, a, logOf(r, ".out.json"), logOf(r, ".err.txt"));
                if (r.pid < 0) {
                    r.status = "crashed";
                    r.reason = std::string("could not start: ") + std::strerror(errno);
                } else {
                    r.status = "running";
                    running[r.pid] = next;
                }
                ++next;
            }
            if (running.empty()) break;
            int status = 0;
            const pid_t done = ::waitpid(-1, &status, WNOHANG);
            if (done > 0 && running.count(done) != 0) {
                RunSlot& r = slots[running[done]];
                running.erase(done);
                finish(r, status, stopAsked, runDir(r), logOf(r, ".err.txt"));
                std::fprintf(stderr, "montecarlo: seed %llu %s%s%s\n",
                             static_cast<unsigned long long>(r.seed), r.status.c_str(),
                             r.reason.empty() ? "" : ": ", r.reason.c_str());
            } else if (done <= 0) {
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
            }
        }

        std::vector<Json> summaries;
        Json runList = Json::array();
        std::map<std::string, int> counts = {
            {"completed", 0}, {"failed", 0}, {"crashed", 0}, {"stopped", 0}, {"not run", 0}};
        for (const RunSlot& r : slots) {
            ++counts[r.status];
            if (r.haveSummary) summaries.push_back(r.summary);
            runList.push_back(
                {{"seed", r.seed},
                 {"status", r.status},
                 {"exit_code", r.exitCode >= 0 ? Json(r.exitCode) : Json(nullptr)},
                 {"signal", r.signal != 0 ? Json(r.signal) : Json(nullptr)},
                 {"reason", r.reason.empty() ? Json(nullptr) : Json(r.reason)},
                 {"summary", r.haveSummary
                                 ? Json("runs/seed-" + std::to_string(r.seed) + "/summary.json")
                                 : Json(nullptr)}});
        }
        Json json = {{"scenario", args->scenario},
                     {"runs", runs},
                     {"jobs", jobs},
                     {"first_seed", args->firstSeed},
                     {"simulate_arguments", common},
                     {"stopped", stopAsked},
                     {"counts", counts},
                     {"summaries", summaries.size()},
                     {"definitions", monteCarloDefinitions()},
                     {"figures", figureDistribution(summaries)},
                     {"plot", "montecarlo.png"},
                     {"run_list", runList}};
        requireFiniteResult(json);
        writeMonteCarloPlot(dir / "montecarlo.png", slots);
        records::writeFileAtomically(dir / "montecarlo.json", json.dump(2) + '\n');
        printJson(json);
        if (stopAsked)
            throw StoppedError(stopSignal().load(),
                               "montecarlo stopped: " + std::to_string(counts["completed"]) +
                                   " of " + std::to_string(runs) + " runs completed, written to " +
                                   args->outDir);
        if (counts["completed"] != runs)
            throw RefusedError(std::to_string(runs - counts["completed"]) + " of " +
                               std::to_string(runs) + " runs did not complete (see run_list)");
    });
}

}  // namespace
M3_COMMAND(addMonteCarloCommand)
}  // namespace m3::cli
