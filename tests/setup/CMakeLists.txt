# Building a system from a Config or a state file (setup/system_builder.hpp).
granpipe_test(setup_system_builder_test SOURCES system_builder_test.cpp LIBS granpipe_setup
              LABELS unit)
