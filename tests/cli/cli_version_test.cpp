// `granpipe --version`: the version, the commit the binary was built from (the source
// checkout's HEAD, "-dirty" when tracked files had changes), the build type, the compiler.
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>
#include <string>

#include "cli_test_util.hpp"

namespace granpipe::testing {
namespace {

/// The output of the shell command `cmd`, its trailing newline cut; empty if it failed.
std::string output_of(const std::string& cmd) {
    std::string out;
    if (FILE* pipe = ::popen(cmd.c_str(), "r")) {
        char buf[256];
        while (std::fgets(buf, sizeof buf, pipe)) out += buf;
        if (::pclose(pipe) != 0) out.clear();
    }
    while (!out.empty() && out.back() == '\n') out.pop_back();
    return out;
}

TEST(CliVersion, NamesVersionCommitBuildTypeAndCompiler) {
    ScratchDir dir;
    const CliResult r = run_cli("--version", dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    std::smatch m;
    const std::regex form(
        "granpipe ([0-9.]+)\ncommit: ([0-9a-f]{7}(-dirty)?|unknown)\nbuild type: (\\w+)\n"
        "compiler: .+\n");
    ASSERT_TRUE(std::regex_match(r.output, m, form)) << r.output;
    EXPECT_EQ(m[1], GRANPIPE_VERSION);
    // Built from a git checkout (the tests' source tree): its HEAD, as of the build.
    const char* source = std::getenv("GRANPIPE_SOURCE");
    ASSERT_NE(source, nullptr);
    const std::string head =
        output_of("git -C '" + std::string(source) + "' rev-parse --short=7 HEAD 2>/dev/null");
    if (head.empty()) GTEST_SKIP() << "the source tree is not a git checkout";
    EXPECT_EQ(m[2].str().substr(0, 7), head) << "granpipe is not built from HEAD: rebuild it";
}

}  // namespace
}  // namespace granpipe::testing
