ag_add_core_library(vision
  SOURCES face_landmarks.cc zdf.cc
  DEPS ag_core_geometry opencv_core opencv_imgproc dlib::dlib)
target_compile_definitions(ag_core_vision PRIVATE
  AG_DLIB_LANDMARK_MODEL="/usr/share/dlib/shape_predictor_68_face_landmarks.dat")
