#pragma once
// Reads a run record back (tests, plots, summaries): whole columns as vectors, in row order.
// Not for the control loop: it allocates and throws (std::invalid_argument for an unknown
// table or column, std::runtime_error for a database error).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace m3::records {

namespace sqlite {
class Database;
}

struct RunInfo {
    int schemaVersion = 0;
    std::string name;
    std::string configName;
    std::string configYaml;
    std::string notes;
    double startUnixS = 0.0;
    std::string startUtc;
    bool closed = false;  ///< close() ran (end time and totals present)
    double endUnixS = 0.0;
    std::int64_t rowsWritten = 0;
    std::int64_t rowsDropped = 0;
};

class RunReader {
  public:
    /// Opens read-only. A database left by a killed writer is read as far as it was
    /// committed (SQLite recovers the WAL).
    explicit RunReader(const std::filesystem::path& databasePath);
    ~RunReader();
    RunReader(const RunReader&) = delete;
    RunReader& operator=(const RunReader&) = delete;

    RunInfo run() const;
    /// "wal" for a record written by RunRecorder.
    std::string journalMode() const;

    std::vector<std::string> tables() const;
    std::vector<std::string> columns(const std::string& table) const;
    std::int64_t rowCount(const std::string& table) const;

    /// One column in row order; NULL reads as NaN / 0 / "".
    std::vector<double> series(const std::string& table, const std::string& column) const;
    std::vector<std::int64_t> integers(const std::string& table, const std::string& column) const;
    std::vector<std::string> texts(const std::string& table, const std::string& column) const;

  private:
    std::string checkedColumn(const std::string& table, const std::string& column) const;

    std::unique_ptr<sqlite::Database> db_;
};

}  // namespace m3::records
