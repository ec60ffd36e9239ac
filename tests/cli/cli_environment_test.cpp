// The environment refusing (a directory that cannot be created, a read-only directory, a
// name too long, a full disk, a directory where a file should be): exit status 3 and one
// line naming the path and the cause, never "internal error". The run directory stays
// resumable where one was begun.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>

#include "cli_run_util.hpp"

namespace granpipe::testing {
namespace {

void expect_environment_error(const CliResult& r, const std::vector<std::string>& words) {
    EXPECT_EQ(r.status, 3) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
    for (const auto& w : words) EXPECT_NE(r.output.find(w), std::string::npos) << r.output;
}

TEST(CliEnvironment, OutUnderARegularFile) {
    ScratchDir dir;
    std::ofstream(dir / "plain") << "a file, not a directory\n";
    expect_environment_error(run_cli("run --steps 10 --out plain/r" + kQuiet, dir.path()),
                             {"plain/r", "Not a directory"});
}

TEST(CliEnvironment, ANameTooLong) {
    ScratchDir dir;
    const std::string name(300, 'n');
    expect_environment_error(run_cli("run --steps 10 --out " + name + kQuiet, dir.path()),
                             {"File name too long"});
}

/// A directory nobody may write into: mode 0555 for a user; for root (whom modes do not
/// stop) the immutable attribute. Skips the test where neither works.
class ReadOnlyDir {
  public:
    explicit ReadOnlyDir(const fs::path& path) : path_(path) {
        fs::create_directories(path_);
        if (::geteuid() != 0) {
            ::chmod(path_.c_str(), 0555);
        } else {
            immutable_ =
                std::system(("chattr +i '" + path_.string() + "' 2>/dev/null").c_str()) == 0;
        }
        std::ofstream probe(path_ / "probe");
        writable_ = static_cast<bool>(probe);
        probe.close();
        if (writable_) fs::remove(path_ / "probe");
    }
    ~ReadOnlyDir() {
        if (immutable_) std::system(("chattr -i '" + path_.string() + "'").c_str());
        ::chmod(path_.c_str(), 0755);
    }
    bool read_only() const { return !writable_; }

  private:
    fs::path path_;
    bool immutable_ = false, writable_ = true;
};

TEST(CliEnvironment, OutInAReadOnlyDirectory) {
    ScratchDir dir;
    const ReadOnlyDir locked(dir / "locked");
    if (!locked.read_only()) GTEST_SKIP() << "no way to make a read-only directory here";
    expect_environment_error(run_cli("run --steps 10 --out locked/r" + kQuiet, dir.path()),
                             {"locked/r"});
}

/// A run of 4,000 steps, paused at step 2,000 for the test to change its directory, then
/// continued: the status and output of the rest.
CliResult run_with_pause(const fs::path& cwd, const std::function<void(const fs::path&)>& change) {
    SpawnedRun run({"run", "--steps", "4000", "--out", "r", "--set", "output.checkpoint_every=1000",
                    "-q", "--no-figures", "--no-analysis"},
                   cwd, "STOP@2000");
    CliResult r;
    if (!run.wait_stopped()) {
        ADD_FAILURE() << "the run did not pause: " << run.output();
        return r;
    }
    change(cwd / "r");
    run.resume();
    r.status = run.wait_exit();
    r.output = run.output();
    return r;
}

TEST(CliEnvironment, CheckpointBinADirectory) {
    ScratchDir dir;
    const CliResult r = run_with_pause(dir.path(), [](const fs::path& run) {
        fs::remove(run / "checkpoint.bin");
        fs::create_directory(run / "checkpoint.bin");
    });
    expect_environment_error(r, {"checkpoint.bin", "Is a directory"});
    // And a resume that finds a directory there says so too.
    expect_environment_error(run_cli("run --resume r" + kQuiet, dir.path()),
                             {"checkpoint.bin", "is a directory"});
}

TEST(CliEnvironment, AFullDisk) {
    // /dev/full answers every write with ENOSPC: the next checkpoint is written into it.
    if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
    ScratchDir dir;
    const CliResult r = run_with_pause(dir.path(), [](const fs::path& run) {
        fs::create_symlink("/dev/full", run / "checkpoint.bin.part");
    });
    expect_environment_error(r, {"checkpoint.bin.part", "No space left on device"});
    // The checkpoint of step 2,000 is still there: with room again, the run continues.
    fs::remove(dir / "r" / "checkpoint.bin.part");
    const CliResult resumed = run_cli("run --resume r" + kQuiet, dir.path());
    EXPECT_EQ(resumed.status, 0) << resumed.output;
}

}  // namespace
}  // namespace granpipe::testing
