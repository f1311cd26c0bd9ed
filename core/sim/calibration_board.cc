#include "core/sim/calibration_board.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/geometry/rotation.h"

namespace ag::sim {

// Texels per square: fine enough for the narrowest zoom (a 30 mm square 0.6 m away at 9.5x on
// a 320 px image is about 130 px) within about 3600 texels a side, and at least two texels per
// marker cell (a small marker on a large board).
int CalibrationBoard::TexelsPerSquare(const calib::BoardSpec& b) {
  const int squares = std::max(b.CornerCols(), b.CornerRows()) + 1;
  const int for_markers =
      b.MarkerCells() > 0
          ? static_cast<int>(std::ceil(2.0 * b.MarkerCells() * b.square_m / b.marker_m))
          : 0;
  return std::max(std::clamp(3600 / (squares + 1), 16, 160), for_markers);
}

CalibrationBoard::CalibrationBoard(const CalibrationBoardSpec& spec)
    : spec_(spec), board_(calib::ParseBoardSpec(spec.board)) {
  const int pps = TexelsPerSquare(board_);
  const int margin = pps / 2;  // a white border of half a square, as printed boards have
  cv::Mat grey = calib::DrawBoard(board_, pps, margin), bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  texture_ = Texture(bgr, cv::Mat(), false);
  // Texel (u, v) of a board point: square edges fall between texels (texel centres at integers).
  const float s = static_cast<float>(board_.square_m);
  const float m = margin * s / pps;  // the margin in metres
  const auto outline = board_.OutlinePoints();
  const float w = outline[2].x, h = outline[2].y;
  auto uv = [&](float x, float y) {
    return Eigen::Vector2f(margin + x / s * pps - 0.5f, margin + y / s * pps - 0.5f);
  };
  const Eigen::Vector3f n(0, 0, -1);
  panel_.vertices = {{{-m, -m, 0}, n, uv(-m, -m)},
                     {{w + m, -m, 0}, n, uv(w + m, -m)},
                     {{w + m, h + m, 0}, n, uv(w + m, h + m)},
                     {{-m, h + m, 0}, n, uv(-m, h + m)}};
  // Counter-clockwise seen from the front (-z): the renderer culls back faces.
  panel_.triangles = {{0, 2, 1}, {0, 3, 2}};
}

std::size_t CalibrationBoard::StationAt(double t) const {
  std::size_t k = 0;
  for (std::size_t i = 0; i < spec_.stations.size(); ++i)
    if (spec_.stations[i].t_s <= t) k = i;
  return k;
}

Eigen::Isometry3d CalibrationBoard::WorldFromBoard(double t) const {
  const BoardStation& st = spec_.stations[StationAt(t)];
  const Eigen::Vector3d r = st.rotation_deg * (M_PI / 180.0);
  // Square-on and upright: the board's x to the world's -x (the head's right, the image's right),
  // its y down (-y), its z away from the head (+z).
  const Eigen::Matrix3d facing = RotZ(M_PI);
  const Eigen::Matrix3d world_from_board = facing * RotX(r.x()) * RotY(r.y()) * RotZ(r.z());
  const auto outline = board_.OutlinePoints();
  const Eigen::Vector3d centre(outline[2].x / 2.0, outline[2].y / 2.0, 0.0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = world_from_board;
  pose.translation() = st.position_m - world_from_board * centre;
  return pose;
}

}  // namespace ag::sim
