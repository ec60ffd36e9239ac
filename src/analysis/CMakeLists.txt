# granpipe_analysis: pure numerical analysis of in-memory run outputs (power laws, spectra,
# plugs, transition, profiles, divergence, ensemble tests). No file I/O; see docs/analysis.md.
file(GLOB analysis_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(granpipe_analysis STATIC ${analysis_sources})
target_link_libraries(granpipe_analysis
  PUBLIC granpipe_engine PkgConfig::GSL PkgConfig::FFTW fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE granpipe_flags)
