ag_add_core_library(pipeline
  SOURCES behaviour.cc camera_session.cc engine.cc engine_calibration.cc engine_parameters.cc face_report.cc gaze_source.cc overlay.cc
          replay_session.cc report.cc search_hypotheses.cc behaviour_search.cc
          attention_report.cc behaviour_attention.cc person_tracker.cc session_runner.cc sim_session.cc vision_gaze_source.cc dynamixel_head.cc visca_zoom_head.cc head_config.cc live_head.cc live_calibration_capture.cc device_probe.cc
  DEPS ag_core_sim ag_core_vision ag_core_estimation ag_core_control ag_core_sensors ag_core_dynamixel ag_core_visca
       nlohmann_json::nlohmann_json)
