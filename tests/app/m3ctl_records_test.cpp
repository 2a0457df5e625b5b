// m3ctl simulate's record as issue 8 wants it, on the real executable (fork/exec): a new run
// never destroys an earlier record, two runs never share a directory, planted links are not
// followed, SIGINT/SIGTERM close the record with the stop's reason, SIGKILL loses a fraction
// of a second and never the database's integrity, and a record rate bounds the size.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/records/RunReader.hpp"
#include "core/records/Sqlite.hpp"
#include "tests/app/M3ctlProcess.hpp"
#include "tests/core/ScratchFiles.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new m3::test::ScratchFiles("m3ctl-records"));
using m3::test::Exit;
using m3::test::M3ctl;
using m3::test::ScratchFiles;

double unixNowS() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

// ---------------------------------------------------------------------------------------------
Exit m3ctl(const std::vector<std::string>& args) {
    return M3ctl(args).wait();
}

/// A short headless station-keeping run into `dir` (about half a second of wall time).
std::vector<std::string> hold(const fs::path& dir, double holdS = 2.0) {
    return {"simulate", "--scenario", "hold", "--hold-duration", std::to_string(holdS),
            "--out",    dir.string()};
}

std::vector<std::string> plus(std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

bool waitFor(const std::function<bool()>& condition, double timeoutS = 60.0) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeoutS);
    while (!condition()) {
        if (Clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
}

/// The folder a running (or killed) run writes in; empty if none.
fs::path unfinishedFolder(const fs::path& dir) {
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
        if (e.path().filename().string().rfind("unfinished-run-", 0) == 0) return e.path();
    return {};
}

/// Waits until the run's record exists (the session is built, the run is about to start).
fs::path waitForRecord(const fs::path& dir) {
    fs::path record;
    waitFor([&] {
        const fs::path folder = unfinishedFolder(dir);
        record = folder.empty() ? fs::path() : folder / "run.sqlite";
        return !folder.empty() && fs::exists(record);
    });
    return record;
}

/// Every entry of `dir` but the lock, with a regular file's bytes ("<link>", "<dir>" else).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name == ".m3-run.lock") continue;
        files[name] = e.is_symlink()     ? "<link>"
                      : e.is_directory() ? "<dir>"
                                         : m3::test::fileContents(e.path());
    }
    return files;
}

std::string integrity(const fs::path& database) {
    m3::records::sqlite::Database db(database.string(), SQLITE_OPEN_READONLY);
    return db.queryText("PRAGMA integrity_check");
}

/// A whole, closed record in `dir`: integrity, one file, the totals.
void expectWholeRecord(const fs::path& dir) {
    const fs::path db = dir / "run.sqlite";
    ASSERT_TRUE(fs::is_regular_file(fs::symlink_status(db))) << db;
    EXPECT_EQ(integrity(db), "ok");
    EXPECT_FALSE(fs::exists(fs::symlink_status(dir / "run.sqlite-wal")));
    EXPECT_FALSE(fs::exists(fs::symlink_status(dir / "run.sqlite-shm")));
    EXPECT_TRUE(unfinishedFolder(dir).empty());
    const m3::records::RunReader reader(db);
    EXPECT_EQ(reader.journalMode(), "delete");
    const m3::records::RunInfo info = reader.run();
    EXPECT_TRUE(info.closed);
    EXPECT_GE(info.endUnixS, info.startUnixS);
    std::int64_t rows = 0;
    for (const std::string& t : reader.tables())
        if (t != "run") rows += reader.rowCount(t);
    EXPECT_EQ(info.rowsWritten, rows);
    EXPECT_EQ(info.rowsDropped, 0);
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "summary.json")));
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "errors.png")));
}

double randomIn(double lo, double hi) {
    static std::mt19937 random(std::random_device{}());
    return std::uniform_real_distribution<double>(lo, hi)(random);
}

