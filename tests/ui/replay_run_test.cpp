// The replay's model on a real run: the figures it recomputes from run.sqlite equal the run's
// summary.json, frameAt gives the recorded machine, and files that are not run records are
// refused with a reason that names them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "ReplayTestSupport.hpp"
#include "core/records/RunSchema.hpp"
#include "core/records/Sqlite.hpp"
#include "ui/replay/ReplayRun.hpp"

namespace m3::ui {
namespace {

namespace fs = std::filesystem;

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new m3::test::ScratchFiles("replay-run"));

class ReplayRunTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { runDir() = test::simulateShortRun("run"); }
    static fs::path& runDir() {
        static fs::path dir;
        return dir;
    }
};

TEST_F(ReplayRunTest, FiguresEqualTheRunsSummary) {
    const ReplayRun run(runDir() / "run.sqlite");
    const nlohmann::json summary = test::readSummary(runDir());
    EXPECT_FALSE(run.decimated());
    ASSERT_GT(summary.at("samples").get<double>(), 1000.0);
    ASSERT_GT(summary.at("waits").at("count").get<int>(), 0);  // the pause is exercised
    ASSERT_GT(summary.at("feed_peak_steady_mm").get<double>(), 0.0);

    int compared = 0;
    for (const ReplayFigure& f : run.figures()) {
        const std::optional<double> expected = test::summaryValue(summary, f.key);
        if (!f.value) {
            ASSERT_TRUE(test::summaryHas(summary, f.key)) << f.key << " is not a summary figure";
            // Unavailable for what the record lacks (with the reason), or without a value
            // because its window holds no cycle: then the summary's is null too.
            if (f.unavailableReason.empty()) {
                EXPECT_FALSE(expected.has_value()) << f.key << ": the summary has a value";
            }
            continue;
        }
        ASSERT_TRUE(expected.has_value()) << f.key << " is not in summary.json";
        if (f.isCount)
            EXPECT_EQ(*f.value, *expected) << f.key;
        else
            EXPECT_NEAR(*f.value, *expected, 1e-9 * std::max(1.0, std::abs(*expected))) << f.key;
        ++compared;
    }
    EXPECT_GE(compared, 71);  // every figure the record holds (71 today)
    // The error figures the issue asks about are there, with values, over the tracking.
    for (const char* key :
         {"cabin_error_mm.x.rms", "cabin_error_mm.y.peak", "feed_error_mm.z.rms",
          "feed_orientation_error_arcmin.peak", "cabin_error_reduction_percent",
          "feed_peak_initial_mm", "cabin_peak_to_peak_first_20s_mm", "cabin_vibration_mm.z.rms",
          "cabin_vibration_mm.z.dominant_hz", "cabin_error_reduction_by_axis_percent.z",
          "preadjustment.feed_error_mm.y.peak"}) {
        const ReplayFigure* f = run.figure(key);
        ASSERT_NE(f, nullptr) << key;
        ASSERT_TRUE(f->value.has_value()) << key;
        EXPECT_GT(*f->value, 0.0) << key;
    }
    const ReplayFigure* rms = run.figure("cabin_error_mm.x.rms");
    EXPECT_EQ(rms->window, FigureWindow::Tracking);
    EXPECT_LT(rms->windowFromS, rms->windowToS);
    EXPECT_NEAR(rms->windowToS - rms->windowFromS, 25.0, 0.5);
}

TEST_F(ReplayRunTest, RunInfoComesFromTheRecord) {
    const ReplayRun run(runDir() / "run.sqlite");
    EXPECT_EQ(run.info().name, "hold");
    EXPECT_FALSE(run.info().configName.empty());
    EXPECT_FALSE(run.info().startUtc.empty());
    EXPECT_TRUE(run.info().closed);
    const nlohmann::json summary = test::readSummary(runDir());
    // The record holds the machine from its start (preadjusting) on: so does the replay.
    const auto& phases = run.series().phases;
    const auto preadjusting = std::find_if(phases.begin(), phases.end(),
                                           [](const auto& p) { return p.name == "preadjusting"; });
    ASSERT_NE(preadjusting, phases.end());
    EXPECT_EQ(run.startS(), preadjusting->timeS);
    EXPECT_NEAR(run.endS(), summary.at("sim_time_s").get<double>(), 0.01);
    ASSERT_FALSE(run.series().phases.empty());
    EXPECT_EQ(run.series().phases.back().name, summary.at("final_state").get<std::string>());
}

