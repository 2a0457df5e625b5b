// The run record: every table round-trips, the database is in WAL mode, batches are committed
// within the commit interval, a run killed with SIGKILL loses at most its last second, and a
// full queue drops and counts rows without ever blocking the caller.
#include "core/records/RunRecorder.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <thread>
#include <vector>

#include "core/config/ConfigLoader.hpp"
#include "core/config/ConfigToYaml.hpp"
#include "core/records/RunReader.hpp"
#include "tests/core/AllocationCounter.hpp"
#include "tests/core/ScratchFiles.hpp"
#include "tests/core/TestConfig.hpp"

namespace m3::records {
namespace {

namespace fs = std::filesystem;

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new m3::test::ScratchFiles("m3-run-recorder-test"));
using m3::test::ScratchFiles;

fs::path freshPath(const std::string& name) {
    const fs::path dir = ScratchFiles::root();
    fs::create_directories(dir);
    const fs::path path = dir / name;
    std::error_code ignored;
    fs::remove(path, ignored);
    return path;
}

double unixNowS() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

RunHeader testHeader(const std::string& name) {
    return RunHeader::fromConfig(test::fiftyMetreModel(), name);
}

MeasurementRow measurement(double t) {
    MeasurementRow r;
    r.timeS = t;
    r.cabinPose = {t, 2.0, 13.0, 0.001, -0.002, 0.3};
    return r;
}

// Values chosen to catch column mix-ups: every field distinct, negative and fractional
// values, integers beyond 32 bits, text with quotes.
TEST(RunRecorder, EveryTableRoundTrips) {
    const fs::path path = freshPath("roundtrip.sqlite");
    const Config config = test::fiftyMetreModel();
    std::vector<CommandRow> commands;
    std::vector<MeasurementRow> measurements;
    std::vector<ErrorRow> errors;
    std::vector<PlannerRow> plans;
    std::vector<WaitRow> waits;
    std::vector<EventRow> events;
    std::vector<LoopTimingRow> timings;
    for (int k = 0; k < 3; ++k) {
        const double t = 0.25 + k / 330.0;
        CommandRow c;
        c.timeS = t;
        MeasurementRow m;
        m.timeS = t + 1e-4;
        for (int i = 0; i < 6; ++i) {
            c.winchPulses[i] = (i % 2 ? -1 : 1) * (1000 * k + 17 * i + 3);
            c.winchFrequencyHz[i] = 1234.5 + 10.0 * i + k;
            c.legSetpointM[i] = 0.52 + 0.001 * i - 1e-5 * k;
            m.cabinPose[i] = (i < 3 ? 0.05 : 0.001) * (i + 1) * (k + 1) * (i % 2 ? -1 : 1);
            m.legLengthM[i] = 0.53 + 0.0001 * i + 1e-6 * k;
            m.winchEncoderCounts[i] = (std::int64_t{1} << 40) + 1000 * i - k;
        }
        commands.push_back(c);
        measurements.push_back(m);
        ErrorRow e;
        e.timeS = t + 2e-4;
        e.cabinErrorM = {0.012 * (k + 1), -0.034, 0.0056};
        e.feedErrorM = {-0.0007, 0.0008 * k, 0.0009};
        e.feedOrientationErrorRad = 1.1e-4 * (k + 1);
        e.trueError = k != 1;
        errors.push_back(e);
        PlannerRow p;
        p.timeS = t + 3e-4;
        p.coarseIndex = 5'000'000'000LL + k;
        p.thetaRad = -0.1234 * (k + 1);
        p.planMs = 3.5 + k;
        p.iterations = 12 + k;
        p.evaluations = 40 + k;
        p.status = k == 2 ? -3 : 0;
        plans.push_back(p);
        waits.push_back(WaitRow{t + 4e-4, 0.0125 * (k + 1), 100 + k});
        EventRow ev;
        ev.timeS = t + 5e-4;
        ev.kind = k == 0 ? EventKind::Event : EventKind::Alarm;
        ev.sequence = 7u + static_cast<std::uint64_t>(k);
        ev.code = 13 + k;
        ev.severity = k;
        ev.axis = k + 1;
        ev.setName("tracker_stale");
        ev.setText("tracker data stale (age 0.12 s > 0.05 s) 'quoted' \"double\" #" +
                   std::to_string(k));
        events.push_back(ev);
        timings.push_back(LoopTimingRow{t + 6e-4, 1.0 / 330.0 + 1e-6 * k, 8e-6 * (k + 1), k == 2});
    }
    {
        RunRecorder recorder(path, RunHeader::fromConfig(config, "paper-arc"));
        for (int k = 0; k < 3; ++k) {
            ASSERT_TRUE(recorder.record(commands[k]));
            ASSERT_TRUE(recorder.record(measurements[k]));
            ASSERT_TRUE(recorder.record(errors[k]));
            ASSERT_TRUE(recorder.record(plans[k]));
            ASSERT_TRUE(recorder.record(waits[k]));
            ASSERT_TRUE(recorder.record(events[k]));
            ASSERT_TRUE(recorder.record(timings[k]));
        }
        recorder.close();
        EXPECT_EQ(recorder.stats().written, 21u);
        EXPECT_EQ(recorder.stats().dropped, 0u);
        EXPECT_EQ(recorder.lastError(), "");
    }
    const RunReader reader(path);
    const RunInfo info = reader.run();
    EXPECT_EQ(info.name, "paper-arc");
    EXPECT_EQ(info.configName, config.name);
    EXPECT_EQ(info.configYaml, configToYaml(config));
    // The snapshot is a configuration again.
    const Config back = loadConfigFromString(info.configYaml, "snapshot");
    EXPECT_EQ(back.cable.maxTensionN, config.cable.maxTensionN);
    EXPECT_TRUE(info.closed);
    EXPECT_EQ(info.rowsWritten, 21);
    EXPECT_EQ(info.rowsDropped, 0);
    EXPECT_EQ(info.schemaVersion, 1);
    EXPECT_NEAR(info.startUnixS, unixNowS(), 60.0);
    EXPECT_EQ(info.startUtc.size(), 24u);  // 2025-01-01T12:00:00.000Z
    EXPECT_GE(info.endUnixS, info.startUnixS);

    for (const char* table :
         {"commands", "measurements", "errors", "planner", "waits", "events", "loop_timing"})
        EXPECT_EQ(reader.rowCount(table), 3) << table;
    for (int i = 0; i < 6; ++i) {
        const std::string n = std::to_string(i + 1);
        const auto pulses = reader.integers("commands", "winch" + n + "_pulses");
        const auto hz = reader.series("commands", "winch" + n + "_hz");
        const auto leg = reader.series("commands", "leg" + n + "_m");
        const auto legM = reader.series("measurements", "leg" + n + "_m");
        const auto counts = reader.integers("measurements", "winch" + n + "_counts");
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(pulses[k], commands[k].winchPulses[i]);
            EXPECT_EQ(hz[k], commands[k].winchFrequencyHz[i]);  // bit-exact: REAL is binary64
            EXPECT_EQ(leg[k], commands[k].legSetpointM[i]);
            EXPECT_EQ(legM[k], measurements[k].legLengthM[i]);
            EXPECT_EQ(counts[k], measurements[k].winchEncoderCounts[i]);
        }
    }
    const char* poseColumns[] = {"cabin_x_m",     "cabin_y_m",     "cabin_z_m",
                                 "cabin_psi_rad", "cabin_phi_rad", "cabin_theta_rad"};
    for (int j = 0; j < 6; ++j) {
        const auto v = reader.series("measurements", poseColumns[j]);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(v[k], measurements[k].cabinPose[j]);
    }
    const char* errorColumns[] = {"cabin_ex_m", "cabin_ey_m", "cabin_ez_m",
                                  "feed_ex_m",  "feed_ey_m",  "feed_ez_m"};
    for (int j = 0; j < 6; ++j) {
        const auto v = reader.series("errors", errorColumns[j]);
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(v[k], j < 3 ? errors[k].cabinErrorM[j] : errors[k].feedErrorM[j - 3]);
    }
    const auto orientation = reader.series("errors", "feed_orientation_rad");
    const auto trueError = reader.integers("errors", "true_error");
    const auto coarse = reader.integers("planner", "coarse_index");
    const auto theta = reader.series("planner", "theta_rad");
    const auto planMs = reader.series("planner", "plan_ms");
    const auto iterations = reader.integers("planner", "iterations");
    const auto evaluations = reader.integers("planner", "evaluations");
    const auto status = reader.integers("planner", "status");
    const auto waitStart = reader.series("waits", "start_s");
    const auto waitDuration = reader.series("waits", "duration_s");
    const auto waitIndex = reader.integers("waits", "coarse_index");
    const auto kind = reader.texts("events", "kind");
    const auto sequence = reader.integers("events", "sequence");
    const auto code = reader.integers("events", "code");
    const auto severity = reader.integers("events", "severity");
    const auto axis = reader.integers("events", "axis");
    const auto name = reader.texts("events", "name");
    const auto text = reader.texts("events", "text");
    const auto period = reader.series("loop_timing", "period_s");
    const auto compute = reader.series("loop_timing", "compute_s");
    const auto overrun = reader.integers("loop_timing", "overrun");
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(reader.series("commands", "t_s")[k], commands[k].timeS);
        EXPECT_EQ(reader.series("measurements", "t_s")[k], measurements[k].timeS);
        EXPECT_EQ(reader.series("errors", "t_s")[k], errors[k].timeS);
        EXPECT_EQ(orientation[k], errors[k].feedOrientationErrorRad);
        EXPECT_EQ(trueError[k], errors[k].trueError ? 1 : 0);
        EXPECT_EQ(reader.series("planner", "t_s")[k], plans[k].timeS);
        EXPECT_EQ(coarse[k], plans[k].coarseIndex);
        EXPECT_EQ(theta[k], plans[k].thetaRad);
        EXPECT_EQ(planMs[k], plans[k].planMs);
        EXPECT_EQ(iterations[k], plans[k].iterations);
        EXPECT_EQ(evaluations[k], plans[k].evaluations);
        EXPECT_EQ(status[k], plans[k].status);
        EXPECT_EQ(waitStart[k], waits[k].startS);
        EXPECT_EQ(waitDuration[k], waits[k].durationS);
        EXPECT_EQ(waitIndex[k], waits[k].coarseIndex);
        EXPECT_EQ(reader.series("events", "t_s")[k], events[k].timeS);
        EXPECT_EQ(kind[k], k == 0 ? "event" : "alarm");
        EXPECT_EQ(sequence[k], static_cast<std::int64_t>(events[k].sequence));
        EXPECT_EQ(code[k], events[k].code);
        EXPECT_EQ(severity[k], events[k].severity);
        EXPECT_EQ(axis[k], events[k].axis);
        EXPECT_EQ(name[k], "tracker_stale");
        EXPECT_EQ(text[k], events[k].text);
        EXPECT_EQ(reader.series("loop_timing", "t_s")[k], timings[k].timeS);
        EXPECT_EQ(period[k], timings[k].periodS);
        EXPECT_EQ(compute[k], timings[k].computeS);
        EXPECT_EQ(overrun[k], timings[k].overrun ? 1 : 0);
    }
}

