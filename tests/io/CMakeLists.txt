# I/O layer: atomic files, state CSV, LAMMPS data files, numeric tables, trajectories.
granpipe_test(io_atomic_file_test SOURCES atomic_file_test.cpp LIBS granpipe_io LABELS unit)
granpipe_test(io_csv_state_test SOURCES csv_state_test.cpp LIBS granpipe_io LABELS unit)
granpipe_test(io_lammps_data_test SOURCES lammps_data_test.cpp LIBS granpipe_io LABELS unit)
granpipe_test(io_csv_table_test SOURCES csv_table_test.cpp LIBS granpipe_io LABELS unit)
granpipe_test(io_vtk_trajectory_test SOURCES vtk_trajectory_test.cpp LIBS granpipe_io ZLIB::ZLIB LABELS unit)
granpipe_test(io_lammps_dump_test SOURCES lammps_dump_test.cpp LIBS granpipe_io LABELS unit)
granpipe_test(io_lammps_data_writer_test SOURCES lammps_data_writer_test.cpp LIBS granpipe_io LABELS unit)
granpipe_test(io_h5md_trajectory_test SOURCES h5md_trajectory_test.cpp LIBS granpipe_io PkgConfig::HDF5C LABELS unit)
