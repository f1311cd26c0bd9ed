// Head kinematics YAML (core/geometry/kinematics_io.h): CheckStructure, the YAML-subset guard,
// OpenCV FileStorage and the field reader. A geometry that parses passes Check(), gives finite
// camera poses, and what the writer makes of it reads back equal.
#include <cmath>

#include "core/geometry/kinematics_io.h"
#include "core/util/check.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (ag::fuzz::Quiet(), true);
  (void)quiet;
  if (size > (64 << 10)) return 0;  // head kinematics files are ~600 bytes
  ag::HeadGeometry g;
  try {
    g = ag::HeadGeometryFromYamlString(ag::fuzz::AsString(data, size), "fuzz.yml");
  } catch (const ag::CheckError& e) {
    ag::fuzz::Rejected(e);
    return 0;
  }
  AG_FUZZ_ASSERT(g.Check(), "accepted geometry fails Check()");
  AG_FUZZ_ASSERT(g.baseline_m >= 0.01 && g.baseline_m <= 2.0, "baseline out of range");
  for (const ag::JointLimit& l : g.limits)
    AG_FUZZ_ASSERT(l.min_rad < l.max_rad, "joint limits not ordered");
  const ag::HeadKinematics kinematics(g);
  for (const ag::Eye eye : {ag::Eye::kLeft, ag::Eye::kRight}) {
    const Eigen::Isometry3d pose = kinematics.WorldFromCamera(ag::JointState(), eye);
    AG_FUZZ_ASSERT(pose.matrix().allFinite(), "non-finite camera pose");
  }
  std::string yaml;
  try {
    yaml = ag::HeadGeometryToYamlString(g);
  } catch (const ag::CheckError& e) {
    ag::fuzz::PropertyFailed("cannot write an accepted geometry", e.what());
  }
  try {
    const ag::HeadGeometry back = ag::HeadGeometryFromYamlString(yaml, "roundtrip.yml");
    bool same = back.baseline_m == g.baseline_m && back.tilt_above_pan_m == g.tilt_above_pan_m &&
                back.vergence_forward_m == g.vergence_forward_m &&
                back.left_camera_offset_m == g.left_camera_offset_m &&
                back.right_camera_offset_m == g.right_camera_offset_m &&
                (back.left_camera_rotation - g.left_camera_rotation).norm() < 1e-12 &&
                (back.right_camera_rotation - g.right_camera_rotation).norm() < 1e-12;
    for (int i = 0; i < ag::kNumJoints; ++i)
      same = same && std::abs(back.limits[i].min_rad - g.limits[i].min_rad) < 1e-12 &&
             std::abs(back.limits[i].max_rad - g.limits[i].max_rad) < 1e-12;
    AG_FUZZ_ASSERT(same, "written geometry reads back different:\n" + yaml);
  } catch (const ag::CheckError& e) {
    ag::fuzz::PropertyFailed("written geometry does not read back",
                             std::string(e.what()) + "\n" + yaml);
  }
  return 0;
}
