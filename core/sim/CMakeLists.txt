ag_add_core_library(sim
  SOURCES mesh.cc texture.cc renderer.cc scenario.cc person_model.cc world.cc ground_truth.cc
          stereo_rig.cc gaze_sensor.cc sim_camera_source.cc scenario_variants.cc evaluation_scenes.cc calibration_board.cc sim_calibration_capture.cc
  DEPS ag_core_geometry ag_core_calibration ag_core_vision ag_core_sensors ag_core_control opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
