# Scenario layer: TOML scenario files <-> Config, validation, built-in scenarios.
add_library(granpipe_scenario STATIC
  builtin_scenarios.cpp
  config_loader.cpp
  config_validate.cpp
  config_writer.cpp
  did_you_mean.cpp
  toml_field.cpp)
target_link_libraries(granpipe_scenario
  PUBLIC granpipe_engine
  PRIVATE PkgConfig::TOMLPP fmt::fmt granpipe_flags)