TEST_F(ReplayRunTest, FrameAtGivesTheRecordedMachine) {
    const ReplayRun run(runDir() / "run.sqlite");
    records::RunReader reader(runDir() / "run.sqlite");
    const std::vector<double> t = reader.series("measurements", "t_s");
    const std::vector<double> x = reader.series("measurements", "cabin_x_m");
    const std::vector<double> theta = reader.series("measurements", "cabin_theta_rad");
    const std::vector<double> leg3 = reader.series("measurements", "leg3_m");
    const std::vector<double> ex = reader.series("errors", "cabin_ex_m");
    const std::vector<double> errorT = reader.series("errors", "t_s");
    ASSERT_GT(t.size(), 1000u);
    for (std::size_t i : {std::size_t{0}, t.size() / 3, t.size() / 2, t.size() - 1}) {
        const ReplayFrame frame = run.frameAt(t[i]);
        EXPECT_EQ(frame.measurementIndex, i);
        EXPECT_EQ(frame.recordedTimeS, t[i]);
        EXPECT_EQ(frame.cabinPose[0], x[i]);
        EXPECT_EQ(frame.cabinPose[5], theta[i]);
        EXPECT_EQ(frame.legLengthsM[2], leg3[i]);
        // The scene is the recorded machine: the cabin where it was measured, the legs as long.
        EXPECT_NEAR(frame.scene.cabin.translation().x(), x[i], 1e-12);
        EXPECT_NEAR(frame.scene.stewart.legLengthsM[2], leg3[i], 1e-6);
        // Halfway between two rows: still the earlier row.
        if (i + 1 < t.size()) {
            EXPECT_EQ(run.frameAt(0.5 * (t[i] + t[i + 1])).measurementIndex, i);
        }
    }
    // During the tracking the frame carries the recorded error of that cycle.
    const double mid = errorT[errorT.size() / 2];
    const ReplayFrame tracking = run.frameAt(mid);
    EXPECT_EQ(tracking.phaseName, "tracking");
    ASSERT_TRUE(tracking.cabinErrorMm.has_value());
    EXPECT_EQ((*tracking.cabinErrorMm)[0], 1e3 * ex[errorT.size() / 2]);
    // The first frame is the start: preadjusting, with its error.
    EXPECT_EQ(run.frameAt(run.startS()).phaseName, "preadjusting");
    EXPECT_TRUE(run.frameAt(run.startS()).cabinErrorMm.has_value());
    // Outside the record: clamped to its ends.
    EXPECT_EQ(run.frameAt(-100.0).measurementIndex, 0u);
    EXPECT_EQ(run.frameAt(1e9).measurementIndex, t.size() - 1);
    EXPECT_EQ(run.frameAt(NAN).measurementIndex, 0u);
}

TEST_F(ReplayRunTest, SeriesInAWindowHoldOnlyThatWindow) {
    const ReplayRun run(runDir() / "run.sqlite");
    const ReplaySeries window = run.seriesIn(30.0, 35.0);
    ASSERT_FALSE(window.errorTimeS.empty());
    EXPECT_GE(window.errorTimeS.front(), 30.0);
    EXPECT_LE(window.errorTimeS.back(), 35.0);
    EXPECT_EQ(window.cabinErrorMm[1].size(), window.errorTimeS.size());
    EXPECT_EQ(window.cabinPose[2].size(), window.poseTimeS.size());
    ASSERT_FALSE(window.phases.empty());
    EXPECT_LE(window.phases.front().timeS, 30.0);  // the phase in force at the window's start
    EXPECT_LT(window.poseTimeS.size(), run.series().poseTimeS.size());
}

TEST_F(ReplayRunTest, ADecimatedRecordSaysItsFiguresAreEstimates) {
    const fs::path dir = m3::test::ScratchFiles::freshDir("decimated");
    m3::test::Exit exit = m3::test::M3ctl({"simulate", "--scenario", "hold", "--hold-duration", "2",
                                           "--record-rate", "10", "--out", dir.string()})
                              .wait(180.0);
    ASSERT_EQ(exit.code, 0) << exit.err;
    const ReplayRun run(dir / "run.sqlite");
    EXPECT_TRUE(run.decimated());
}

