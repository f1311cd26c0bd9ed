ag_add_core_library(sensors
  SOURCES camera_source.cc
  DEPS ag_core_geometry opencv_core)
