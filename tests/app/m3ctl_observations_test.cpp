// m3ctl observe and m3ctl queue on the real executable (fork/exec): an observation's record and
// figures, the refusals and their exit codes, the queue's edits, a queue run, a run killed or
// stopped mid-observation (the queue resumes at the next entry, never mid-path), and the queue
// reordered by a second process while a run executes it.
//
// The sky: 3C 286 passes near the zenith of the configured site around 2026-12-18T00:00-03:00Z
// and is below the 40 deg zenith limit from about 03:40Z to 21:17Z that day. Headless runs go
// about 40-60 times faster than real time.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/app/M3ctlProcess.hpp"
#include "tests/core/ScratchFiles.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using Json = nlohmann::json;
using m3::test::Exit;
using m3::test::M3ctl;
using m3::test::ScratchFiles;

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new ScratchFiles("m3ctl-observations"));

constexpr const char* kSource = "3C 286";
constexpr const char* kNow = "2026-12-18T01:00:00Z";  // the source near the zenith
constexpr double kCyclesPerS = 1000.0 / 3.0;          // the 3 ms control cycle

// ---------------------------------------------------------------------------------------------
Exit m3ctl(const std::vector<std::string>& args) {
    return M3ctl(args).wait();
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

bool startsWith(const std::string& text, const std::string& prefix) {
    return text.rfind(prefix, 0) == 0;
}

bool waitFor(const std::function<bool()>& condition, double timeoutS = 60.0) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeoutS);
    while (!condition()) {
        if (Clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
}

/// The names in `dir` (none when it does not exist).
std::vector<std::string> namesIn(const fs::path& dir) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
        names.push_back(e.path().filename().string());
    return names;
}

Json readJson(const fs::path& path) {
    return Json::parse(m3::test::fileContents(path));
}

// ---------------------------------------------------------------------------------------------
// Observations and the queue.

std::vector<std::string> observe(const std::vector<std::string>& observation, const fs::path& out) {
    std::vector<std::string> args{"observe", "--source", kSource};
    args.insert(args.end(), observation.begin(), observation.end());
    args.insert(args.end(), {"--out", out.string()});
    return args;
}

std::vector<std::string> track(const std::string& start, double durationS) {
    return {"--mode", "track", "--start", start, "--duration", std::to_string(durationS)};
}

Exit queueCmd(const fs::path& db, const std::vector<std::string>& args) {
    std::vector<std::string> all{"queue", "--db", db.string()};
    all.insert(all.end(), args.begin(), args.end());
    return m3ctl(all);
}

Exit addTrack(const fs::path& db, const std::string& start, double durationS) {
    std::vector<std::string> args{"add", "--source", kSource, "--now", kNow};
    for (const std::string& a : track(start, durationS)) args.push_back(a);
    return queueCmd(db, args);
}

std::vector<std::string> runArgs(const fs::path& db, const fs::path& out) {
    return {"queue", "--db", db.string(), "run", "--utc-start", kNow, "--out", out.string()};
}

Json list(const fs::path& db) {
    const Exit e = queueCmd(db, {"list"});
    EXPECT_EQ(e.code, 0) << e.err;
    return e.code == 0 ? e.json() : Json{{"entries", Json::array()}};
}

std::vector<std::int64_t> ids(const Json& listing) {
    std::vector<std::int64_t> out;
    for (const Json& e : listing["entries"]) out.push_back(e["id"].get<std::int64_t>());
    return out;
}

Json entryOf(const Json& listing, std::int64_t id) {
    for (const Json& e : listing["entries"])
        if (e["id"] == id) return e;
    return Json();
}

std::string stateOf(const fs::path& db, std::int64_t id) {
    const Json e = entryOf(list(db), id);
    return e.is_null() ? "" : e["state"].get<std::string>();
}

/// Waits until the queue shows entry `id` in `state` (polled from a second process).
bool waitForState(const fs::path& db, std::int64_t id, const std::string& state,
                  double timeoutS = 60.0) {
    return waitFor([&] { return stateOf(db, id) == state; }, timeoutS);
}

/// The summary's observation `id`.
Json observationOf(const Json& summary, std::int64_t id) {
    for (const Json& o : summary["observations"])
        if (o["id"] == id) return o;
    return Json();
}

