# The bench layer (ARCHITECTURE.md): the library of `granpipe bench` (the suite and the
# host yardstick timed next to it), and its programs: Google Benchmark microbenchmarks
# (contact kernel, neighbour search, integrator), a stand-alone driver of the same suite
# without the CLI (A/B timing, docs/performance.md), and the benchmark's system as a
# LAMMPS data file, for timing LAMMPS on the same work. Built with GRANPIPE_BUILD_BENCH.
set(programs micro_engine.cpp suite_main.cpp lammps_state.cpp)
granpipe_layer(bench EXCLUDE ${programs})
target_link_libraries(granpipe_bench PRIVATE fmt::fmt)

add_executable(granpipe_microbench micro_engine.cpp)
target_link_libraries(granpipe_microbench PRIVATE granpipe_bench benchmark::benchmark
                      benchmark::benchmark_main granpipe_flags)

add_executable(granpipe_bench_suite suite_main.cpp)
target_link_libraries(granpipe_bench_suite PRIVATE granpipe_bench granpipe_flags)

add_executable(granpipe_lammps_state lammps_state.cpp)
target_link_libraries(granpipe_lammps_state PRIVATE granpipe_bench granpipe_flags)