void sleepS(double s) {
    std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

// ---------------------------------------------------------------------------------------------

TEST(M3ctlRecords, RerunIsRefusedAndTheEarlierRecordKeptByteForByte) {
    const fs::path dir = ScratchFiles::freshDir("rerun");
    const Exit first = m3ctl(hold(dir));
    ASSERT_EQ(first.code, 0) << first.err;
    expectWholeRecord(dir);
    const auto before = snapshot(dir);
    ASSERT_EQ(before.size(), 4u);  // run.sqlite, summary.json, two plots

    const Exit again = m3ctl(hold(dir));
    EXPECT_EQ(again.code, 4) << again.err;  // refused: README's exit codes
    EXPECT_NE(again.err.find("holds a record"), std::string::npos) << again.err;
    EXPECT_NE(again.err.find("--overwrite"), std::string::npos) << again.err;
    EXPECT_EQ(snapshot(dir), before) << "the earlier record changed";
}

TEST(M3ctlRecords, OverwriteReplacesTheWholeRecordOnlyAtTheEnd) {
    const fs::path dir = ScratchFiles::freshDir("overwrite");
    ASSERT_EQ(m3ctl(hold(dir)).code, 0);
    // As if the earlier record had been a paper-line run's: a plot this run does not make.
    std::ofstream(dir / "preadjustment.png") << "an earlier plot";
    const auto before = snapshot(dir);
    const double earlierStart = m3::records::RunReader(dir / "run.sqlite").run().startUnixS;

    // Real time, so that the run lasts: while it goes, the earlier record is untouched.
    M3ctl run(plus(hold(dir, 30.0), {"--real-time", "--overwrite"}));
    ASSERT_FALSE(waitForRecord(dir).empty());
    sleepS(0.5);
    auto during = snapshot(dir);
    during.erase(unfinishedFolder(dir).filename().string());
    EXPECT_EQ(during, before) << "the earlier record changed before the run's end";
    run.signal(SIGTERM);
    const Exit e = run.wait();
    EXPECT_EQ(e.code, 128 + SIGTERM) << e.err;
    expectWholeRecord(dir);
    EXPECT_GT(m3::records::RunReader(dir / "run.sqlite").run().startUnixS, earlierStart);
    EXPECT_FALSE(fs::exists(dir / "preadjustment.png")) << "a file of the earlier record is left";
    for (const auto& [name, bytes] : snapshot(dir))
        EXPECT_TRUE(name == "run.sqlite" || name == "summary.json" || name == "errors.png" ||
                    name == "cables_theta.png")
            << name;
}

TEST(M3ctlRecords, TwoRunsIntoOneDirectoryNeverInterleave) {
    {
        // Started together: exactly one runs.
        const fs::path dir = ScratchFiles::freshDir("race");
        M3ctl a(hold(dir, 60.0));
        M3ctl b(hold(dir, 60.0));
        const Exit ea = a.wait();
        const Exit eb = b.wait();
        EXPECT_EQ((ea.code == 0) + (eb.code == 0), 1) << ea.err << eb.err;
        EXPECT_EQ((ea.code == 4) + (eb.code == 4), 1) << ea.err << eb.err;
        expectWholeRecord(dir);
    }
    // One runs, the other comes while it does: refused, naming the first's pid.
    const fs::path dir = ScratchFiles::freshDir("overlap");
    M3ctl first(plus(hold(dir, 30.0), {"--real-time"}));
    ASSERT_FALSE(waitForRecord(dir).empty());
    const Exit second = m3ctl(hold(dir));
    EXPECT_EQ(second.code, 4) << second.err;
    EXPECT_NE(second.err.find("in use by another run (pid " + std::to_string(first.pid()) + ")"),
              std::string::npos)
        << second.err;
    EXPECT_EQ(snapshot(dir).size(), 1u);  // only the first run's folder: the second wrote nothing
    first.signal(SIGINT);
    const Exit e = first.wait();
    EXPECT_EQ(e.code, 128 + SIGINT) << e.err;
    expectWholeRecord(dir);
}

TEST(M3ctlRecords, PlantedSymlinksAreNotFollowed) {
    const fs::path dir = ScratchFiles::freshDir("planted");
    const fs::path victim = ScratchFiles::root() / "victim";
    const fs::path nowhere = ScratchFiles::root() / "nowhere";
    std::ofstream(victim) << "the victim's bytes";
    fs::create_symlink(victim, dir / "run.sqlite");
    fs::create_symlink(victim, dir / "run.sqlite-wal");
    fs::create_symlink(victim, dir / "errors.png");
    fs::create_symlink(nowhere, dir / "summary.json");

    const Exit refused = m3ctl(hold(dir));
    EXPECT_EQ(refused.code, 4) << refused.err;
    EXPECT_TRUE(fs::is_symlink(dir / "run.sqlite"));

    const Exit replaced = m3ctl(plus(hold(dir), {"--overwrite"}));
    EXPECT_EQ(replaced.code, 0) << replaced.err;
    EXPECT_EQ(m3::test::fileContents(victim), "the victim's bytes");
    EXPECT_FALSE(fs::exists(fs::symlink_status(nowhere)));
    expectWholeRecord(dir);
    EXPECT_NO_THROW(nlohmann::json::parse(m3::test::fileContents(dir / "summary.json")));

    // A link where the run lock goes.
    const fs::path locked = ScratchFiles::freshDir("planted-lock");
    fs::create_symlink(victim, locked / ".m3-run.lock");
    const Exit lock = m3ctl(plus(hold(locked), {"--overwrite"}));
    EXPECT_EQ(lock.code, 4) << lock.err;
    EXPECT_NE(lock.err.find("symbolic link"), std::string::npos) << lock.err;

    // m3ctl plant's CSV.
    const fs::path csv = ScratchFiles::freshDir("planted-csv") / "plant.csv";
    fs::create_symlink(victim, csv);
    const Exit plant = m3ctl({"plant", "--duration", "0.2", "--out", csv.string()});
    EXPECT_EQ(plant.code, 0) << plant.err;
    EXPECT_FALSE(fs::is_symlink(csv));
    EXPECT_EQ(m3::test::fileContents(csv).rfind("time_s,", 0), 0u);
    EXPECT_EQ(m3::test::fileContents(victim), "the victim's bytes");
}

TEST(M3ctlRecords, SigtermAndSigintStopTheRunAndCloseTheRecord) {
    struct Case {
        int signal;
        const char* reason;
        std::vector<std::string> extra;
        double holdS;
        double maxDelayS;
    };
    // Headless (a long hold, stopped well before its end) and in real time.
    for (const Case& c : {Case{SIGTERM, "stopped by SIGTERM", {}, 600.0, 1.0},
                          Case{SIGINT, "stopped by SIGINT", {"--real-time"}, 30.0, 2.0}}) {
        SCOPED_TRACE(c.reason);
        const fs::path dir =
            ScratchFiles::freshDir(std::string("signal-") + std::to_string(c.signal));
        M3ctl run(plus(hold(dir, c.holdS), c.extra));
        ASSERT_FALSE(waitForRecord(dir).empty());
        const double delayS = randomIn(0.0, c.maxDelayS);
        sleepS(delayS);
        run.signal(c.signal);
        const Exit e = run.wait();
        std::printf("%s %.3f s after the record was made\n", c.reason, delayS);
        EXPECT_EQ(e.code, 128 + c.signal) << e.err;
        EXPECT_NE(e.err.find(c.reason), std::string::npos) << e.err;
        const nlohmann::json summary =
            nlohmann::json::parse(m3::test::fileContents(dir / "summary.json"));
        EXPECT_EQ(e.json(), summary);
        EXPECT_FALSE(summary["completed"].get<bool>());
        EXPECT_EQ(summary["stop_reason"], c.reason);
        EXPECT_EQ(summary["final_state"], "estop");  // stopped as the operator's e-stop does
        expectWholeRecord(dir);
        const m3::records::RunReader reader(dir / "run.sqlite");
        const auto names = reader.texts("events", "name");
        const auto texts = reader.texts("events", "text");
        const auto stop = std::find(names.begin(), names.end(), "stop");
        ASSERT_NE(stop, names.end());
        EXPECT_EQ(texts[stop - names.begin()], c.reason);
        EXPECT_NE(std::find(texts.begin() + (stop - names.begin()), texts.end(),
                            "e-stop commanded by the operator"),
                  texts.end());
    }
}

TEST(M3ctlRecords, SigkillLosesAFractionOfASecondAndNeverTheIntegrity) {
    const fs::path dir = ScratchFiles::freshDir("sigkill");
    constexpr int kKills = 3;
    for (int k = 0; k < kKills; ++k) {
        std::error_code ignored;
        fs::remove_all(unfinishedFolder(dir), ignored);
        // Real time: the record's controller time runs with the wall clock from the start, so
        // that what the kill lost can be told in seconds.
        M3ctl run(plus(hold(dir, 30.0), {"--real-time"}));
        const fs::path db = waitForRecord(dir);
        ASSERT_FALSE(db.empty());
        sleepS(randomIn(0.8, 2.5));
        const double killUnixS = unixNowS();
        run.signal(SIGKILL);
        const Exit e = run.wait();
        ASSERT_EQ(e.signal, SIGKILL);

        EXPECT_EQ(integrity(db), "ok");
        const m3::records::RunReader reader(db);
        EXPECT_FALSE(reader.run().closed);
        // "paced to the wall clock from here: unix S s" at controller time T0.
        const auto names = reader.texts("events", "name");
        const auto pacedAt = std::find(names.begin(), names.end(), "real_time") - names.begin();
        ASSERT_LT(pacedAt, static_cast<long>(names.size()));
        const std::string text = reader.texts("events", "text")[pacedAt];
        const double epochUnixS = std::stod(text.substr(text.find("unix ") + 5));
        const double epochS = reader.series("events", "t_s")[pacedAt];
        const auto times = reader.series("measurements", "t_s");
        ASSERT_FALSE(times.empty());
        const double lostS = epochS + (killUnixS - epochUnixS) - times.back();
        std::printf("kill %d: the last row is %.3f s before the kill\n", k + 1, lostS);
        EXPECT_GT(lostS, -0.02);
        EXPECT_LT(lostS, 0.3);  // commits every 0.15 s
    }
    // The killed run's record stays where it was: refused as an earlier record, or replaced.
    const Exit refused = m3ctl(hold(dir));
    EXPECT_EQ(refused.code, 4) << refused.err;
    EXPECT_NE(refused.err.find("unfinished-run-"), std::string::npos) << refused.err;
    ASSERT_EQ(m3ctl(plus(hold(dir), {"--overwrite"})).code, 0);
    expectWholeRecord(dir);
}

TEST(M3ctlRecords, RecordRateDecimatesTheFullRateTablesOnly) {
    const fs::path full = ScratchFiles::freshDir("rate-full");
    const fs::path decimated = ScratchFiles::freshDir("rate-10");
    const Exit a = m3ctl(hold(full, 5.0));
    const Exit b = m3ctl(plus(hold(decimated, 5.0), {"--record-rate", "10"}));
    ASSERT_EQ(a.code, 0) << a.err;
    ASSERT_EQ(b.code, 0) << b.err;
    expectWholeRecord(decimated);
    // Every cycle: the control rate, the tracker's 330 Hz rounded to the plant's step (today
    // 1 / 3 ms = 333.3 Hz).
    EXPECT_TRUE(a.json()["record_every_cycle"].get<bool>());
    EXPECT_NEAR(a.json()["record_rate_hz"].get<double>(), 330.0, 4.0);
    EXPECT_FALSE(b.json()["record_every_cycle"].get<bool>());
    EXPECT_EQ(b.json()["record_rate_hz"], 10.0);
    const m3::records::RunReader f(full / "run.sqlite");
    const m3::records::RunReader d(decimated / "run.sqlite");
    EXPECT_NE(d.run().notes.find("10 Hz"), std::string::npos) << d.run().notes;
    const auto times = d.series("measurements", "t_s");
    const auto fullTimes = f.series("measurements", "t_s");
    ASSERT_GT(times.size(), 100u);
    EXPECT_NEAR(static_cast<double>(times.size()), 10.0 * (fullTimes.back() - fullTimes.front()),
                2.0);
    // On a 0.1 s grid, each row the first cycle at or after its point (cycles of 3 ms).
    for (std::size_t k = 1; k < times.size(); ++k)
        ASSERT_NEAR(times[k] - times[k - 1], 0.1, 0.0035) << k;
    EXPECT_NEAR((times.back() - times.front()) / static_cast<double>(times.size() - 1), 0.1, 0.001);
    EXPECT_EQ(d.series("errors", "t_s"), times);
    EXPECT_LE(d.rowCount("commands"), f.rowCount("commands") / 20);
    // Plans and events in full.
    EXPECT_EQ(d.rowCount("planner"), f.rowCount("planner"));
    EXPECT_EQ(d.texts("events", "text"), f.texts("events", "text"));
    EXPECT_LT(b.json()["record_bytes"].get<double>(), a.json()["record_bytes"].get<double>() / 8);
}

}  // namespace
