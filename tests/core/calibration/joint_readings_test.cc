#include "core/calibration/joint_readings.h"

#include <gtest/gtest.h>

#include "core/geometry/rotation.h"

namespace ag::calib {
namespace {

const std::string kHeader = std::string(kJointReadingsHeader) + "\n";

std::string ErrorOf(const std::string& text) {
  try {
    ParseJointReadings(text, "joints.csv");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(JointReadingsTest, RowsRoundTripWithFullPrecision) {
  std::vector<JointReading> in(2);
  in[0] = {"s0_j00.png", 0, {DegToRad(-7.45), DegToRad(8.0), DegToRad(-1.2345678901), 0.1}};
  in[1] = {"s3_j01.png", 3, {0, 0, 0, DegToRad(12.5)}};
  const std::vector<JointReading> out = ParseJointReadings(JointReadingsCsv(in), "joints.csv");
  ASSERT_EQ(out.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(out[i].image, in[i].image);
    EXPECT_EQ(out[i].station, in[i].station);
    EXPECT_NEAR((out[i].joints.AsVector() - in[i].joints.AsVector()).norm(), 0.0, 1e-15);
  }
  // Windows line ends and a blank last line are fine.
  EXPECT_EQ(ParseJointReadings(kHeader + "a.png,1,0,0,0,0\r\n\n", "j").size(), 1u);
}

TEST(JointReadingsTest, AZoomColumnIsReadAndWrittenWhenAnyReadingHasAZoom) {
  std::vector<JointReading> in(2);
  in[0] = {"s0_j00.png", 0, {0.1, 0, 0, 0}, 1.0};
  in[1] = {"s0_z2.82_j00.png", 0, {0.1, 0.02, 0, 0}, 2.8183829312644537};
  const std::string csv = JointReadingsCsv(in);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), kJointReadingsZoomHeader);
  const std::vector<JointReading> out = ParseJointReadings(csv, "joints.csv");
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].zoom, 1.0);
  EXPECT_EQ(out[1].zoom, in[1].zoom);
  // Without the column the zoom is not given (0), and the old header is written.
  in[0].zoom = in[1].zoom = 0;
  EXPECT_EQ(ParseJointReadings(JointReadingsCsv(in), "j")[1].zoom, 0.0);
  EXPECT_EQ(JointReadingsCsv(in).substr(0, JointReadingsCsv(in).find('\n')), kJointReadingsHeader);
  // One reading without a zoom among readings with one: no guess is written.
  in[1].zoom = 2;
  EXPECT_THROW(JointReadingsCsv(in), std::invalid_argument);
  const std::string zoom_header = std::string(kJointReadingsZoomHeader) + "\n";
  EXPECT_NE(ErrorOf(zoom_header + "a.png,0,0,0,0,0,0.5\n").find("joints.csv:2: column 'zoom'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(zoom_header + "a.png,0,0,0,0,0,2x\n").find("column 'zoom'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(zoom_header + "a.png,0,0,0,0,0\n").find("expected 7"), std::string::npos);
  EXPECT_NE(ErrorOf(kHeader + "a.png,0,0,0,0,0,2\n").find("expected 6"), std::string::npos);
}

TEST(JointReadingsTest, BadInputNamesTheLineAndTheColumn) {
  EXPECT_EQ(ErrorOf(""), "joints.csv: empty (expected the header)");
  EXPECT_NE(ErrorOf("image,pan\n").find("joints.csv:1: the first line must be the header"),
            std::string::npos);
  EXPECT_EQ(ErrorOf(kHeader), "joints.csv: no rows after the header");
  EXPECT_NE(ErrorOf(kHeader + "a.png,0,0,0,0\n").find("joints.csv:2: expected 6"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHeader + "a.png,0,0,x,0,0\n").find("joints.csv:2: column 'tilt_deg'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHeader + "a.png,0,0,0,nan,0\n").find("column 'left_vergence_deg'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHeader + "a.png,0,0,0,0,181\n").find("column 'right_vergence_deg'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHeader + "a.png,1.5,0,0,0,0\n").find("column 'station'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHeader + "../a.png,1,0,0,0,0\n").find("column 'image'"), std::string::npos);
  // A name with a control character (found by fuzz_joint_readings: it did not write back).
  EXPECT_NE(ErrorOf(kHeader + std::string("a.png\x01\0,1,0,0,0,0\n", 18)).find("column 'image'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHeader + "a.png,1,0,0,0,0\na.png,2,0,0,0,0\n").find("joints.csv:3:"),
            std::string::npos);
}

}  // namespace
}  // namespace ag::calib