TEST(RunRecorder, DatabaseIsInWalMode) {
    const fs::path path = freshPath("wal.sqlite");
    RunRecorder recorder(path, testHeader("wal"));
    recorder.record(measurement(1.0));
    recorder.flush();
    EXPECT_TRUE(fs::exists(path.string() + "-wal"));  // the log lives beside the database
    EXPECT_EQ(RunReader(path).journalMode(), "wal");
    recorder.close();
    // Closed: the WAL folded in and WAL mode left, the database the one file.
    EXPECT_EQ(RunReader(path).journalMode(), "delete");
    EXPECT_FALSE(fs::exists(path.string() + "-wal"));
}

// Without any flush, rows reach the database within the commit interval (0.15 s).
TEST(RunRecorder, BatchesAreCommittedWithinTheInterval) {
    const fs::path path = freshPath("batches.sqlite");
    RunRecorder recorder(path, testHeader("batches"));
    for (int k = 0; k < 100; ++k) ASSERT_TRUE(recorder.record(measurement(k * 0.003)));
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    EXPECT_EQ(RunReader(path).rowCount("measurements"), 100);
    EXPECT_EQ(recorder.pendingRows(), 0u);
    EXPECT_GE(recorder.stats().commits, 1u);
    // flush() makes rows visible at once.
    for (int k = 0; k < 10; ++k) recorder.record(measurement(1.0 + k));
    recorder.flush();
    EXPECT_EQ(RunReader(path).rowCount("measurements"), 110);
}

