foreach(name renderer scenario world gaze_sensor calibration_board evaluation_scenes)
  ag_add_gtest(core/sim/${name}_test SOURCES ${name}_test.cc DEPS ag_core_sim)
endforeach()
ag_add_gtest(core/sim/face_render_test SOURCES face_render_test.cc DEPS ag_core_sim ag_core_vision)
