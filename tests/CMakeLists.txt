# Tests are GoogleTest executables, one per concept, registered with ctest.
# Labels: "unit" (fast), "integration" (runs the CLI or the engine for seconds), both also
# run under ASan+UBSan by `make test` (the CLI tests with that build's granpipe), and
# "validate" (long; `make validate` only, not CI).
function(granpipe_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main granpipe_flags)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}"
    ENVIRONMENT "GRANPIPE_BIN=${PROJECT_BINARY_DIR}/granpipe;GRANPIPE_SOURCE=${PROJECT_SOURCE_DIR}")
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
