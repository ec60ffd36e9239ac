# Google Benchmark microbenchmarks (contact kernel, neighbour search, integrator).
# Whole-run speed targets live in `granpipe bench`; see docs/performance.md.
file(GLOB bench_sources ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(bench_sources)
  add_executable(granpipe_microbench ${bench_sources})
  target_link_libraries(granpipe_microbench PRIVATE granpipe_engine fmt::fmt benchmark::benchmark benchmark::benchmark_main granpipe_flags)
  target_include_directories(granpipe_microbench PRIVATE ${PROJECT_SOURCE_DIR}/src)
endif()
