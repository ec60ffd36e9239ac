# The `granpipe` executable: argument parsing and dispatch only; the work is in the
# libraries. Built at build/granpipe.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(granpipe ${cli_sources})
target_link_libraries(granpipe PRIVATE granpipe_run CLI11::CLI11 fmt::fmt granpipe_flags)
set_target_properties(granpipe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
