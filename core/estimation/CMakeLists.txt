ag_add_core_library(estimation
  SOURCES gaze_smoother.cc kalman.cc pose_fit.cc steady_gaze.cc stereo_pose_refine.cc
  DEPS ag_core_geometry ag_core_util)
