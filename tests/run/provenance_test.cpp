// The provenance a run records in summary.json: this build's identity, the command line
// main() recorded, the thread count, and times as ISO 8601 UTC.
#include "run/provenance.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <regex>

#include "run/build_info.hpp"

namespace granpipe {
namespace {

using namespace std::chrono;

TEST(Provenance, TimesAreIso8601UtcToTheSecond) {
    const sys_days day = year{2026} / December / 17;
    EXPECT_EQ(utc_iso8601(day + hours{12} + minutes{30} + seconds{5} + milliseconds{999}),
              "2026-12-17T12:30:05Z");
    EXPECT_EQ(utc_iso8601(system_clock::time_point{}), "1970-01-01T00:00:00Z");
}

TEST(Provenance, ARunRecordsTheBuildTheCommandLineAndTheThreads) {
    const char* argv[] = {"granpipe", "run", "--steps", "100"};
    record_command_line(4, argv);
    const auto started = sys_days{year{2026} / January / 2};
    const RunProvenance p = provenance_of_run(started);
    EXPECT_EQ(p.command_line, (std::vector<std::string>{"granpipe", "run", "--steps", "100"}));
    EXPECT_EQ(p.git_commit, build_info().git_commit);
    EXPECT_EQ(p.git_dirty, build_info().git_dirty);
    EXPECT_EQ(p.build_type, build_info().build_type);
    EXPECT_EQ(p.threads, omp_get_max_threads());
    EXPECT_FALSE(p.host.empty());
    EXPECT_EQ(p.started_utc, "2026-01-02T00:00:00Z");
    EXPECT_GT(p.ended_utc, p.started_utc);  // ISO 8601 sorts as it counts
}

TEST(BuildInfo, TheVersionTextNamesVersionCommitBuildTypeAndCompiler) {
    BuildInfo b{"0.1.0", "b7b4c222ce3f6ffed9a3363cd8ec12061940eb12", false, "Release",
                "GNU 12.2.0"};
    EXPECT_EQ(describe_commit(b), "b7b4c22");
    EXPECT_EQ(version_text(b),
              "granpipe 0.1.0\ncommit: b7b4c22\nbuild type: Release\ncompiler: GNU 12.2.0");
    b.git_dirty = true;
    EXPECT_EQ(describe_commit(b), "b7b4c22-dirty");
    b = {"0.1.0", "unknown", false, "Debug", "GNU 12.2.0"};
    EXPECT_EQ(describe_commit(b), "unknown");
    // This build's: the version of CMakeLists.txt, a hash or "unknown".
    EXPECT_EQ(build_info().version, GRANPIPE_VERSION);
    EXPECT_TRUE(std::regex_match(build_info().git_commit, std::regex("[0-9a-f]{40}|unknown")))
        << build_info().git_commit;
    EXPECT_FALSE(build_info().build_type.empty());
}

}  // namespace
}  // namespace granpipe
