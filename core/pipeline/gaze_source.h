// Where the engine's gaze measurements come from: the simulated gaze sensor now (the commercial
// tracker the paper assumed), vision-based gaze later. Not thread-safe (the vision thread polls
// it).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/estimation/steady_gaze.h"
#include "core/pipeline/face_view.h"
#include "core/sensors/camera_source.h"
#include "core/sim/gaze_sensor.h"

namespace ag {

class GazeSource {
 public:
  virtual ~GazeSource() = default;
  // Each frame, before SamplesUntil(frame.t_s): sources that measure gaze from the images do it
  // here (vision_gaze_source.h); the others ignore it.
  virtual void OnFrame(const StereoFrame& frame) { (void)frame; }
  // All samples taken after the previous call, up to and including time t.
  virtual std::vector<GazeSample> SamplesUntil(double t_s) = 0;
  virtual std::string Name() const = 0;
  // The face tracker's view of the last frame OnFrame saw (sources that track a face).
  virtual std::optional<FaceView> Face() const { return std::nullopt; }
};

// Adapts sim::SimulatedGazeSensor (60 Hz).
class SimulatedGazeSource : public GazeSource {
 public:
  explicit SimulatedGazeSource(const sim::World& world) : sensor_(world) {}
  std::vector<GazeSample> SamplesUntil(double t_s) override;
  std::string Name() const override { return "simulated"; }

 private:
  sim::SimulatedGazeSensor sensor_;
  long next_ = 0;
};

// Replays recorded gaze samples (a recording's gaze.csv) in time order.
class RecordedGazeSource : public GazeSource {
 public:
  explicit RecordedGazeSource(std::vector<GazeSample> samples) : samples_(std::move(samples)) {}
  std::vector<GazeSample> SamplesUntil(double t_s) override;
  std::string Name() const override { return "recorded"; }

 private:
  std::vector<GazeSample> samples_;
  std::size_t next_ = 0;
};

}  // namespace ag
