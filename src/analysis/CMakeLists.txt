# Pure numerical analysis of in-memory run outputs (power laws, spectra, plugs,
# transition, profiles, divergence, ensemble tests). No file I/O; see docs/analysis.md.
granpipe_layer(analysis)
target_link_libraries(granpipe_analysis PUBLIC nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::GSL PkgConfig::FFTW fmt::fmt)
