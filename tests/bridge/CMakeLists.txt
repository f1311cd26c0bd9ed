# The ROS 2 bridge (bridge/): its conventions, and the bridge with a ROS 2 peer.
ag_add_gtest(bridge/ros2_frames_test SOURCES ros2_frames_test.cc DEPS ag_bridge)
ag_add_gtest(bridge/ros2_bridge_test SOURCES ros2_bridge_test.cc DEPS ag_bridge ag_core_sim)
# activegaze-cli in its own process, this test as the ROS 2 node: alone, like the other
# real-time tests.
ag_add_gtest(bridge/ros2_wire_test SOURCES ros2_wire_test.cc DEPS ag_bridge)
target_compile_definitions(bridge_ros2_wire_test PRIVATE AG_CLI_PATH="$<TARGET_FILE:activegaze-cli>")
add_dependencies(bridge_ros2_wire_test activegaze-cli)
set_tests_properties(bridge/ros2_wire_test PROPERTIES RUN_SERIAL TRUE)
add_test(NAME bridge/ros2_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ros2_cli_test.sh
                 $<TARGET_FILE:activegaze-cli> ${AG_RESOURCE_DIR})
