#pragma once
// Writing a run's outputs safely (issue 8): never through a symbolic link planted at an
// output's name, never half written, never over an earlier record unless asked, never two
// runs into one directory at once.
//
// One file (a CSV, a summary): AtomicFile writes a temporary in the target's own directory,
// created with O_CREAT | O_EXCL (which never follows a link) under a fresh random name, then
// rename()s it over the target. rename() replaces whatever directory entry has the target's
// name (a planted link included) and never writes through it; a reader sees the old file or
// the whole new one.
//
// A run's record directory (run.sqlite, summary.json, plots): RecordDirectory. SQLite
// creates run.sqlite and then its -wal, -shm (and -journal) by name, with O_CREAT but without
// O_EXCL, so a link planted at any of those names would be followed; checking with lstat()
// before the open is a race. So the run writes all its files in a folder of its own inside
// the directory, made by mkdtemp() (mode 0700: no other user can plant a name there), and
// publish() renames them into the directory at the end. A run killed with SIGKILL leaves its
// record in that folder, `unfinished-run-XXXXXX/`, where the next run finds it (and refuses
// to start unless told to overwrite).
#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace m3::records {

/// A well-formed request refused for the state of the directory.
struct OutputRefused : std::runtime_error {
    enum class Why {
        InUse,        ///< another run holds the directory
        HoldsRecord,  ///< an earlier record is there and overwriting was not asked for
        Unsafe,       ///< e.g. a link where the lock file must be
    };
    OutputRefused(Why reason, const std::string& what) : std::runtime_error(what), why(reason) {}
    Why why;
};

/// One output file written to a temporary beside it and renamed over it by commit(). Without
/// commit() (an error, an exception) the temporary is removed and the target left as it was.
/// Errors throw std::system_error naming the file.
class AtomicFile {
  public:
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// Buffered; the stream's failbit is set when a write fails (commit() then throws).
    std::ostream& stream();
    void write(std::string_view text) { stream() << text; }
    /// Flushes, syncs, closes and renames the temporary over the target.
    void commit();

    const std::filesystem::path& target() const { return target_; }
    const std::filesystem::path& temporary() const { return temporary_; }

  private:
    class Buffer;

    std::filesystem::path target_;
    std::filesystem::path temporary_;
    int fd_ = -1;
    std::unique_ptr<Buffer> buffer_;
    std::unique_ptr<std::ostream> stream_;
};

/// The whole of `contents` as `target`, through AtomicFile.
void writeFileAtomically(const std::filesystem::path& target, std::string_view contents);

/// The directory of one run's record, held for the object's lifetime.
class RecordDirectory {
  public:
    /// `recordNames`: the names a record of this kind consists of (e.g. run.sqlite,
    /// run.sqlite-wal, summary.json, the plots), in the order publish() moves them (the last,
    /// e.g. summary.json, says the record is complete). The directory must exist.
    ///
    /// Takes the directory's run lock (flock() on `.m3-run.lock`, which also holds the
    /// holder's pid) and keeps it until destruction; refuses (OutputRefused) when another run
    /// holds it, naming that run's pid, or when the directory holds a record (any of
    /// `recordNames`, a link so named included, or a non-empty folder an unfinished or
    /// interrupted run left) and `overwrite` is false. Then makes the run's private folder.
    RecordDirectory(std::filesystem::path dir, std::vector<std::string> recordNames,
                    bool overwrite);
    /// Without publish(): removes the private folder if the run wrote nothing in it, and
    /// leaves it (an unfinished record) otherwise. Releases the lock.
    ~RecordDirectory();
    RecordDirectory(const RecordDirectory&) = delete;
    RecordDirectory& operator=(const RecordDirectory&) = delete;

    const std::filesystem::path& dir() const { return dir_; }
    /// Where the run writes `name` (inside the private folder).
    std::filesystem::path staged(const std::string& name) const { return staging_ / name; }
    const std::filesystem::path& stagingDir() const { return staging_; }

    /// Moves the run's files into the directory. With overwrite, an earlier record is first
    /// moved aside (into `replaced-run-XXXXXX/`), and removed once the new one is in place,
    /// so the directory never mixes files of two runs. Without overwrite, a name that
    /// appeared in the directory during the run is not replaced: publish() throws
    /// OutputRefused and the run's files stay in the private folder.
    void publish();

    /// The entries of `dir` that belong to a record (for messages and tests).
    std::vector<std::string> existingRecord() const;

  private:
    std::filesystem::path dir_;
    std::vector<std::string> recordNames_;
    bool overwrite_ = false;
    int lockFd_ = -1;
    std::filesystem::path staging_;
    bool published_ = false;
};

}  // namespace m3::records
