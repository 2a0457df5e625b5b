#pragma once
// Runs a program as a user would (fork + exec, no shell, so any bytes pass as arguments), with
// its stdout and stderr captured and a wall-clock limit; tells an exit from a signal.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace m3::test {

struct ProcessRun {
    int exitCode = -1;  ///< when it exited
    int signal = 0;     ///< when a signal ended it (0: it exited)
    bool timedOut = false;
    std::string out;
    std::string err;
};

inline std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// `program args...`; stdout and stderr go through files in `tempDir` (one pair per process,
/// ctest runs tests in parallel). A run longer than `timeoutS` is killed (timedOut, signal).
inline ProcessRun runProcess(const std::string& program, const std::vector<std::string>& args,
                             const std::string& tempDir, double timeoutS = 60.0) {
    const std::string stem = tempDir + "run_" + std::to_string(getpid()) + "_";
    const std::string outPath = stem + "out.txt";
    const std::string errPath = stem + "err.txt";
    ProcessRun run;
    // Everything the child needs is built before fork: after it, only async-signal-safe calls.
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t child = fork();
    if (child < 0) return run;
    if (child == 0) {
        const int out = open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (out < 0 || err < 0) _exit(127);
        dup2(out, 1);
        dup2(err, 2);
        execv(argv[0], argv.data());
        _exit(127);
    }
    const auto start = std::chrono::steady_clock::now();
    int status = 0;
    for (;;) {
        const pid_t done = waitpid(child, &status, WNOHANG);
        if (done == child) break;
        const double elapsedS =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (elapsedS > timeoutS && !run.timedOut) {
            run.timedOut = true;
            kill(child, SIGKILL);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (WIFEXITED(status)) run.exitCode = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
    run.out = slurp(outPath);
    run.err = slurp(errPath);
    std::remove(outPath.c_str());
    std::remove(errPath.c_str());
    return run;
}

}  // namespace m3::test
