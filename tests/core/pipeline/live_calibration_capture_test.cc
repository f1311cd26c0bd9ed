// The live calibration capture on real devices' code paths: OpenCV image sequences as the cameras,
// the Dynamixel driver and the VISCA driver talking to their emulators over pseudo-terminals.
// The frames are the simulator's, rendered beforehand in the order the capture grabs them (the
// calibration scene, at the joints and zooms the capture asks for): the live capture must grab
// the same frames at the same steps, read the lens at each zoom and the encoders after each move,
// and so yield the same views and joint readings as the simulated capture itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "core/calibration/procedure.h"
#include "core/pipeline/live_calibration_capture.h"
#include "core/sensors/opencv_camera_source.h"
#include "core/sim/scenario.h"
#include "core/sim/sim_calibration_capture.h"
#include "core/sim/world.h"

namespace ag {
namespace {

namespace fs = std::filesystem;

// Grabs through another capture, at its first `stations` stations, and writes every stereo frame
// to DIR/{left,right}_NNNN.png.
class SequenceWriter : public calib::CalibrationCapture {
 public:
  SequenceWriter(calib::CalibrationCapture* inner, fs::path dir, int stations)
      : inner_(inner), dir_(dir), stations_(std::min(stations, inner->StationCount())) {}
  int StationCount() const override { return stations_; }
  void GoToStation(int s) override { inner_->GoToStation(s); }
  void SetZoom(double z) override { inner_->SetZoom(z); }
  std::array<cv::Mat, 2> Grab() override {
    const auto f = inner_->Grab();
    char name[32];
    for (int side = 0; side < 2; ++side) {
      std::snprintf(name, sizeof name, "%s_%04d.png", side == 0 ? "left" : "right", frames_);
      EXPECT_TRUE(cv::imwrite((dir_ / name).string(), f[side]));
    }
    ++frames_;
    return f;
  }
  std::optional<JointState> MoveJoints(const JointState& t) override {
    return inner_->MoveJoints(t);
  }
  std::optional<JointState> HomeJoints(int s) const override { return inner_->HomeJoints(s); }

