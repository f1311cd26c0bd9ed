foreach(name board zoom_centre mono_calibration stereo_calibration zoom_calibration hand_eye joint_readings)
  ag_add_gtest(core/calibration/${name}_test SOURCES ${name}_test.cc DEPS ag_core_calibration)
endforeach()
