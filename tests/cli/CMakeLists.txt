# activegaze-cli as users call it.
add_test(NAME cli/run_options_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_options_test.sh
                 $<TARGET_FILE:activegaze-cli> ${AG_RESOURCE_DIR})
add_test(NAME cli/track_face_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/track_face_test.sh
                 $<TARGET_FILE:activegaze-cli> ${AG_RESOURCE_DIR})
add_test(NAME cli/bad_input_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh
                 $<TARGET_FILE:activegaze-cli> ${AG_RESOURCE_DIR})
# Real-time runs through device emulators in separate processes: alone, like the other real-time
# tests, so that their threads are not starved.
add_test(NAME cli/devices_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/devices_test.sh
                 $<TARGET_FILE:activegaze-cli> ${AG_RESOURCE_DIR})
set_tests_properties(cli/devices_test PROPERTIES RUN_SERIAL TRUE)
add_test(NAME cli/calibrate_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_test.sh
                 $<TARGET_FILE:activegaze-cli> ${PROJECT_SOURCE_DIR}/tests/data)
# Real time (emulated servos and lens): alone, like the other real-time tests.
add_test(NAME cli/calibrate_live_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_live_test.sh
                 $<TARGET_FILE:activegaze-cli> ${PROJECT_SOURCE_DIR}/tests/data)
set_tests_properties(cli/calibrate_live_test PROPERTIES RUN_SERIAL TRUE)
add_test(NAME cli/calibrate_scenario_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_scenario_test.sh
                 $<TARGET_FILE:activegaze-cli> ${AG_RESOURCE_DIR})
add_test(NAME cli/calibrate_kinematics_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_kinematics_test.sh
                 $<TARGET_FILE:activegaze-cli> ${AG_RESOURCE_DIR})
add_test(NAME cli/engine_calibration_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/engine_calibration_test.sh
                 $<TARGET_FILE:activegaze-cli> ${AG_RESOURCE_DIR})
