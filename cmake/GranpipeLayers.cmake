# One CMake target per layer, linked as ARCHITECTURE.md draws the layers.
#
# The drawing's machine-readable form is the block of ARCHITECTURE.md fenced as ```layers:
# one line per layer, "name: public layers | private layers", the public ones those its
# headers include (its users need them too), the private ones those only its sources
# include. tests/layers/check_layers.py holds every include of src/ to the same lines.

set(GRANPIPE_LAYER_TABLE ${PROJECT_SOURCE_DIR}/ARCHITECTURE.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GRANPIPE_LAYER_TABLE})

# Reads the table into GRANPIPE_LAYERS (the names) and GRANPIPE_LAYER_<name>_PUBLIC and
# GRANPIPE_LAYER_<name>_PRIVATE (lists of layer names).
function(granpipe_read_layer_table file)
  file(STRINGS ${file} lines)
  set(in_block FALSE)
  set(layers "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^```layers[ \t]*$")
      set(in_block TRUE)
    elseif(in_block AND line MATCHES "^```")
      set(in_block FALSE)
    elseif(in_block)
      string(REGEX REPLACE "#.*" "" line "${line}")
      string(STRIP "${line}" line)
      if(line STREQUAL "")
        continue()
      endif()
      if(NOT line MATCHES "^([a-z_]+):([a-z_ ]*)(\\|([a-z_ ]*))?$")
        message(FATAL_ERROR "${file}: the layer line '${line}' is not 'name: public | private'")
      endif()
      set(name ${CMAKE_MATCH_1})
      separate_arguments(public UNIX_COMMAND "${CMAKE_MATCH_2}")
      separate_arguments(private UNIX_COMMAND "${CMAKE_MATCH_4}")
      list(APPEND layers ${name})
      set(GRANPIPE_LAYER_${name}_PUBLIC "${public}" PARENT_SCOPE)
      set(GRANPIPE_LAYER_${name}_PRIVATE "${private}" PARENT_SCOPE)
    endif()
  endforeach()
  if(NOT layers)
    message(FATAL_ERROR "${file}: no block fenced as ```layers")
  endif()
  set(GRANPIPE_LAYERS "${layers}" PARENT_SCOPE)
endfunction()

granpipe_read_layer_table(${GRANPIPE_LAYER_TABLE})

# Layers an option leaves out of the build; their users build without them.
set(GRANPIPE_OFF_LAYERS "")
if(NOT GRANPIPE_BUILD_RENDER)
  list(APPEND GRANPIPE_OFF_LAYERS render)
endif()
if(NOT GRANPIPE_BUILD_BENCH)
  list(APPEND GRANPIPE_OFF_LAYERS bench)
endif()

# granpipe_layer(<name> [EXECUTABLE <target>] [EXCLUDE <file>...])
# The target of the layer in the current folder: the executable <target>, or the library
# granpipe_<name>, STATIC from the folder's .cpp files (but the EXCLUDEd ones) or
# INTERFACE when it has none (header-only). Its headers are a file set based on the
# folder's parent, so that "<name>/file.hpp" names them, and are installed under
# include/granpipe/, the library in the export set granpipeTargets. Links the layers of
# its table line that are built: the public ones PUBLIC (INTERFACE for a header-only
# layer), the private ones PRIVATE.
function(granpipe_layer name)
  cmake_parse_arguments(L "" "EXECUTABLE" "EXCLUDE" ${ARGN})
  if(NOT name IN_LIST GRANPIPE_LAYERS)
    message(FATAL_ERROR "layer ${name} (${CMAKE_CURRENT_SOURCE_DIR}) is not in the table of "
                        "${GRANPIPE_LAYER_TABLE}")
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
  foreach(file IN LISTS L_EXCLUDE)
    list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  endforeach()
  get_filename_component(base ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)
  set(public ${GRANPIPE_LAYER_${name}_PUBLIC})
  set(private ${GRANPIPE_LAYER_${name}_PRIVATE})
  if(GRANPIPE_OFF_LAYERS)
    list(REMOVE_ITEM public ${GRANPIPE_OFF_LAYERS})
    list(REMOVE_ITEM private ${GRANPIPE_OFF_LAYERS})
  endif()
  list(TRANSFORM public PREPEND granpipe_)
  list(TRANSFORM private PREPEND granpipe_)

  if(L_EXECUTABLE)
    add_executable(${L_EXECUTABLE} ${sources})
    target_include_directories(${L_EXECUTABLE} PRIVATE ${base})
    target_link_libraries(${L_EXECUTABLE} PRIVATE ${public} ${private} granpipe_flags)
    install(TARGETS ${L_EXECUTABLE} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    return()
  endif()
  set(target granpipe_${name})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_sources(${target} PUBLIC FILE_SET HEADERS BASE_DIRS ${base} FILES ${headers})
    target_link_libraries(${target} PUBLIC ${public} PRIVATE ${private} granpipe_flags)
  else()
    if(private)
      message(FATAL_ERROR "layer ${name} has no sources, so no private layers: ${private}")
    endif()
    add_library(${target} INTERFACE)
    target_sources(${target} INTERFACE FILE_SET HEADERS BASE_DIRS ${base} FILES ${headers})
    target_link_libraries(${target} INTERFACE ${public})
  endif()
  # Exported as granpipe::<name> (cmake/GranpipeInstall.cmake); consumers include the
  # headers as the project does, "engine/simulation.hpp", from include/granpipe/.
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS ${target} EXPORT granpipeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/granpipe)
endfunction()
