// A granpipe built without the bench suite (GRANPIPE_BUILD_BENCH=OFF) still knows
// `granpipe bench`, and says with EnvironmentError (exit 3) which option left it out,
// whatever the flags. Built in every configuration from cli/cmd_bench_unavailable.cpp.
#include <gtest/gtest.h>

#include <string>

#include "cli/commands.hpp"
#include "support/input_error_util.hpp"

namespace granpipe::cli {
namespace {

TEST(BenchUnavailable, TheCommandNamesTheOption) {
    CLI::App app;
    Action action;
    add_bench_command(app, action);
    app.parse("bench --quick --threads 1,2", false);
    ASSERT_TRUE(action);
    const std::string message = test::error_message<EnvironmentError>([&] { action(); });
    EXPECT_NE(message.find("GRANPIPE_BUILD_BENCH=OFF"), std::string::npos) << message;
    EXPECT_NE(message.find("-DGRANPIPE_BUILD_BENCH=ON"), std::string::npos) << message;
}

}  // namespace
}  // namespace granpipe::cli
