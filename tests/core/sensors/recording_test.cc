#include "core/sensors/recording.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "core/util/check.h"

namespace ag {
namespace {

std::string FreshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/ag_recording_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

StereoFrame Frame(std::uint64_t i) {
  StereoFrame f;
  f.index = i;
  f.t_s = 0.1 + i / 30.0;
  f.left = cv::Mat(24, 32, CV_8UC3, cv::Scalar(10 + i, 20, 30));
  f.right = cv::Mat(24, 32, CV_8UC3, cv::Scalar(40, 50 + i, 60));
  f.joints = {0.1 * i, -0.2, -0.05 - 0.001 * i, 0.05 + 0.001 * i};
  f.zoom = 1.5;
  return f;
}

TEST(RecordingTest, FramesJointsAndGazeRoundTripExactly) {
  const std::string dir = FreshDir("roundtrip");
  {
    RecordingWriter w(dir);
    for (std::uint64_t i = 0; i < 3; ++i) {
      w.WriteFrame(Frame(i), {"TrackHead", 1.5, 2.5, false, 0.25});
      w.WriteGaze({{0.1 + i / 60.0, {0.1, 1.2, 1.1}, {0.0, -0.6, -0.8}, 0.9}});
    }
  }
  RecordingSource src(dir);
  EXPECT_EQ(src.FrameCount(), 3u);
  EXPECT_NEAR(src.FrameRateHz(), 30.0, 1e-6);
  for (std::uint64_t i = 0; i < 3; ++i) {
    const auto f = src.Grab();
    ASSERT_TRUE(f);
    const StereoFrame expected = Frame(i);
    EXPECT_EQ(f->index, i);
    EXPECT_DOUBLE_EQ(f->t_s, expected.t_s);
    EXPECT_LT((f->joints.AsVector() - expected.joints.AsVector()).cwiseAbs().maxCoeff(),
              1e-15);  // 17 digits
    EXPECT_DOUBLE_EQ(f->zoom, 1.5);
    EXPECT_EQ(cv::norm(f->left, expected.left, cv::NORM_INF), 0.0);  // PNG is lossless
    EXPECT_EQ(cv::norm(f->right, expected.right, cv::NORM_INF), 0.0);
  }
  EXPECT_FALSE(src.Grab());
  const auto gaze = ReadRecordedGaze(dir);
  ASSERT_EQ(gaze.size(), 3u);
  EXPECT_DOUBLE_EQ(gaze[2].confidence, 0.9);
  EXPECT_DOUBLE_EQ(gaze[1].direction.y(), -0.6);
}

// `run --telemetry`: one CSV, attention columns filled when the engine has them, no images.
TEST(RecordingTest, TelemetryOnlyWritesTheCsvWithAttentionColumns) {
  const std::string dir = FreshDir("telemetry");
  std::filesystem::create_directories(dir);
  const std::string csv = dir + "/t.csv";
  {
    auto w = RecordingWriter::TelemetryOnly(csv);
    TelemetryExtras x{"TrackPerson", 0, 0, false, std::nullopt, std::nullopt};
    TelemetryExtras::Attention a;
    a.p_o_left = 0.25;
    a.p_o_right = 0.5;
    a.left_x_px = 160;
    a.person_m = {{0.5, 1.5, 2.0}};
    x.attention = a;
    w->WriteFrame(Frame(0), x);
    w->WriteFrame(Frame(1), {"Idle", 0, 0, false, std::nullopt, std::nullopt});
    w->WriteGaze({{0.1, {0.1, 1.2, 1.1}, {0.0, -0.6, -0.8}, 0.9}});  // no gaze file: ignored
  }
  std::ifstream in(csv);
  std::string header, row0, row1;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  EXPECT_NE(header.find(",zdf,p_o_left,p_o_right,left_x_px,left_y_px,right_x_px,right_y_px,"
                        "person_x_m,person_y_m,person_z_m"),
            std::string::npos);
  EXPECT_NE(row0.find(",TrackPerson,"), std::string::npos);
  EXPECT_NE(row0.find(",0.25,0.5,160,0,0,0,0.5,1.5,2"), std::string::npos) << row0;
  EXPECT_EQ(std::count(row1.begin(), row1.end(), ','),
            std::count(header.begin(), header.end(), ','));
  EXPECT_FALSE(std::filesystem::exists(dir + "/left_00000.png"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/gaze.csv"));
}

TEST(RecordingTest, BadRecordingsAreClearErrors) {
  EXPECT_THROW(RecordingSource("/nonexistent/recording"), CheckError);
  const std::string dir = FreshDir("bad");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/telemetry.csv")
      << "frame,t_s,pan_deg,tilt_deg,left_vergence_deg,right_vergence_deg,zoom\n"
      << "0,0,1,2,3,4,1\n1,0.03,1,nan,3,4,1\n";
  try {
    RecordingSource src(dir);
    ADD_FAILURE() << "accepted a NaN joint";
  } catch (const CheckError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  std::ofstream(dir + "/telemetry.csv")
      << "frame,t_s,pan_deg,tilt_deg,left_vergence_deg,right_vergence_deg,zoom\n"
      << "0,0,1,2,3,4,1\n";
  RecordingSource missing_images(dir);
  EXPECT_FALSE(missing_images.Grab());  // the PNGs are not there: the source ends, saying why
  ASSERT_TRUE(missing_images.Error());
  EXPECT_NE(missing_images.Error()->find("frame 0"), std::string::npos);
  EXPECT_THROW(ReadRecordedGaze(dir), CheckError);  // no gaze.csv
}

const char kRequiredHeader[] =
    "frame,t_s,pan_deg,tilt_deg,left_vergence_deg,right_vergence_deg,zoom\n";

TEST(RecordingTest, IrregularFrameTimesAreKeptAndGivenBeforeEachGrab) {
  // A live session's frames: the vision takes what it can, so the times are irregular and the
  // frame numbers have gaps.
  const std::string dir = FreshDir("irregular");
  const std::vector<double> times = {0.1, 0.13, 0.31, 0.35, 0.9};
  {
    RecordingWriter w(dir);
    for (std::size_t i = 0; i < times.size(); ++i) {
      StereoFrame f = Frame(3 * i);
      f.t_s = times[i];
      w.WriteFrame(f, {"Attend"});
    }
  }
  RecordingSource src(dir);
  for (std::size_t i = 0; i < times.size(); ++i) {
    ASSERT_TRUE(src.NextFrameTime());
    EXPECT_DOUBLE_EQ(*src.NextFrameTime(), times[i]);  // known before the grab
    const auto f = src.Grab();
    ASSERT_TRUE(f);
    EXPECT_EQ(f->index, 3 * i);
    EXPECT_DOUBLE_EQ(f->t_s, times[i]);
  }
  // Gaps 0.03, 0.18, 0.04, 0.55: the median is 0.18 s; the end comes that long after the last.
  EXPECT_NEAR(src.FrameRateHz(), 1.0 / 0.18, 1e-9);
  EXPECT_NEAR(src.EndTimeS(), 0.9 + 0.18, 1e-12);
  ASSERT_TRUE(src.NextFrameTime());
  EXPECT_DOUBLE_EQ(*src.NextFrameTime(), src.EndTimeS());
  EXPECT_FALSE(src.Grab());
  EXPECT_FALSE(src.Error());
}

TEST(RecordingTest, FrameTimesMustIncreaseWithinTheGapBound) {
  const auto message = [](const std::string& rows) -> std::string {
    try {
      ParseTelemetry(kRequiredHeader + rows, "t.csv");
    } catch (const CheckError& e) {
      return e.what();
    }
    return "accepted";
  };
  // Irregular but bounded: accepted, every row as written.
  const auto rows =
      ParseTelemetry(std::string(kRequiredHeader) +
                         "0,0.5,0,0,0,0,1\n4,0.62,0,0,0,0,1\n5,0.7,0,0,0,0,1\n9,0.95,0,0,0,0,1\n"
                         "10,59.6,0,0,0,0,1\n",
                     "t.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[1].frame, 4u);
  EXPECT_DOUBLE_EQ(rows[4].t_s, 59.6);
  EXPECT_NE(message("0,0.5,0,0,0,0,1\n1,0.5,0,0,0,0,1\n").find("line 3: times must increase"),
            std::string::npos);
  // A gap beyond kMaxTelemetryGapS (the corrupt time that made a replay run for ever).
  const std::string late = message("0,0,0,0,0,0,1\n1,0.03,0,0,0,0,1\n2,9999999,0,0,0,0,1\n");
  EXPECT_NE(late.find("line 4: frame 2 comes 1e+07 s after the previous frame"), std::string::npos)
      << late;
  EXPECT_EQ(message("0,0,0,0,0,0,1\n1,0.25,0,0,0,0,1\n2,0.5,0,0,0,0,1\n3,60.5,0,0,0,0,1\n"),
            "accepted");  // the bound itself
  // A recording started during a run: its first frame comes late, the replay starts there.
  EXPECT_EQ(message("0,60.5,0,0,0,0,1\n1,60.6,0,0,0,0,1\n"), "accepted");
}

TEST(RecordingTest, ALiveRecordingsCameraModelNeverReplacesACalibration) {
  namespace fs = std::filesystem;
  const std::string dir = ::testing::TempDir() + "/ag_recording_calibration";
  fs::remove_all(dir);
  fs::create_directories(dir);
  { std::ofstream(dir + "/camera.yml") << "%YAML:1.0\n---\nfx: 1\n"; }  // someone's calibration
  EXPECT_FALSE(RecordingWriter::HoldsRecording(dir));  // a camera.yml alone is not a recording
  {
    RecordingWriter writer(dir);
    try {
      writer.WriteCameraModel("%YAML:1.0\n---\nfx: 2\n", 320, 240);
      ADD_FAILURE() << "replaced the calibration";
    } catch (const CheckError& e) {
      EXPECT_NE(std::string(e.what()).find("camera.yml is not a recording's"), std::string::npos)
          << e.what();
    }
  }
  std::ifstream in(dir + "/camera.yml");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "%YAML:1.0\n---\nfx: 1\n");
  // A live recording's own camera.yml goes with it when the recording is replaced.
  const std::string live = ::testing::TempDir() + "/ag_recording_live_camera";
  fs::remove_all(live);
  {
    RecordingWriter writer(live);
    writer.WriteCameraModel("%YAML:1.0\n---\nfx: 3\n", 320, 240);
  }
  EXPECT_TRUE(RecordingWriter::HoldsRecording(live));
  EXPECT_THROW(RecordingWriter(live, false), CheckError);  // never replaced unasked
  {
    RecordingWriter again(live, true);
    EXPECT_NO_THROW(again.WriteCameraModel("%YAML:1.0\n---\nfx: 4\n", 320, 240));
    EXPECT_NO_THROW(again.WriteHeadKinematics("%YAML:1.0\n---\nbaseline_m: 0.3\n"));
  }
  // ... and so does its kinematics.yml; one that is not a recording's stays.
  {
    RecordingWriter again(live, true);
    EXPECT_FALSE(fs::exists(live + "/kinematics.yml"));
    EXPECT_NO_THROW(again.WriteHeadKinematics("%YAML:1.0\n---\nbaseline_m: 0.25\n"));
  }
  // A folder holding someone's kinematics.yml only: refused before anything is written, so it
  // never becomes a recording whose replacement would delete that file.
  const std::string kin_dir = ::testing::TempDir() + "/ag_recording_user_kinematics";
  fs::remove_all(kin_dir);
  fs::create_directories(kin_dir);
  { std::ofstream(kin_dir + "/kinematics.yml") << "%YAML:1.0\n---\nbaseline_m: 1\n"; }
  for (int attempt = 0; attempt < 2; ++attempt) {
    RecordingWriter other(kin_dir, attempt == 1);
    EXPECT_THROW(other.WriteCameraModel("%YAML:1.0\n---\nfx: 2\n", 320, 240), CheckError);
    EXPECT_FALSE(fs::exists(kin_dir + "/camera.yml"));
    EXPECT_FALSE(fs::exists(kin_dir + "/recording.json"));
  }
  std::ifstream kin(kin_dir + "/kinematics.yml");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(kin), {}), "%YAML:1.0\n---\nbaseline_m: 1\n");
  // The right camera's model of a live session whose two cameras differ: camera_right.yml, gone
  // with its recording when that is replaced; someone's camera_right.yml is refused, and kept.
  const std::string pair = ::testing::TempDir() + "/ag_recording_live_pair";
  fs::remove_all(pair);
  {
    RecordingWriter again(pair, true);
    EXPECT_NO_THROW(again.WriteCameraModel("%YAML:1.0\n---\nfx: 5\n", 320, 240));
    EXPECT_NO_THROW(again.WriteRightCameraModel("%YAML:1.0\n---\nfx: 6\n"));
    EXPECT_TRUE(fs::exists(pair + "/camera_right.yml"));
  }
  {
    RecordingWriter again(pair, true);
    EXPECT_FALSE(fs::exists(pair + "/camera_right.yml"));
  }
  const std::string right_dir = ::testing::TempDir() + "/ag_recording_user_right_camera";
  fs::remove_all(right_dir);
  fs::create_directories(right_dir);
  { std::ofstream(right_dir + "/camera_right.yml") << "%YAML:1.0\n---\nfx: 7\n"; }
  {
    RecordingWriter other(right_dir, false);
    EXPECT_THROW(other.WriteCameraModel("%YAML:1.0\n---\nfx: 2\n", 320, 240), CheckError);
  }
  std::ifstream right(right_dir + "/camera_right.yml");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(right), {}), "%YAML:1.0\n---\nfx: 7\n");
}

}  // namespace
}  // namespace ag
