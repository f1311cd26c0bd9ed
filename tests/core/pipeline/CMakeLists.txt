foreach(name behaviour search_hypotheses search_scenarios randomised_search engine_modes session overlay vision_gaze
             attention_scenarios attention_report hardware_in_loop head_config device_probe
             replay_timing sim_session live_calibration_capture)
  ag_add_gtest(core/pipeline/${name}_test SOURCES ${name}_test.cc DEPS ag_core_pipeline)
endforeach()
set_tests_properties(core/pipeline/randomised_search_test PROPERTIES TIMEOUT 900)
# The evaluation's test set, in two halves (one executable each) that ctest runs side by side.
foreach(half 0 1)
  ag_add_gtest(core/pipeline/evaluation_search_${half}_test SOURCES evaluation_search_test.cc
               DEPS ag_core_pipeline)
  target_compile_definitions(core_pipeline_evaluation_search_${half}_test PRIVATE AG_EVAL_HALF=${half})
  set_tests_properties(core/pipeline/evaluation_search_${half}_test PROPERTIES TIMEOUT 900)
endforeach()
# Real-time threaded runs: alone, so that other tests do not starve their workers.
set_tests_properties(core/pipeline/engine_modes_test PROPERTIES RUN_SERIAL TRUE)
set_tests_properties(core/pipeline/live_calibration_capture_test PROPERTIES RUN_SERIAL TRUE)
