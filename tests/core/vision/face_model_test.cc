// Face model files: a model survives a save/load round trip exactly; every kind of corrupt or
// hostile file is a clear error naming the file and the field; a failed save leaves the saved model
// intact.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/util/check.h"
#include "core/vision/face_model.h"

namespace ag {
namespace {

namespace fs = std::filesystem;

FaceModel SyntheticModel() {
  FaceModel m;
  const std::array<Eigen::Vector3d, kNumFaceFeatures> p = {
      Eigen::Vector3d(-0.045, 0.0, -0.008), Eigen::Vector3d(-0.015, 0.0, -0.003),
      Eigen::Vector3d(0.015, 0.0, -0.003),  Eigen::Vector3d(0.045, 0.0, -0.008),
      Eigen::Vector3d(-0.025, -0.07, 0.0),  Eigen::Vector3d(0.025, -0.07, 0.0)};
  std::mt19937 rng(5);
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    m.features[f].position_m = p[f];
    m.features[f].patch = cv::Mat(15, 15, CV_8UC1);
    cv::randu(m.features[f].patch, 0, 255);
    m.features[f].u_axis_m = Eigen::Vector3d(-0.0011, 0.0, 0.0001 * f);
    m.features[f].v_axis_m = Eigen::Vector3d(0.0, -0.0011, 0.0);
    m.face_template_features_px[f] = Eigen::Vector2d(4.25 + 3 * f, 10.5 + f);
  }
  // The eye-corner patches leave the eye opening out.
  for (int f : {kRightEyeOuter, kLeftEyeInner}) {
    m.features[f].mask = cv::Mat(15, 15, CV_8UC1, cv::Scalar(255));
    cv::circle(m.features[f].mask, cv::Point(f == kRightEyeOuter ? 12 : 2, 7), 4, cv::Scalar(0),
               -1);
  }
  m.features[kLeftEyeInner].view_m = Eigen::Vector3d(0.1, 0.0, 1.0).normalized();
  m.face_template = cv::Mat(32, 28, CV_8UC1);
  cv::randu(m.face_template, 0, 255);
  for (int i = 0; i < 6; ++i)
    m.eye_opening_m[0].push_back(
        Eigen::Vector3d(-0.03 + 0.015 * std::cos(i), 0.005 * std::sin(i), -0.005));
  m.right_eyeball_m = Eigen::Vector3d(-0.03, 0.0, -0.015);
  m.left_eyeball_m = Eigen::Vector3d(0.03, 0.0, -0.015);
  m.iris_angle_rad[0] = 0.5321;  // calibrated right eye; the left one not calibrated
  return m;
}

class FaceModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ag_face_model_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / "alice.yml").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string ReadText(const std::string& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  void WriteText(const std::string& p, const std::string& text) { std::ofstream(p) << text; }
  // Replaces the first occurrence of `from` in the saved YAML.
  void Edit(const std::string& from, const std::string& to) {
    std::string text = ReadText(path_);
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    WriteText(path_, text);
  }
  // Loading must fail with a message containing every fragment.
  void ExpectLoadError(std::initializer_list<std::string> fragments) {
    try {
      LoadFaceModel(path_);
      ADD_FAILURE() << "loaded a bad model";
    } catch (const CheckError& e) {
      for (const std::string& f : fragments)
        EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what() << " / " << f;
    }
  }

  fs::path dir_;
  std::string path_;
};