// A child records rows stamped with the wall clock at about 1 kHz and is killed with SIGKILL
// after about 2.5 s; what it committed must reach to within a second of the kill.
TEST(RunRecorder, SigkillLosesAtMostTheLastSecond) {
    const fs::path path = freshPath("killed.sqlite");
    const RunHeader header = testHeader("killed");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        try {
            RunRecorder recorder(path, header);
            for (;;) {
                recorder.record(measurement(unixNowS()));
                ::usleep(1000);
            }
        } catch (...) {
            ::_exit(3);
        }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));
    const double killTime = unixNowS();
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
    ASSERT_EQ(WTERMSIG(status), SIGKILL);

    const RunReader reader(path);
    EXPECT_FALSE(reader.run().closed);  // no totals: it never closed
    const std::vector<double> times = reader.series("measurements", "t_s");
    ASSERT_GT(times.size(), 500u);  // ~2.4 s at up to 1 kHz
    EXPECT_LE(times.back(), killTime);
    EXPECT_GE(times.back(), killTime - 1.0)
        << "lost the last " << killTime - times.back() << " s of " << times.size() << " rows";
    for (std::size_t k = 1; k < times.size(); ++k) ASSERT_GT(times[k], times[k - 1]);
    std::printf("killed after %zu rows; the last committed row is %.3f s before the kill\n",
                times.size(), killTime - times.back());
}

