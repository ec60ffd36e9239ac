// AtomicFile: the target appears only on commit, complete; never a partial file.
#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "core/error.hpp"
#include "support/input_error_util.hpp"

namespace granpipe {
namespace {

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(AtomicFile, UncommittedLeavesNoFile) {
    const test::ScratchDir dir;
    const auto target = dir.path() / "out.csv";
    {
        AtomicFile file(target);
        file.stream() << "half a table";
        EXPECT_TRUE(std::filesystem::exists(file.temp_path()));
        EXPECT_FALSE(std::filesystem::exists(target));
    }
    EXPECT_FALSE(std::filesystem::exists(target));
    EXPECT_FALSE(std::filesystem::exists(AtomicFile::temp_path_for(target)));
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(AtomicFile, CommitPublishesTheWholeContent) {
    const test::ScratchDir dir;
    const auto target = dir.path() / "out.csv";
    {
        AtomicFile file(target);
        file.stream() << "a,b\n1,2\n";
        file.commit();
    }
    EXPECT_EQ(slurp(target), "a,b\n1,2\n");
    EXPECT_FALSE(std::filesystem::exists(AtomicFile::temp_path_for(target)));
}

TEST(AtomicFile, OldContentStaysUntilCommit) {
    const test::ScratchDir dir;
    const auto target = dir.write("out.csv", "old");
    {
        AtomicFile file(target);
        file.stream() << "new";
        file.stream().flush();
        EXPECT_EQ(slurp(target), "old");
    }
    EXPECT_EQ(slurp(target), "old");  // abandoned: the old file survives
    write_file_atomically(target, "new");
    EXPECT_EQ(slurp(target), "new");
}

TEST(AtomicFile, MovedFileCommitsOnce) {
    const test::ScratchDir dir;
    const auto target = dir.path() / "out.txt";
    AtomicFile first(target);
    first.stream() << "x";
    AtomicFile second(std::move(first));
    second.commit();
    EXPECT_EQ(slurp(target), "x");
}

std::string environment_error(const std::function<void()>& action) {
    return test::error_message<EnvironmentError>(action);
}

TEST(AtomicFile, AMissingDirectoryIsAnEnvironmentErrorNamingPathAndCause) {
    EXPECT_EQ(environment_error([] { AtomicFile("/nonexistent/dir/out.csv"); }),
              "cannot write '/nonexistent/dir/out.csv.part': No such file or directory");
    const test::ScratchDir dir;
    const auto plain = dir.write("plain", "a file");
    EXPECT_EQ(environment_error([&] { write_file_atomically(plain / "out.csv", "x"); }),
              "cannot write '" + (plain / "out.csv.part").string() + "': Not a directory");
}

TEST(AtomicFile, AFullDiskIsAnEnvironmentError) {
    // /dev/full fails every write with ENOSPC, as a full disk does.
    if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
    const test::ScratchDir dir;
    const auto target = dir.path() / "out.csv";
    std::filesystem::create_symlink("/dev/full", AtomicFile::temp_path_for(target));
    const std::string message =
        environment_error([&] { write_file_atomically(target, std::string(1 << 16, 'x')); });
    EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
    EXPECT_NE(message.find("out.csv.part"), std::string::npos) << message;
    EXPECT_FALSE(std::filesystem::exists(target));
}

TEST(AtomicFile, ADirectoryInTheTargetsPlaceIsAnEnvironmentError) {
    const test::ScratchDir dir;
    std::filesystem::create_directory(dir.path() / "out.csv");
    const std::string message =
        environment_error([&] { write_file_atomically(dir.path() / "out.csv", "x"); });
    EXPECT_NE(message.find("cannot rename"), std::string::npos) << message;
    EXPECT_NE(message.find("Is a directory"), std::string::npos) << message;
}

}  // namespace
}  // namespace granpipe