/// Finite figures over a sampled observation of about durationS.
void expectFigures(const Json& o, double durationS) {
    SCOPED_TRACE(o.dump());
    ASSERT_TRUE(o.is_object());
    EXPECT_EQ(o["state"], "completed");
    EXPECT_NEAR(o["samples"].get<double>(), durationS * kCyclesPerS,
                0.002 * durationS * kCyclesPerS);
    ASSERT_TRUE(o["feed_error_mm"].is_object());
    // A real feed errs (never exactly 0), and an rms is never above its peak.
    for (const char* axis : {"x", "y", "z"}) {
        const double rms = o["feed_error_mm"][axis]["rms"].get<double>();
        const double peak = o["feed_error_mm"][axis]["peak"].get<double>();
        EXPECT_GT(rms, 0.0) << axis;
        EXPECT_LE(rms, peak) << axis;
    }
    ASSERT_TRUE(o["pointing_error_arcsec"].is_object());
    EXPECT_GT(o["pointing_error_arcsec"]["rms"].get<double>(), 0.0);
    EXPECT_LE(o["pointing_error_arcsec"]["rms"].get<double>(),
              o["pointing_error_arcsec"]["peak"].get<double>());
}

/// Indices in `events` of the first event starting with each prefix, in order; fails when one
/// is missing or they are out of order.
void expectInOrder(const Json& events, const std::vector<std::string>& prefixes) {
    std::size_t from = 0;
    for (const std::string& prefix : prefixes) {
        std::size_t k = from;
        while (k < events.size() && !startsWith(events[k].get<std::string>(), prefix)) ++k;
        ASSERT_LT(k, events.size())
            << "no '" << prefix << "' after event " << from << " in " << events.dump(1);
        from = k + 1;
    }
}

// ---------------------------------------------------------------------------------------------

TEST(M3ctlObserve, TrackCompletesWithItsFiguresAndRecord) {
    const fs::path dir = ScratchFiles::freshDir("observe-track");
    constexpr double kDurationS = 120.0;
    const Exit e = m3ctl(observe(track("2026-12-18T01:05:00Z", kDurationS), dir));
    ASSERT_EQ(e.code, 0) << e.err;
    const Json summary = e.json();
    EXPECT_EQ(summary, readJson(dir / "summary.json"));
    EXPECT_EQ(summary["kind"], "observations");
    EXPECT_EQ(summary["queue_drained"], true);
    EXPECT_TRUE(summary["stop_reason"].is_null());
    ASSERT_EQ(summary["observations"].size(), 1u);
    const Json& o = summary["observations"][0];
    expectFigures(o, kDurationS);
    EXPECT_EQ(o["id"], 1);
    EXPECT_EQ(o["source"], kSource);
    EXPECT_EQ(o["mode"], "track");
    EXPECT_EQ(o["observation"]["start_utc"], "2026-12-18T01:05:00.000Z");
    // On time: sampled over the span asked for (to a few cycles).
    EXPECT_EQ(o["observed_utc"]["first"].get<std::string>().substr(0, 19), "2026-12-18T01:05:00");
    EXPECT_EQ(o["observed_utc"]["last"].get<std::string>().substr(0, 19), "2026-12-18T01:06:59");
    // Measured: feed at most 0.44 mm rms per axis, pointing 5.8" rms, 6.1" peak: the plant's
    // standing offset from its own Stewart joints and registrations.
    for (const char* axis : {"x", "y", "z"})
        EXPECT_LT(o["feed_error_mm"][axis]["rms"].get<double>(), 0.65) << axis;
    EXPECT_LT(o["pointing_error_arcsec"]["rms"].get<double>(), 8.0);
    EXPECT_LT(o["pointing_error_arcsec"]["peak"].get<double>(), 9.0);

    // The record, and the queue it ran from, published.
    for (const char* name : {"run.sqlite", "queue.sqlite", "summary.json", "errors.png"})
        EXPECT_TRUE(fs::is_regular_file(dir / name)) << name;
    for (const std::string& name : namesIn(dir))
        EXPECT_FALSE(startsWith(name, "unfinished-run-") || contains(name, "-wal") ||
                     contains(name, "-shm") || contains(name, "-active.lock"))
            << name;
    const Json published = list(dir / "queue.sqlite");
    ASSERT_EQ(published["entries"].size(), 1u);
    EXPECT_EQ(published["entries"][0]["state"], "completed");

    // waiting, slewing, preadjusting, observing, completed: once each, in that order.
    const Json& events = summary["events"];
    ASSERT_EQ(events.size(), 5u) << events.dump(1);
    const char* states[] = {"waiting", "slewing", "preadjusting", "observing", "completed"};
    for (std::size_t k = 0; k < 5; ++k)
        EXPECT_TRUE(startsWith(events[k].get<std::string>(),
                               std::string("observation 1 ") + states[k] + ":"))
            << events[k];
}

