# Crash-safe output files, state CSV, LAMMPS data and dumps, numeric tables, VTK
# trajectories (zlib-compressed, for ParaView), H5MD trajectories (HDF5).
granpipe_layer(io)
target_link_libraries(granpipe_io PUBLIC fmt::fmt PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB
                                                      PkgConfig::HDF5C)
