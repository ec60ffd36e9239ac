# Long validation runs: `make validate` (ctest -L validate), not part of CI.
granpipe_test(validate_paper_claims SOURCES paper_claims_test.cpp
              LIBS nlohmann_json::nlohmann_json LABELS validate)
set_tests_properties(validate_paper_claims PROPERTIES TIMEOUT 3600)
# The restitution error at the paper's time step (seconds; a claim of the README).
granpipe_test(validate_restitution_time_step SOURCES restitution_time_step_test.cpp
              LIBS granpipe_engine LABELS unit)
