# Google Benchmark microbenchmarks (contact kernel, neighbour search, integrator), and a
# stand-alone driver of the whole-run suite behind `granpipe bench` (the same
# run_bench_suite, without the CLI; see docs/performance.md).
add_executable(granpipe_microbench ${CMAKE_CURRENT_SOURCE_DIR}/micro_engine.cpp)
target_link_libraries(granpipe_microbench PRIVATE granpipe_engine fmt::fmt benchmark::benchmark benchmark::benchmark_main granpipe_flags)
target_include_directories(granpipe_microbench PRIVATE ${PROJECT_SOURCE_DIR}/src)

add_executable(granpipe_bench_suite ${CMAKE_CURRENT_SOURCE_DIR}/suite_main.cpp)
target_link_libraries(granpipe_bench_suite PRIVATE granpipe_engine fmt::fmt granpipe_flags)
target_include_directories(granpipe_bench_suite PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The benchmark's system as a LAMMPS data file, for timing LAMMPS on the same work.
add_executable(granpipe_lammps_state ${CMAKE_CURRENT_SOURCE_DIR}/lammps_state.cpp)
target_link_libraries(granpipe_lammps_state PRIVATE granpipe_engine granpipe_io fmt::fmt granpipe_flags)
target_include_directories(granpipe_lammps_state PRIVATE ${PROJECT_SOURCE_DIR}/src)
