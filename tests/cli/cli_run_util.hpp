// Runs of `granpipe run` that a test interrupts at a chosen point (GRANPIPE_TEST_SIGNAL,
// run/test_signal.hpp: no sleeps, no races), and the comparison of two run directories
// file by file, byte for byte.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "cli_test_util.hpp"
#include "run/checkpoint.hpp"

namespace granpipe::testing {

inline const std::string kQuiet = " -q --no-figures --no-analysis";

/// A sanitizer build runs the engine some ten times slower: its runs are made shorter (the
/// same checks, on fewer steps or grains), so that `make test` stays within minutes.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

/// `n` steps, a third of them in a sanitizer build.
inline int scaled(int n) {
    return kSanitized ? n / 3 : n;
}

/// The name of the snapshot of `step` in a run directory.
inline std::string snapshot_name(int step) {
    char name[40];
    std::snprintf(name, sizeof name, "snapshots/step_%010d.csv", step);
    return name;
}

/// `granpipe ARGS` in `cwd` with GRANPIPE_TEST_SIGNAL=`signal` (none when empty).
inline CliResult run_cli_signalled(const std::string& signal, const std::string& args,
                                   const fs::path& cwd) {
    if (signal.empty()) return run_cli(args, cwd);
    ::setenv("GRANPIPE_TEST_SIGNAL", signal.c_str(), 1);
    const CliResult r = run_cli(args, cwd);
    ::unsetenv("GRANPIPE_TEST_SIGNAL");
    return r;
}

/// The exit status of a process killed by `sig`, as run_cli reports it.
inline int killed_by(int sig) {
    return 128 + sig;
}

/// A granpipe process of the test's own (not through a shell), for runs that stop
/// themselves (STOP@N) and wait for the test to act and continue them.
class SpawnedRun {
  public:
    SpawnedRun(const std::vector<std::string>& args, const fs::path& cwd,
               const std::string& signal) {
        log_ = cwd / ".spawned-output";
        pid_ = fork();
        if (pid_ == 0) {
            if (chdir(cwd.c_str()) != 0) _exit(126);
            if (!signal.empty()) setenv("GRANPIPE_TEST_SIGNAL", signal.c_str(), 1);
            if (!freopen(log_.c_str(), "w", stdout) || dup2(fileno(stdout), 2) < 0) _exit(126);
            std::vector<char*> argv;
            const std::string bin = granpipe_bin();
            argv.push_back(const_cast<char*>(bin.c_str()));
            for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
            argv.push_back(nullptr);
            execv(bin.c_str(), argv.data());
            _exit(127);
        }
    }
    ~SpawnedRun() {
        if (pid_ > 0 && !reaped_) {
            kill(pid_, SIGKILL);
            waitpid(pid_, nullptr, 0);
        }
    }
    /// Waits until the process has stopped itself; false if it ended instead.
    bool wait_stopped() {
        int status = 0;
        if (waitpid(pid_, &status, WUNTRACED) != pid_) return false;
        if (WIFSTOPPED(status)) return true;
        reaped_ = true;
        status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        return false;
    }
    /// Sends `sig` (if any), then SIGCONT.
    void resume(int sig = 0) {
        if (sig != 0) kill(pid_, sig);
        kill(pid_, SIGCONT);
    }
    /// The exit status (or 128 + signal), once it has ended.
    int wait_exit() {
        if (!reaped_) {
            int status = 0;
            while (waitpid(pid_, &status, 0) == pid_ && WIFSTOPPED(status)) kill(pid_, SIGCONT);
            reaped_ = true;
            status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        }
        return status_;
    }
    std::string output() const { return read_text(log_); }

  private:
    pid_t pid_ = -1;
    bool reaped_ = false;
    int status_ = -1;
    fs::path log_;
};

/// Every file under `dir`, by path relative to it.
inline std::set<std::string> files_under(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (e.is_regular_file()) names.insert(fs::relative(e.path(), dir).string());
    }
    return names;
}

/// Every file's content under `dir`, by relative path (to tell that nothing changed).
inline std::map<std::string, std::string> contents_under(const fs::path& dir) {
    std::map<std::string, std::string> all;
    for (const auto& name : files_under(dir)) all[name] = read_text(dir / name);
    return all;
}

/// The checkpoint's state without its run id, as bytes (two runs of one scenario and seed
/// differ only in their ids).
inline std::string checkpoint_state(const fs::path& file, const fs::path& scratch) {
    Checkpoint c = read_checkpoint(file);
    c.run_id = "-";
    write_checkpoint(scratch, c);
    return read_text(scratch);
}

/// The same files in both run directories, each byte for byte: the tables, final.csv,
/// config.toml, snapshots and trajectories; checkpoints in their state (run.json and
/// summary.json hold the run's id and timings, so they differ, and so does index.html,
/// which shows the timings).
inline void expect_same_run(const fs::path& a, const fs::path& b) {
    const std::set<std::string> names = files_under(a);
    EXPECT_EQ(names, files_under(b)) << a << " and " << b << " hold other files";
    for (const auto& name : names) {
        if (name == "run.json" || name == "summary.json" || name == "index.html" ||
            !fs::exists(b / name))
            continue;
        if (name == "checkpoint.bin") {
            EXPECT_EQ(checkpoint_state(a / name, a.parent_path() / "ckpt-a"),
                      checkpoint_state(b / name, b.parent_path() / "ckpt-b"))
                << "checkpoint.bin differs";
            continue;
        }
        EXPECT_TRUE(read_text(a / name) == read_text(b / name)) << name << " differs";
    }
}

}  // namespace granpipe::testing
