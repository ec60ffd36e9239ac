# What `cmake --install build --prefix P` (`make install PREFIX=P`) puts under P, beside
# the executable and the layer libraries with their headers (cmake/GranpipeLayers.cmake):
#   lib/cmake/granpipe/   the CMake package: find_package(granpipe) gives granpipe::<layer>
#   share/man/man1/       granpipe.1, made by help2man from `granpipe --help` (if installed)
#   share/bash-completion/completions/granpipe   from `granpipe completion bash`
# and, with GRANPIPE_BUILD_PYTHON, the Python package under
# lib/python3.X/dist-packages/granpipe (its rules are in python/CMakeLists.txt, beside the
# module's target).
include(CMakePackageConfigHelpers)

set(GRANPIPE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/granpipe)

# The flags every library links (LINK_ONLY: a consumer gets only their link options, the
# sanitizers of a sanitizer build).
set_target_properties(granpipe_flags PROPERTIES EXPORT_NAME flags)
install(TARGETS granpipe_flags EXPORT granpipeTargets)
install(EXPORT granpipeTargets NAMESPACE granpipe:: DESTINATION ${GRANPIPE_CMAKE_DIR})
configure_package_config_file(cmake/granpipeConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/granpipeConfig.cmake
                              INSTALL_DESTINATION ${GRANPIPE_CMAKE_DIR})
# 0.x: a minor version may change the libraries' interfaces.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/granpipeConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/granpipeConfig.cmake
              ${PROJECT_BINARY_DIR}/granpipeConfigVersion.cmake
        DESTINATION ${GRANPIPE_CMAKE_DIR})

# The bash completion script, written by the built granpipe.
set(completion ${PROJECT_BINARY_DIR}/granpipe.bash)
add_custom_command(OUTPUT ${completion}
                   COMMAND sh -c "'$<TARGET_FILE:granpipe>' completion bash > '${completion}.tmp'"
                   COMMAND ${CMAKE_COMMAND} -E rename ${completion}.tmp ${completion}
                   DEPENDS granpipe VERBATIM)
add_custom_target(granpipe_completion ALL DEPENDS ${completion})
install(FILES ${completion} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME granpipe)

# The man page, from `granpipe --help`; its version is the project's (the commit and build
# type of `--version` are the binary's, not the manual's).
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(man_page ${PROJECT_BINARY_DIR}/granpipe.1)
  add_custom_command(OUTPUT ${man_page}
                     COMMAND ${HELP2MAN} --no-info --output=${man_page}
                             "--name=granular flow through narrow pipes (2D DEM)"
                             "--version-string=granpipe ${PROJECT_VERSION}"
                             $<TARGET_FILE:granpipe>
                     DEPENDS granpipe VERBATIM)
  add_custom_target(granpipe_man ALL DEPENDS ${man_page})
  install(FILES ${man_page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man page (make deps installs it)")
endif()
