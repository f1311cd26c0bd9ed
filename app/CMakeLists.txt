# Executables. app/ only parses command lines and assembles; the work is in core/ and widgets/.
add_executable(activegaze-cli
  cli/main.cc
  cli/command_line.cc
  cli/kinematics_command.cc
  cli/landmarks_command.cc
  cli/render_command.cc
  cli/run_command.cc
  cli/replay_command.cc
  cli/attend_command.cc
  cli/track_face_command.cc
  cli/skin_chart_command.cc
  cli/emulate_command.cc
  cli/live_command.cc
  cli/calibrate_command.cc cli/calibrate_kinematics.cc
  cli/ros2_cli.cc)
target_include_directories(activegaze-cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(activegaze-cli PRIVATE ag_core_geometry ag_core_vision ag_core_sim ag_core_pipeline ag_core_dynamixel ag_core_visca ag_core_calibration ag_bridge opencv_imgcodecs opencv_videoio)
target_compile_definitions(activegaze-cli PRIVATE
  AG_VERSION="${PROJECT_VERSION}" AG_RESOURCE_DIR="${AG_RESOURCE_DIR}")

if(AG_BUILD_GUI)
  set(CMAKE_AUTOMOC ON)
  # The window assembly, shared by the executable and the widget tests.
  add_library(ag_gui_window STATIC gui/main_window.cc gui/main_window_engine_files.cc)
  target_include_directories(ag_gui_window PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(ag_gui_window PUBLIC ag_widgets)
  add_executable(activegaze gui/main.cc)
  target_link_libraries(activegaze PRIVATE ag_gui_window)
  target_compile_definitions(activegaze PRIVATE
    AG_VERSION="${PROJECT_VERSION}" AG_RESOURCE_DIR="${AG_RESOURCE_DIR}")
  vtk_module_autoinit(TARGETS activegaze MODULES ${AG_VTK_MODULES})
endif()
