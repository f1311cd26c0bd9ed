# The ROS 2 bridge (bridge/): its conventions, and the bridge with a ROS 2 peer.
ag_add_gtest(bridge/ros2_frames_test SOURCES ros2_frames_test.cc DEPS ag_bridge)
ag_add_gtest(bridge/ros2_bridge_test SOURCES ros2_bridge_test.cc DEPS ag_bridge ag_core_sim)
