# Header-only: the seeded generator, the error types, callbacks, parallel loops (OpenMP).
granpipe_layer(core)
target_link_libraries(granpipe_core INTERFACE OpenMP::OpenMP_CXX)
