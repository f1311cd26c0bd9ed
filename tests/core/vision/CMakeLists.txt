ag_add_gtest(core/vision/zdf_test SOURCES zdf_test.cc DEPS ag_core_vision ag_core_sim)
foreach(name optical_flow attention_filter skin_colour)
  ag_add_gtest(core/vision/${name}_test SOURCES ${name}_test.cc DEPS ag_core_vision opencv_imgcodecs)
endforeach()
ag_add_gtest(core/vision/attention_tracker_test SOURCES attention_tracker_test.cc DEPS ag_core_vision)
ag_add_gtest(core/vision/attention_video_test SOURCES attention_video_test.cc
             DEPS ag_core_vision opencv_video opencv_videoio)
ag_add_gtest(core/vision/template_match_test SOURCES template_match_test.cc DEPS ag_core_vision)
ag_add_gtest(core/vision/face_model_test SOURCES face_model_test.cc DEPS ag_core_vision)
ag_add_gtest(core/vision/face_acquisition_test SOURCES face_acquisition_test.cc
             DEPS ag_core_vision ag_core_sim)
ag_add_gtest(core/vision/face_tracker_test SOURCES face_tracker_test.cc
             DEPS ag_core_vision ag_core_sim)
ag_add_gtest(core/vision/eye_fit_test SOURCES eye_fit_test.cc DEPS ag_core_vision)
ag_add_gtest(core/vision/eye_gaze_test SOURCES eye_gaze_test.cc DEPS ag_core_vision ag_core_sim)
ag_add_gtest(core/vision/mono_face_tracker_test SOURCES mono_face_tracker_test.cc DEPS ag_core_vision ag_core_sim)
