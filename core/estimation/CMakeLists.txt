ag_add_core_library(estimation
  SOURCES kalman.cc steady_gaze.cc
  DEPS ag_core_geometry ag_core_util)
