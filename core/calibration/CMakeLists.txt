ag_add_core_library(calibration
  SOURCES board.cc mono_calibration.cc zoom_centre.cc zoom_calibration.cc zoom_bundle.cc stereo_calibration.cc procedure.cc hand_eye.cc joint_readings.cc
  DEPS ag_core_geometry Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d opencv_aruco)
