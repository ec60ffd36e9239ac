# What a build without figures or without the bench suite says, tested in every build from
# the files such a build compiles instead (src/run/CMakeLists.txt, src/cli/CMakeLists.txt).
granpipe_test(options_figures_unavailable_test
              SOURCES figures_unavailable_test.cpp ${PROJECT_SOURCE_DIR}/src/run/figures_unavailable.cpp
              LIBS nlohmann_json::nlohmann_json LABELS unit)
granpipe_test(options_bench_unavailable_test
              SOURCES bench_unavailable_test.cpp ${PROJECT_SOURCE_DIR}/src/cli/cmd_bench_unavailable.cpp
              LIBS CLI11::CLI11 LABELS unit)
