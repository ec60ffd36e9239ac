// AtomicFile: the target appears only on commit, complete; never a partial file.
#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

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

TEST(AtomicFile, UnwritableDirectoryThrowsSystemError) {
    EXPECT_THROW(AtomicFile("/nonexistent/dir/out.csv"), std::system_error);
}

}  // namespace
}  // namespace granpipe
