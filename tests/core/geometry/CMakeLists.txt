foreach(name camera_model camera_io kinematics_io head_kinematics head_ik ego_motion gaze_line triangulation)
  ag_add_gtest(core/geometry/${name}_test SOURCES ${name}_test.cc DEPS ag_core_geometry)
endforeach()
