# Unit tests of the analysis layer (synthetic data with known answers).
foreach(t power_law spectrum plugs pattern_velocity jam energy_history divergence ensemble
          regime)
  granpipe_test(test_analysis_${t} SOURCES test_${t}.cpp LIBS granpipe_analysis LABELS unit)
endforeach()
# Plugs of a real run too.
target_link_libraries(test_analysis_plugs PRIVATE granpipe_setup granpipe_observe)
