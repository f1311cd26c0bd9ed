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
