#include "core/records/RunReader.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/records/Sqlite.hpp"

namespace m3::records {
namespace {

std::string quoted(const std::string& identifier) {
    std::string out = "\"";
    for (char c : identifier) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

std::string columnText(sqlite3_stmt* s, int i) {
    const unsigned char* text = sqlite3_column_text(s, i);
    return text ? reinterpret_cast<const char*>(text) : "";
}

}  // namespace

RunReader::RunReader(const std::filesystem::path& databasePath) {
    if (!std::filesystem::exists(databasePath))
        throw std::runtime_error("no run record at " + databasePath.string());
    db_ = std::make_unique<sqlite::Database>(databasePath.string(), SQLITE_OPEN_READONLY);
    sqlite3_busy_timeout(db_->get(), 5000);
}

RunReader::~RunReader() = default;

RunInfo RunReader::run() const {
    sqlite::Statement s(
        *db_,
        "SELECT schema_version, name, config_name, config_yaml, notes, start_unix_s, "
        "start_utc, end_unix_s, rows_written, rows_dropped FROM run WHERE id = 1");
    RunInfo info;
    const int rc = sqlite3_step(s.get());
    if (rc != SQLITE_ROW) throw std::runtime_error("run record has no run row: " + db_->message());
    sqlite3_stmt* r = s.get();
    info.schemaVersion = sqlite3_column_int(r, 0);
    info.name = columnText(r, 1);
    info.configName = columnText(r, 2);
    info.configYaml = columnText(r, 3);
    info.notes = columnText(r, 4);
    info.startUnixS = sqlite3_column_double(r, 5);
    info.startUtc = columnText(r, 6);
    info.closed = sqlite3_column_type(r, 7) != SQLITE_NULL;
    info.endUnixS = info.closed ? sqlite3_column_double(r, 7) : 0.0;
    info.rowsWritten = sqlite3_column_int64(r, 8);
    info.rowsDropped = sqlite3_column_int64(r, 9);
    return info;
}

std::string RunReader::journalMode() const {
    return db_->queryText("PRAGMA journal_mode");
}

std::vector<std::string> RunReader::tables() const {
    sqlite::Statement s(*db_, "SELECT name FROM sqlite_schema WHERE type = 'table' ORDER BY rowid");
    std::vector<std::string> out;
    while (sqlite3_step(s.get()) == SQLITE_ROW) out.push_back(columnText(s.get(), 0));
    return out;
}

std::vector<std::string> RunReader::columns(const std::string& table) const {
    sqlite::Statement s(*db_, "SELECT name FROM pragma_table_info(?1) ORDER BY cid");
    sqlite3_bind_text(s.get(), 1, table.c_str(), -1, SQLITE_TRANSIENT);
    std::vector<std::string> out;
    while (sqlite3_step(s.get()) == SQLITE_ROW) out.push_back(columnText(s.get(), 0));
    if (out.empty()) throw std::invalid_argument("run record has no table '" + table + "'");
    return out;
}

std::string RunReader::checkedColumn(const std::string& table, const std::string& column) const {
    const std::vector<std::string> names = columns(table);
    if (std::find(names.begin(), names.end(), column) == names.end())
        throw std::invalid_argument("run record table '" + table + "' has no column '" + column +
                                    "'");
    return "SELECT " + quoted(column) + " FROM " + quoted(table) + " ORDER BY rowid";
}

std::int64_t RunReader::rowCount(const std::string& table) const {
    columns(table);  // throws for an unknown table
    sqlite::Statement s(*db_, "SELECT count(*) FROM " + quoted(table));
    if (sqlite3_step(s.get()) != SQLITE_ROW) throw std::runtime_error(db_->message());
    return sqlite3_column_int64(s.get(), 0);
}

std::vector<double> RunReader::series(const std::string& table, const std::string& column) const {
    sqlite::Statement s(*db_, checkedColumn(table, column));
    std::vector<double> out;
    int rc = 0;
    while ((rc = sqlite3_step(s.get())) == SQLITE_ROW)
        out.push_back(sqlite3_column_type(s.get(), 0) == SQLITE_NULL
                          ? NAN
                          : sqlite3_column_double(s.get(), 0));
    if (rc != SQLITE_DONE) throw std::runtime_error("reading " + table + ": " + db_->message());
    return out;
}

std::vector<std::int64_t> RunReader::integers(const std::string& table,
                                              const std::string& column) const {
    sqlite::Statement s(*db_, checkedColumn(table, column));
    std::vector<std::int64_t> out;
    int rc = 0;
    while ((rc = sqlite3_step(s.get())) == SQLITE_ROW)
        out.push_back(sqlite3_column_int64(s.get(), 0));
    if (rc != SQLITE_DONE) throw std::runtime_error("reading " + table + ": " + db_->message());
    return out;
}

std::vector<std::string> RunReader::texts(const std::string& table,
                                          const std::string& column) const {
    sqlite::Statement s(*db_, checkedColumn(table, column));
    std::vector<std::string> out;
    int rc = 0;
    while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) out.push_back(columnText(s.get(), 0));
    if (rc != SQLITE_DONE) throw std::runtime_error("reading " + table + ": " + db_->message());
    return out;
}

}  // namespace m3::records
