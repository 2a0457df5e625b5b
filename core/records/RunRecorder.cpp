#include "core/records/RunRecorder.hpp"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <ctime>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/config/ConfigToYaml.hpp"
#include "core/records/RunSchema.hpp"
#include "core/records/Sqlite.hpp"

namespace m3::records {
namespace {

using Clock = std::chrono::steady_clock;

double unixNowS() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

std::string isoUtc(double unixS) {
    const auto whole = static_cast<std::time_t>(std::floor(unixS));
    const int millis = static_cast<int>((unixS - static_cast<double>(whole)) * 1000.0);
    std::tm tm{};
    gmtime_r(&whole, &tm);
    char text[40];
    const std::size_t n = std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &tm);
    std::snprintf(text + n, sizeof text - n, ".%03dZ", millis);
    return text;
}

// Binding one row to its table's INSERT, columns in RunSchema's order.
struct Binder {
    sqlite3_stmt* s;
    int next = 1;
    void real(double v) { sqlite3_bind_double(s, next++, v); }
    void integer(std::int64_t v) { sqlite3_bind_int64(s, next++, v); }
    void text(const char* v) { sqlite3_bind_text(s, next++, v, -1, SQLITE_STATIC); }

    void operator()(const CommandRow& r) {
        real(r.timeS);
        for (auto v : r.winchPulses) integer(v);
        for (auto v : r.winchFrequencyHz) real(v);
        for (auto v : r.legSetpointM) real(v);
    }
    void operator()(const MeasurementRow& r) {
        real(r.timeS);
        for (auto v : r.cabinPose) real(v);
        for (auto v : r.legLengthM) real(v);
        for (auto v : r.winchEncoderCounts) integer(v);
    }
    void operator()(const ErrorRow& r) {
        real(r.timeS);
        for (auto v : r.cabinErrorM) real(v);
        for (auto v : r.feedErrorM) real(v);
        real(r.feedOrientationErrorRad);
        integer(r.trueError ? 1 : 0);
        for (auto v : r.feedErrorPaperM) real(v);  // NaN binds as NULL
    }
    void operator()(const PlannerRow& r) {
        real(r.timeS);
        integer(r.coarseIndex);
        real(r.thetaRad);
        real(r.planMs);
        integer(r.iterations);
        integer(r.evaluations);
        integer(r.status);
    }
    void operator()(const WaitRow& r) {
        real(r.startS);
        real(r.durationS);
        integer(r.coarseIndex);
    }
    void operator()(const EventRow& r) {
        real(r.timeS);
        text(r.kind == EventKind::Alarm ? "alarm" : "event");
        integer(static_cast<std::int64_t>(r.sequence));
        integer(r.code);
        integer(r.severity);
        integer(r.axis);
        text(r.name);
        text(r.text);
    }
    void operator()(const LoopTimingRow& r) {
        real(r.timeS);
        real(r.periodS);
        real(r.computeS);
        integer(r.overrun ? 1 : 0);
    }
};

}  // namespace

RunHeader RunHeader::fromConfig(const Config& config, std::string runName) {
    RunHeader header;
    header.name = std::move(runName);
    header.configName = config.name;
    header.configYaml = configToYaml(config);
    return header;
}

// ---------------------------------------------------------------------------------------------

