# A system ready to step, from a Config or a state file.
granpipe_layer(setup)
target_link_libraries(granpipe_setup PRIVATE fmt::fmt)
