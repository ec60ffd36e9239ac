# Performance-related correctness: the golden run of the default scenario (physics
# unchanged by optimisation) and bit-identical results for any thread count.
granpipe_test(test_perf_golden SOURCES golden_test.cpp LIBS granpipe_setup granpipe_observe fmt::fmt
              LABELS integration)
target_compile_definitions(test_perf_golden PRIVATE GRANPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
granpipe_test(test_perf_thread_determinism SOURCES thread_determinism_test.cpp
              LIBS granpipe_setup fmt::fmt LABELS integration)
granpipe_test(test_perf_no_allocation SOURCES no_allocation_test.cpp
              LIBS granpipe_setup fmt::fmt LABELS integration)