class RunRecorder::Writer {
  public:
    Writer(const std::filesystem::path& path, const RunHeader& header,
           const RunRecorderOptions& options, RecordQueue<RecordRow>& queue)
        : options_(options),
          queue_(queue),
          db_(path.string(), SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) {
        sqlite3_busy_timeout(db_.get(), static_cast<int>(options.busyTimeoutS * 1000.0));
        const std::string mode = db_.queryText("PRAGMA journal_mode=WAL");
        if (mode != "wal")
            throw std::runtime_error("run record " + path.string() + ": WAL mode refused (" + mode +
                                     ")");
        db_.exec("PRAGMA synchronous=NORMAL", "run record: synchronous");
        db_.exec("BEGIN", "run record: begin schema");
        db_.exec(createTableSql(runTable()), "run record: create run");
        for (const TableSchema& t : rowTables()) db_.exec(createTableSql(t), "run record: create");
        {
            sqlite::Statement insert(
                db_,
                "INSERT INTO run (id, schema_version, name, config_name, config_yaml, notes, "
                "start_unix_s, start_utc) VALUES (1, ?1, ?2, ?3, ?4, ?5, ?6, ?7)");
            const double start = header.startUnixS > 0.0 ? header.startUnixS : unixNowS();
            const std::string utc = isoUtc(start);
            sqlite3_stmt* s = insert.get();
            sqlite3_bind_int(s, 1, kSchemaVersion);
            sqlite3_bind_text(s, 2, header.name.c_str(), -1, SQLITE_STATIC);
            sqlite3_bind_text(s, 3, header.configName.c_str(), -1, SQLITE_STATIC);
            sqlite3_bind_text(s, 4, header.configYaml.c_str(), -1, SQLITE_STATIC);
            sqlite3_bind_text(s, 5, header.notes.c_str(), -1, SQLITE_STATIC);
            sqlite3_bind_double(s, 6, start);
            sqlite3_bind_text(s, 7, utc.c_str(), -1, SQLITE_STATIC);
            if (sqlite3_step(s) != SQLITE_DONE)
                throw std::runtime_error("run record: cannot write the run header: " +
                                         db_.message());
        }
        db_.exec("COMMIT", "run record: commit schema");
        for (const TableSchema& t : rowTables())
            inserts_.push_back(std::make_unique<sqlite::Statement>(db_, insertSql(t)));
        thread_ = std::thread([this] { run(); });
    }

    ~Writer() { stop(); }

    /// Waits until `target` rows have been taken from the queue and committed.
    void flush(std::uint64_t target) {
        std::uint64_t previous = flushTarget_.load(std::memory_order_relaxed);
        while (previous < target &&
               !flushTarget_.compare_exchange_weak(previous, target, std::memory_order_release)) {
        }
        std::unique_lock lock(mutex_);
        cv_.wait(lock, [&] { return committed_.load() >= target || finished_; });
    }

    void stop() {
        stop_.store(true, std::memory_order_release);
        if (thread_.joinable()) thread_.join();
    }

    /// After writeTotals(): the WAL folded into the database and WAL mode left, so that the
    /// closed record is the one file. (Closing the last connection would checkpoint too, but
    /// leave the file in WAL mode: a reader then needs to create -shm beside it.)
    void foldWal() {
        std::string error;
        if (!db_.tryExec("PRAGMA wal_checkpoint(TRUNCATE)", error))
            setError("wal checkpoint: " + error);
        else if (db_.queryText("PRAGMA journal_mode=DELETE") != "delete")
            setError("run record left in WAL mode (another connection open?)");
    }

    /// After stop(): the totals into the run row.
    void writeTotals(std::uint64_t dropped) {
        sqlite::Statement update(
            db_,
            "UPDATE run SET end_unix_s = ?1, rows_written = ?2, rows_dropped = ?3 WHERE id = 1");
        sqlite3_bind_double(update.get(), 1, unixNowS());
        sqlite3_bind_int64(update.get(), 2, static_cast<std::int64_t>(written_.load()));
        sqlite3_bind_int64(update.get(), 3, static_cast<std::int64_t>(dropped));
        if (sqlite3_step(update.get()) != SQLITE_DONE) setError("run totals: " + db_.message());
    }

    std::uint64_t committed() const { return committed_.load(std::memory_order_acquire); }
    std::uint64_t written() const { return written_.load(); }
    std::uint64_t failed() const { return failed_.load(); }
    std::uint64_t commits() const { return commits_.load(); }
    std::string lastError() const {
        std::lock_guard lock(mutex_);
        return lastError_;
    }

  private:
    void setError(const std::string& message) {
        std::lock_guard lock(mutex_);
        lastError_ = message;
    }

    bool insert(const RecordRow& row) {
        sqlite3_stmt* s = inserts_[row.index()]->get();
        std::visit(Binder{s}, row);
        const int rc = sqlite3_step(s);
        sqlite3_reset(s);
        if (rc == SQLITE_DONE) return true;
        setError(std::string("insert into ") + rowTables()[row.index()].name + ": " +
                 sqlite3_errstr(rc));
        return false;
    }

