// Running the granpipe binary from tests: a scratch directory per test, the command's
// exit status and output captured.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace granpipe::testing {

namespace fs = std::filesystem;

inline std::string granpipe_bin() {
    const char* bin = std::getenv("GRANPIPE_BIN");
    return bin ? bin : "granpipe";
}

inline std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

struct CliResult {
    int status = -1;     ///< exit status, or 128 + signal
    std::string output;  ///< stdout and stderr together
};

/// A fresh directory under the system temp dir, removed at the end of the test.
class ScratchDir {
  public:
    /// Named after the running test, or `name` (outside a test, e.g. in SetUpTestSuite).
    explicit ScratchDir(std::string name = {}) {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        if (name.empty() && info) name = std::string(info->test_suite_name()) + "-" + info->name();
        path_ = fs::temp_directory_path() / ("granpipe-" + name + "-" + std::to_string(::getpid()));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~ScratchDir() { fs::remove_all(path_); }
    const fs::path& path() const { return path_; }
    fs::path operator/(const std::string& name) const { return path_ / name; }

  private:
    fs::path path_;
};

/// Runs `granpipe ARGS` in `cwd` through the shell (ARGS is shell text).
inline CliResult run_cli(const std::string& args, const fs::path& cwd) {
    const fs::path log = cwd / ".cli-output";
    const std::string cmd = "cd '" + cwd.string() + "' && '" + granpipe_bin() + "' " + args +
                            " > '" + log.string() + "' 2>&1 < /dev/null";
    const int raw = std::system(cmd.c_str());
    CliResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.output = read_text(log);
    fs::remove(log);
    return r;
}

/// `program script` run in `cwd`, with `text` as the script named `name`.
inline CliResult run_script(const std::string& program, const std::string& text,
                            const fs::path& cwd, const std::string& name) {
    const fs::path script = cwd / name;
    std::ofstream(script) << text;
    const fs::path log = cwd / (name + ".out");
    const std::string cmd = "cd '" + cwd.string() + "' && " + program + " '" + script.string() +
                            "' > '" + log.string() + "' 2>&1 < /dev/null";
    const int raw = std::system(cmd.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw), read_text(log)};
}

/// A LAMMPS input run by `lmp` (which exits with an error if it loses atoms).
inline CliResult run_lammps(const std::string& input, const fs::path& cwd,
                            const std::string& name) {
    return run_script("lmp -log none -in", input, cwd, name);
}

inline bool lammps_installed() {
    return std::system("command -v lmp > /dev/null 2>&1") == 0;
}

}  // namespace granpipe::testing