TEST(M3ctlObserve, RefusalsSayWhyAndWriteNothing) {
    struct Case {
        const char* what;
        std::vector<std::string> observation;
        int code;
        std::vector<std::string> says;
    };
    const std::vector<Case> cases = {
        {"below the limit at its start",
         track("2026-12-18T12:00:00Z", 120),
         4,
         {"not visible at its start", "zenith angle", "40 deg limit"}},
        {"a start without its zone",
         track("2026-12-18T01:05:00", 120),
         2,
         {"--start", "no time zone"}},
        {"a malformed start", track("2026-12-18X01:05:00Z", 120), 2, {"--start"}},
        {"a start that is not a time", track("tomorrow", 120), 2, {"--start"}},
        {"an onoff option on a track",
         {"--mode", "track", "--start", "2026-12-18T01:05:00Z", "--duration", "120", "--cycles",
          "2"},
         2,
         {"--cycles", "only with --mode onoff"}},
        {"an otf option on a track",
         {"--mode", "track", "--start", "2026-12-18T01:05:00Z", "--duration", "120", "--map-width",
          "1"},
         2,
         {"--map-width", "only with --mode otf"}},
        {"a NaN duration", track("2026-12-18T01:05:00Z", std::nan("")), 2, {"--duration"}},
        {"a zero duration",
         {"--mode", "track", "--start", "2026-12-18T01:05:00Z", "--duration", "0"},
         2,
         {"--duration", "out of range"}},
        {"an otf map longer than its window",
         {"--mode", "otf", "--start", "2026-12-18T01:05:00Z", "--duration", "60", "--map-width",
          "2", "--map-height", "2", "--row-spacing", "0.01", "--scan-speed", "0.01"},
         4,
         {"observation refused", "turnarounds, more than the 60 s duration"}},
        {"the same with --start next",
         {"--mode", "otf", "--start", "next", "--duration", "60", "--map-width", "2",
          "--map-height", "2", "--row-spacing", "0.01", "--scan-speed", "0.01"},
         4,
         {"observation refused", "turnarounds, more than the 60 s duration"}},
    };
    int k = 0;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        const fs::path dir = ScratchFiles::freshDir("refused-" + std::to_string(++k));
        const Exit e = m3ctl(observe(c.observation, dir));
        EXPECT_EQ(e.code, c.code) << e.err;
        for (const std::string& part : c.says) EXPECT_TRUE(contains(e.err, part)) << e.err;
        EXPECT_TRUE(e.out.empty()) << e.out;
        EXPECT_FALSE(fs::exists(dir / "summary.json"));
        EXPECT_TRUE(namesIn(dir).empty()) << namesIn(dir).front();
    }
    // An unknown source.
    const fs::path dir = ScratchFiles::freshDir("refused-source");
    const Exit e = m3ctl({"observe", "--source", "3C 999", "--mode", "track", "--start",
                          "2026-12-18T01:05:00Z", "--duration", "120", "--out", dir.string()});
    EXPECT_EQ(e.code, 2) << e.err;
    EXPECT_TRUE(contains(e.err, "unknown source '3C 999'")) << e.err;
    EXPECT_TRUE(namesIn(dir).empty());
}

