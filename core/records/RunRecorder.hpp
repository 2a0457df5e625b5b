#pragma once
// The run record (issue 4): one SQLite database per run, written by its own thread.
//
// The control loop calls record(row): the row is copied into a fixed-capacity lock-free queue
// and the call returns; it never waits, never allocates, never touches SQLite. When the queue
// is full the row is dropped and counted. The writer thread drains the queue into the
// database in batched transactions, committing at least every commitIntervalS of wall time
// (0.15 s) and every commitRows rows, in WAL mode with synchronous=NORMAL: a committed batch is
// in the WAL file as soon as COMMIT returns, so a process killed with SIGKILL loses at most
// what was still queued or in the open batch — under a second at any rate the writer keeps
// up with. (A power cut may lose more: WAL is synced only at checkpoints.) close() folds the
// WAL into the database (wal_checkpoint(TRUNCATE)) and returns it to journal_mode DELETE: a
// closed record is the one file, with no -wal or -shm beside it, readable where it is copied.
//
// Size: at full rate a record grows by about 356 MB per hour of a 330 Hz loop (measured, 99 kB
// per second: measurements, errors and leg setpoints every cycle, about 300 bytes a cycle).
// RunRecorderOptions::recordRateHz keeps those three streams at a lower rate; winch orders, plans,
// waits, events and loop timing stay in full.
//
// Schema (version kSchemaVersion; times are controller time in s unless said otherwise;
// axes numbered from 1; rows in insertion order = rowid order):
//
//   run           one row: id = 1, schema_version, name (scenario/run label), config_name,
//                 config_yaml (configToYaml snapshot of the controller's model), notes,
//                 start_unix_s (wall clock), start_utc (ISO 8601), and, written by close():
//                 end_unix_s, rows_written, rows_dropped (NULL: the run did not close, e.g.
//                 it was killed)
//   commands      t_s, winch1_pulses..winch6_pulses, winch1_hz..winch6_hz (pulse orders sent
//                 this cycle), leg1_m..leg6_m (leg length setpoints, joint to joint)
//   measurements  t_s, cabin_x_m, cabin_y_m, cabin_z_m, cabin_psi_rad, cabin_phi_rad,
//                 cabin_theta_rad (measured cabin pose, global frame, R = Rx Ry Rz),
//                 leg1_m..leg6_m (measured leg lengths), winch1_counts..winch6_counts
//                 (motor encoder counts since homing)
//   errors        t_s, cabin_ex_m, cabin_ey_m, cabin_ez_m, feed_ex_m, feed_ey_m, feed_ez_m
//                 (actual minus desired position, global frame), feed_orientation_rad
//                 (angle between actual and desired feed frames), true_error (1: against the
//                 simulated world's truth; 0: against the controller's measurements),
//                 feed_paper_ex_m, feed_paper_ey_m, feed_paper_ez_m (the paper's measure of
//                 the feed error: the tracker's raw cabin and the legs' encoders; NULL in a
//                 cycle without it)
//   planner       t_s (plan finished), coarse_index, theta_rad, plan_ms, iterations,
//                 evaluations, status (planner status code, 0 = ok)
//   waits         start_s, duration_s, coarse_index (judge-and-wait pauses)
//   events        t_s, kind ('event' | 'alarm'), sequence (alarm sequence, 0 for events),
//                 code, severity (AlarmCode / AlarmSeverity values for alarms), axis (0: none),
//                 name (short code name), text (the reason sentence)
//   loop_timing   t_s, period_s, compute_s, overrun (0/1): the control loop's own timing
//
// Lifetime: construct (creates the file, writes `run`, starts the thread; throws on failure),
// record() from any thread, close() or destroy (drains, commits, writes the totals).
#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "core/config/Config.hpp"
#include "core/records/RecordQueue.hpp"
#include "core/records/RecordRows.hpp"

namespace m3::records {

struct RunHeader {
    std::string name;        ///< run label, e.g. the scenario
    std::string configName;  ///< Config::name
    std::string configYaml;  ///< configToYaml(config)
    std::string notes;
    double startUnixS = 0.0;  ///< wall-clock start; 0: now

