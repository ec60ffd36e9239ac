# The installed tree: `cmake --install` into a scratch prefix, a consumer project built
# against it (find_package(granpipe)), the man page and the completion; the script that
# stamps the build with its git commit; the release files against the version.
find_program(HELP2MAN help2man)
add_test(NAME install_consumer_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_install.py
                 --build ${PROJECT_BINARY_DIR} --source ${PROJECT_SOURCE_DIR}
                 --cxx ${CMAKE_CXX_COMPILER} --man $<BOOL:${HELP2MAN}>
                 "--python=$<$<BOOL:${GRANPIPE_BUILD_PYTHON}>:${GRANPIPE_PYTHON_INSTALL_DIR}>")
set_tests_properties(install_consumer_test PROPERTIES LABELS integration)
add_test(NAME install_build_info_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/build_info_test.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(install_build_info_test PROPERTIES LABELS unit)
add_test(NAME install_release_files_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/release_files_test.py
                 ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(install_release_files_test PROPERTIES LABELS unit)