TEST_F(FaceModelTest, RoundTripIsExact) {
  const FaceModel m = SyntheticModel();
  ASSERT_TRUE(m.Check()) << m.Problem();
  SaveFaceModel(m, path_);
  EXPECT_TRUE(fs::exists(dir_ / "alice_face.png"));
  EXPECT_TRUE(fs::exists(dir_ / "alice_mouth_left.png"));
  EXPECT_TRUE(fs::exists(dir_ / "alice_left_eye_inner_mask.png"));
  EXPECT_FALSE(fs::exists(dir_ / "alice_mouth_left_mask.png"));
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  const FaceModel r = LoadFaceModel(path_);
  EXPECT_EQ(r.acquisition, m.acquisition);
  for (int f = 0; f < kNumFaceFeatures; ++f) {
    EXPECT_EQ((r.features[f].position_m - m.features[f].position_m).norm(), 0.0);
    EXPECT_EQ((r.features[f].u_axis_m - m.features[f].u_axis_m).norm(), 0.0);
    EXPECT_EQ((r.features[f].v_axis_m - m.features[f].v_axis_m).norm(), 0.0);
    EXPECT_EQ(cv::norm(r.features[f].patch, m.features[f].patch, cv::NORM_INF), 0.0);
    EXPECT_EQ(r.features[f].mask.empty(), m.features[f].mask.empty());
    if (!m.features[f].mask.empty())
      EXPECT_EQ(cv::norm(r.features[f].mask, m.features[f].mask, cv::NORM_INF), 0.0);
    EXPECT_EQ((r.features[f].view_m - m.features[f].view_m).norm(), 0.0);
    EXPECT_EQ((r.face_template_features_px[f] - m.face_template_features_px[f]).norm(), 0.0);
  }
  EXPECT_EQ(cv::norm(r.face_template, m.face_template, cv::NORM_INF), 0.0);
  EXPECT_EQ((r.right_eyeball_m - m.right_eyeball_m).norm(), 0.0);
  ASSERT_EQ(r.eye_opening_m[0].size(), 6u);
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ((r.eye_opening_m[0][i] - m.eye_opening_m[0][i]).norm(), 0.0);
  EXPECT_TRUE(r.eye_opening_m[1].empty());
  EXPECT_EQ((r.left_eyeball_m - m.left_eyeball_m).norm(), 0.0);
  EXPECT_EQ(r.iris_angle_rad[0], m.iris_angle_rad[0]);
  EXPECT_EQ(r.iris_angle_rad[1], 0.0);
}

TEST_F(FaceModelTest, MissingAndCorruptFilesAreClearErrors) {
  ExpectLoadError({path_, "not found"});
  WriteText(path_, "%YAML:1.0\nmodel: [unterminated\n");
  ExpectLoadError({path_});
  WriteText(path_, "%YAML:1.0\nmodel: activegaze_zoom_camera\n");
  ExpectLoadError({path_, "'model'"});
  std::ofstream(path_, std::ios::binary) << std::string("\x89PNG\r\n\x1a\n\0\0\0", 11);
  ExpectLoadError({path_});
}

TEST_F(FaceModelTest, BadFieldsNameTheField) {
  SaveFaceModel(SyntheticModel(), path_);
  const std::string good = ReadText(path_);
  auto restore = [&] { WriteText(path_, good); };
  Edit("version: 1", "version: 7");
  ExpectLoadError({"'version'"});
  restore();
  Edit("name: mouth_left", "name: nose_tip");
  ExpectLoadError({"features[5].name", "nose_tip"});
  restore();
  Edit("name: mouth_left", "name: mouth_right");
  ExpectLoadError({"listed twice"});
  restore();
  Edit("position_m: [ -4.4999999999999998e-02", "position_m: [ .nan");
  ExpectLoadError({"position_m"});
  restore();
  Edit("position_m: [ -4.4999999999999998e-02", "position_m: [ -45.");
  ExpectLoadError({"right_eye_outer", "position"});
  restore();
  Edit("acquisition: automatic", "acquisition: guessed");
  ExpectLoadError({"acquisition"});
  restore();
  Edit("right_eye_opening_m: [", "right_eye_opening_m: [ 1.,");
  ExpectLoadError({"right_eye_opening_m"});
  restore();
  Edit("right_iris_angle_rad: 5.3210000000000002e-01", "right_iris_angle_rad: [ 1 ]");
  ExpectLoadError({"right_iris_angle_rad"});
  restore();
  Edit("right_iris_angle_rad: 5.3210000000000002e-01", "right_iris_angle_rad: 3.0");
  ExpectLoadError({"iris angles"});
  restore();
}

TEST_F(FaceModelTest, HostileTemplateNamesAreRefused) {
  SaveFaceModel(SyntheticModel(), path_);
  const std::string good = ReadText(path_);
  for (const std::string bad :
       {"../../etc/passwd.png", "/etc/x.png", "alice_face.txt", ".hidden.png"}) {
    WriteText(path_, good);
    Edit("face_template: \"alice_face.png\"", "face_template: \"" + bad + "\"");
    ExpectLoadError({"face_template", "plain .png file name"});
  }
}

