#pragma once
// The console's event log (status page): every command with its reply, every alarm and every
// state change, in an SQLite file in the console's data folder, so that the log outlives the
// console. Plain C++ (no Qt), one writer (the GUI thread); each append is one small
// transaction (WAL, synchronous NORMAL: no fsync per event, the database never corrupt).
//
// Schema (application_id 0x4d334556 "M3EV", user_version 1):
//   events(id INTEGER PRIMARY KEY, utc_unix_s REAL, kind TEXT, text TEXT)
// A file that is not an SQLite database, or one that is but not an event log, is refused with
// a clear error (std::runtime_error naming the file) and left untouched.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace m3::records::sqlite {
class Database;
}

namespace m3::ui {

enum class EventKind : std::uint8_t {
    Command,  ///< a command and its reply (accepted, or refused with the reason)
    Alarm,    ///< an alarm raised by the supervisor
    State,    ///< the machine's state changed
    Note,     ///< anything else the console records (a fault injected, the log opened)
};
const char* toString(EventKind kind);
/// "command", "alarm", "state", "note"; false for anything else.
bool parseEventKind(const std::string& text, EventKind& out);

struct LoggedEvent {
    std::int64_t id = 0;  ///< increasing
    double utcUnixS = 0.0;
    EventKind kind = EventKind::Note;
    std::string text;
};

class EventLog {
  public:
    /// Opens (or creates) the log at `path`; its folder must exist. Throws std::runtime_error
    /// ("event log <path>: ...") for a file that is not an event log.
    explicit EventLog(const std::string& path);
    ~EventLog();
    EventLog(const EventLog&) = delete;
    EventLog& operator=(const EventLog&) = delete;

    /// Appends one event; returns its id. Throws std::runtime_error when the write fails.
    std::int64_t append(double utcUnixS, EventKind kind, const std::string& text);
    /// The newest `count` events, oldest first.
    std::vector<LoggedEvent> recent(int count) const;
    std::int64_t size() const;
    const std::string& path() const { return path_; }

    static constexpr std::int32_t kApplicationId = 0x4d334556;  // "M3EV"
    static constexpr int kSchemaVersion = 1;

  private:
    std::string path_;
    std::unique_ptr<records::sqlite::Database> db_;
};

}  // namespace m3::ui