    void publish(std::uint64_t processed) {
        if (processed == committed_.load(std::memory_order_relaxed)) return;
        {
            std::lock_guard lock(mutex_);
            committed_.store(processed, std::memory_order_release);
        }
        cv_.notify_all();
    }

    void run() {
        const auto interval = std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(options_.commitIntervalS));
        const auto idle = std::chrono::duration<double>(options_.idleSleepS);
        bool inTransaction = false;
        std::size_t rowsInTransaction = 0;
        std::uint64_t insertedInTransaction = 0;
        Clock::time_point transactionStart{};
        std::uint64_t processed = 0;
        RecordRow row;
        std::string error;
        const auto commit = [&] {
            if (db_.tryExec("COMMIT", error)) {
                written_ += insertedInTransaction;
                ++commits_;
            } else {
                setError("commit: " + error);
                failed_ += insertedInTransaction;
                db_.tryExec("ROLLBACK", error);
            }
            // The pop loop stops at commitRows rows: without this reset the writer would never
            // take another row after its first full batch, and flush() would wait forever.
            inTransaction = false;
            rowsInTransaction = 0;
            insertedInTransaction = 0;
        };
        for (;;) {
            const bool stopping = stop_.load(std::memory_order_acquire);
            std::size_t popped = 0;
            // Up to a few hundred rows between looks at the clock.
            while (popped < 256 && rowsInTransaction < options_.commitRows && queue_.tryPop(row)) {
                if (!inTransaction) {
                    if (!db_.tryExec("BEGIN", error)) setError("begin: " + error);
                    inTransaction = true;
                    rowsInTransaction = 0;
                    insertedInTransaction = 0;
                    transactionStart = Clock::now();
                }
                if (insert(row))
                    ++insertedInTransaction;
                else
                    ++failed_;
                ++popped;
                ++rowsInTransaction;
                ++processed;
            }
            if (inTransaction) {
                const std::uint64_t target = flushTarget_.load(std::memory_order_acquire);
                const bool flushDue = target > committed_.load() && processed >= target;
                if (rowsInTransaction >= options_.commitRows ||
                    Clock::now() - transactionStart >= interval || flushDue ||
                    (stopping && popped == 0))
                    commit();
            }
            if (!inTransaction) publish(processed);
            if (stopping && popped == 0 && !inTransaction && queue_.popped() >= queue_.pushed())
                break;
            if (popped == 0) std::this_thread::sleep_for(idle);
        }
        {
            std::lock_guard lock(mutex_);
            finished_ = true;
        }
        cv_.notify_all();
    }

    RunRecorderOptions options_;
    RecordQueue<RecordRow>& queue_;
    sqlite::Database db_;
    std::vector<std::unique_ptr<sqlite::Statement>> inserts_;
    std::thread thread_;
    std::atomic<bool> stop_{false};
    std::atomic<std::uint64_t> flushTarget_{0};
    std::atomic<std::uint64_t> committed_{0};  ///< rows taken from the queue and settled
    std::atomic<std::uint64_t> written_{0};
    std::atomic<std::uint64_t> failed_{0};
    std::atomic<std::uint64_t> commits_{0};
    mutable std::mutex mutex_;
    std::condition_variable cv_;
    bool finished_ = false;
    std::string lastError_;
};

// ---------------------------------------------------------------------------------------------

namespace {

std::size_t checkedCapacity(const RunRecorderOptions& options) {
    if (!(options.commitIntervalS > 0.0) || options.commitRows == 0 ||
        !(options.idleSleepS > 0.0) || !(options.busyTimeoutS >= 0.0))
        throw std::invalid_argument(
            "run recorder: commit interval, commit rows and idle sleep must be positive");
    return options.queueCapacity;
}

void prepareFile(const std::filesystem::path& path, bool replace) {
    namespace fs = std::filesystem;
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    // symlink_status: a link at the path is the entry that exists (and is removed), never
    // its target. (A directory others can write to needs more: see RecordDirectory.)
    if (fs::exists(fs::symlink_status(path))) {
        if (!replace) throw std::runtime_error("run record " + path.string() + " already exists");
        fs::remove(path);
    }
    std::error_code ignored;
    fs::remove(path.string() + "-wal", ignored);
    fs::remove(path.string() + "-shm", ignored);
}

}  // namespace