TEST(M3ctlQueue, AddListMoveRemoveAndFilesThatAreNotAQueue) {
    const fs::path dir = ScratchFiles::freshDir("queue-edit");
    const fs::path db = dir / "q.sqlite";
    for (const double durationS : {60.0, 61.0, 62.0}) {
        const Exit e = addTrack(db, "next", durationS);
        ASSERT_EQ(e.code, 0) << e.err;
    }
    Json listing = list(db);
    EXPECT_EQ(listing["db"], db.string());
    ASSERT_EQ(ids(listing), (std::vector<std::int64_t>{1, 2, 3}));
    for (int k = 0; k < 3; ++k) {
        const Json& entry = listing["entries"][k];
        EXPECT_EQ(entry["position"], k + 1);
        EXPECT_EQ(entry["state"], "queued");
        EXPECT_EQ(entry["observation"]["duration_s"], 60.0 + k);
        EXPECT_EQ(entry["observation"]["start_utc"], "next");
        // "next" at --now: as soon as the track's ramp allows.
        EXPECT_EQ(entry["planned_start_utc"], "2026-12-18T01:00:02.000Z");
    }

    Exit e = queueCmd(db, {"move", "3", "up"});
    ASSERT_EQ(e.code, 0) << e.err;
    EXPECT_EQ(ids(e.json()), (std::vector<std::int64_t>{1, 3, 2}));
    listing = list(db);
    ASSERT_EQ(ids(listing), (std::vector<std::int64_t>{1, 3, 2}));
    for (int k = 0; k < 3; ++k) EXPECT_EQ(listing["entries"][k]["position"], k + 1);

    // Refused edits leave the queue as it was.
    struct Refusal {
        std::vector<std::string> args;
        const char* says;
    };
    for (const Refusal& r : {Refusal{{"move", "1", "up"}, "already first"},
                             Refusal{{"move", "2", "down"}, "already last"},
                             Refusal{{"move", "9", "down"}, "no observation 9"},
                             Refusal{{"remove", "9"}, "no observation 9"}}) {
        e = queueCmd(db, r.args);
        EXPECT_EQ(e.code, 4) << e.err;
        EXPECT_TRUE(contains(e.err, r.says)) << e.err;
        EXPECT_EQ(list(db), listing);
    }
    // An observation that cannot be made at its start is not added.
    e = addTrack(db, "2026-12-18T12:00:00Z", 60);
    EXPECT_EQ(e.code, 4) << e.err;
    EXPECT_TRUE(contains(e.err, "not visible at its start")) << e.err;
    e = queueCmd(db, {"add", "--source", kSource, "--now", kNow, "--mode", "otf", "--start", "next",
                      "--duration", "60", "--map-width", "2", "--map-height", "2", "--row-spacing",
                      "0.01", "--scan-speed", "0.01"});
    EXPECT_EQ(e.code, 4) << e.err;
    EXPECT_TRUE(contains(e.err, "more than the 60 s duration")) << e.err;
    e = addTrack(db, "2026-12-18T01:05:00", 60);
    EXPECT_EQ(e.code, 2) << e.err;
    EXPECT_TRUE(contains(e.err, "--start")) << e.err;
    EXPECT_EQ(list(db), listing);

    e = queueCmd(db, {"remove", "2"});
    ASSERT_EQ(e.code, 0) << e.err;
    listing = list(db);
    EXPECT_EQ(ids(listing), (std::vector<std::int64_t>{1, 3}));
    EXPECT_EQ(listing["entries"][1]["position"], 2);
    // Ids are never reused.
    ASSERT_EQ(addTrack(db, "next", 30).code, 0);
    EXPECT_EQ(ids(list(db)), (std::vector<std::int64_t>{1, 3, 4}));

    // Files that are not a queue: refused with their name, left as they were.
    const fs::path text = dir / "notes.txt";
    std::ofstream(text) << "not a queue\n";
    const fs::path record = ScratchFiles::freshDir("queue-edit-record");
    ASSERT_EQ(
        m3ctl({"simulate", "--scenario", "hold", "--hold-duration", "1", "--out", record.string()})
            .code,
        0);
    for (const fs::path& file : {text, record / "run.sqlite"}) {
        SCOPED_TRACE(file.string());
        const std::string before = m3::test::fileContents(file);
        for (const std::vector<std::string>& args :
             {std::vector<std::string>{"list"}, std::vector<std::string>{"remove", "1"}}) {
            e = queueCmd(file, args);
            EXPECT_EQ(e.code, 2) << e.err;
            EXPECT_TRUE(contains(e.err, "--db: " + file.string() + " is not an observation queue"))
                << e.err;
        }
        e = addTrack(file, "next", 30);
        EXPECT_EQ(e.code, 2) << e.err;
        EXPECT_EQ(m3::test::fileContents(file), before);
        EXPECT_FALSE(fs::exists(file.string() + "-active.lock"));
    }
    e = queueCmd(dir / "no-such-folder" / "q.sqlite", {"list"});
    EXPECT_EQ(e.code, 2) << e.err;
    EXPECT_TRUE(contains(e.err, (dir / "no-such-folder" / "q.sqlite").string())) << e.err;
}

