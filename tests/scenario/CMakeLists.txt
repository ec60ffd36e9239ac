# Scenario layer: loading, overrides, validation, TOML output, built-ins.
granpipe_test(scenario_loader_test SOURCES config_loader_test.cpp LIBS granpipe_scenario LABELS unit)
granpipe_test(scenario_override_test SOURCES override_test.cpp LIBS granpipe_scenario LABELS unit)
granpipe_test(scenario_validate_test SOURCES config_validate_test.cpp
              LIBS granpipe_scenario granpipe_setup LABELS unit)
granpipe_test(scenario_writer_test SOURCES config_writer_test.cpp LIBS granpipe_scenario LABELS unit)
granpipe_test(scenario_builtin_test SOURCES builtin_scenarios_test.cpp LIBS granpipe_scenario LABELS unit)
granpipe_test(scenario_sweep_grid_test SOURCES sweep_grid_test.cpp LIBS granpipe_scenario
              LABELS unit)
