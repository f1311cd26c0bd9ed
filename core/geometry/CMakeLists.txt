ag_add_core_library(geometry
  SOURCES camera_model.cc camera_io.cc kinematics_io.cc head_kinematics.cc head_ik.cc ego_motion.cc gaze_line.cc
          stereo_cameras.cc stereo_zoom_camera.cc triangulation.cc
  DEPS ag_core_util Eigen3::Eigen opencv_core)
