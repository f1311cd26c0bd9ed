ag_add_gtest(core/estimation/steady_gaze_test SOURCES steady_gaze_test.cc DEPS ag_core_estimation)
ag_add_gtest(core/estimation/kalman_test SOURCES kalman_test.cc DEPS ag_core_estimation)
ag_add_gtest(core/estimation/pose_fit_test SOURCES pose_fit_test.cc DEPS ag_core_estimation)
ag_add_gtest(core/estimation/gaze_smoother_test SOURCES gaze_smoother_test.cc DEPS ag_core_estimation)
