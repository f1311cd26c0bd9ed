#include "core/sensors/recording.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "core/geometry/rotation.h"
#include "core/util/check.h"

namespace ag {
namespace {

constexpr char kTelemetryHeader[] =
    "frame,t_s,pan_deg,tilt_deg,left_vergence_deg,right_vergence_deg,zoom,state,sigma_yaw_deg,"
    "sigma_pitch_deg,steady,zdf,p_o_left,p_o_right,left_x_px,left_y_px,right_x_px,right_y_px,"
    "person_x_m,person_y_m,person_z_m";
constexpr char kGazeHeader[] =
    "t_s,origin_x_m,origin_y_m,origin_z_m,direction_x,direction_y,direction_z,confidence";

std::string FramePath(const std::string& dir, const char* side, std::uint64_t index) {
  char name[64];
  std::snprintf(name, sizeof(name), "/%s_%05llu.png", side, static_cast<unsigned long long>(index));
  return dir + name;
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

double ParseNumber(const std::string& cell, const std::string& where) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  THROW_CHECK_MSG(used == cell.size() && !cell.empty() && std::isfinite(v),
                  where << ": not a number: '" << cell << "'");
  return v;
}

}  // namespace

RecordingWriter::RecordingWriter(const std::string& dir) : dir_(dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  telemetry_.open(dir_ + "/telemetry.csv", std::ios::trunc);
  gaze_.open(dir_ + "/gaze.csv", std::ios::trunc);
  THROW_CHECK_MSG(telemetry_.good() && gaze_.good(), dir_ << ": cannot write a recording here");
  telemetry_ << kTelemetryHeader << "\n" << std::setprecision(17);
  gaze_ << kGazeHeader << "\n" << std::setprecision(17);
}

std::unique_ptr<RecordingWriter> RecordingWriter::TelemetryOnly(const std::string& csv_path) {
  std::unique_ptr<RecordingWriter> w(new RecordingWriter());
  w->images_ = false;
  w->dir_ = std::filesystem::path(csv_path).parent_path().string();
  w->telemetry_.open(csv_path, std::ios::trunc);
  THROW_CHECK_MSG(w->telemetry_.good(), csv_path << ": cannot write the telemetry here");
  w->telemetry_ << kTelemetryHeader << "\n" << std::setprecision(17);
  return w;
}

void RecordingWriter::WriteFrame(const StereoFrame& f, const TelemetryExtras& x) {
  THROW_CHECK_MSG(!images_ || (cv::imwrite(FramePath(dir_, "left", f.index), f.left) &&
                               cv::imwrite(FramePath(dir_, "right", f.index), f.right)),
                  dir_ << ": cannot write frame " << f.index);
  telemetry_ << f.index << ',' << f.t_s << ',' << RadToDeg(f.joints.pan_rad) << ','
             << RadToDeg(f.joints.tilt_rad) << ',' << RadToDeg(f.joints.left_vergence_rad) << ','
             << RadToDeg(f.joints.right_vergence_rad) << ',' << f.zoom << ',' << x.state << ','
             << x.sigma_yaw_deg << ',' << x.sigma_pitch_deg << ',' << (x.steady ? 1 : 0) << ',';
  if (x.zdf) telemetry_ << *x.zdf;
  if (x.attention) {
    const auto& a = *x.attention;
    telemetry_ << ',' << a.p_o_left << ',' << a.p_o_right << ',' << a.left_x_px << ','
               << a.left_y_px << ',' << a.right_x_px << ',' << a.right_y_px << ',';
    if (a.person_m) {
      telemetry_ << (*a.person_m)[0] << ',' << (*a.person_m)[1] << ',' << (*a.person_m)[2];
    } else {
      telemetry_ << ",,";
    }
  } else {
    telemetry_ << ",,,,,,,,,";
  }
  telemetry_ << '\n';
  telemetry_.flush();
}

void RecordingWriter::WriteGaze(const std::vector<GazeSample>& samples) {
  if (!gaze_.is_open()) return;
  for (const auto& g : samples) {
    gaze_ << g.t_s << ',' << g.origin_m.x() << ',' << g.origin_m.y() << ',' << g.origin_m.z() << ','
          << g.direction.x() << ',' << g.direction.y() << ',' << g.direction.z() << ','
          << g.confidence << '\n';
  }
  gaze_.flush();
}

RecordingSource::RecordingSource(const std::string& dir) : dir_(dir) {
  const std::string path = dir_ + "/telemetry.csv";
  std::ifstream in(path);
  THROW_CHECK_MSG(in.good(), path << ": not a recording (telemetry.csv missing or unreadable)");
  std::string line;
  THROW_CHECK_MSG(std::getline(in, line) && line.rfind("frame,t_s,pan_deg", 0) == 0,
                  path << ": line 1: not an ActiveGaze telemetry header");
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::string where = path + ": line " + std::to_string(n);
    const auto cells = SplitCsv(line);
    THROW_CHECK_MSG(cells.size() >= 7,
                    where << ": expected at least 7 columns, got " << cells.size());
    Row r;
    const double frame = ParseNumber(cells[0], where);
    THROW_CHECK_MSG(frame >= 0 && frame == std::floor(frame), where << ": bad frame number");
    r.frame = static_cast<std::uint64_t>(frame);
    r.t_s = ParseNumber(cells[1], where);
    THROW_CHECK_MSG(rows_.empty() || r.t_s > rows_.back().t_s, where << ": times must increase");
    r.joints = {DegToRad(ParseNumber(cells[2], where)), DegToRad(ParseNumber(cells[3], where)),
                DegToRad(ParseNumber(cells[4], where)), DegToRad(ParseNumber(cells[5], where))};
    r.zoom = ParseNumber(cells[6], where);
    rows_.push_back(r);
  }
  THROW_CHECK_MSG(!rows_.empty(), path << ": the recording has no frames");
  if (rows_.size() > 1)
    frame_rate_hz_ = (rows_.size() - 1) / (rows_.back().t_s - rows_.front().t_s);
}

