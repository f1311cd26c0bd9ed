ag_add_core_library(vision
  SOURCES attention_filter.cc attention_tracker.cc eye_fit.cc eye_gaze.cc face_acquisition.cc face_features.cc face_landmarks.cc face_model.cc face_tracker.cc mono_face_tracker.cc template_match.cc optical_flow.cc skin_colour.cc zdf.cc
  DEPS ag_core_geometry ag_core_estimation opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d dlib::dlib)
target_compile_definitions(ag_core_vision PRIVATE
  AG_DLIB_LANDMARK_MODEL="/usr/share/dlib/shape_predictor_68_face_landmarks.dat")