TEST_F(FaceModelTest, BadTemplateImagesAreRefused) {
  SaveFaceModel(SyntheticModel(), path_);
  const std::string patch = (dir_ / "alice_left_eye_inner.png").string();
  cv::imwrite(patch, cv::Mat(14, 14, CV_8UC1, cv::Scalar(9)));  // even side
  ExpectLoadError({"features[2].patch", "odd side"});
  cv::imwrite(patch, cv::Mat(15, 15, CV_8UC3, cv::Scalar(9, 9, 9)));  // colour
  ExpectLoadError({"features[2].patch", "grey"});
  WriteText(patch, "not a png at all");
  ExpectLoadError({"features[2].patch", "not a PNG"});
  fs::remove(patch);
  ExpectLoadError({"features[2].patch", "not found"});
  SaveFaceModel(SyntheticModel(), path_);
  cv::imwrite((dir_ / "alice_left_eye_inner_mask.png").string(),
              cv::Mat(13, 13, CV_8UC1, cv::Scalar(255)));
  ExpectLoadError({"left_eye_inner", "mask", "size"});
  cv::imwrite((dir_ / "alice_left_eye_inner_mask.png").string(),
              cv::Mat(15, 15, CV_8UC1, cv::Scalar(0)));
  ExpectLoadError({"left_eye_inner", "mask", "quarter"});
}

TEST_F(FaceModelTest, InvalidModelsAreNotSaved) {
  FaceModel m = SyntheticModel();
  m.features[kLeftEyeOuter].position_m.x() = 0.3;  // 34 cm between the outer eye corners
  EXPECT_THROW(SaveFaceModel(m, path_), CheckError);
  EXPECT_FALSE(fs::exists(path_));
  m = SyntheticModel();
  m.features[kMouthLeft].patch = cv::Mat();
  EXPECT_THROW(SaveFaceModel(m, path_), CheckError);
  m = SyntheticModel();
  m.iris_angle_rad[1] = NAN;
  EXPECT_THROW(SaveFaceModel(m, path_), CheckError);
}

TEST_F(FaceModelTest, DegenerateModelsAreRefused) {
  // Coincident eye corners gave poses 50 deg off at confidence 1: refused on save and on load.
  FaceModel m = SyntheticModel();
  m.features[kLeftEyeInner].position_m = m.features[kLeftEyeOuter].position_m;
  EXPECT_NE(m.Problem().find("at least 5 mm apart"), std::string::npos) << m.Problem();
  EXPECT_THROW(SaveFaceModel(m, path_), CheckError);
  // A saved file edited so: the left inner corner's position_m replaced by the left outer one's.
  SaveFaceModel(SyntheticModel(), path_);
  std::string text = ReadText(path_);
  const auto position_of = [&](const std::string& name) {
    const std::size_t at = text.find("position_m", text.find("name: " + name));
    return std::make_pair(at, text.find(']', at) + 1 - at);
  };
  const auto [outer_at, outer_n] = position_of("left_eye_outer");
  const std::string outer = text.substr(outer_at, outer_n);
  const auto [inner_at, inner_n] = position_of("left_eye_inner");
  ASSERT_NE(text.substr(inner_at, inner_n), outer);
  text.replace(inner_at, inner_n, outer);
  WriteText(path_, text);
  ExpectLoadError({path_, "at least 5 mm apart"});
  // Every feature on one line across the face: a rotation about that line is unmeasured.
  FaceModel line = SyntheticModel();
  for (int f = 0; f < kNumFaceFeatures; ++f) {  // y = -x: the mouth still below the eyes
    const double x = -0.05 + 0.02 * f;
    line.features[f].position_m = Eigen::Vector3d(x, -x, 0.0);
  }
  EXPECT_NE(line.Problem().find("one line"), std::string::npos) << line.Problem();
}

TEST_F(FaceModelTest, FailedSaveKeepsTheSavedModel) {
  const FaceModel first = SyntheticModel();
  SaveFaceModel(first, path_);
  const std::string yaml_before = ReadText(path_);
  // Block one template's temporary file with a directory so that write fails midway.
  fs::create_directories(dir_ / "alice_mouth_left.png.tmp.png");
  FaceModel second = SyntheticModel();
  for (auto& f : second.features) f.patch.setTo(cv::Scalar(1));
  second.features[kRightEyeOuter].position_m.z() = -0.02;
  EXPECT_THROW(SaveFaceModel(second, path_), CheckError);
  EXPECT_EQ(ReadText(path_), yaml_before);
  const FaceModel kept = LoadFaceModel(path_);
  for (int f = 0; f < kNumFaceFeatures; ++f)
    EXPECT_EQ(cv::norm(kept.features[f].patch, first.features[f].patch, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace ag
