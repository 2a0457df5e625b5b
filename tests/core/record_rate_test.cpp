// A record's size for long runs (issue 8): the full-rate streams (measurements, errors, leg
// setpoints) kept at a chosen rate; winch orders, plans, waits, events and loop timing in full.
// A closed record is the one file (no -wal, -shm).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "core/records/RunReader.hpp"
#include "core/records/RunRecorder.hpp"
#include "tests/core/TestConfig.hpp"

namespace m3::records {
namespace {

namespace fs = std::filesystem;

fs::path testPath(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("m3-record-rate-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

class TemporaryFiles : public ::testing::Environment {
  public:
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(testPath("x").parent_path(), ignored);
    }
};
const auto* const kTemporaryFiles = ::testing::AddGlobalTestEnvironment(new TemporaryFiles);

constexpr double kPeriodS = 1.0 / 330.0;
constexpr int kCycles = 3300;  // 10 s of a 330 Hz loop

// One cycle's rows as the session records them: a measurement, an error, leg setpoints, and
// every 25th cycle a winch order, every 100th a plan, every 500th an event.
void recordCycle(RunRecorder& recorder, int k) {
    const double t = 20.0 + k * kPeriodS;
    MeasurementRow m;
    m.timeS = t;
    recorder.record(m);
    ErrorRow e;
    e.timeS = t;
    recorder.record(e);
    CommandRow c;
    c.timeS = t;
    c.legSetpointM.fill(0.52);
    if (k % 25 == 0) {
        if (k % 50 != 0) c.winchPulses[k % 6] = 7;
        c.winchPulses[(k + 1) % 6] = -3;
        c.winchFrequencyHz[(k + 1) % 6] = 100.0;
    }
    recorder.record(c);
    if (k % 100 == 0) {
        PlannerRow p;
        p.timeS = t;
        p.coarseIndex = k / 100;
        recorder.record(p);
    }
    if (k % 500 == 0) {
        EventRow ev;
        ev.timeS = t;
        ev.setText("event " + std::to_string(k));
        recorder.record(ev);
    }
    LoopTimingRow l;
    l.timeS = t;
    recorder.record(l);
}

TEST(RecordRate, FullRateStreamsAreDecimatedTheRestKeptInFull) {
    const fs::path path = testPath("decimated.sqlite");
    RunRecorderOptions options;
    options.recordRateHz = 10.0;
    RecorderStats stats;
    {
        RunRecorder recorder(path, RunHeader::fromConfig(test::fiftyMetreModel(), "rate"), options);
        for (int k = 0; k < kCycles; ++k) recordCycle(recorder, k);
        recorder.close();
        stats = recorder.stats();
    }
    EXPECT_EQ(stats.dropped, 0u);
    const RunReader reader(path);
    EXPECT_EQ(reader.run().rowsWritten, static_cast<std::int64_t>(stats.written));
    // 10 Hz over 10 s: 100 rows, every 33rd cycle, on the grid.
    const auto times = reader.series("measurements", "t_s");
    ASSERT_EQ(times.size(), 100u);
    for (std::size_t k = 1; k < times.size(); ++k)
        EXPECT_NEAR(times[k] - times[k - 1], 0.1, 1e-9) << k;
    EXPECT_EQ(reader.series("errors", "t_s"), times);
    // Every winch order is there (a row with pulses or a frequency on any winch); the rows
    // with leg setpoints only at 10 Hz.
    const auto commandTimes = reader.series("commands", "t_s");
    std::vector<bool> isOrder(commandTimes.size(), false);
    for (int i = 1; i <= 6; ++i) {
        const auto p = reader.integers("commands", "winch" + std::to_string(i) + "_pulses");
        const auto f = reader.series("commands", "winch" + std::to_string(i) + "_hz");
        for (std::size_t k = 0; k < p.size(); ++k)
            if (p[k] != 0 || f[k] != 0.0) isOrder[k] = true;
    }
    const auto orders = std::count(isOrder.begin(), isOrder.end(), true);
    EXPECT_EQ(orders, 132);  // every 25th of 3300 cycles
    const auto legsOnly = static_cast<long>(commandTimes.size()) - orders;
    EXPECT_GE(legsOnly, 99);
    EXPECT_LE(legsOnly, 101);
    EXPECT_EQ(stats.decimated, 3u * kCycles - 2u * times.size() - commandTimes.size());
    EXPECT_EQ(reader.rowCount("planner"), 33);
    EXPECT_EQ(reader.rowCount("events"), 7);
    EXPECT_EQ(reader.rowCount("loop_timing"), kCycles);
}

TEST(RecordRate, ZeroKeepsEveryRow) {
    const fs::path path = testPath("full.sqlite");
    {
        RunRecorder recorder(path, RunHeader::fromConfig(test::fiftyMetreModel(), "full"));
        for (int k = 0; k < 330; ++k) recordCycle(recorder, k);
        recorder.close();
        EXPECT_EQ(recorder.stats().decimated, 0u);
    }
    const RunReader reader(path);
    EXPECT_EQ(reader.rowCount("measurements"), 330);
    EXPECT_EQ(reader.rowCount("commands"), 330);
    RunRecorderOptions bad;
    bad.recordRateHz = -1.0;
    EXPECT_THROW(RunRecorder(testPath("bad.sqlite"), RunHeader{}, bad), std::invalid_argument);
}

TEST(RecordRate, AClosedRecordIsOneFileOutOfWalMode) {
    const fs::path path = testPath("closed.sqlite");
    RunRecorder recorder(path, RunHeader::fromConfig(test::fiftyMetreModel(), "closed"));
    for (int k = 0; k < 330; ++k) recordCycle(recorder, k);
    recorder.flush();
    EXPECT_TRUE(fs::exists(path.string() + "-wal"));
    EXPECT_EQ(RunReader(path).journalMode(), "wal");  // while the run goes
    recorder.close();
    EXPECT_EQ(recorder.lastError(), "");
    EXPECT_FALSE(fs::exists(path.string() + "-wal"));
    EXPECT_FALSE(fs::exists(path.string() + "-shm"));
    EXPECT_EQ(RunReader(path).journalMode(), "delete");
    EXPECT_EQ(RunReader(path).rowCount("measurements"), 330);
}

}  // namespace
}  // namespace m3::records
