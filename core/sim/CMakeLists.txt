ag_add_core_library(sim
  SOURCES mesh.cc texture.cc renderer.cc scenario.cc person_model.cc world.cc ground_truth.cc
          stereo_rig.cc gaze_sensor.cc
  DEPS ag_core_geometry opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