 private:
  calib::CalibrationCapture* inner_;
  fs::path dir_;
  int stations_;
  int frames_ = 0;
};

void ExpectSameViews(const calib::CameraViews& a, const calib::CameraViews& b) {
  ASSERT_EQ(a.levels.size(), b.levels.size());
  for (std::size_t i = 0; i < a.levels.size(); ++i) {
    ASSERT_EQ(a.levels[i].views.size(), b.levels[i].views.size()) << "zoom " << a.levels[i].zoom;
    for (std::size_t k = 0; k < a.levels[i].views.size(); ++k) {
      const auto& va = a.levels[i].views[k];
      const auto& vb = b.levels[i].views[k];
      EXPECT_EQ(va.station, vb.station);
      ASSERT_EQ(va.image_points.size(), vb.image_points.size());
      for (std::size_t p = 0; p < va.image_points.size(); ++p)
        EXPECT_NEAR(cv::norm(va.image_points[p] - vb.image_points[p]), 0.0, 1e-3);
    }
  }
  ASSERT_EQ(a.sweep.size(), b.sweep.size());
}

TEST(LiveCalibrationCapture, GrabsWhatTheSimulatedHeadGrabsThroughTheRealDrivers) {
  const sim::Scenario scenario =
      sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/calibration.json");
  const sim::World world(scenario, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
  const calib::BoardSpec spec = calib::ParseBoardSpec(scenario.calibration_board->board);
  sim::SimCalibrationCapture sim(world,
                                 sim::InitialJoints(world, sim::ScenarioKinematics(scenario)));
  const JointState home = *sim.HomeJoints(0);
  sim.MoveJoints(home);

  // Two zooms and a four-step sweep at the first station; every third joint state of the plan.
  calib::CapturePlan plan;
  plan.zooms = {1.0, 2.0};
  plan.sweep_steps = 4;
  std::vector<JointState> joints;
  const auto full = calib::KinematicJointPlan(home);
  for (std::size_t i = 0; i < full.size(); i += 3) joints.push_back(full[i]);

  const fs::path dir = fs::path(testing::TempDir()) / "live_calibration_capture_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Four stations keep the test short: the lens runs between 1x and 2x at each in real time.
  SequenceWriter writer(&sim, dir, 4);
  const calib::Captured want = calib::CaptureViews(writer, spec, plan);
  const calib::KinematicCaptured want_k =
      calib::CaptureKinematicViews(writer, spec, 0, 1.0, joints);
  ASSERT_GT(want.frames, 0);
  ASSERT_FALSE(want_k.left.empty());

  OpenCvStereoSpec cameras =
      ParseCameraSpec((dir / "left_%04d.png").string() + "," + (dir / "right_%04d.png").string());
  LiveDevices devices;
  devices.motors = ParseMotorSpec("dynamixel:emulated");
  devices.zoom = ParseZoomSpec("visca:emulated");
  LiveCalibrationHead head(cameras, devices, HeadKinematics(HeadGeometry::Default()), 2.0, home);
  ASSERT_NE(head.Motors(), nullptr);
  ASSERT_NE(head.Zoom(), nullptr);
  EXPECT_FALSE(head.LiveCameras());  // files: nothing buffered to drop
  std::vector<int> placed;
  LiveCaptureOptions options;
  options.stations = writer.StationCount();
  ASSERT_EQ(options.stations, 4);
  LiveCalibrationCapture live(
      &head.Cameras(), &head.GetClock(), head.Motors(), head.Zoom(),
      [&](int station, int count) {
        EXPECT_EQ(count, writer.StationCount());
        placed.push_back(station);
      },
      options, head.LiveCameras());

  const calib::Captured got = calib::CaptureViews(live, spec, plan);
  EXPECT_EQ(got.frames, want.frames);
  ExpectSameViews(got.left, want.left);
  ExpectSameViews(got.right, want.right);
  ASSERT_EQ(static_cast<int>(placed.size()), writer.StationCount());
  for (int i = 0; i < writer.StationCount(); ++i) EXPECT_EQ(placed[i], i);
  // The lens was waited for: it reads the last zoom asked for (the sweep's end, 2x).
  EXPECT_NEAR(head.Zoom()->Read().zoom, 2.0, 0.02);

  const calib::KinematicCaptured got_k = calib::CaptureKinematicViews(live, spec, 0, 1.0, joints);
  ASSERT_EQ(got_k.left.size(), want_k.left.size());
  // The encoders' readings after each move are the simulated head's (both quantised to 4096
  // counts a turn; one count of rounding allowed: 0.0015 rad).
  for (std::size_t i = 0; i < got_k.left.size(); ++i) {
    const Eigen::Vector4d d = got_k.left[i].joints.AsVector() - want_k.left[i].joints.AsVector();
    EXPECT_LT(d.cwiseAbs().maxCoeff(), 0.0016) << "joint state " << i;
    ASSERT_EQ(got_k.left[i].image_points.size(), want_k.left[i].image_points.size());
  }
  EXPECT_EQ(live.FramesGrabbed(), want.frames + static_cast<int>(joints.size()));
  EXPECT_EQ(live.FramesDropped(), 0);
  // One frame more than the sequence holds: a clear error, not a hang or an empty view.
  try {
    live.Grab();
    FAIL() << "grabbed past the sequence's end";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("left_%04d.png"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(LiveCalibrationCapture, WithoutAZoomDriverOnlyOneTimesIsPossible) {
  const fs::path dir = fs::path(testing::TempDir()) / "live_calibration_nozoom";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const cv::Mat frame(48, 64, CV_8UC3, cv::Scalar(40, 80, 120));
  for (const char* name : {"l_0.png", "r_0.png"}) cv::imwrite((dir / name).string(), frame);
  LiveCalibrationHead head(
      ParseCameraSpec((dir / "l_%d.png").string() + "," + (dir / "r_%d.png").string()), {},
      HeadKinematics(HeadGeometry::Default()), 1.0);
  EXPECT_EQ(head.Motors(), nullptr);
  LiveCalibrationCapture live(&head.Cameras(), &head.GetClock(), nullptr, nullptr, {}, {}, false);
  EXPECT_NO_THROW(live.SetZoom(1.0));
  EXPECT_THROW(live.SetZoom(2.0), std::invalid_argument);
  EXPECT_FALSE(live.MoveJoints(JointState()).has_value());
  EXPECT_FALSE(live.HomeJoints(0).has_value());
  EXPECT_EQ(live.Grab()[0].size(), frame.size());
  EXPECT_THROW(live.Grab(), std::runtime_error);  // the sequence had one frame
  fs::remove_all(dir);
}

// Frames numbered in their order, as a camera device delivers them (its buffer included).
class CountingSource : public CameraSource {
 public:
  std::optional<StereoFrame> Grab() override {
    StereoFrame f;
    f.index = next_++;
    f.left = f.right = cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(double(f.index % 256)));
    return f;
  }
  double FrameRateHz() const override { return 30.0; }
  std::string Describe() const override { return "counting"; }
  bool Live() const override { return true; }

 private:
  std::uint64_t next_ = 0;
};

TEST(LiveCalibrationCapture, DropsACameraDevicesBufferedFramesAfterEachStation) {
  CountingSource source;
  VirtualClock clock;
  LiveCaptureOptions options;
  options.stations = 3;
  int placed = 0;
  LiveCalibrationCapture live(&source, &clock, nullptr, nullptr, [&](int, int) { ++placed; },
                              options, /*live_cameras=*/true);
  const auto value = [](const std::array<cv::Mat, 2>& f) { return int(f[0].at<cv::Vec3b>(0)[0]); };
  live.GoToStation(0);
  EXPECT_EQ(value(live.Grab()), 4);  // frames 0-3 were in the buffer before the board was placed
  EXPECT_EQ(value(live.Grab()), 5);  // nothing moved since: the next frame
  live.SetZoom(1.0);                 // no lens: nothing moves, nothing dropped
  EXPECT_EQ(value(live.Grab()), 6);
  live.GoToStation(1);
  EXPECT_EQ(value(live.Grab()), 11);
  EXPECT_EQ(live.FramesDropped(), 8);
  EXPECT_EQ(live.FramesGrabbed(), 4);
  EXPECT_EQ(placed, 2);
  EXPECT_THROW(live.GoToStation(3), std::invalid_argument);
  // Files are not buffered: nothing is dropped.
  LiveCalibrationCapture files(&source, &clock, nullptr, nullptr, {}, options, false);
  files.GoToStation(0);
  EXPECT_EQ(value(files.Grab()), 12);
}

TEST(ParseCameraSpec, DevicesFilesSequencesAndSideBySide) {
  EXPECT_EQ(ParseCameraSpec("0,1").kind, OpenCvStereoSpec::Kind::kTwoDevices);
  EXPECT_EQ(ParseCameraSpec(" 2 , 3 ").right_device, 3);
  const OpenCvStereoSpec files = ParseCameraSpec("a.avi,b_%04d.png");
  EXPECT_EQ(files.kind, OpenCvStereoSpec::Kind::kTwoFiles);
  EXPECT_EQ(files.right_file, "b_%04d.png");
  EXPECT_EQ(ParseCameraSpec("stereo.avi").kind, OpenCvStereoSpec::Kind::kSideBySide);
  // A file whose name has a '%' is that file, not a sequence.
  const std::string odd = testing::TempDir() + "/clip%20a.png";
  cv::imwrite(odd, cv::Mat(16, 32, CV_8UC3, cv::Scalar(1, 2, 3)));
  VirtualClock clock;
  OpenCvStereoSpec s = ParseCameraSpec(odd);
  EXPECT_NO_THROW(OpenCvCameraSource(s, &clock));
  EXPECT_THROW(ParseCameraSpec(""), std::invalid_argument);
  EXPECT_THROW(ParseCameraSpec("a,b,c"), std::invalid_argument);
  EXPECT_THROW(ParseCameraSpec(",b"), std::invalid_argument);
}

TEST(OpenCvCameraSource, RefusesAMalformedOrMissingImageSequence) {
  VirtualClock clock;
  const std::string dir = testing::TempDir();
  for (const std::string& bad : {dir + "/x_%s.png", dir + "/x_%d_%d.png", dir + "/x_%1234d.png",
                                dir + "/none_%04d.png"}) {
    OpenCvStereoSpec s;
    s.kind = OpenCvStereoSpec::Kind::kSideBySide;
    s.left_file = bad;
    try {
      OpenCvCameraSource source(s, &clock);
      FAIL() << bad << " was opened";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ag
