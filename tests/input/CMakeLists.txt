# Bad input and its consequences: the engine survives what a reader lets through (NaN
# ghosts, exceptions in parallel regions), readers refuse what they must, and the
# bad-input corpus (bad_inputs/*.cases: one malformed input per line) exits 2 with a
# message naming the file, line, key or flag, leaving no run directory behind.
granpipe_test(input_grain_ghosts_test SOURCES grain_ghosts_test.cpp LIBS granpipe_setup
              LABELS unit)
granpipe_test(input_parallel_errors_test SOURCES parallel_errors_test.cpp LIBS granpipe_setup
              LABELS unit)
granpipe_test(input_cell_budget_test SOURCES cell_budget_test.cpp LIBS granpipe_neighbor
              LABELS unit)
granpipe_test(input_state_readers_test SOURCES state_readers_test.cpp LIBS granpipe_io LABELS unit)
granpipe_test(input_initial_state_run_test SOURCES initial_state_run_test.cpp
              LIBS granpipe_io nlohmann_json::nlohmann_json LABELS integration)
# The corpus runs one granpipe process per case (about 0.1 s each, most of it loading the
# libraries), in two shards that ctest -j2 runs side by side.
granpipe_test(input_bad_input_corpus_test SOURCES bad_input_corpus_test.cpp LABELS integration)
target_compile_definitions(input_bad_input_corpus_test PRIVATE
                           GRANPIPE_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs")
set_tests_properties(input_bad_input_corpus_test PROPERTIES DISABLED TRUE)
foreach(shard 0 1)
  add_test(NAME input_bad_input_corpus_${shard} COMMAND input_bad_input_corpus_test)
  set_tests_properties(input_bad_input_corpus_${shard} PROPERTIES LABELS integration
    ENVIRONMENT "GRANPIPE_BIN=${PROJECT_BINARY_DIR}/granpipe;GTEST_TOTAL_SHARDS=2;GTEST_SHARD_INDEX=${shard}")
endforeach()