std::string refusalOf(const fs::path& path) {
    try {
        ReplayRun run(path);
    } catch (const ReplayRefused& e) {
        return e.what();
    }
    return "";
}

TEST(ReplayRunRefusal, AGarbageFileIsRefusedNamingIt) {
    const fs::path path = m3::test::ScratchFiles::freshDir("garbage") / "not-a-run.sqlite";
    std::ofstream(path) << "these bytes are not an SQLite database, let alone a run record\n";
    const std::string reason = refusalOf(path);
    EXPECT_NE(reason.find(path.string()), std::string::npos) << reason;
    EXPECT_NE(reason.find("not a run record"), std::string::npos) << reason;
}

TEST(ReplayRunRefusal, AnSqliteFileThatIsNotARunRecordIsRefusedNamingIt) {
    const fs::path path = m3::test::ScratchFiles::freshDir("other-sqlite") / "other.sqlite";
    {
        records::sqlite::Database db(path.string(), SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
        db.exec("CREATE TABLE shopping (item TEXT, count INTEGER)", "test table");
    }
    const std::string reason = refusalOf(path);
    EXPECT_NE(reason.find(path.string()), std::string::npos) << reason;
    EXPECT_NE(reason.find("'run' table"), std::string::npos) << reason;
}

TEST(ReplayRunRefusal, ARecordOfAnotherSchemaVersionIsRefusedSayingWhich) {
    const fs::path source = m3::test::ScratchFiles::freshDir("schema-source");
    m3::test::Exit exit = m3::test::M3ctl({"simulate", "--scenario", "hold", "--hold-duration", "1",
                                           "--out", source.string()})
                              .wait(180.0);
    ASSERT_EQ(exit.code, 0) << exit.err;
    for (int version : {records::kSchemaVersion + 1, records::kSchemaVersion - 1}) {
        const fs::path path =
            m3::test::ScratchFiles::freshDir("schema-" + std::to_string(version)) / "run.sqlite";
        fs::copy_file(source / "run.sqlite", path);
        {
            records::sqlite::Database db(path.string(), SQLITE_OPEN_READWRITE);
            db.exec("UPDATE run SET schema_version = " + std::to_string(version), "schema");
        }
        const std::string reason = refusalOf(path);
        EXPECT_NE(reason.find(path.string()), std::string::npos) << reason;
        EXPECT_NE(reason.find("schema version " + std::to_string(version)), std::string::npos)
            << reason;
        EXPECT_NE(reason.find(version > records::kSchemaVersion ? "newer" : "older"),
                  std::string::npos)
            << reason;
    }
}

TEST_F(ReplayRunTest, AnObservationRunsTrackingFiguresAreUnavailable) {
    // Its summary counts the observing spans only, which the record does not mark.
    const fs::path path = m3::test::ScratchFiles::freshDir("observations") / "run.sqlite";
    fs::copy_file(runDir() / "run.sqlite", path);
    {
        records::sqlite::Database db(path.string(), SQLITE_OPEN_READWRITE);
        db.exec("UPDATE run SET name = 'observations'", "name");
    }
    const ReplayRun run(path);
    for (const char* key : {"samples", "cabin_error_mm.x.rms", "feed_peak_steady_mm"}) {
        ASSERT_NE(run.figure(key), nullptr) << key;
        EXPECT_FALSE(run.figure(key)->value.has_value()) << key;
        EXPECT_FALSE(run.figure(key)->unavailableReason.empty()) << key;
    }
    ASSERT_TRUE(run.figure("planner_ms.max")->value.has_value());
}

TEST(ReplayRunRefusal, AMissingFileIsRefusedNamingIt) {
    const fs::path path = m3::test::ScratchFiles::freshDir("missing") / "run.sqlite";
    const std::string reason = refusalOf(path);
    EXPECT_NE(reason.find(path.string()), std::string::npos) << reason;
}

}  // namespace
}  // namespace m3::ui
