# I/O layer: crash-safe output files, state CSV, LAMMPS data files, numeric tables,
# trajectories (VTK XML with zlib-compressed data for ParaView, LAMMPS dumps for OVITO).
add_library(granpipe_io STATIC
  atomic_file.cpp
  column_map.cpp
  csv_state.cpp
  csv_table.cpp
  initial_state.cpp
  lammps_data.cpp
  lammps_dump.cpp
  number_text.cpp
  vtk_appended.cpp
  vtk_trajectory.cpp)
target_link_libraries(granpipe_io
  PUBLIC granpipe_engine
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json ZLIB::ZLIB granpipe_flags)
