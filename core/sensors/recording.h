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

class RecordingWriter {
 public:
  // Creates the folder; throws CheckError if it cannot be written.
  explicit RecordingWriter(const std::string& dir);
  // Telemetry only: one CSV file, no images and no gaze file (`activegaze-cli run --telemetry`).
  static std::unique_ptr<RecordingWriter> TelemetryOnly(const std::string& csv_path);
  void WriteFrame(const StereoFrame& frame, const TelemetryExtras& extras);
  void WriteGaze(const std::vector<GazeSample>& samples);
  const std::string& Dir() const { return dir_; }

 private:
  RecordingWriter() = default;
  std::string dir_;
  bool images_ = true;
  std::ofstream telemetry_, gaze_;
};

class RecordingSource : public CameraSource {
 public:
  // Reads telemetry.csv; throws CheckError naming the file and line on a missing or malformed file.
  explicit RecordingSource(const std::string& dir);
  std::optional<StereoFrame> Grab() override;
  double FrameRateHz() const override { return frame_rate_hz_; }
  std::string Describe() const override { return "recording: " + dir_; }
  std::optional<std::string> Error() const override { return error_; }
  std::size_t FrameCount() const { return rows_.size(); }

 private:
  struct Row {
    std::uint64_t frame;
    double t_s;
    JointState joints;
    double zoom;
  };
  std::string dir_;
  std::vector<Row> rows_;
  std::size_t next_ = 0;
  double frame_rate_hz_ = 30.0;
  std::optional<std::string> error_;
};

// The gaze samples of a recording (gaze.csv), in time order. Throws CheckError on a bad file.
std::vector<GazeSample> ReadRecordedGaze(const std::string& dir);

}  // namespace ag
