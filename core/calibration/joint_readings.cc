#include "core/calibration/joint_readings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "core/geometry/rotation.h"
#include "core/util/strict_number.h"

namespace ag::calib {
namespace {

std::vector<std::string> SplitCommas(const std::string& line) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = line.find(',', begin);
    out.push_back(line.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return out;
}

}  // namespace

std::vector<JointReading> ParseJointReadings(const std::string& text, const std::string& origin) {
  std::vector<JointReading> out;
  std::set<std::string> images;
  std::size_t begin = 0;
  int line_no = 0;
  static const char* const kColumns[] = {"image", "station", "pan_deg", "tilt_deg",
                                         "left_vergence_deg", "right_vergence_deg"};
  std::size_t columns = 6;  // 7 with the zoom column
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = origin + ":" + std::to_string(line_no) + ": ";
    if (line_no == 1) {
      if (line == kJointReadingsZoomHeader) {
        columns = 7;
      } else if (line != kJointReadingsHeader) {
        throw std::invalid_argument(where + "the first line must be the header '" +
                                    kJointReadingsHeader + "' (or with ',zoom' at its end)");
      }
      continue;
    }
    if (line.empty()) continue;
    const std::vector<std::string> f = SplitCommas(line);
    if (f.size() != columns)
      throw std::invalid_argument(where + "expected " + std::to_string(columns) +
                                  " comma-separated fields, got " + std::to_string(f.size()));
    JointReading r;
    r.image = f[0];
    const bool control = std::any_of(r.image.begin(), r.image.end(), [](char c) {
      return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    });
    if (r.image.empty() || r.image.size() > 255 || r.image == "." || r.image == ".." ||
        r.image.find_first_of("/\\") != std::string::npos || control)
      throw std::invalid_argument(where +
                                  "column 'image': give a file name without folders or control "
                                  "characters");
    if (!images.insert(r.image).second)
      throw std::invalid_argument(where + "column 'image': '" + r.image + "' is listed twice");
    const auto station = ParseStrictDouble(f[1]);
    if (!station || *station < 0 || *station > 999 || *station != std::floor(*station))
      throw std::invalid_argument(where + "column 'station': give a whole number 0-999");
    r.station = static_cast<int>(*station);
    for (int j = 0; j < kNumJoints; ++j) {
      const auto deg = ParseStrictDouble(f[2 + j]);
      if (!deg || !(*deg >= -180.0 && *deg <= 180.0))
        throw std::invalid_argument(where + "column '" + kColumns[2 + j] +
                                    "': give an angle in degrees, -180 to 180");
      r.joints[static_cast<Joint>(j)] = DegToRad(*deg);
    }
    if (columns == 7) {
      const auto zoom = ParseStrictDouble(f[6]);
      if (!zoom || !(*zoom >= 1.0 && *zoom <= 100.0))
        throw std::invalid_argument(where + "column 'zoom': give a zoom factor, 1 to 100");
      r.zoom = *zoom;
    }
    if (out.size() >= 100000) throw std::invalid_argument(where + "more than 100000 rows");
    out.push_back(r);
  }
  if (line_no == 0) throw std::invalid_argument(origin + ": empty (expected the header)");
  if (out.empty()) throw std::invalid_argument(origin + ": no rows after the header");
  return out;
}

std::string JointReadingsCsv(const std::vector<JointReading>& readings) {
  const bool zoom = std::any_of(readings.begin(), readings.end(),
                                [](const JointReading& r) { return r.zoom > 0; });
  std::string out = std::string(zoom ? kJointReadingsZoomHeader : kJointReadingsHeader) + "\n";
  for (const auto& r : readings) {
    char row[200];
    std::snprintf(row, sizeof row, ",%d,%.17g,%.17g,%.17g,%.17g", r.station,
                  RadToDeg(r.joints.pan_rad), RadToDeg(r.joints.tilt_rad),
                  RadToDeg(r.joints.left_vergence_rad), RadToDeg(r.joints.right_vergence_rad));
    out += r.image + row;
    if (zoom) {
      // A reading without a zoom among readings with one: the zoom is not known, so 1 would be a
      // guess; the caller gives every reading its zoom.
      if (!(r.zoom >= 1.0 && r.zoom <= 100.0))
        throw std::invalid_argument("joint readings: " + r.image + " has no zoom, others have");
      std::snprintf(row, sizeof row, ",%.17g", r.zoom);
      out += row;
    }
    out += "\n";
  }
  return out;
}

}  // namespace ag::calib
