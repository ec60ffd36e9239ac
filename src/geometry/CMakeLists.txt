# The rough wall, the initial placement, the checks of a state's geometry.
granpipe_layer(geometry)
target_link_libraries(granpipe_geometry PRIVATE fmt::fmt)
