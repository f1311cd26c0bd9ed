#include "core/vision/face_features.h"

#include <cstring>

#include "core/util/check.h"

namespace ag {

namespace {
constexpr const char* kNames[kNumFaceFeatures] = {"right_eye_outer", "right_eye_inner",
                                                  "left_eye_inner",  "left_eye_outer",
                                                  "mouth_right",     "mouth_left"};
}  // namespace

const char* FaceFeatureName(int f) {
  CHECK(f >= 0 && f < kNumFaceFeatures);
  return kNames[f];
}

int FaceFeatureFromName(const char* name) {
  for (int f = 0; f < kNumFaceFeatures; ++f)
    if (std::strcmp(kNames[f], name) == 0) return f;
  return -1;
}

int FaceFeatureIbugIndex(int f) {
  static const int index[kNumFaceFeatures] = {36, 39, 42, 45, 48, 54};
  CHECK(f >= 0 && f < kNumFaceFeatures);
  return index[f];
}

}  // namespace ag
