#include "core/sensors/recording.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/geometry/rotation.h"
#include "core/util/bounded_text.h"
#include "core/util/check.h"
#include "core/util/file_io.h"
#include "core/util/image_file.h"
#include "core/util/logging.h"
#include "core/util/strict_number.h"

namespace ag {
namespace {

constexpr char kTelemetryHeader[] =
    "frame,t_s,pan_deg,tilt_deg,left_vergence_deg,right_vergence_deg,zoom,state,sigma_yaw_deg,"
    "sigma_pitch_deg,steady,zdf,p_o_left,p_o_right,left_x_px,left_y_px,right_x_px,right_y_px,"
    "person_x_m,person_y_m,person_z_m";
constexpr char kTelemetryRequiredHeader[] =
    "frame,t_s,pan_deg,tilt_deg,left_vergence_deg,right_vergence_deg,zoom";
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
  return ParseNumberOrThrow(cell, where);
}

// The complete lines of a CSV text after its header: a last line without its '\n' is a row cut
// off by a killed run, dropped with a warning. Calls fn(line, where) for each non-empty line.
template <typename Fn>
void ForEachRow(const std::string& text, const std::string& origin, const std::string& header,
                bool header_is_prefix, Fn fn) {
  std::size_t pos = text.find('\n');
  const std::string first = text.substr(0, pos);
  const bool header_ok = header_is_prefix ? first.rfind(header, 0) == 0 : first == header;
  THROW_CHECK_MSG(pos != std::string::npos && header_ok,
                  origin << ": line 1: not an ActiveGaze header (" << header << ")");
  int n = 1;
  while (++pos < text.size()) {
    ++n;
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) {
      AG_LOG(WARNING) << origin << ": line " << n
                      << ": the last row is incomplete (the run was cut off while writing it); "
                         "it is left out";
      break;
    }
    const std::string line = text.substr(pos, end - pos);
    pos = end;
    if (line.empty()) continue;
    fn(line, origin + ": line " + std::to_string(n));
  }
}

std::string ReadWholeFile(const std::string& path, const std::string& missing) {
  std::ifstream in(path, std::ios::binary);
  THROW_CHECK_MSG(in.good(), path << ": " << missing);
  std::ostringstream text;
  text << in.rdbuf();
  THROW_CHECK_MSG(!in.bad(), path << ": cannot read");
  return text.str();
}

// Writes an image under a temporary name and renames it into place: a killed run never leaves
// half a PNG under a frame's name.
bool WriteImageAtomically(const std::string& path, const cv::Mat& image) {
  const std::string tmp = path + ".tmp.png";
  if (!cv::imwrite(tmp, image)) return false;
  return std::rename(tmp.c_str(), path.c_str()) == 0;
}

bool IsRecordingFile(const std::string& name) {
  static const char* kFiles[] = {"telemetry.csv", "gaze.csv", "scenario.json", "events.json",
                                 "recording.json"};
  for (const char* f : kFiles)
    if (name == f) return true;
  const bool frame = (name.rfind("left_", 0) == 0 || name.rfind("right_", 0) == 0) &&
                     name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0;
  return frame;
}

}  // namespace

std::string Fnv1a64Hex(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : bytes) {
    h ^= static_cast<std::uint8_t>(c);
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof(out), "%016llx", static_cast<unsigned long long>(h));
  return out;
}

bool RecordingWriter::HoldsRecording(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return false;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (IsRecordingFile(e.path().filename().string())) return true;
  return false;
}

RecordingWriter::RecordingWriter(const std::string& dir, bool overwrite) : dir_(dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  THROW_CHECK_MSG(!fs::exists(dir_, ec) || fs::is_directory(dir_, ec),
                  dir_ << ": exists and is not a folder; cannot record here");
  if (HoldsRecording(dir_)) {
    THROW_CHECK_MSG(overwrite, dir_ << ": already holds a recording; choose another folder (or "
                                       "--overwrite to replace it)");
    // A live recording's camera.yml goes with it (its manifest says it is a recording's); a
    // camera.yml beside other files only is left alone (WriteCameraModel then refuses).
    const bool own_camera = fs::exists(dir_ + "/recording.json", ec);
    for (const auto& e : fs::directory_iterator(dir_, ec)) {
      const std::string name = e.path().filename().string();
      if (IsRecordingFile(name) ||
          (own_camera &&
           (name == "camera.yml" || name == "camera_right.yml" || name == "kinematics.yml")))
        fs::remove(e.path(), ec);
    }
  }
  fs::create_directories(dir_, ec);
  telemetry_.open(dir_ + "/telemetry.csv", std::ios::trunc);
  gaze_.open(dir_ + "/gaze.csv", std::ios::trunc);
  THROW_CHECK_MSG(telemetry_.good() && gaze_.good(), dir_ << ": cannot write a recording here");
  telemetry_ << kTelemetryHeader << "\n" << std::setprecision(17);
  gaze_ << kGazeHeader << "\n" << std::setprecision(17);
  telemetry_.flush();
  gaze_.flush();
}

