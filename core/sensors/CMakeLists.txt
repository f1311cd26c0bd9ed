ag_add_core_library(sensors
  SOURCES camera_source.cc recording.cc opencv_camera_source.cc
  DEPS ag_core_geometry ag_core_estimation ag_core_control opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json
       opencv_videoio)
