// The six facial features of the stereo face-tracking paper (outer and inner eye corners, mouth
// corners), in the person's right/left order, with their names (file and report keys) and their
// iBUG-68 landmark indices (dlib's shape predictor numbering: the person's right eye is on the
// image's left).
#pragma once

namespace ag {

enum FaceFeature {
  kRightEyeOuter = 0,
  kRightEyeInner = 1,
  kLeftEyeInner = 2,
  kLeftEyeOuter = 3,
  kMouthRight = 4,
  kMouthLeft = 5,
  kNumFaceFeatures = 6
};

// "right_eye_outer", "right_eye_inner", "left_eye_inner", "left_eye_outer", "mouth_right",
// "mouth_left".
const char* FaceFeatureName(int feature);
// -1 for an unknown name.
int FaceFeatureFromName(const char* name);
// 36, 39, 42, 45, 48, 54.
int FaceFeatureIbugIndex(int feature);

}  // namespace ag
