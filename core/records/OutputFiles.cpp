#include "core/records/OutputFiles.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <streambuf>
#include <system_error>

namespace m3::records {
namespace fs = std::filesystem;

namespace {

constexpr const char* kLockName = ".m3-run.lock";
constexpr const char* kUnfinishedPrefix = "unfinished-run-";
constexpr const char* kReplacedPrefix = "replaced-run-";

[[noreturn]] void fail(const std::string& what, const fs::path& path, int error = errno) {
    throw std::system_error(error, std::generic_category(), what + " " + path.string());
}

/// The process's umask without setting it (umask() would, for a moment, for every thread).
mode_t processUmask() {
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == "Umask:") {
            std::string octal;
            status >> octal;
            return static_cast<mode_t>(std::strtoul(octal.c_str(), nullptr, 8));
        }
        status.ignore(4096, '\n');
    }
    return 022;
}

/// What mkdtemp()/mkstemp() fill in: `prefix` + XXXXXX in `dir`.
std::string templateIn(const fs::path& dir, const std::string& prefix) {
    return (dir / (prefix + "XXXXXX")).string();
}

void syncPath(const fs::path& path, bool directory) {
    const int fd =
        ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | (directory ? O_DIRECTORY : 0));
    if (fd < 0) fail("cannot open", path);
    const int rc = ::fsync(fd);
    const int error = errno;
    ::close(fd);
    if (rc != 0) fail("cannot sync", path, error);
}

bool startsWith(const std::string& s, const char* prefix) {
    return s.rfind(prefix, 0) == 0;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

class AtomicFile::Buffer : public std::streambuf {
  public:
    explicit Buffer(int fd) : fd_(fd) { setp(data_.data(), data_.data() + data_.size()); }

  protected:
    int_type overflow(int_type c) override {
        if (!drain()) return traits_type::eof();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override { return drain() ? 0 : -1; }

  private:
    bool drain() {
        const char* p = pbase();
        while (p < pptr()) {
            const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) return false;
            p += n;
        }
        setp(data_.data(), data_.data() + data_.size());
        return true;
    }

    int fd_;
    std::array<char, 1 << 16> data_{};
};

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
    const fs::path dir = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
    std::string prefix = ".";
    prefix += target_.filename().string();
    prefix += '.';
    std::string name = templateIn(dir, prefix);
    // mkostemp: O_CREAT | O_EXCL under a fresh name, so nothing planted is ever followed.
    fd_ = ::mkostemp(name.data(), O_CLOEXEC);
    if (fd_ < 0) fail("cannot create a temporary for", target_);
    temporary_ = name;
    ::fchmod(fd_, 0666 & ~processUmask());  // mkostemp's 0600: give the file the usual mode
    buffer_ = std::make_unique<Buffer>(fd_);
    stream_ = std::make_unique<std::ostream>(buffer_.get());
}

AtomicFile::~AtomicFile() {
    if (fd_ >= 0) {
        ::close(fd_);
        ::unlink(temporary_.c_str());
    }
}

std::ostream& AtomicFile::stream() {
    return *stream_;
}

void AtomicFile::commit() {
    if (fd_ < 0) return;
    stream_->flush();
    if (!*stream_) fail("cannot write", target_, errno ? errno : EIO);
    if (::fsync(fd_) != 0) fail("cannot sync", target_);
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) {
        const int error = errno;
        ::unlink(temporary_.c_str());
        fail("cannot write", target_, error);
    }
    if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
        const int error = errno;
        ::unlink(temporary_.c_str());
        fail("cannot rename the temporary over", target_, error);
    }
}

void writeFileAtomically(const fs::path& target, std::string_view contents) {
    AtomicFile file(target);
    file.write(contents);
    file.commit();
}

// ---------------------------------------------------------------------------------------------

