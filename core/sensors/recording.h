// Recordings: a folder with left_NNNNN.png / right_NNNNN.png per frame, telemetry.csv (one row per
// frame: frame, t_s, joints in degrees at full precision, zoom, and the engine's state columns),
// gaze.csv (the gaze samples the engine used) and, for simulated runs, scenario.json. The writer
// is what `activegaze-cli run --record` uses; RecordingSource feeds a recording back through the
// same pipeline (`activegaze-cli replay`). Format: docs/file_formats.md.
#pragma once

#include <array>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/estimation/steady_gaze.h"
#include "core/sensors/camera_source.h"

namespace ag {

// Per-frame engine state written beside the frame (telemetry columns after the joints).
struct TelemetryExtras {
  std::string state;
  double sigma_yaw_deg = 0.0, sigma_pitch_deg = 0.0;
  bool steady = false;
  std::optional<double> zdf;
  // Attention (empty cells when the engine has no attention pipeline): p_o and centroid per
  // camera, the person's Kalman-filtered world position.
  struct Attention {
    double p_o_left = 0.0, p_o_right = 0.0;
    double left_x_px = 0.0, left_y_px = 0.0, right_x_px = 0.0, right_y_px = 0.0;
    std::optional<std::array<double, 3>> person_m;
  };
  std::optional<Attention> attention;
};

// What a recording was made from (recording.json): the scenario file's fingerprint and the seed
// the run used, so that a replay scores against the same truth or not at all.
struct RecordingManifest {
  std::string scenario_fnv1a64;  // hex FNV-1a 64 of scenario.json's bytes; "" for real cameras
  std::optional<std::uint32_t> seed;  // the run's seed (a --seed override included)
  int image_width = 0, image_height = 0;
};

// FNV-1a 64 of `bytes`, as 16 hex digits.
std::string Fnv1a64Hex(const std::string& bytes);

class RecordingWriter {
 public:
  // Creates the folder. A folder that already holds a recording is refused (CheckError), before
  // anything in it is touched, unless `overwrite`: then the old recording's files are removed
  // first. Throws CheckError if the folder cannot be written.
  explicit RecordingWriter(const std::string& dir, bool overwrite = false);
  // True when `dir` holds a recording's files (telemetry.csv, frames, gaze.csv).
  static bool HoldsRecording(const std::string& dir);
  // Telemetry only: one CSV file, no images and no gaze file (`activegaze-cli run --telemetry`).
  static std::unique_ptr<RecordingWriter> TelemetryOnly(const std::string& csv_path);
  void WriteFrame(const StereoFrame& frame, const TelemetryExtras& extras);
  void WriteGaze(const std::vector<GazeSample>& samples);
  void WriteManifest(const RecordingManifest& manifest);  // recording.json, atomically
  // A live session's camera model (camera.yml, the calibration it ran on: a replay without a
  // scenario uses it) and the manifest with the image size.
  void WriteCameraModel(const std::string& camera_yaml, int image_width, int image_height);
  // The right camera's model (camera_right.yml) when it differs from camera.yml's; after
  // WriteCameraModel. Refuses a camera_right.yml that is not a recording's.
  void WriteRightCameraModel(const std::string& camera_yaml);
  // A live session's head kinematics (kinematics.yml, the geometry it ran on: a replay without a
  // scenario uses it). Refuses a kinematics.yml that is not a recording's.
  void WriteHeadKinematics(const std::string& kinematics_yaml);
  // A simulated run's truth: scenario.json (`scenario_json` as the run parsed it) and the
  // manifest with its fingerprint, the run's seed and image size.
  void WriteScenario(const std::string& scenario_json, std::uint32_t seed, int image_width,
                     int image_height);
  const std::string& Dir() const { return dir_; }

 private:
  RecordingWriter() = default;
  std::string dir_;
  bool images_ = true;
  std::ofstream telemetry_, gaze_;
};

// One telemetry row as the replay reads it.
struct TelemetryRow {
  std::uint64_t frame;
  double t_s;
  JointState joints;
  double zoom;
};

// The longest a recording's clock may go without a frame, between two frames (the first frame may
// come at any time up to 1e7 s: a recording started during a run; the replay starts there). The replay steps the control loop through a gap (100 ticks per second), so
// the bound keeps a replay's work proportional to its rows (a corrupt time of 1e7 s made it run
// for ever); a live session's slow vision takes well under a second per frame, and a camera
// silent for a minute has failed.
constexpr double kMaxTelemetryGapS = 60.0;

// Parses telemetry.csv's text (`origin` names it in errors). Strict: the header, every column,
// numbers (no hex, no junk), frame numbers and times strictly increasing, joints within +-180
// deg, zoom 0.5-100, times 0..1e7 s, every gap between frames within kMaxTelemetryGapS, a
// median frame period of 1 ms to 10 s. The frame times may be irregular (a live session's vision
// is slower than its cameras): the replay plays each frame at its own time. A last row without
// its line end (a run killed while writing) is dropped with a warning. Throws CheckError naming
// the line.
std::vector<TelemetryRow> ParseTelemetry(const std::string& text, const std::string& origin);
// The frame rate of parsed rows: 1 / the median frame period (30 Hz for a single row).
double TelemetryFrameRateHz(const std::vector<TelemetryRow>& rows);
// Parses gaze.csv's text; the same rules (a truncated last row dropped, times not decreasing,
// unit directions, confidence 0-1).
std::vector<GazeSample> ParseRecordedGaze(const std::string& text, const std::string& origin);
// Parses recording.json's text.
RecordingManifest ParseRecordingManifest(const std::string& text, const std::string& origin);

class RecordingSource : public CameraSource {
 public:
  // Reads telemetry.csv; throws CheckError naming the file and line on a missing or malformed
  // file. With `image_size`, every frame's images must have that size (the camera model's).
  explicit RecordingSource(const std::string& dir, cv::Size image_size = cv::Size());
  std::optional<StereoFrame> Grab() override;
  double FrameRateHz() const override { return frame_rate_hz_; }
  // The next frame's recorded time; after the last frame, EndTimeS().
  std::optional<double> NextFrameTime() const override;
  // When the recording ends: its last frame's time plus one median frame period (where a
  // fixed-rate replay of a steady recording ends too).
  double EndTimeS() const { return rows_.back().t_s + 1.0 / frame_rate_hz_; }
  double StartTimeS() const { return rows_.front().t_s; }  // the first frame's time
  std::string Describe() const override { return "recording: " + dir_; }
  std::optional<std::string> Error() const override { return error_; }
  std::size_t FrameCount() const { return rows_.size(); }

 private:
  std::string dir_;
  cv::Size image_size_;
  std::vector<TelemetryRow> rows_;
  std::size_t next_ = 0;
  double frame_rate_hz_ = 30.0;
  std::optional<std::string> error_;
};

// The gaze samples of a recording (gaze.csv), in time order. Throws CheckError on a bad file.
std::vector<GazeSample> ReadRecordedGaze(const std::string& dir);
// The recording's manifest (recording.json); nullopt when it has none.
std::optional<RecordingManifest> ReadRecordingManifest(const std::string& dir);

}  // namespace ag
