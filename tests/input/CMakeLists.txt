# Bad input and its consequences: the engine survives what a reader lets through (NaN
# ghosts, exceptions in parallel regions), readers refuse what they must, and the
# bad-input corpus (bad_inputs/*.cases: one malformed input per line) exits 2 with a
# message naming the file, line, key or flag, leaving no run directory behind.
granpipe_test(input_grain_ghosts_test SOURCES grain_ghosts_test.cpp LIBS granpipe_engine
              LABELS unit)
granpipe_test(input_parallel_errors_test SOURCES parallel_errors_test.cpp LIBS granpipe_engine
              LABELS unit)
granpipe_test(input_cell_budget_test SOURCES cell_budget_test.cpp LIBS granpipe_engine LABELS unit)
granpipe_test(input_state_readers_test SOURCES state_readers_test.cpp LIBS granpipe_io LABELS unit)
granpipe_test(input_initial_state_test SOURCES initial_state_test.cpp LIBS granpipe_engine
              LABELS unit)
granpipe_test(input_initial_state_run_test SOURCES initial_state_run_test.cpp
              LIBS granpipe_io nlohmann_json::nlohmann_json LABELS integration)
