granpipe_test(cli_errors_test SOURCES cli_errors_test.cpp LIBS granpipe_io LABELS integration)
granpipe_test(cli_run_test SOURCES cli_run_test.cpp LIBS granpipe_io nlohmann_json::nlohmann_json LABELS integration)
granpipe_test(cli_figures_test SOURCES cli_figures_test.cpp LIBS granpipe_run LABELS integration)
granpipe_test(cli_interop_test SOURCES cli_interop_test.cpp LIBS granpipe_io nlohmann_json::nlohmann_json LABELS integration)
