#include "core/sensors/opencv_camera_source.h"

#include <fstream>

#include <gtest/gtest.h>

#include "core/util/check.h"

namespace ag {
namespace {

// OpenCV's vtest.avi at half size (tests/data/CREDITS.md).
const std::string kVideo = std::string(AG_TEST_DATA_DIR) + "/video/vtest_384x288.avi";

TEST(OpenCvCameraSourceTest, TwoVideoFilesGiveTimestampedStereoFramesWithAFixedHead) {
  VirtualClock clock;
  OpenCvStereoSpec spec;
  spec.kind = OpenCvStereoSpec::Kind::kTwoFiles;
  spec.left_file = spec.right_file = kVideo;
  const JointState fixed{0.1, -0.05, -0.08, 0.08};
  OpenCvCameraSource src(spec, &clock, nullptr, nullptr, fixed, 2.0);
  EXPECT_NEAR(src.FrameRateHz(), 10.0, 0.5);  // vtest.avi: 10 fps (data/README.md)
  for (int i = 0; i < 3; ++i) {
    clock.AdvanceTo(i * 0.1);
    const auto f = src.Grab();
    ASSERT_TRUE(f);
    EXPECT_EQ(f->left.size(), cv::Size(384, 288));
    EXPECT_EQ(f->left.type(), CV_8UC3);
    EXPECT_EQ(cv::norm(f->left, f->right, cv::NORM_INF), 0.0);  // the same file on both sides
    EXPECT_DOUBLE_EQ(f->t_s, i * 0.1);
    EXPECT_EQ(f->joints.AsVector(), fixed.AsVector());
    EXPECT_EQ(f->zoom, 2.0);
    EXPECT_EQ(f->index, static_cast<std::uint64_t>(i));
  }
}

TEST(OpenCvCameraSourceTest, SideBySideStreamIsSplitInHalves) {
  VirtualClock clock;
  OpenCvStereoSpec spec;
  spec.kind = OpenCvStereoSpec::Kind::kSideBySide;
  spec.left_file = kVideo;
  OpenCvCameraSource src(spec, &clock);
  const auto f = src.Grab();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->left.size(), cv::Size(192, 288));
  EXPECT_EQ(f->right.size(), cv::Size(192, 288));
  EXPECT_GT(cv::norm(f->left, f->right, cv::NORM_INF), 0.0);  // two different halves
}

TEST(OpenCvCameraSourceTest, MissingDevicesAndFilesAreClearErrors) {
  VirtualClock clock;
  OpenCvStereoSpec files;
  files.kind = OpenCvStereoSpec::Kind::kTwoFiles;
  files.left_file = "/nonexistent/left.avi";
  files.right_file = kVideo;
  try {
    OpenCvCameraSource src(files, &clock);
    ADD_FAILURE() << "opened a missing file";
  } catch (const CheckError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/left.avi: video file not found"),
              std::string::npos)
        << e.what();
  }
  const std::string junk = ::testing::TempDir() + "/ag_not_a_video.avi";
  std::ofstream(junk) << "this is not a video";
  files.left_file = junk;
  EXPECT_THROW(OpenCvCameraSource(files, &clock), CheckError);
  OpenCvStereoSpec devices;  // no cameras on a build machine: devices 60 and 61 do not exist
  devices.left_device = 60;
  devices.right_device = 61;
  try {
    OpenCvCameraSource src(devices, &clock);
    ADD_FAILURE() << "opened camera 60";
  } catch (const CheckError& e) {
    EXPECT_NE(std::string(e.what()).find("camera device 60"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ag
