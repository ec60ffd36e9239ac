# TOML scenario files <-> Config, validation, built-in scenarios.
granpipe_layer(scenario)
target_link_libraries(granpipe_scenario PRIVATE PkgConfig::TOMLPP fmt::fmt)
