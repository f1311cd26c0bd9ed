ag_add_core_library(estimation
  SOURCES steady_gaze.cc
  DEPS ag_core_geometry ag_core_util)
