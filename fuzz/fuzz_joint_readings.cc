// Joint readings CSV (core/calibration/joint_readings.h, calibrate --kinematics DIR/joints.csv).
// Accepted readings have plain file names, stations 0-999, finite angles within +-180 deg, a zoom
// of 1-100 or none (0), and what JointReadingsCsv writes from them reads back equal.
#include <cmath>
#include <stdexcept>

#include "core/calibration/joint_readings.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (ag::fuzz::Quiet(), true);
  (void)quiet;
  if (size > (64 << 10)) return 0;  // a joints.csv of a few hundred views is ~20 KB
  std::vector<ag::calib::JointReading> readings;
  try {
    readings = ag::calib::ParseJointReadings(ag::fuzz::AsString(data, size), "joints.csv");
  } catch (const std::invalid_argument& e) {
    ag::fuzz::Rejected(e);
    return 0;
  }
  AG_FUZZ_ASSERT(!readings.empty(), "accepted no rows");
  for (const auto& r : readings) {
    AG_FUZZ_ASSERT(!r.image.empty() && r.image.find('/') == std::string::npos, "bad image name");
    AG_FUZZ_ASSERT(r.station >= 0 && r.station <= 999, "station out of range");
    AG_FUZZ_ASSERT(r.joints.AllFinite(), "non-finite joint");
    AG_FUZZ_ASSERT(r.joints.AsVector().cwiseAbs().maxCoeff() <= M_PI + 1e-12, "joint beyond 180");
    AG_FUZZ_ASSERT(r.zoom == 0.0 || (r.zoom >= 1.0 && r.zoom <= 100.0), "zoom out of range");
  }
  const std::string csv = ag::calib::JointReadingsCsv(readings);
  try {
    const auto back = ag::calib::ParseJointReadings(csv, "roundtrip.csv");
    bool same = back.size() == readings.size();
    for (std::size_t i = 0; same && i < back.size(); ++i)
      same = back[i].image == readings[i].image && back[i].station == readings[i].station &&
             (back[i].joints.AsVector() - readings[i].joints.AsVector()).cwiseAbs().maxCoeff() <
                 1e-12 &&
             back[i].zoom == readings[i].zoom;
    AG_FUZZ_ASSERT(same, "written readings read back different:\n" + csv);
  } catch (const std::invalid_argument& e) {
    ag::fuzz::PropertyFailed("written readings do not read back", std::string(e.what()) + "\n" + csv);
  }
  return 0;
}