std::optional<StereoFrame> RecordingSource::Grab() {
  if (next_ >= rows_.size()) return std::nullopt;
  const Row& r = rows_[next_++];
  StereoFrame f;
  f.index = r.frame;
  f.t_s = r.t_s;
  f.joints = r.joints;
  f.zoom = r.zoom;
  f.left = cv::imread(FramePath(dir_, "left", r.frame), cv::IMREAD_COLOR);
  f.right = cv::imread(FramePath(dir_, "right", r.frame), cv::IMREAD_COLOR);
  if (f.left.empty() || f.right.empty() || f.left.size() != f.right.size()) {
    error_ = dir_ + ": frame " + std::to_string(r.frame) +
             ": images missing, unreadable or of different sizes";
    return std::nullopt;
  }
  return f;
}

std::vector<GazeSample> ReadRecordedGaze(const std::string& dir) {
  const std::string path = dir + "/gaze.csv";
  std::ifstream in(path);
  THROW_CHECK_MSG(in.good(), path << ": gaze samples missing or unreadable");
  std::string line;
  THROW_CHECK_MSG(std::getline(in, line) && line == kGazeHeader,
                  path << ": line 1: not an ActiveGaze gaze header");
  std::vector<GazeSample> out;
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::string where = path + ": line " + std::to_string(n);
    const auto c = SplitCsv(line);
    THROW_CHECK_MSG(c.size() == 8, where << ": expected 8 columns, got " << c.size());
    GazeSample g;
    g.t_s = ParseNumber(c[0], where);
    g.origin_m = {ParseNumber(c[1], where), ParseNumber(c[2], where), ParseNumber(c[3], where)};
    g.direction = {ParseNumber(c[4], where), ParseNumber(c[5], where), ParseNumber(c[6], where)};
    g.confidence = ParseNumber(c[7], where);
    THROW_CHECK_MSG(out.empty() || g.t_s >= out.back().t_s, where << ": times must not decrease");
    out.push_back(g);
  }
  return out;
}

}  // namespace ag
