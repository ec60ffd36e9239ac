# The layers of ARCHITECTURE.md's table against the includes of src/ and bench/, and the
# check itself on small trees with one fault each.
add_test(NAME layers_check COMMAND Python3::Interpreter
         ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layers_check_selftest COMMAND Python3::Interpreter
         ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.py)
set_tests_properties(layers_check layers_check_selftest PROPERTIES LABELS unit)
