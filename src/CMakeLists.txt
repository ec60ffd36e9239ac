# The physics engine: the layers state -> physics -> neighbor -> integrate -> geometry
# -> engine -> observe, one folder each (see ARCHITECTURE.md), built as one library
# because the step loop ties them together. The outer layers (scenario, io, analysis,
# render, cli) are libraries of their own, each with its CMakeLists.txt.
set(engine_layers core state physics neighbor integrate geometry engine observe setup)
set(engine_sources "")
foreach(layer ${engine_layers})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  list(APPEND engine_sources ${layer_sources})
endforeach()
list(APPEND engine_sources ${PROJECT_SOURCE_DIR}/bench/bench_suite.cpp
     ${PROJECT_SOURCE_DIR}/bench/host_yardstick.cpp)
add_library(granpipe_engine STATIC ${engine_sources})
target_include_directories(granpipe_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(granpipe_engine PUBLIC granpipe_flags OpenMP::OpenMP_CXX fmt::fmt)

foreach(layer scenario io analysis render run cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
