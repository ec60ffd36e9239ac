# Figures of a run: energy history, space-time density diagram, pipe snapshots and
# enlargements, movies (docs/figures.md). Charts through PLplot's extcairo device,
# grains through Cairo, both on one Cairo surface per file.
file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(granpipe_render STATIC ${render_sources})
target_link_libraries(granpipe_render
  PUBLIC granpipe_engine PkgConfig::CAIRO PkgConfig::PLPLOT fmt::fmt
  PRIVATE granpipe_flags)
