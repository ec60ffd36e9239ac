# Parser fuzzing (docs/verification.md, "Fuzzing"): one harness per reader, each a
# LLVMFuzzerTestOneInput in <name>_fuzz.cpp, its corpus in corpus/<name>/.
#   GRANPIPE_FUZZ=ON (clang): fuzz_<name>, a libFuzzer binary (`make fuzz` runs each).
#   otherwise: fuzz_replay_<name>, the same harness with replay_main.cpp, a unit test that
#   feeds it every corpus file once (seconds; under ASan + UBSan in `make test` too).
set(granpipe_fuzz_harnesses scenario set_override csv_state lammps_data lammps_dump checkpoint)
set(granpipe_fuzz_libs_scenario granpipe_scenario)
set(granpipe_fuzz_libs_set_override granpipe_scenario)
set(granpipe_fuzz_libs_csv_state granpipe_setup)
set(granpipe_fuzz_libs_lammps_data granpipe_setup)
set(granpipe_fuzz_libs_lammps_dump granpipe_setup)
# The checkpoint reader alone, not the whole run layer (figures, analysis) it lives in.
set(granpipe_fuzz_libs_checkpoint granpipe_engine granpipe_io granpipe_scenario)
set(granpipe_fuzz_sources_checkpoint ${PROJECT_SOURCE_DIR}/src/run/checkpoint.cpp
    ${PROJECT_SOURCE_DIR}/src/run/test_signal.cpp)

foreach(harness ${granpipe_fuzz_harnesses})
  if(GRANPIPE_FUZZ)
    set(target fuzz_${harness})
    add_executable(${target} ${harness}_fuzz.cpp ${granpipe_fuzz_sources_${harness}})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target fuzz_replay_${harness})
    add_executable(${target} ${harness}_fuzz.cpp replay_main.cpp ${granpipe_fuzz_sources_${harness}})
    add_test(NAME ${target} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${harness})
    set_tests_properties(${target} PROPERTIES LABELS unit)
  endif()
  target_link_libraries(${target} PRIVATE ${granpipe_fuzz_libs_${harness}} granpipe_flags)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
endforeach()
