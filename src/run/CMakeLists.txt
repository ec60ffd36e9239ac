# One run from scenario to run directory (samplers, checkpoints, progress, signals,
# figures, post-run analysis). Without figures (GRANPIPE_BUILD_RENDER=OFF) the files that
# draw give way to figures_unavailable.cpp, whose functions say so (exit 3).
# A sweep's ranks: with MPI (GRANPIPE_WITH_MPI) sweep_ranks_mpi.cpp, the one file that
# uses it, else sweep_ranks_serial.cpp.
set(drawing figures.cpp analysis_figures.cpp twin_figures.cpp sweep_figures.cpp)
if(GRANPIPE_WITH_MPI)
  set(ranks_excluded sweep_ranks_serial.cpp)
else()
  set(ranks_excluded sweep_ranks_mpi.cpp)
endif()
if(GRANPIPE_BUILD_RENDER)
  granpipe_layer(run EXCLUDE figures_unavailable.cpp ${ranks_excluded})
else()
  granpipe_layer(run EXCLUDE ${drawing} ${ranks_excluded})
endif()
target_link_libraries(granpipe_run PUBLIC nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
if(GRANPIPE_WITH_MPI)
  target_link_libraries(granpipe_run PRIVATE MPI::MPI_CXX)
endif()

# The build's identity (run/build_info.*): a header generated at configure time and again
# at every build, included by build_info.cpp only (cmake/GranpipeBuildInfo.cmake).
find_package(Git QUIET)
set(build_info_header ${PROJECT_BINARY_DIR}/generated/granpipe_build_info.hpp)
set(build_info_command ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DOUTPUT=${build_info_header} -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
    -P ${PROJECT_SOURCE_DIR}/cmake/GranpipeBuildInfo.cmake)
execute_process(COMMAND ${build_info_command})
add_custom_target(granpipe_build_info COMMAND ${build_info_command}
                  BYPRODUCTS ${build_info_header} VERBATIM)
add_dependencies(granpipe_run granpipe_build_info)
set_property(SOURCE build_info.cpp APPEND PROPERTY INCLUDE_DIRECTORIES
             ${PROJECT_BINARY_DIR}/generated)