RunRecorder::RunRecorder(const std::filesystem::path& databasePath, const RunHeader& header,
                         const RunRecorderOptions& options)
    : path_(databasePath), queue_(checkedCapacity(options)) {
    if (options.recordRateHz < 0.0 || !std::isfinite(options.recordRateHz))
        throw std::invalid_argument("run recorder: the record rate must be 0 (full) or positive");
    recordPeriodS_ = options.recordRateHz > 0.0 ? 1.0 / options.recordRateHz : 0.0;
    for (auto& next : nextKeptS_) next.store(-HUGE_VAL, std::memory_order_relaxed);
    prepareFile(path_, options.replaceExisting);
    writer_ = std::make_unique<Writer>(path_, header, options, queue_);
    open_.store(true, std::memory_order_release);
}

RunRecorder::~RunRecorder() {
    try {
        close();
    } catch (...) {
        // The destructor must not throw; the rows are committed as far as they go.
    }
}

bool RunRecorder::keepAtRecordRate(const RecordRow& row) noexcept {
    double timeS = 0.0;
    std::size_t stream = 0;
    if (const auto* c = std::get_if<CommandRow>(&row)) {
        // A row that orders no winch pulses carries leg setpoints only (an order of no pulses
        // leaves the card as it is): decimated. Every winch order is kept.
        for (int i = 0; i < kAxes; ++i)
            if (c->winchPulses[i] != 0 || c->winchFrequencyHz[i] != 0.0) return true;
        timeS = c->timeS;
        stream = 0;
    } else if (const auto* m = std::get_if<MeasurementRow>(&row)) {
        timeS = m->timeS;
        stream = 1;
    } else if (const auto* e = std::get_if<ErrorRow>(&row)) {
        timeS = e->timeS;
        stream = 2;
    } else {
        return true;
    }
    // Within a microsecond of the grid counts as on it (row times are sums of periods).
    constexpr double kSlackS = 1e-6;
    const double next = nextKeptS_[stream].load(std::memory_order_relaxed);
    if (timeS + kSlackS < next) return false;
    // On the grid of periods while the rows come steadily; from this row after a gap.
    nextKeptS_[stream].store(
        timeS - next < recordPeriodS_ ? next + recordPeriodS_ : timeS + recordPeriodS_,
        std::memory_order_relaxed);
    return true;
}

bool RunRecorder::record(const RecordRow& row) noexcept {
    if (recordPeriodS_ > 0.0 && open_.load(std::memory_order_acquire) && !keepAtRecordRate(row)) {
        decimated_.fetch_add(1, std::memory_order_relaxed);
        return true;
    }
    if (open_.load(std::memory_order_acquire) && queue_.tryPush(row)) return true;
    dropped_.fetch_add(1, std::memory_order_relaxed);
    droppedByKind_[row.index()].fetch_add(1, std::memory_order_relaxed);
    return false;
}

void RunRecorder::flush() {
    if (writer_) writer_->flush(queue_.pushed());
}

void RunRecorder::close() {
    if (!writer_) return;
    open_.store(false, std::memory_order_release);
    writer_->stop();
    writer_->writeTotals(dropped_.load());
    writer_->foldWal();
    finalStats_ = stats();
    finalError_ = writer_->lastError();
    writer_.reset();  // closes the database
}

std::uint64_t RunRecorder::pendingRows() const {
    if (!writer_) return 0;
    return queue_.pushed() - writer_->committed();
}

RecorderStats RunRecorder::stats() const {
    if (!writer_) return finalStats_;
    RecorderStats s;
    s.queued = queue_.pushed();
    s.dropped = dropped_.load();
    s.decimated = decimated_.load();
    for (std::size_t k = 0; k < kRowKinds; ++k) s.droppedByKind[k] = droppedByKind_[k].load();
    s.written = writer_->written();
    s.failed = writer_->failed();
    s.commits = writer_->commits();
    return s;
}

std::string RunRecorder::lastError() const {
    return writer_ ? writer_->lastError() : finalError_;
}

}  // namespace m3::records