TEST(M3ctlQueue, RunExecutesTheQueueInOrder) {
    const fs::path dir = ScratchFiles::freshDir("queue-run");
    const fs::path db = dir / "q.sqlite";
    ASSERT_EQ(addTrack(db, "next", 30).code, 0);
    ASSERT_EQ(addTrack(db, "next", 30).code, 0);
    const fs::path out = dir / "run";
    const Exit e = m3ctl(runArgs(db, out));
    ASSERT_EQ(e.code, 0) << e.err;
    const Json summary = e.json();
    EXPECT_EQ(summary, readJson(out / "summary.json"));
    EXPECT_TRUE(fs::is_regular_file(out / "run.sqlite"));
    EXPECT_EQ(summary["queue_drained"], true);
    EXPECT_EQ(summary["utc_start"], "2026-12-18T01:00:00.000Z");
    ASSERT_EQ(summary["observations"].size(), 2u);
    for (const std::int64_t id : {1, 2}) {
        SCOPED_TRACE(id);
        const Json o = observationOf(summary, id);
        expectFigures(o, 30.0);
        // Measured: 5.9" rms, the plant's standing offset. (A track that started 0.9 s late
        // after its short slew kept that lag, 11.3" rms on the plant then, whose offset was
        // 0.9", until a late start was taken up where the sky is.)
        EXPECT_LT(o["pointing_error_arcsec"]["rms"].get<double>(), 8.0);
    }
    // One after the other, the first before the second.
    EXPECT_LT(observationOf(summary, 1)["observed_utc"]["last"].get<std::string>(),
              observationOf(summary, 2)["observed_utc"]["first"].get<std::string>());
    expectInOrder(summary["events"],
                  {"observation 1 slewing", "observation 1 observing", "observation 1 completed",
                   "observation 2 slewing", "observation 2 observing", "observation 2 completed"});
    const Json listing = list(db);
    for (const std::int64_t id : {1, 2}) {
        EXPECT_EQ(entryOf(listing, id)["state"], "completed");
        EXPECT_EQ(entryOf(listing, id)["position"], 0);
    }
    // History newest first.
    EXPECT_EQ(ids(listing), (std::vector<std::int64_t>{2, 1}));

    // Nothing left: a second run ends at once with an empty summary.
    const Exit again = m3ctl(runArgs(db, dir / "run-again"));
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_TRUE(again.json()["observations"].empty());
}

TEST(M3ctlQueue, AKilledRunResumesAtTheNextObservationNeverMidPath) {
    const fs::path dir = ScratchFiles::freshDir("queue-kill");
    const fs::path db = dir / "q.sqlite";
    ASSERT_EQ(addTrack(db, "next", 1200).code, 0);
    ASSERT_EQ(addTrack(db, "next", 30).code, 0);
    {
        M3ctl run(runArgs(db, dir / "run1"));
        ASSERT_TRUE(waitForState(db, 1, "observing")) << stateOf(db, 1);
        // A second process that opens the queue while the run holds it changes nothing.
        EXPECT_EQ(stateOf(db, 2), "queued");
        run.signal(SIGKILL);
        const Exit e = run.wait();
        ASSERT_EQ(e.signal, SIGKILL) << e.err;
    }
    // The next program to open the queue finds entry 1 left active by a dead one.
    Json listing = list(db);
    const Json first = entryOf(listing, 1);
    EXPECT_EQ(first["state"], "aborted");
    EXPECT_TRUE(startsWith(first["reason"].get<std::string>(), "interrupted")) << first["reason"];
    EXPECT_TRUE(contains(first["reason"].get<std::string>(), "while observing")) << first["reason"];
    EXPECT_EQ(entryOf(listing, 2)["state"], "queued");
    EXPECT_EQ(entryOf(listing, 2)["position"], 1);

    const Exit second = m3ctl(runArgs(db, dir / "run2"));
    ASSERT_EQ(second.code, 0) << second.err;
    const Json summary = second.json();
    ASSERT_EQ(summary["observations"].size(), 1u) << summary["observations"].dump(1);
    const Json o = observationOf(summary, 2);
    expectFigures(o, 30.0);
    for (const Json& event : summary["events"])
        EXPECT_TRUE(startsWith(event.get<std::string>(), "observation 2 ")) << event;
    listing = list(db);
    EXPECT_EQ(entryOf(listing, 1)["state"], "aborted");
    EXPECT_EQ(entryOf(listing, 1)["reason"], first["reason"]);
    EXPECT_EQ(entryOf(listing, 2)["state"], "completed");
}

