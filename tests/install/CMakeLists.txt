# The script that stamps the build with its git commit.
add_test(NAME install_build_info_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/build_info_test.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(install_build_info_test PROPERTIES LABELS unit)
