# Figures of a run (docs/figures.md): charts through PLplot's extcairo device, grains
# through Cairo, both on one Cairo surface per file. Built with GRANPIPE_BUILD_RENDER.
granpipe_layer(render)
target_link_libraries(granpipe_render PUBLIC PkgConfig::CAIRO PkgConfig::PLPLOT PRIVATE fmt::fmt)
