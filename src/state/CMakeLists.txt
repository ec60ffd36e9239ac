# The particle store, its reordering, its memory.
granpipe_layer(state)
target_link_libraries(granpipe_state PRIVATE fmt::fmt)
