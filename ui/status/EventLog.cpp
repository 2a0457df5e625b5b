#include "ui/status/EventLog.hpp"

#include <stdexcept>

#include "core/records/Sqlite.hpp"

namespace m3::ui {

const char* toString(EventKind kind) {
    switch (kind) {
        case EventKind::Command:
            return "command";
        case EventKind::Alarm:
            return "alarm";
        case EventKind::State:
            return "state";
        case EventKind::Note:
            return "note";
    }
    return "note";
}

bool parseEventKind(const std::string& text, EventKind& out) {
    for (EventKind k : {EventKind::Command, EventKind::Alarm, EventKind::State, EventKind::Note}) {
        if (text == toString(k)) {
            out = k;
            return true;
        }
    }
    return false;
}

namespace {

std::int64_t queryInt(records::sqlite::Database& db, const char* sql) {
    records::sqlite::Statement st(db, sql);
    const int rc = sqlite3_step(st.get());
    if (rc == SQLITE_ROW) return sqlite3_column_int64(st.get(), 0);
    if (rc == SQLITE_DONE) return 0;
    throw std::runtime_error(db.message());
}

}  // namespace

EventLog::EventLog(const std::string& path) : path_(path) {
    const auto fail = [&](const std::string& why) {
        db_.reset();
        std::string text = "event log " + path_ + ": ";
        if (why.find("file is not a database") != std::string::npos)
            text += "not an SQLite database (" + why + ")";
        else
            text += why;
        throw std::runtime_error(text + "; the file is left as it is");
    };
    try {
        db_ = std::make_unique<records::sqlite::Database>(
            path_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, "event log");
        // The first read of a file that is not a database fails here ("file is not a database").
        const std::int64_t tables =
            queryInt(*db_, "SELECT count(*) FROM sqlite_master WHERE type = 'table'");
        const std::int64_t appId = queryInt(*db_, "PRAGMA application_id");
        if (tables == 0 && appId == 0) {
            db_->exec("PRAGMA journal_mode = WAL", "event log");
            db_->exec("PRAGMA application_id = " + std::to_string(kApplicationId), "event log");
            db_->exec("PRAGMA user_version = " + std::to_string(kSchemaVersion), "event log");
            db_->exec(
                "CREATE TABLE events (id INTEGER PRIMARY KEY, utc_unix_s REAL NOT NULL, "
                "kind TEXT NOT NULL, text TEXT NOT NULL)",
                "event log");
        } else if (appId != kApplicationId) {
            fail("an SQLite database, but not an M3 event log (application_id " +
                 std::to_string(appId) + ")");
        } else if (const std::int64_t v = queryInt(*db_, "PRAGMA user_version");
                   v != kSchemaVersion) {
            fail("schema version " + std::to_string(v) + ", this console reads " +
                 std::to_string(kSchemaVersion));
        } else {
            db_->exec("PRAGMA journal_mode = WAL", "event log");
        }
        db_->exec("PRAGMA synchronous = NORMAL", "event log");
        // The table is really there and has its columns.
        records::sqlite::Statement check(*db_,
                                         "SELECT id, utc_unix_s, kind, text FROM events LIMIT 1");
        (void)check;
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        if (what.rfind("event log " + path_, 0) == 0) throw;
        fail(what);
    }
}

EventLog::~EventLog() = default;

std::int64_t EventLog::append(double utcUnixS, EventKind kind, const std::string& text) {
    records::sqlite::Statement st(*db_,
                                  "INSERT INTO events (utc_unix_s, kind, text) VALUES (?, ?, ?)");
    sqlite3_bind_double(st.get(), 1, utcUnixS);
    sqlite3_bind_text(st.get(), 2, toString(kind), -1, SQLITE_STATIC);
    sqlite3_bind_text(st.get(), 3, text.c_str(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
    if (sqlite3_step(st.get()) != SQLITE_DONE)
        throw std::runtime_error("event log " + path_ + ": cannot write: " + db_->message());
    return sqlite3_last_insert_rowid(db_->get());
}

std::vector<LoggedEvent> EventLog::recent(int count) const {
    std::vector<LoggedEvent> out;
    if (count <= 0) return out;
    records::sqlite::Statement st(
        *db_,
        "SELECT id, utc_unix_s, kind, text FROM (SELECT * FROM events ORDER BY id DESC LIMIT ?) "
        "ORDER BY id");
    sqlite3_bind_int(st.get(), 1, count);
    int rc = 0;
    while ((rc = sqlite3_step(st.get())) == SQLITE_ROW) {
        LoggedEvent e;
        e.id = sqlite3_column_int64(st.get(), 0);
        e.utcUnixS = sqlite3_column_double(st.get(), 1);
        const auto* kind = reinterpret_cast<const char*>(sqlite3_column_text(st.get(), 2));
        if (!kind || !parseEventKind(kind, e.kind)) e.kind = EventKind::Note;
        const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(st.get(), 3));
        e.text = text ? text : "";
        out.push_back(std::move(e));
    }
    if (rc != SQLITE_DONE)
        throw std::runtime_error("event log " + path_ + ": cannot read: " + db_->message());
    return out;
}

std::int64_t EventLog::size() const {
    return queryInt(*db_, "SELECT count(*) FROM events");
}

}  // namespace m3::ui