TEST(M3ctlQueue, SigtermAbortsTheObservationAndPublishesTheRecord) {
    const fs::path dir = ScratchFiles::freshDir("queue-term");
    const fs::path db = dir / "q.sqlite";
    ASSERT_EQ(addTrack(db, "next", 1200).code, 0);
    ASSERT_EQ(addTrack(db, "next", 30).code, 0);
    const fs::path out = dir / "run";
    M3ctl run(runArgs(db, out));
    ASSERT_TRUE(waitForState(db, 1, "observing")) << stateOf(db, 1);
    run.signal(SIGTERM);
    const Exit e = run.wait();
    EXPECT_EQ(e.code, 128 + SIGTERM) << e.err;
    EXPECT_TRUE(contains(e.err, "stopped by SIGTERM")) << e.err;
    const Json summary = e.json();
    EXPECT_EQ(summary, readJson(out / "summary.json"));
    EXPECT_TRUE(fs::is_regular_file(out / "run.sqlite"));
    for (const std::string& name : namesIn(out))
        EXPECT_FALSE(startsWith(name, "unfinished-run-")) << name;
    EXPECT_EQ(summary["queue_drained"], false);
    EXPECT_EQ(summary["stop_reason"], "stopped by SIGTERM");
    EXPECT_EQ(summary["run"]["completed"], false);
    const Json o = observationOf(summary, 1);
    EXPECT_EQ(o["state"], "aborted");
    EXPECT_EQ(o["reason"], "stopped by SIGTERM");
    EXPECT_GT(o["samples"].get<double>(), 0.0);  // it was observing
    EXPECT_TRUE(observationOf(summary, 2).is_null());

    const Json listing = list(db);
    EXPECT_EQ(entryOf(listing, 1)["state"], "aborted");
    EXPECT_EQ(entryOf(listing, 1)["reason"], "stopped by SIGTERM");
    EXPECT_EQ(entryOf(listing, 2)["state"], "queued");
}

TEST(M3ctlQueue, ReorderedWhileTheRunExecutesIt) {
    const fs::path dir = ScratchFiles::freshDir("queue-reorder");
    const fs::path db = dir / "q.sqlite";
    ASSERT_EQ(addTrack(db, "next", 300).code, 0);
    ASSERT_EQ(addTrack(db, "next", 30).code, 0);
    ASSERT_EQ(addTrack(db, "next", 31).code, 0);
    const fs::path out = dir / "run";
    M3ctl run(runArgs(db, out));
    ASSERT_TRUE(waitForState(db, 1, "observing")) << stateOf(db, 1);
    // The active entry never moves; the queued ones do, from a second process.
    Exit e = queueCmd(db, {"move", "1", "down"});
    EXPECT_EQ(e.code, 4) << e.err;
    e = queueCmd(db, {"move", "3", "up"});
    ASSERT_EQ(e.code, 0) << e.err;
    const Json during = e.json();
    EXPECT_EQ(ids(during), (std::vector<std::int64_t>{1, 3, 2}));
    EXPECT_EQ(entryOf(during, 1)["state"], "observing");
    EXPECT_EQ(entryOf(during, 1)["position"], 1);
    e = queueCmd(db, {"remove", "1"});
    EXPECT_EQ(e.code, 4) << e.err;
    EXPECT_TRUE(contains(e.err, "observation 1 is observing")) << e.err;

    const Exit end = run.wait();
    ASSERT_EQ(end.code, 0) << end.err;
    const Json summary = end.json();
    ASSERT_EQ(summary["observations"].size(), 3u);
    expectFigures(observationOf(summary, 1), 300.0);
    expectFigures(observationOf(summary, 3), 31.0);
    expectFigures(observationOf(summary, 2), 30.0);
    EXPECT_EQ(observationOf(summary, 1)["reason"].get<std::string>().find("interrupted"),
              std::string::npos);
    expectInOrder(summary["events"],
                  {"observation 1 observing", "observation 1 completed", "observation 3 slewing",
                   "observation 3 completed", "observation 2 slewing", "observation 2 completed"});
    // Observed in that order, and completed in that order in the queue.
    const auto firstOf = [&](std::int64_t id) {
        return observationOf(summary, id)["observed_utc"]["first"].get<std::string>();
    };
    EXPECT_LT(firstOf(1), firstOf(3));
    EXPECT_LT(firstOf(3), firstOf(2));
    const Json listing = list(db);
    for (const std::int64_t id : {1, 2, 3}) EXPECT_EQ(entryOf(listing, id)["state"], "completed");
    EXPECT_EQ(ids(listing), (std::vector<std::int64_t>{2, 3, 1}));  // history newest first
    EXPECT_LT(entryOf(listing, 1)["updated_utc"].get<std::string>(),
              entryOf(listing, 3)["updated_utc"].get<std::string>());
    EXPECT_LT(entryOf(listing, 3)["updated_utc"].get<std::string>(),
              entryOf(listing, 2)["updated_utc"].get<std::string>());
}

}  // namespace
