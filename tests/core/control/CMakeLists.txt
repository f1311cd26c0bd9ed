ag_add_gtest(core/control/simulated_motor_driver_test SOURCES simulated_motor_driver_test.cc DEPS ag_core_control)
ag_add_gtest(core/control/safety_test SOURCES safety_test.cc DEPS ag_core_control)
