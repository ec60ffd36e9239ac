granpipe_test(cli_errors_test SOURCES cli_errors_test.cpp LIBS granpipe_io LABELS integration)
granpipe_test(cli_version_test SOURCES cli_version_test.cpp LABELS integration)
granpipe_test(cli_run_test SOURCES cli_run_test.cpp LIBS granpipe_run nlohmann_json::nlohmann_json LABELS integration)
granpipe_test(cli_interop_test SOURCES cli_interop_test.cpp LIBS granpipe_io nlohmann_json::nlohmann_json LABELS integration)
granpipe_test(cli_ensemble_test SOURCES cli_ensemble_test.cpp LIBS nlohmann_json::nlohmann_json LABELS integration)
granpipe_test(cli_compare_test SOURCES cli_compare_test.cpp LIBS nlohmann_json::nlohmann_json LABELS integration)
granpipe_test(cli_run_directory_test SOURCES cli_run_directory_test.cpp LABELS integration)
granpipe_test(cli_resume_test SOURCES cli_resume_test.cpp LIBS granpipe_run LABELS integration)
granpipe_test(cli_environment_test SOURCES cli_environment_test.cpp LIBS granpipe_run LABELS integration)
granpipe_test(cli_blowup_test SOURCES cli_blowup_test.cpp LIBS granpipe_run LABELS integration)
if(GRANPIPE_BUILD_RENDER)
  granpipe_test(cli_figures_test SOURCES cli_figures_test.cpp LIBS granpipe_run LABELS integration)
  # Under ASan: full stacks for the allocations of PDF and SVG figures, so that cairo's own
  # leaks can be told from granpipe's (tests/sanitizer/lsan.supp).
  set_property(TEST cli_figures_test APPEND PROPERTY ENVIRONMENT "ASAN_OPTIONS=fast_unwind_on_malloc=0")
endif()
granpipe_test(cli_sweep_test SOURCES cli_sweep_test.cpp LIBS granpipe_run nlohmann_json::nlohmann_json
              LABELS integration)
# Whether the mpirun cases can run (granpipe spreads a sweep over ranks only with MPI), and
# whether the sweep draws its figures.
target_compile_definitions(cli_sweep_test PRIVATE
                           GRANPIPE_TEST_WITH_MPI=$<BOOL:${GRANPIPE_WITH_MPI}>
                           GRANPIPE_TEST_WITH_RENDER=$<BOOL:${GRANPIPE_BUILD_RENDER}>)
# The H5MD trajectory of real runs, read with h5py: its layout and last frame, and resumes.
foreach(mode layout resume)
  add_test(NAME cli_h5md_${mode}_test
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/h5md_trajectory_test.py ${mode})
  set_tests_properties(cli_h5md_${mode}_test PROPERTIES LABELS integration
    ENVIRONMENT "GRANPIPE_BIN=${PROJECT_BINARY_DIR}/granpipe")
endforeach()
