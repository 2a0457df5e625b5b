// The status page's event log: persists across reopening, gives the newest events in order,
// and refuses a file that is not an event log with a clear error, leaving it untouched.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "tests/core/ScratchFiles.hpp"
#include "ui/status/EventLog.hpp"

namespace m3::ui {
namespace {

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new test::ScratchFiles("m3-status-event-log"));

std::string refusal(const std::string& path) {
    try {
        EventLog log(path);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

TEST(StatusEventLog, PersistsAcrossReopenAndGivesTheNewestInOrder) {
    const std::string path = (test::ScratchFiles::freshDir("persist") / "events.sqlite").string();
    {
        EventLog log(path);
        EXPECT_EQ(log.size(), 0);
        log.append(100.0, EventKind::State, "state e_stop");
        log.append(101.5, EventKind::Command, "reset: accepted (state disabled)");
        log.append(102.0, EventKind::Command, "enable: refused: enable refused: fault active");
        log.append(103.25, EventKind::Alarm, "alarm 1 (fault, winch_drive_fault, axis 3): ...");
    }
    EventLog again(path);
    EXPECT_EQ(again.size(), 4);
    const std::vector<LoggedEvent> all = again.recent(10);
    ASSERT_EQ(all.size(), 4u);
    EXPECT_EQ(all[0].kind, EventKind::State);
    EXPECT_EQ(all[0].text, "state e_stop");
    EXPECT_DOUBLE_EQ(all[0].utcUnixS, 100.0);
    EXPECT_EQ(all[2].text, "enable: refused: enable refused: fault active");
    EXPECT_EQ(all[3].kind, EventKind::Alarm);
    EXPECT_LT(all[2].id, all[3].id);
    // The newest two, oldest first.
    const std::vector<LoggedEvent> two = again.recent(2);
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(two[0].text, all[2].text);
    EXPECT_EQ(two[1].text, all[3].text);
    // Appends after reopening follow the earlier ones.
    again.append(104.0, EventKind::Note, "a note");
    EXPECT_EQ(again.recent(1).at(0).text, "a note");
    EXPECT_GT(again.recent(1).at(0).id, all[3].id);
}

TEST(StatusEventLog, AMalformedFileIsRefusedWithAClearErrorAndLeftAlone) {
    const auto dir = test::ScratchFiles::freshDir("malformed");
    // Not a database at all.
    const std::string garbage = (dir / "garbage.sqlite").string();
    {
        std::ofstream out(garbage, std::ios::binary);
        for (int i = 0; i < 4096; ++i) out.put(static_cast<char>((i * 7919) & 0xff));
    }
    const auto before = std::filesystem::file_size(garbage);
    const std::string e1 = refusal(garbage);
    std::printf("  %s\n", e1.c_str());
    EXPECT_EQ(e1.rfind("event log " + garbage + ": ", 0), 0u) << e1;
    EXPECT_NE(e1.find("not a database"), std::string::npos) << e1;
    EXPECT_EQ(std::filesystem::file_size(garbage), before);

    // An SQLite database of something else.
    const std::string other = (dir / "other.sqlite").string();
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(other.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE queue (id INTEGER PRIMARY KEY, name TEXT)", nullptr,
                           nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
    const std::string e2 = refusal(other);
    std::printf("  %s\n", e2.c_str());
    EXPECT_EQ(e2.rfind("event log " + other + ": ", 0), 0u) << e2;
    EXPECT_NE(e2.find("not an M3 event log"), std::string::npos) << e2;

    // An event log whose table was damaged.
    const std::string damaged = (dir / "damaged.sqlite").string();
    { EventLog log(damaged); }
    ASSERT_EQ(sqlite3_open(damaged.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "DROP TABLE events", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
    const std::string e3 = refusal(damaged);
    std::printf("  %s\n", e3.c_str());
    EXPECT_EQ(e3.rfind("event log " + damaged + ": ", 0), 0u) << e3;
    EXPECT_NE(e3.find("events"), std::string::npos) << e3;

    // A folder that does not exist.
    const std::string nowhere = (dir / "no-such-folder" / "events.sqlite").string();
    const std::string e4 = refusal(nowhere);
    std::printf("  %s\n", e4.c_str());
    EXPECT_EQ(e4.rfind("event log " + nowhere + ": ", 0), 0u) << e4;
}

}  // namespace
}  // namespace m3::ui