RecordDirectory::RecordDirectory(fs::path dir, std::vector<std::string> recordNames, bool overwrite)
    : dir_(std::move(dir)), recordNames_(std::move(recordNames)), overwrite_(overwrite) {
    const fs::path lockPath = dir_ / kLockName;
    lockFd_ = ::open(lockPath.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (lockFd_ < 0) {
        if (errno == ELOOP)
            throw OutputRefused(
                OutputRefused::Why::Unsafe,
                lockPath.string() + " is a symbolic link; refusing to use it as the run lock");
        fail("cannot open the run lock", lockPath);
    }
    struct stat st {};
    if (::fstat(lockFd_, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(lockFd_);
        lockFd_ = -1;
        throw OutputRefused(OutputRefused::Why::Unsafe,
                            lockPath.string() + " is not a regular file; refusing to use it");
    }
    // flock(): per open file description, so that it also keeps a second run in this same
    // process out (a POSIX record lock would not); the kernel drops it when the holder dies,
    // SIGKILL included. The holder writes its pid into the file for the refusal to name.
    if (::flock(lockFd_, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        std::array<char, 32> text{};
        const ssize_t n = ::pread(lockFd_, text.data(), text.size() - 1, 0);
        ::close(lockFd_);
        lockFd_ = -1;
        if (error != EWOULDBLOCK) fail("cannot lock", lockPath, error);
        const long pid = n > 0 ? std::strtol(text.data(), nullptr, 10) : 0;
        throw OutputRefused(OutputRefused::Why::InUse,
                            dir_.string() + " is in use by another run" +
                                (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) +
                                "; two runs never write into one directory");
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(lockFd_, 0) != 0 ||
        ::pwrite(lockFd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
        // The pid is for the refusal's message; the lock itself holds.
    }

    const std::vector<std::string> earlier = existingRecord();
    if (!earlier.empty() && !overwrite_) {
        std::string names;
        for (const std::string& n : earlier) names += (names.empty() ? "" : ", ") + n;
        ::close(lockFd_);
        lockFd_ = -1;
        throw OutputRefused(OutputRefused::Why::HoldsRecord,
                            dir_.string() + " holds a record already (" + names +
                                "); a new run does not replace it");
    }
    std::string staging = templateIn(dir_, kUnfinishedPrefix);
    if (::mkdtemp(staging.data()) == nullptr) {
        const int error = errno;
        ::close(lockFd_);
        lockFd_ = -1;
        fail("cannot make the run's folder in", dir_, error);
    }
    staging_ = staging;
}

RecordDirectory::~RecordDirectory() {
    if (!published_ && !staging_.empty()) {
        std::error_code ec;
        if (fs::is_empty(staging_, ec) && !ec) fs::remove(staging_, ec);
    }
    if (lockFd_ >= 0) {
        if (::ftruncate(lockFd_, 0) != 0) {
            // Only the pid for people goes stale; the lock ends with the descriptor.
        }
        ::close(lockFd_);
    }
}

std::vector<std::string> RecordDirectory::existingRecord() const {
    std::vector<std::string> found;
    for (const std::string& name : recordNames_) {
        std::error_code ec;
        if (fs::exists(fs::symlink_status(dir_ / name, ec))) found.push_back(name);
    }
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir_, ec)) {
        const std::string name = e.path().filename().string();
        // A run killed before it wrote anything leaves an empty folder: not a record.
        std::error_code empty;
        if ((startsWith(name, kUnfinishedPrefix) || startsWith(name, kReplacedPrefix)) &&
            e.path() != staging_ && !(fs::is_empty(e.path(), empty) && !empty))
            found.push_back(name);
    }
    return found;
}

void RecordDirectory::publish() {
    if (published_) return;
    // The run's files, in the record's order (its last name says the record is complete).
    std::vector<std::string> files;
    for (const fs::directory_entry& e : fs::directory_iterator(staging_))
        files.push_back(e.path().filename().string());
    const auto rank = [&](const std::string& name) {
        return std::find(recordNames_.begin(), recordNames_.end(), name) - recordNames_.begin();
    };
    std::sort(files.begin(), files.end(), [&](const std::string& a, const std::string& b) {
        return rank(a) != rank(b) ? rank(a) < rank(b) : a < b;
    });

    fs::path aside;
    if (overwrite_) {
        const std::vector<std::string> earlier = existingRecord();
        if (!earlier.empty()) {
            std::string name = templateIn(dir_, kReplacedPrefix);
            if (::mkdtemp(name.data()) == nullptr) fail("cannot make a folder in", dir_);
            aside = name;
            for (const std::string& n : earlier)
                if (::rename((dir_ / n).c_str(), (aside / n).c_str()) != 0)
                    fail("cannot move the earlier record aside:", dir_ / n);
        }
    } else {
        for (const std::string& n : files) {
            std::error_code ec;
            if (fs::exists(fs::symlink_status(dir_ / n, ec)))
                throw OutputRefused(OutputRefused::Why::HoldsRecord,
                                    (dir_ / n).string() +
                                        " appeared during the run; the run's record stays in " +
                                        staging_.string());
        }
    }
    for (const std::string& n : files) {
        const fs::path from = staging_ / n;
        const fs::path to = dir_ / n;
        syncPath(from, false);
        // rename() replaces the entry at `to` (a link planted there included) and never
        // writes through it; without overwrite it may not replace anything at all.
        const int rc = overwrite_ ? ::rename(from.c_str(), to.c_str())
                                  : ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(),
                                                RENAME_NOREPLACE);
        if (rc != 0) {
            if (errno == EEXIST)
                throw OutputRefused(OutputRefused::Why::HoldsRecord,
                                    to.string() + " appeared during the run; " + n +
                                        " and what follows it stay in " + staging_.string());
            fail("cannot move the run's file into place:", to);
        }
    }
    syncPath(dir_, true);
    published_ = true;
    std::error_code ec;
    fs::remove(staging_, ec);
    if (!aside.empty()) fs::remove_all(aside, ec);
    // Empty folders of runs killed before they wrote anything (rmdir() takes only those).
    for (const fs::directory_entry& e : fs::directory_iterator(dir_, ec)) {
        const std::string name = e.path().filename().string();
        if (startsWith(name, kUnfinishedPrefix) || startsWith(name, kReplacedPrefix))
            ::rmdir(e.path().c_str());
    }
}

}  // namespace m3::records