// The writer is held up by another connection's write lock; the producer keeps recording:
// the queue fills, the rest is dropped and counted, and no call waits.
TEST(RunRecorder, OverflowIsCountedWithoutBlocking) {
    const fs::path path = freshPath("overflow.sqlite");
    RunRecorderOptions options;
    options.queueCapacity = 64;
    RunRecorder recorder(path, testHeader("overflow"), options);
    sqlite3* blocker = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &blocker), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(blocker, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr), SQLITE_OK);

    constexpr int kRows = 1000;
    int accepted = 0;
    const long allocationsBefore = gAllocations;
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < kRows; ++k) accepted += recorder.record(measurement(k * 0.001)) ? 1 : 0;
    const double elapsedS =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(gAllocations - allocationsBefore, 0);  // record() never allocates
    // The writer took at most one row before it stuck on the lock.
    EXPECT_GE(accepted, 64);
    EXPECT_LE(accepted, 65);
    RecorderStats stats = recorder.stats();
    EXPECT_EQ(stats.dropped, static_cast<std::uint64_t>(kRows - accepted));
    EXPECT_EQ(stats.droppedByKind[1], stats.dropped);  // all measurements
    EXPECT_EQ(stats.queued, static_cast<std::uint64_t>(accepted));
    // A thousand calls against a stuck writer: microseconds each, far from the writer's 10 s
    // busy wait.
    EXPECT_LT(elapsedS, 0.2);

    ASSERT_EQ(sqlite3_exec(blocker, "COMMIT", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(blocker);
    recorder.close();
    stats = recorder.stats();
    EXPECT_EQ(stats.written, static_cast<std::uint64_t>(accepted));
    const RunReader reader(path);
    EXPECT_EQ(reader.rowCount("measurements"), accepted);
    EXPECT_EQ(reader.run().rowsDropped, kRows - accepted);
    // What was kept is the oldest, in order: the 64 the queue held, and the one the writer may
    // have taken before it stuck, which on a slow (sanitized) build can be a later row if the
    // writer started only once the queue was full.
    const std::vector<double> times = reader.series("measurements", "t_s");
    ASSERT_EQ(times.size(), static_cast<std::size_t>(accepted));
    for (int k = 0; k < 64; ++k) EXPECT_EQ(times[k], k * 0.001);
    if (accepted == 65) {
        EXPECT_GT(times[64], times[63]);
    }
}

// Several producers at once (control loop, planner worker, console): nothing lost with room in
// the queue, and each producer's rows keep their order.
TEST(RunRecorder, ManyProducersKeepTheirOrder) {
    const fs::path path = freshPath("producers.sqlite");
    RunRecorderOptions options;
    options.queueCapacity = 1 << 16;
    RunRecorder recorder(path, testHeader("producers"), options);
    constexpr int kProducers = 4;
    constexpr int kRowsEach = 5000;
    std::vector<std::thread> threads;
    for (int p = 0; p < kProducers; ++p)
        threads.emplace_back([&recorder, p] {
            for (int k = 0; k < kRowsEach; ++k) {
                WaitRow w;
                w.startS = k;
                w.coarseIndex = p;
                while (!recorder.record(w)) std::this_thread::yield();
            }
        });
    for (auto& t : threads) t.join();
    recorder.close();
    const RunReader reader(path);
    const auto producer = reader.integers("waits", "coarse_index");
    const auto value = reader.series("waits", "start_s");
    ASSERT_EQ(producer.size(), static_cast<std::size_t>(kProducers * kRowsEach));
    std::vector<double> last(kProducers, -1.0);
    for (std::size_t k = 0; k < producer.size(); ++k) {
        ASSERT_EQ(value[k], last[producer[k]] + 1.0) << "row " << k;
        last[producer[k]] = value[k];
    }
}

// A transaction never holds more than commitRows rows, however fast they come.
TEST(RunRecorder, CommitsEveryNRows) {
    const fs::path path = freshPath("rows.sqlite");
    RunRecorderOptions options;
    options.commitRows = 100;
    options.commitIntervalS = 60.0;  // only the row count can trigger a commit
    RunRecorder recorder(path, testHeader("rows"), options);
    for (int k = 0; k < 1050; ++k) ASSERT_TRUE(recorder.record(measurement(k)));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (recorder.stats().written < 1000 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_EQ(recorder.stats().written, 1000u);  // ten full batches, the last 50 still open
    EXPECT_EQ(recorder.stats().commits, 10u);
    EXPECT_EQ(RunReader(path).rowCount("measurements"), 1000);
    recorder.close();
    EXPECT_EQ(RunReader(path).rowCount("measurements"), 1050);
}

// A headless run pushes rows from one thread as fast as it can and calls flush() whenever more
// than commitRows are pending (SimSession does). Regression: after the first full batch the
// writer's row count per transaction was never reset, so it stopped taking rows, committed
// stayed at commitRows and flush() waited forever. The work runs in a child process so that a
// stall fails the test (the child is killed at the deadline) instead of hanging it; the child
// leaves without close(), so every row in the file was committed by flush() itself.
TEST(RunRecorder, FlushKeepsUpWithASteadyProducer) {
    const fs::path path = freshPath("steady.sqlite");
    const RunHeader header = testHeader("steady");
    RunRecorderOptions options;      // commitRows 8192, queue 16384: the headless run's settings
    options.commitIntervalS = 60.0;  // only the row count and flush() may commit
    constexpr int kRows = 50000;     // six full batches and then some
    ASSERT_GT(static_cast<std::size_t>(kRows), 2 * options.commitRows);
    enum ChildExit { Ok = 0, Threw = 3, Refused = 4, StillPending = 5, NotWritten = 6 };
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        try {
            RunRecorder recorder(path, header, options);
            for (int k = 0; k < kRows; ++k) {
                // Never more than commitRows + 1 pending: the queue always has room.
                if (!recorder.record(measurement(k))) ::_exit(Refused);
                if (recorder.pendingRows() > options.commitRows) recorder.flush();
            }
            recorder.flush();
            if (recorder.pendingRows() != 0) ::_exit(StillPending);
            if (recorder.stats().written != static_cast<std::uint64_t>(kRows)) ::_exit(NotWritten);
            // Out without close() or destructors: what is in the file came from flush().
            ::_exit(Ok);
        } catch (...) {
            ::_exit(Threw);
        }
    }
    // 50 000 rows take well under a second; the bound only separates "slow" from "stuck".
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    int status = 0;
    pid_t done = 0;
    while ((done = ::waitpid(child, &status, WNOHANG)) == 0 &&
           std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (done == 0) {
        ::kill(child, SIGKILL);
        ::waitpid(child, &status, 0);
        FAIL() << "the recorder stalled: rows pushed, flush() never returned";
    }
    ASSERT_EQ(done, child);
    ASSERT_TRUE(WIFEXITED(status)) << "child died with signal " << WTERMSIG(status);
    ASSERT_EQ(WEXITSTATUS(status), Ok) << "child exit code (see ChildExit)";

    const RunReader reader(path);
    EXPECT_FALSE(reader.run().closed);
    ASSERT_EQ(reader.rowCount("measurements"), kRows);
    const std::vector<double> times = reader.series("measurements", "t_s");
    for (int k = 0; k < kRows; ++k) ASSERT_EQ(times[static_cast<std::size_t>(k)], k);
}

TEST(RunRecorder, EventTextIsCutNotOverflowed) {
    EventRow e;
    e.setText(std::string(500, 'x'));
    EXPECT_EQ(std::string(e.text).size(), sizeof e.text - 1);
    e.setName("a_name_much_longer_than_thirty_two_characters_in_all");
    EXPECT_EQ(std::string(e.name).size(), sizeof e.name - 1);
}

TEST(RunRecorder, ExistingFileIsReplacedOrRefused) {
    const fs::path path = freshPath("existing.sqlite");
    {
        RunRecorder first(path, testHeader("first"));
        first.record(measurement(1.0));
    }
    { RunRecorder second(path, testHeader("second")); }
    EXPECT_EQ(RunReader(path).run().name, "second");
    EXPECT_EQ(RunReader(path).rowCount("measurements"), 0);
    RunRecorderOptions keep;
    keep.replaceExisting = false;
    EXPECT_THROW(RunRecorder(path, testHeader("third"), keep), std::runtime_error);
    keep.queueCapacity = 100;  // not a power of two
    EXPECT_THROW(RunRecorder(freshPath("bad.sqlite"), testHeader("bad"), keep),
                 std::invalid_argument);
}

TEST(RunReader, RefusesUnknownNames) {
    const fs::path path = freshPath("names.sqlite");
    RunRecorder(path, testHeader("names")).close();
    const RunReader reader(path);
    EXPECT_THROW(reader.series("measurements", "no_such_column"), std::invalid_argument);
    EXPECT_THROW(reader.series("no_such_table", "t_s"), std::invalid_argument);
    EXPECT_THROW(reader.rowCount("x; DROP TABLE run"), std::invalid_argument);
    EXPECT_THROW(RunReader(freshPath("missing.sqlite")), std::runtime_error);
    const std::vector<std::string> tables = reader.tables();
    EXPECT_EQ(tables.size(), 8u);  // run + seven row tables
}

}  // namespace
}  // namespace m3::records
