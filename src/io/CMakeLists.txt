# I/O layer: crash-safe output files, state CSV, LAMMPS data files, numeric tables.
add_library(granpipe_io STATIC
  atomic_file.cpp
  csv_state.cpp
  csv_table.cpp
  lammps_data.cpp
  number_text.cpp)
target_link_libraries(granpipe_io
  PUBLIC granpipe_engine
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json granpipe_flags)
