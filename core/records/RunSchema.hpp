#pragma once
// The tables of a run record, as data: the recorder creates and fills them from these
// definitions and the reader checks names against them, so the two cannot drift apart.
// The schema itself is documented in RunRecorder.hpp.
#include <cstddef>
#include <string>
#include <vector>

namespace m3::records {

constexpr int kSchemaVersion = 1;

struct ColumnSchema {
    std::string name;
    std::string type;  ///< REAL, INTEGER or TEXT
};

struct TableSchema {
    std::string name;
    std::vector<ColumnSchema> columns;
};

/// The row tables, in the order of RecordRow's alternatives (commands, measurements, errors,
/// planner, waits, events, loop_timing).
const std::vector<TableSchema>& rowTables();

/// The `run` table (one row: the run's header and, once closed, its totals).
const TableSchema& runTable();

std::string createTableSql(const TableSchema& table);
/// "INSERT INTO t (c1, ...) VALUES (?1, ...)".
std::string insertSql(const TableSchema& table);

}  // namespace m3::records
