# The `granpipe` executable: argument parsing and dispatch only; the work is in the
# libraries. Built at build/granpipe. Without the bench suite (GRANPIPE_BUILD_BENCH=OFF)
# `granpipe bench` is cmd_bench_unavailable.cpp, which says so (exit 3).
if(GRANPIPE_BUILD_BENCH)
  granpipe_layer(cli EXECUTABLE granpipe EXCLUDE cmd_bench_unavailable.cpp)
else()
  granpipe_layer(cli EXECUTABLE granpipe EXCLUDE cmd_bench.cpp)
endif()
target_link_libraries(granpipe PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
set_target_properties(granpipe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
