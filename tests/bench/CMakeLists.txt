# The bench suite's arithmetic (bench/bench_suite.hpp): paired ratios, thread counts.
granpipe_test(bench_ratios_test SOURCES bench_ratios_test.cpp LIBS granpipe_bench
              LABELS unit)
