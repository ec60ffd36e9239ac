# One folder per layer, each with its CMakeLists.txt: granpipe_layer() (cmake/
# GranpipeLayers.cmake) makes its target and links the layers ARCHITECTURE.md gives it;
# the folder adds only what it needs from outside the project. A layer an option
# switches off (GRANPIPE_OFF_LAYERS) is not built.
foreach(layer IN LISTS GRANPIPE_LAYERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt AND
     NOT layer IN_LIST GRANPIPE_OFF_LAYERS)
    add_subdirectory(${layer})
  endif()
endforeach()
