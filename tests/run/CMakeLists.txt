# The run layer: health checks of a state, checkpoints.
granpipe_test(run_health_check_test SOURCES health_check_test.cpp LIBS granpipe_run granpipe_setup
              LABELS unit)
granpipe_test(run_checkpoint_test SOURCES checkpoint_test.cpp LIBS granpipe_run granpipe_setup
              LABELS unit)
granpipe_test(run_result_json_test SOURCES result_json_test.cpp LIBS granpipe_run LABELS unit)
granpipe_test(run_provenance_test SOURCES provenance_test.cpp LIBS granpipe_run LABELS unit)
granpipe_test(run_ensemble_pool_test SOURCES ensemble_pool_test.cpp LIBS granpipe_run LABELS unit)
granpipe_test(run_twin_driver_test SOURCES twin_driver_test.cpp LIBS granpipe_run granpipe_setup
              LABELS integration)
granpipe_test(run_report_test SOURCES report_test.cpp LIBS granpipe_run LABELS unit)
