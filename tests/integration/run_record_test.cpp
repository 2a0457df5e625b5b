// The run record of a whole-stack run: one SQLite database with the configuration snapshot,
// the commands (winch pulses and leg setpoints), the measurements and true errors at full
// rate, the planner's statistics, and the state changes and alarms.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>

#include "core/records/RunReader.hpp"
#include "tests/integration/SessionFixture.hpp"

namespace m3 {
namespace {

TEST(RunRecord, PaperLineRunIsRecordedInFull) {
    const std::string path = ::testing::TempDir() + "line_" + std::to_string(getpid()) + ".sqlite";
    app::ScenarioOptions options;
    options.scenario = app::Scenario::PaperLine;
    options.recordPath = path;
    app::RunSummary summary;
    {
        const Config config = loadConfig(test::defaultConfigPath());
        app::SimSession session(config, sim::loadSimSettings(test::defaultConfigPath()), options);
        summary = session.run();
    }  // closing the session closes the record
    ASSERT_TRUE(summary.completed);
    records::RunReader reader(path);
    EXPECT_EQ(reader.journalMode(), "delete");  // closed: the WAL folded in, one file
    EXPECT_NE(reader.run().configYaml.find("anchors_m"), std::string::npos);
    // Measurements and errors at the control rate over the whole run from the start.
    const std::int64_t measurements = reader.rowCount("measurements");
    EXPECT_GT(measurements, static_cast<std::int64_t>(0.9 * 300.0 * 330.0));
    EXPECT_EQ(reader.rowCount("errors"), measurements);
    // Every coarse via point of the 1.5 m line (every 5 mm) was planned and recorded.
    EXPECT_EQ(reader.rowCount("planner"), 301);
    // The winches were ordered pulses along the way, and the legs streamed.
    const auto pulses = reader.integers("commands", "winch1_pulses");
    EXPECT_TRUE(std::any_of(pulses.begin(), pulses.end(), [](std::int64_t p) { return p != 0; }));
    // The state changes are there, in order.
    const auto texts = reader.texts("events", "text");
    const auto find = [&](const std::string& t) {
        return std::find(texts.begin(), texts.end(), t) - texts.begin();
    };
    EXPECT_LT(find("state ready -> preadjusting"), find("state preadjusting -> tracking"));
    EXPECT_LT(find("state preadjusting -> tracking"), static_cast<long>(texts.size()));
}

}  // namespace
}  // namespace m3
