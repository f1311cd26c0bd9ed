foreach(name behaviour search_hypotheses search_scenarios randomised_search engine_modes session overlay vision_gaze
             attention_scenarios attention_report hardware_in_loop head_config device_probe
             replay_timing sim_session live_calibration_capture)
  ag_add_gtest(core/pipeline/${name}_test SOURCES ${name}_test.cc DEPS ag_core_pipeline)
endforeach()
set_tests_properties(core/pipeline/randomised_search_test PROPERTIES TIMEOUT 900)
# Real-time threaded runs: alone, so that other tests do not starve their workers.
set_tests_properties(core/pipeline/engine_modes_test PROPERTIES RUN_SERIAL TRUE)
set_tests_properties(core/pipeline/live_calibration_capture_test PROPERTIES RUN_SERIAL TRUE)
