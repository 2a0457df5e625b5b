#include "core/records/RunSchema.hpp"

#include "core/records/RecordRows.hpp"

namespace m3::records {
namespace {

void add(TableSchema& t, std::string name, const char* type) {
    t.columns.push_back({std::move(name), type});
}

void addAxes(TableSchema& t, const char* prefix, const char* suffix, const char* type) {
    for (int i = 1; i <= kAxes; ++i) {
        std::string name(prefix);
        name += std::to_string(i);
        name += suffix;
        add(t, std::move(name), type);
    }
}

std::vector<TableSchema> makeRowTables() {
    std::vector<TableSchema> tables;
    {
        TableSchema t{"commands", {}};
        add(t, "t_s", "REAL");
        addAxes(t, "winch", "_pulses", "INTEGER");
        addAxes(t, "winch", "_hz", "REAL");
        addAxes(t, "leg", "_m", "REAL");
        tables.push_back(std::move(t));
    }
    {
        TableSchema t{"measurements", {}};
        add(t, "t_s", "REAL");
        for (const char* c : {"cabin_x_m", "cabin_y_m", "cabin_z_m", "cabin_psi_rad",
                              "cabin_phi_rad", "cabin_theta_rad"})
            add(t, c, "REAL");
        addAxes(t, "leg", "_m", "REAL");
        addAxes(t, "winch", "_counts", "INTEGER");
        tables.push_back(std::move(t));
    }
    {
        TableSchema t{"errors", {}};
        add(t, "t_s", "REAL");
        for (const char* c : {"cabin_ex_m", "cabin_ey_m", "cabin_ez_m", "feed_ex_m", "feed_ey_m",
                              "feed_ez_m", "feed_orientation_rad"})
            add(t, c, "REAL");
        add(t, "true_error", "INTEGER");
        for (const char* c : {"feed_paper_ex_m", "feed_paper_ey_m", "feed_paper_ez_m"})
            add(t, c, "REAL");
        tables.push_back(std::move(t));
    }
    {
        TableSchema t{"planner", {}};
        add(t, "t_s", "REAL");
        add(t, "coarse_index", "INTEGER");
        add(t, "theta_rad", "REAL");
        add(t, "plan_ms", "REAL");
        add(t, "iterations", "INTEGER");
        add(t, "evaluations", "INTEGER");
        add(t, "status", "INTEGER");
        tables.push_back(std::move(t));
    }
    {
        TableSchema t{"waits", {}};
        add(t, "start_s", "REAL");
        add(t, "duration_s", "REAL");
        add(t, "coarse_index", "INTEGER");
        tables.push_back(std::move(t));
    }
    {
        TableSchema t{"events", {}};
        add(t, "t_s", "REAL");
        add(t, "kind", "TEXT");
        add(t, "sequence", "INTEGER");
        add(t, "code", "INTEGER");
        add(t, "severity", "INTEGER");
        add(t, "axis", "INTEGER");
        add(t, "name", "TEXT");
        add(t, "text", "TEXT");
        tables.push_back(std::move(t));
    }
    {
        TableSchema t{"loop_timing", {}};
        add(t, "t_s", "REAL");
        add(t, "period_s", "REAL");
        add(t, "compute_s", "REAL");
        add(t, "overrun", "INTEGER");
        tables.push_back(std::move(t));
    }
    return tables;
}

}  // namespace

const std::vector<TableSchema>& rowTables() {
    static const std::vector<TableSchema> tables = makeRowTables();
    return tables;
}

const TableSchema& runTable() {
    static const TableSchema table{"run",
                                   {{"id", "INTEGER PRIMARY KEY CHECK (id = 1)"},
                                    {"schema_version", "INTEGER NOT NULL"},
                                    {"name", "TEXT NOT NULL"},
                                    {"config_name", "TEXT"},
                                    {"config_yaml", "TEXT"},
                                    {"notes", "TEXT"},
                                    {"start_unix_s", "REAL NOT NULL"},
                                    {"start_utc", "TEXT NOT NULL"},
                                    {"end_unix_s", "REAL"},
                                    {"rows_written", "INTEGER"},
                                    {"rows_dropped", "INTEGER"}}};
    return table;
}

std::string createTableSql(const TableSchema& table) {
    std::string sql = "CREATE TABLE " + table.name + " (";
    for (std::size_t i = 0; i < table.columns.size(); ++i) {
        if (i) sql += ", ";
        sql += table.columns[i].name + " " + table.columns[i].type;
    }
    return sql + ")";
}

std::string insertSql(const TableSchema& table) {
    std::string names;
    std::string values;
    for (std::size_t i = 0; i < table.columns.size(); ++i) {
        if (i) {
            names += ", ";
            values += ", ";
        }
        names += table.columns[i].name;
        values += '?';
        values += std::to_string(i + 1);
    }
    return "INSERT INTO " + table.name + " (" + names + ") VALUES (" + values + ")";
}

}  // namespace m3::records
