# The Python module's tests (pytest: python3-pytest), one ctest per file, named
# python_<file>_test and labelled python and integration, run with the built package first
# on PYTHONPATH and the build's granpipe (GRANPIPE_BIN) to compare with. Without the
# module (GRANPIPE_BUILD_PYTHON=OFF: no pybind11, or a sanitizer build) or without pytest
# there are none, and configuring says so.
if(NOT GRANPIPE_BUILD_PYTHON)
  message(STATUS "tests/python: skipped (GRANPIPE_BUILD_PYTHON is OFF)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest
                OUTPUT_QUIET ERROR_QUIET)
if(no_pytest)
  message(STATUS "tests/python: skipped (no pytest for ${Python3_EXECUTABLE}: python3-pytest)")
  return()
endif()
file(GLOB test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file IN LISTS test_files)
  get_filename_component(stem ${file} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${stem})
  add_test(NAME python_${name}_test
           COMMAND Python3::Interpreter -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${name}_test PROPERTIES LABELS "python;integration" TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GRANPIPE_BIN=${PROJECT_BINARY_DIR}/granpipe;GRANPIPE_SOURCE=${PROJECT_SOURCE_DIR}")
endforeach()
