# The analysis commands end to end: the granpipe binary (GRANPIPE_BIN, set by ctest) on
# short real runs and on synthetic inputs (analyze, stats powerlaw, twin, ensemble,
# compare). Under a minute on 2 cores in a release build; several under ASan.
granpipe_test(test_commands_analysis SOURCES analysis_commands_test.cpp
              LIBS nlohmann_json::nlohmann_json fmt::fmt LABELS integration)
set_tests_properties(test_commands_analysis PROPERTIES TIMEOUT 900)
add_dependencies(test_commands_analysis granpipe)
