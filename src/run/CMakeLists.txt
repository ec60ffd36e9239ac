# The run layer: one run from scenario to run directory (samplers, checkpoints,
# progress, signals, figures, post-run analysis). Used by the CLI and the tests.
file(GLOB run_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(granpipe_run STATIC ${run_sources})
target_link_libraries(granpipe_run PUBLIC granpipe_engine granpipe_scenario granpipe_io
                      granpipe_render granpipe_analysis fmt::fmt nlohmann_json::nlohmann_json)