void RecordingWriter::WriteScenario(const std::string& scenario_json, std::uint32_t seed,
                                    int image_width, int image_height) {
  ReplaceTextFile(dir_ + "/scenario.json", scenario_json, "scenario file");
  RecordingManifest m;
  m.scenario_fnv1a64 = Fnv1a64Hex(scenario_json);
  m.seed = seed;
  m.image_width = image_width;
  m.image_height = image_height;
  WriteManifest(m);
}

void RecordingWriter::WriteCameraModel(const std::string& camera_yaml, int image_width,
                                       int image_height) {
  // A camera.yml still here was not an old recording's (that was removed): a calibration, say.
  // The same for kinematics.yml (WriteHeadKinematics comes after): refused before anything is
  // written, so that the folder never becomes a recording holding someone's file.
  for (const char* f : {"/camera.yml", "/camera_right.yml", "/kinematics.yml"})
    THROW_CHECK_MSG(!std::filesystem::exists(dir_ + f),
                    dir_ << f << " is not a recording's (a calibration?); record into another "
                                 "folder");
  ReplaceTextFile(dir_ + "/camera.yml", camera_yaml, "camera model");
  RecordingManifest m;
  m.image_width = image_width;
  m.image_height = image_height;
  WriteManifest(m);
}

void RecordingWriter::WriteRightCameraModel(const std::string& camera_yaml) {
  THROW_CHECK_MSG(!std::filesystem::exists(dir_ + "/camera_right.yml"),
                  dir_ << "/camera_right.yml is not a recording's (a calibration?); record into "
                          "another folder");
  ReplaceTextFile(dir_ + "/camera_right.yml", camera_yaml, "camera model");
}

void RecordingWriter::WriteHeadKinematics(const std::string& kinematics_yaml) {
  THROW_CHECK_MSG(!std::filesystem::exists(dir_ + "/kinematics.yml"),
                  dir_ << "/kinematics.yml is not a recording's (a calibration?); record into "
                          "another folder");
  ReplaceTextFile(dir_ + "/kinematics.yml", kinematics_yaml, "head kinematics");
}