    static RunHeader fromConfig(const Config& config, std::string runName);
};

struct RunRecorderOptions {
    std::size_t queueCapacity = 16384;  ///< rows; a power of two (about 5 s of a 330 Hz loop)
    double commitIntervalS = 0.15;      ///< wall time between commits at the latest
    std::size_t commitRows = 8192;      ///< rows per transaction at the most
    double idleSleepS = 0.002;          ///< the writer's nap when the queue is empty
    double busyTimeoutS = 10.0;         ///< wait this long for a database lock held elsewhere
    bool replaceExisting = true;        ///< delete an existing file (and its -wal, -shm) first
    /// Rows per second (of row time) kept of the full-rate streams: measurements, errors and
    /// command rows that order no winch pulses (leg setpoints only). 0: every row. Winch
    /// orders, plans, waits, events and loop timing are always kept in full.
    double recordRateHz = 0.0;
};

struct RecorderStats {
    std::uint64_t queued = 0;   ///< rows accepted by record()
    std::uint64_t dropped = 0;  ///< rows refused because the queue was full
    std::array<std::uint64_t, kRowKinds> droppedByKind{};  ///< in RecordRow's order
    std::uint64_t decimated = 0;  ///< rows left out by design (recordRateHz), not dropped
    std::uint64_t written = 0;    ///< rows committed to the database
    std::uint64_t failed = 0;     ///< rows the database refused (see lastError)
    std::uint64_t commits = 0;
};

class RunRecorder {
  public:
    RunRecorder(const std::filesystem::path& databasePath, const RunHeader& header,
                const RunRecorderOptions& options = {});
    ~RunRecorder();
    RunRecorder(const RunRecorder&) = delete;
    RunRecorder& operator=(const RunRecorder&) = delete;

    /// Queue one row; false (and counted) when the queue is full or the recorder is closed.
    /// A row left out by the record rate counts as decimated and returns true.
    /// Never blocks, never allocates; callable from any thread.
    bool record(const RecordRow& row) noexcept;
    bool record(const CommandRow& row) noexcept { return record(RecordRow(row)); }
    bool record(const MeasurementRow& row) noexcept { return record(RecordRow(row)); }
    bool record(const ErrorRow& row) noexcept { return record(RecordRow(row)); }
    bool record(const PlannerRow& row) noexcept { return record(RecordRow(row)); }
    bool record(const WaitRow& row) noexcept { return record(RecordRow(row)); }
    bool record(const EventRow& row) noexcept { return record(RecordRow(row)); }
    bool record(const LoopTimingRow& row) noexcept { return record(RecordRow(row)); }

    /// Blocks until every row queued before the call is committed (not for the control loop;
    /// for tests, the end of a phase, or a headless run pacing itself against the writer).
    void flush();
    /// Drains the queue, commits, writes the run's totals, folds the WAL into the database
    /// and leaves WAL mode, stops the thread. Idempotent. Call
    /// it (and stats/lastError/pendingRows) from the thread that owns the recorder; record()
    /// after close() drops the row.
    void close();

    /// Rows accepted but not yet committed.
    std::uint64_t pendingRows() const;
    RecorderStats stats() const;
    /// The writer's last database error ("" if none).
    std::string lastError() const;
    const std::filesystem::path& path() const { return path_; }

  private:
    class Writer;
    bool keepAtRecordRate(const RecordRow& row) noexcept;

    std::filesystem::path path_;
    double recordPeriodS_ = 0.0;  ///< 0: every row
    /// Per full-rate stream (commands, measurements, errors): the row time from which the
    /// next row is kept.
    std::array<std::atomic<double>, 3> nextKeptS_{};
    std::atomic<std::uint64_t> decimated_{0};
    RecordQueue<RecordRow> queue_;
    std::atomic<bool> open_{false};
    std::atomic<std::uint64_t> dropped_{0};
    std::array<std::atomic<std::uint64_t>, kRowKinds> droppedByKind_{};
    std::unique_ptr<Writer> writer_;
    RecorderStats finalStats_;  ///< kept by close()
    std::string finalError_;
};

}  // namespace m3::records
