# Tests are GoogleTest executables, one per concept, registered with ctest.
# Labels: "unit" (fast), "integration" (runs the CLI or the engine for seconds), both also
# run under ASan+UBSan by `make test` (the CLI tests with that build's granpipe), and
# "validate" (long; `make validate` only, not CI). tests/python/ holds pytest files for the
# Python module instead (labels "python" and "integration"; none without the module).
# Without figures (GRANPIPE_BUILD_RENDER=OFF) or the bench suite (GRANPIPE_BUILD_BENCH=OFF)
# the folders of their tests are left out, and so are the CLI tests that draw; the tests
# that run the CLI skip what it cannot do (GRANPIPE_HAS_RENDER, GRANPIPE_HAS_BENCH: 0 or 1).
function(granpipe_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_property(GLOBAL APPEND PROPERTY granpipe_test_targets ${name})
  target_compile_definitions(${name} PRIVATE GRANPIPE_HAS_RENDER=$<BOOL:${GRANPIPE_BUILD_RENDER}>
                                             GRANPIPE_HAS_BENCH=$<BOOL:${GRANPIPE_BUILD_BENCH}>)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main granpipe_flags)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}"
    ENVIRONMENT "GRANPIPE_BIN=${PROJECT_BINARY_DIR}/granpipe;GRANPIPE_SOURCE=${PROJECT_SOURCE_DIR}")
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  get_filename_component(layer ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT layer IN_LIST GRANPIPE_OFF_LAYERS)
    add_subdirectory(${dir})
  endif()
endforeach()

# Every test executable, for builds that want the tests without the rest (make asan).
get_property(test_targets GLOBAL PROPERTY granpipe_test_targets)
add_custom_target(granpipe_tests DEPENDS ${test_targets})