void RecordingWriter::WriteManifest(const RecordingManifest& m) {
  THROW_CHECK_MSG(images_, "a telemetry-only recording has no manifest");
  nlohmann::json j;
  j["format"] = "activegaze-recording";
  j["version"] = 1;
  j["scenario_fnv1a64"] = m.scenario_fnv1a64.empty() ? nlohmann::json(nullptr)
                                                     : nlohmann::json(m.scenario_fnv1a64);
  j["seed"] = m.seed ? nlohmann::json(*m.seed) : nlohmann::json(nullptr);
  j["image_width"] = m.image_width;
  j["image_height"] = m.image_height;
  ReplaceTextFile(dir_ + "/recording.json", j.dump(2) + "\n", "recording manifest");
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
  // Images first, then the row: a row in telemetry.csv means its frame is complete.
  THROW_CHECK_MSG(!images_ || (WriteImageAtomically(FramePath(dir_, "left", f.index), f.left) &&
                               WriteImageAtomically(FramePath(dir_, "right", f.index), f.right)),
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
  THROW_CHECK_MSG(telemetry_.good(), dir_ << ": cannot write the telemetry (disk full?)");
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

std::vector<TelemetryRow> ParseTelemetry(const std::string& text, const std::string& origin) {
  // The first seven columns are required; the engine's state columns after them are optional.
  const std::size_t columns = SplitCsv(text.substr(0, text.find('\n'))).size();
  std::vector<TelemetryRow> rows;
  ForEachRow(text, origin, kTelemetryRequiredHeader, true, [&](const std::string& line,
                                                       const std::string& where) {
    const auto cells = SplitCsv(line);
    THROW_CHECK_MSG(cells.size() == columns,
                    where << ": expected " << columns << " columns, got " << cells.size());
    TelemetryRow r;
    const auto frame = ParseStrictInt(cells[0]);
    THROW_CHECK_MSG(frame && *frame >= 0 && *frame <= 1000000000,
                    where << ": bad frame number '" << QuoteForError(cells[0]) << "'");
    r.frame = static_cast<std::uint64_t>(*frame);
    THROW_CHECK_MSG(rows.empty() || r.frame > rows.back().frame,
                    where << ": frame numbers must increase");
    r.t_s = ParseNumber(cells[1], where);
    THROW_CHECK_MSG(r.t_s >= 0 && r.t_s <= 1e7, where << ": time " << r.t_s
                                                      << " s outside 0 to 1e7 s");
    THROW_CHECK_MSG(rows.empty() || r.t_s > rows.back().t_s, where << ": times must increase");
    // The bound beside kMaxTelemetryGapS says why: a replay steps the control loop through a gap.
    // The first frame may come at any time (a recording started during a run); the replay's
    // clock starts there.
    const double gap = rows.empty() ? 0.0 : r.t_s - rows.back().t_s;
    THROW_CHECK_MSG(gap <= kMaxTelemetryGapS,
                    where << ": frame " << r.frame << " comes " << gap
                          << " s after the previous frame; a recording's frames are at most "
                          << kMaxTelemetryGapS << " s apart (a camera silent that long has failed)");
    double joint_deg[4];
    for (int j = 0; j < 4; ++j) {
      joint_deg[j] = ParseNumber(cells[2 + j], where);
      THROW_CHECK_MSG(std::abs(joint_deg[j]) <= 180.0,
                      where << ": joint angle " << joint_deg[j] << " deg outside +-180");
    }
    r.joints = {DegToRad(joint_deg[0]), DegToRad(joint_deg[1]), DegToRad(joint_deg[2]),
                DegToRad(joint_deg[3])};
    r.zoom = ParseNumber(cells[6], where);
    THROW_CHECK_MSG(r.zoom >= 0.5 && r.zoom <= 100.0, where << ": zoom " << r.zoom
                                                            << " outside 0.5 to 100");
    rows.push_back(r);
  });
  THROW_CHECK_MSG(!rows.empty(), origin << ": the recording has no frames");
  if (rows.size() > 1) {
    const double period = 1.0 / TelemetryFrameRateHz(rows);
    THROW_CHECK_MSG(period >= 1e-3 && period <= 10.0,
                    origin << ": median frame period " << period << " s outside 1 ms to 10 s");
  }
  return rows;
}

double TelemetryFrameRateHz(const std::vector<TelemetryRow>& rows) {
  if (rows.size() < 2) return 30.0;
  std::vector<double> gaps;
  for (std::size_t i = 1; i < rows.size(); ++i) gaps.push_back(rows[i].t_s - rows[i - 1].t_s);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  return 1.0 / gaps[gaps.size() / 2];
}

RecordingSource::RecordingSource(const std::string& dir, cv::Size image_size)
    : dir_(dir), image_size_(image_size) {
  const std::string path = dir_ + "/telemetry.csv";
  rows_ = ParseTelemetry(
      ReadWholeFile(path, "not a recording (telemetry.csv missing or unreadable)"), path);
  frame_rate_hz_ = TelemetryFrameRateHz(rows_);
}

std::optional<double> RecordingSource::NextFrameTime() const {
  return next_ < rows_.size() ? rows_[next_].t_s : EndTimeS();
}

std::optional<StereoFrame> RecordingSource::Grab() {
  if (next_ >= rows_.size()) return std::nullopt;
  const TelemetryRow& r = rows_[next_++];
  StereoFrame f;
  f.index = r.frame;
  f.t_s = r.t_s;
  f.joints = r.joints;
  f.zoom = r.zoom;
  try {
    f.left = ReadImageFile(FramePath(dir_, "left", r.frame), "left image");
    f.right = ReadImageFile(FramePath(dir_, "right", r.frame), "right image");
  } catch (const CheckError& e) {
    error_ = dir_ + ": frame " + std::to_string(r.frame) + ": " + e.what();
    return std::nullopt;
  }
  const cv::Size expected = image_size_.empty() ? f.left.size() : image_size_;
  if (f.left.size() != expected || f.right.size() != expected) {
    error_ = dir_ + ": frame " + std::to_string(r.frame) + ": images of " +
             std::to_string(f.left.cols) + "x" + std::to_string(f.left.rows) + " and " +
             std::to_string(f.right.cols) + "x" + std::to_string(f.right.rows) +
             "; the recording's camera is " + std::to_string(expected.width) + "x" +
             std::to_string(expected.height);
    return std::nullopt;
  }
  if (image_size_.empty()) image_size_ = expected;  // every later frame the size of the first
  return f;
}

std::vector<GazeSample> ParseRecordedGaze(const std::string& text, const std::string& origin) {
  std::vector<GazeSample> out;
  ForEachRow(text, origin, kGazeHeader, false, [&](const std::string& line,
                                                   const std::string& where) {
    const auto c = SplitCsv(line);
    THROW_CHECK_MSG(c.size() == 8, where << ": expected 8 columns, got " << c.size());
    GazeSample g;
    g.t_s = ParseNumber(c[0], where);
    THROW_CHECK_MSG(g.t_s >= 0 && g.t_s <= 1e7, where << ": time outside 0 to 1e7 s");
    g.origin_m = {ParseNumber(c[1], where), ParseNumber(c[2], where), ParseNumber(c[3], where)};
    THROW_CHECK_MSG(g.origin_m.norm() <= 100.0, where << ": gaze origin more than 100 m away");
    g.direction = {ParseNumber(c[4], where), ParseNumber(c[5], where), ParseNumber(c[6], where)};
    THROW_CHECK_MSG(std::abs(g.direction.norm() - 1.0) <= 1e-3,
                    where << ": gaze direction is not a unit vector");
    g.confidence = ParseNumber(c[7], where);
    THROW_CHECK_MSG(g.confidence >= 0 && g.confidence <= 1, where << ": confidence outside 0-1");
    THROW_CHECK_MSG(out.empty() || g.t_s >= out.back().t_s, where << ": times must not decrease");
    out.push_back(g);
  });
  return out;
}

std::vector<GazeSample> ReadRecordedGaze(const std::string& dir) {
  const std::string path = dir + "/gaze.csv";
  return ParseRecordedGaze(ReadWholeFile(path, "gaze samples missing or unreadable"), path);
}

RecordingManifest ParseRecordingManifest(const std::string& text, const std::string& origin) {
  CheckStructure(text, origin, "recording manifest");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    THROW_CHECK_MSG(false, origin << ": not JSON: " << e.what());
  }
  THROW_CHECK_MSG(j.is_object() && j.value("format", nlohmann::json()) == "activegaze-recording" &&
                      j.value("version", nlohmann::json()) == 1,
                  origin << ": not an ActiveGaze recording manifest (format "
                            "activegaze-recording, version 1)");
  RecordingManifest m;
  const auto& fp = j.value("scenario_fnv1a64", nlohmann::json());
  THROW_CHECK_MSG(fp.is_null() || (fp.is_string() && fp.get<std::string>().size() == 16),
                  origin << ": scenario_fnv1a64 must be 16 hex digits or null");
  if (fp.is_string()) m.scenario_fnv1a64 = fp.get<std::string>();
  const auto& seed = j.value("seed", nlohmann::json());
  THROW_CHECK_MSG(seed.is_null() || (seed.is_number_unsigned() && seed.get<std::uint64_t>() <=
                                                                      4294967295ull),
                  origin << ": seed must be a whole number 0-4294967295 or null");
  if (!seed.is_null()) m.seed = static_cast<std::uint32_t>(seed.get<std::uint64_t>());
  const auto size = [&](const char* key) {
    const auto& v = j.value(key, nlohmann::json());
    THROW_CHECK_MSG(v.is_number_integer() && v.get<long long>() >= 1 &&
                        v.get<long long>() <= kMaxImageSidePx,
                    origin << ": " << key << " must be 1 to " << kMaxImageSidePx);
    return static_cast<int>(v.get<long long>());
  };
  m.image_width = size("image_width");
  m.image_height = size("image_height");
  return m;
}

std::optional<RecordingManifest> ReadRecordingManifest(const std::string& dir) {
  const std::string path = dir + "/recording.json";
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  return ParseRecordingManifest(ReadBoundedText(path, "recording manifest"), path);
}

}  // namespace ag
