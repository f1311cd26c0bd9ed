ag_add_core_library(pipeline
  SOURCES behaviour.cc engine.cc gaze_source.cc report.cc sim_session.cc
  DEPS ag_core_sim ag_core_vision ag_core_estimation ag_core_control ag_core_sensors
       nlohmann_json::nlohmann_json)
