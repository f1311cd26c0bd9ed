#include "core/calibration/board.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/util/strict_number.h"

namespace ag::calib {
namespace {

std::vector<std::string> Split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!text.empty() && text.back() == sep) parts.push_back("");
  return parts;
}

const std::map<std::string, int>& Dictionaries() {
  static const std::map<std::string, int> d = {{"4X4_50", cv::aruco::DICT_4X4_50},
                                               {"4X4_100", cv::aruco::DICT_4X4_100},
                                               {"4X4_250", cv::aruco::DICT_4X4_250},
                                               {"4X4_1000", cv::aruco::DICT_4X4_1000},
                                               {"5X5_50", cv::aruco::DICT_5X5_50},
                                               {"5X5_100", cv::aruco::DICT_5X5_100},
                                               {"5X5_250", cv::aruco::DICT_5X5_250},
                                               {"5X5_1000", cv::aruco::DICT_5X5_1000},
                                               {"6X6_50", cv::aruco::DICT_6X6_50},
                                               {"6X6_100", cv::aruco::DICT_6X6_100},
                                               {"6X6_250", cv::aruco::DICT_6X6_250},
                                               {"6X6_1000", cv::aruco::DICT_6X6_1000},
                                               {"7X7_50", cv::aruco::DICT_7X7_50},
                                               {"7X7_100", cv::aruco::DICT_7X7_100},
                                               {"7X7_250", cv::aruco::DICT_7X7_250},
                                               {"7X7_1000", cv::aruco::DICT_7X7_1000},
                                               {"ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL}};
  return d;
}

int DictionarySize(const std::string& name) {
  const auto pos = name.rfind('_');
  return name == "ARUCO_ORIGINAL" ? 1024 : std::stoi(name.substr(pos + 1));
}

cv::Ptr<cv::aruco::CharucoBoard> MakeCharuco(const BoardSpec& s) {
  return cv::aruco::CharucoBoard::create(
      s.cols, s.rows, static_cast<float>(s.square_m), static_cast<float>(s.marker_m),
      cv::aruco::getPredefinedDictionary(Dictionaries().at(s.dictionary)));
}

double ParsePart(const std::string& text, const std::string& what, const std::string& spec) {
  const auto v = ParseStrictDouble(text);
  if (!v)
    throw std::invalid_argument("--board " + spec + ": " + what + " '" + text +
                                "' is not a number");
  return *v;
}

void ParseSize(const std::string& text, const std::string& spec, int* cols, int* rows) {
  const auto x = text.find('x');
  const auto c = x == std::string::npos ? std::nullopt : ParseStrictInt(text.substr(0, x));
  const auto r = x == std::string::npos ? std::nullopt : ParseStrictInt(text.substr(x + 1));
  if (!c || !r)
    throw std::invalid_argument("--board " + spec + ": size '" + text +
                                "' is not COLSxROWS (for example 9x6)");
  if (*c > 64 || *r > 64 || *c < 1 || *r < 1)
    throw std::invalid_argument("--board " + spec + ": size '" + text +
                                "' is out of range (1-64 a side)");
  *cols = static_cast<int>(*c);
  *rows = static_cast<int>(*r);
}

cv::Mat Grey(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return grey;
}

// Mean grey level in a small square around a point (clamped to the image).
double MeanAround(const cv::Mat& grey, cv::Point2f p, int half) {
  cv::Rect r(cvRound(p.x) - half, cvRound(p.y) - half, 2 * half + 1, 2 * half + 1);
  r &= cv::Rect(0, 0, grey.cols, grey.rows);
  if (r.area() == 0) return -1.0;
  return cv::mean(grey(r))[0];
}

// OpenCV may return a chessboard's corners in either of two orders (the board turned by 180
// degrees). The drawn board's first square (outside corner 0) is black; reverse when the square
// outside the last corner is darker, so that corner ids agree between views, cameras and zoom
// steps. Sampled a quarter square from each end corner, with the local grid directions: printed
// boards often cut their outer squares short.
void CanonicalOrder(const cv::Mat& grey, int cols, std::vector<cv::Point2f>* corners) {
  const auto& c = *corners;
  const std::size_t n = c.size();
  const cv::Point2f first_out = -(c[1] - c[0]) - (c[cols] - c[0]);
  const cv::Point2f last_out = (c[n - 1] - c[n - 2]) + (c[n - 1] - c[n - 1 - cols]);
  const float spacing =
      static_cast<float>(std::min(cv::norm(c[1] - c[0]), cv::norm(c[cols] - c[0])));
  const int half = std::max(1, static_cast<int>(spacing / 10));
  const double first = MeanAround(grey, c[0] + 0.25f * first_out, half);
  const double last = MeanAround(grey, c[n - 1] + 0.25f * last_out, half);
  if (first >= 0 && last >= 0 && first > last) std::reverse(corners->begin(), corners->end());
}

// Sub-pixel refinement with a search window of about a third of the corner spacing: large enough
// to converge, small enough never to reach the next corner on a small, distant board.
// `cols` > 0: the corners are a full grid of that many per row (spacing along the rows);
// otherwise the spacing is the smallest distance between any two corners. `reach` is the share of
// the spacing the window may reach (a ChArUco marker's border comes within (1 - m/s)/2 of it).
void RefineCorners(const cv::Mat& grey, std::vector<cv::Point2f>& corners, int cols, int fixed_half,
                   double reach = 1.0 / 3) {
  double spacing = 1e9;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (cols > 0) {
      if ((i + 1) % cols != 0 && i + 1 < corners.size())
        spacing = std::min(spacing, cv::norm(corners[i + 1] - corners[i]));
    } else {
      for (std::size_t j = i + 1; j < corners.size(); ++j)
        spacing = std::min(spacing, cv::norm(corners[j] - corners[i]));
    }
  }
  const int half =
      fixed_half > 0 ? fixed_half : std::clamp(static_cast<int>(spacing * reach), 2, 11);
  cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.01));
}

// Drops markers that do not sit where the others put the board: a misread ID places a marker (and
// the corners interpolated from it) at least two squares from where it is. A RANSAC homography of
// all markers' corners, with a tolerance of half a square (the lens's distortion over the board
// stays well inside it), finds them. Returns false when fewer than 4 markers leave no check.
bool KeepConsistentMarkers(const cv::aruco::CharucoBoard& board, double square_over_marker,
                           std::vector<std::vector<cv::Point2f>>* marker_corners,
                           std::vector<int>* marker_ids) {
  // Markers of the dictionary that are not on this board are misreads too.
  std::map<int, std::size_t> index_of_id;
  for (std::size_t i = 0; i < board.ids.size(); ++i) index_of_id[board.ids[i]] = i;
  {
    std::vector<std::vector<cv::Point2f>> on_board_corners;
    std::vector<int> on_board_ids;
    for (std::size_t m = 0; m < marker_ids->size(); ++m)
      if (index_of_id.count((*marker_ids)[m])) {
        on_board_corners.push_back((*marker_corners)[m]);
        on_board_ids.push_back((*marker_ids)[m]);
      }
    *marker_corners = std::move(on_board_corners);
    *marker_ids = std::move(on_board_ids);
  }
  if (marker_ids->size() < 4) return false;
  std::vector<cv::Point2f> object, image;
  double side = 0.0;
  for (std::size_t m = 0; m < marker_ids->size(); ++m) {
    const auto& o = board.objPoints[index_of_id.at((*marker_ids)[m])];
    const auto& c = (*marker_corners)[m];
    for (int k = 0; k < 4; ++k) {
      object.emplace_back(o[k].x, o[k].y);
      image.push_back(c[k]);
      side += cv::norm(c[k] - c[(k + 1) % 4]) / 4.0;
    }
  }
  const double tolerance = 0.5 * square_over_marker * side / marker_ids->size();
  cv::Mat inliers;
  const cv::Mat h = cv::findHomography(object, image, cv::RANSAC, tolerance, inliers);
  if (h.empty()) return false;
  std::vector<std::vector<cv::Point2f>> kept_corners;
  std::vector<int> kept_ids;
  for (std::size_t m = 0; m < marker_ids->size(); ++m) {
    bool all = true;
    for (int k = 0; k < 4; ++k) all = all && inliers.at<uchar>(static_cast<int>(4 * m + k)) != 0;
    if (!all) continue;
    kept_corners.push_back((*marker_corners)[m]);
    kept_ids.push_back((*marker_ids)[m]);
  }
  *marker_corners = std::move(kept_corners);
  *marker_ids = std::move(kept_ids);
  return true;
}

// A misread marker puts ChArUco corners at the wrong grid positions. Each corner must agree with
// its detected grid neighbours: an affine map fitted to them (grid -> image; local, so the lens's
// distortion does not matter) must predict it within `tolerance` of the local spacing. Corners with
// fewer than three neighbours (on no grid at all) are dropped too.
void KeepConsistentCorners(int cols, std::vector<cv::Point2f>* corners, std::vector<int>* ids,
                           double tolerance = 0.25) {
  std::map<int, cv::Point2f> by_id;
  for (std::size_t i = 0; i < ids->size(); ++i) by_id[(*ids)[i]] = (*corners)[i];
  std::vector<cv::Point2f> kept_corners;
  std::vector<int> kept_ids;
  for (std::size_t i = 0; i < ids->size(); ++i) {
    const int id = (*ids)[i], x = id % cols, y = id / cols;
    std::vector<cv::Point2f> grid, image;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || x + dx < 0 || x + dx >= cols || y + dy < 0) continue;
        const auto it = by_id.find((y + dy) * cols + x + dx);
        if (it == by_id.end()) continue;
        grid.emplace_back(static_cast<float>(dx), static_cast<float>(dy));
        image.push_back(it->second);
      }
    if (grid.size() < 3) continue;
    // Least-squares affine map grid offset -> image: p = c + A * g.
    cv::Mat a(static_cast<int>(grid.size()), 3, CV_64F), bx(a.rows, 1, CV_64F),
        by(a.rows, 1, CV_64F);
    for (int r = 0; r < a.rows; ++r) {
      a.at<double>(r, 0) = 1;
      a.at<double>(r, 1) = grid[r].x;
      a.at<double>(r, 2) = grid[r].y;
      bx.at<double>(r) = image[r].x;
      by.at<double>(r) = image[r].y;
    }
    cv::Mat sx, sy;
    if (!cv::solve(a, bx, sx, cv::DECOMP_SVD) || !cv::solve(a, by, sy, cv::DECOMP_SVD)) continue;
    const cv::Point2f predicted(static_cast<float>(sx.at<double>(0)),
                                static_cast<float>(sy.at<double>(0)));
    const double spacing = std::min(std::hypot(sx.at<double>(1), sy.at<double>(1)),
                                    std::hypot(sx.at<double>(2), sy.at<double>(2)));
    // Three neighbours in a line determine no affine map: the SVD solution is then arbitrary
    // across the line, so such corners are judged along it only by the spacing test below.
    if (!(spacing > 1.0) || cv::norm(predicted - (*corners)[i]) > tolerance * spacing) continue;
    kept_corners.push_back((*corners)[i]);
    kept_ids.push_back(id);
  }
  *corners = std::move(kept_corners);
  *ids = std::move(kept_ids);
}

}  // namespace

std::vector<cv::Point3f> BoardSpec::CornerPoints() const {
  std::vector<cv::Point3f> points;
  if (kind == BoardKind::kCharuco) return MakeCharuco(*this)->chessboardCorners;
  const float s = static_cast<float>(square_m);
  for (int y = 0; y < CornerRows(); ++y)
    for (int x = 0; x < CornerCols(); ++x) points.emplace_back((x + 1) * s, (y + 1) * s, 0.0f);
  return points;
}

std::vector<cv::Point3f> BoardSpec::OutlinePoints() const {
  const float w = static_cast<float>((CornerCols() + 1) * square_m);
  const float h = static_cast<float>((CornerRows() + 1) * square_m);
  return {{0, 0, 0}, {w, 0, 0}, {w, h, 0}, {0, h, 0}};
}

int BoardSpec::MarkerCells() const {
  if (kind != BoardKind::kCharuco || dictionary.empty()) return 0;
  return (dictionary == "ARUCO_ORIGINAL" ? 5 : dictionary[0] - '0') + 2;
}

std::string BoardSpec::ToString() const {
  std::ostringstream out;
  out.precision(10);
  if (kind == BoardKind::kChessboard)
    out << "chessboard:" << cols << "x" << rows << ":" << square_m;
  else
    out << "charuco:" << cols << "x" << rows << ":" << square_m << ":" << marker_m << ":"
        << dictionary;
  return out.str();
}

BoardSpec ParseBoardSpec(const std::string& text) {
  const std::vector<std::string> parts = Split(text, ':');
  BoardSpec s;
  if (parts.empty() || (parts[0] != "chessboard" && parts[0] != "charuco"))
    throw std::invalid_argument("--board '" + text +
                                "': give chessboard:COLSxROWS:SQUARE_M or "
                                "charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT");
  s.kind = parts[0] == "chessboard" ? BoardKind::kChessboard : BoardKind::kCharuco;
  const std::size_t expected = s.kind == BoardKind::kChessboard ? 3 : 5;
  if (parts.size() != expected)
    throw std::invalid_argument("--board '" + text + "': " + parts[0] + " takes " +
                                (s.kind == BoardKind::kChessboard
                                     ? "COLSxROWS:SQUARE_M (inner corners, square side in m)"
                                     : "COLSxROWS:SQUARE_M:MARKER_M:DICT (squares, sides in m, "
                                       "an ArUco dictionary such as 4X4_50)"));
  ParseSize(parts[1], text, &s.cols, &s.rows);
  s.square_m = ParsePart(parts[2], "square side", text);
  if (!(s.square_m >= 0.001 && s.square_m <= 1.0))
    throw std::invalid_argument("--board " + text + ": square side " + parts[2] +
                                " m is out of range (0.001-1 m)");
  if (s.CornerCols() < 3 || s.CornerRows() < 3)
    throw std::invalid_argument("--board " + text + ": at least 3x3 inner corners are needed");
  if (s.kind == BoardKind::kCharuco) {
    s.marker_m = ParsePart(parts[3], "marker side", text);
    if (!(s.marker_m > 0.2 * s.square_m && s.marker_m < s.square_m))
      throw std::invalid_argument("--board " + text + ": marker side " + parts[3] +
                                  " m must be 20-100 % of the square side");
    std::string d = parts[4];
    std::transform(d.begin(), d.end(), d.begin(), ::toupper);
    if (d.rfind("DICT_", 0) == 0) d = d.substr(5);
    if (!Dictionaries().count(d)) {
      std::string names;
      for (const auto& [name, id] : Dictionaries()) names += (names.empty() ? "" : ", ") + name;
      throw std::invalid_argument("--board " + text + ": unknown ArUco dictionary '" + parts[4] +
                                  "' (one of " + names + ")");
    }
    s.dictionary = d;
    const int markers = (s.cols * s.rows) / 2;
    if (markers > DictionarySize(d))
      throw std::invalid_argument("--board " + text + ": the board has " + std::to_string(markers) +
                                  " markers but " + d + " only " +
                                  std::to_string(DictionarySize(d)));
  }
  return s;
}

cv::Mat DrawBoard(const BoardSpec& spec, int px_per_square, int margin_px) {
  const int squares_x = spec.CornerCols() + 1, squares_y = spec.CornerRows() + 1;
  const cv::Size size(squares_x * px_per_square + 2 * margin_px,
                      squares_y * px_per_square + 2 * margin_px);
  if (px_per_square < 1 || margin_px < 0 || size.width > 16384 || size.height > 16384)
    throw std::invalid_argument("board drawing: " + std::to_string(px_per_square) +
                                " px a square is out of range");
  cv::Mat image;
  if (spec.kind == BoardKind::kCharuco) {
    const cv::Ptr<cv::aruco::CharucoBoard> board = MakeCharuco(spec);
    // A marker needs its bits plus a black border on each side, a pixel each at least.
    const int bits = board->dictionary->markerSize + 2;
    if (px_per_square * spec.marker_m / spec.square_m < bits)
      throw std::invalid_argument("board drawing: markers of " + std::to_string(bits) +
                                  " bits need more than " + std::to_string(px_per_square) +
                                  " px a square");
    board->draw(size, image, margin_px, 1);
    return image;
  }
  image = cv::Mat(size, CV_8UC1, cv::Scalar(255));
  for (int y = 0; y < squares_y; ++y)
    for (int x = 0; x < squares_x; ++x)
      if ((x + y) % 2 == 0)
        image(cv::Rect(margin_px + x * px_per_square, margin_px + y * px_per_square, px_per_square,
                       px_per_square))
            .setTo(0);
  return image;
}

std::vector<cv::Point3f> BoardDetection::ObjectPoints(const BoardSpec& spec) const {
  const std::vector<cv::Point3f> all = spec.CornerPoints();
  std::vector<cv::Point3f> points;
  points.reserve(ids.size());
  for (int id : ids) points.push_back(all.at(static_cast<std::size_t>(id)));
  return points;
}

bool DetectOptions::Check() const {
  return min_charuco_corners >= 4 && max_edge_width_px > 0 && std::isfinite(max_edge_width_px) &&
         subpix_half_window_px >= 0 && subpix_half_window_px <= 30 &&
         (charuco_min_markers == 1 || charuco_min_markers == 2);
}

BoardDetection DetectBoard(const cv::Mat& image, const BoardSpec& spec,
                           const DetectOptions& options) {
  BoardDetection d;
  if (!options.Check()) throw std::invalid_argument("board detection: invalid options");
  if (image.empty()) {
    d.problem = "empty image";
    return d;
  }
  const cv::Mat grey = Grey(image);
  if (spec.kind == BoardKind::kChessboard) {
    const cv::Size pattern(spec.cols, spec.rows);
    std::vector<cv::Point2f> corners;
    const int flags =
        cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK;
    if (!cv::findChessboardCorners(grey, pattern, corners, flags)) {
      d.problem = "no " + std::to_string(spec.cols) + "x" + std::to_string(spec.rows) +
                  " chessboard in view (the whole board must be visible)";
      return d;
    }
    RefineCorners(grey, corners, spec.cols, options.subpix_half_window_px);
    const cv::Scalar sharpness = cv::estimateChessboardSharpness(grey, pattern, corners);
    if (sharpness[0] > options.max_edge_width_px) {
      std::ostringstream why;
      why.precision(2);
      why << std::fixed << "blurred: edges " << sharpness[0] << " px wide (at most "
          << options.max_edge_width_px << "); hold the board still or focus";
      d.problem = why.str();
      return d;
    }
    CanonicalOrder(grey, spec.cols, &corners);
    d.image_points = corners;
    d.ids.resize(corners.size());
    for (std::size_t i = 0; i < corners.size(); ++i) d.ids[i] = static_cast<int>(i);
    return d;
  }
  const cv::Ptr<cv::aruco::CharucoBoard> board = MakeCharuco(spec);
  std::vector<std::vector<cv::Point2f>> marker_corners;
  std::vector<int> marker_ids;
  // Fewer bit errors corrected than OpenCV's default (0.6): a small, noisy marker is then missed
  // rather than misread as another.
  const cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  params->errorCorrectionRate = 0.3;
  cv::aruco::detectMarkers(grey, board->dictionary, marker_corners, marker_ids, params);
  if (marker_ids.empty()) {
    d.problem = "no ArUco marker of " + spec.dictionary + " in view";
    return d;
  }
  // One marker per corner is enough once every marker agrees with the rest; without that check
  // (fewer than 4 markers) a corner needs both its markers, so one misread cannot place it.
  const bool checked =
      KeepConsistentMarkers(*board, spec.square_m / spec.marker_m, &marker_corners, &marker_ids);
  if (marker_ids.empty()) {
    d.problem = "no ArUco marker of " + spec.dictionary + " agrees with the others";
    return d;
  }
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, grey, board, corners, ids,
                                       cv::noArray(), cv::noArray(),
                                       checked ? options.charuco_min_markers : 2);
  KeepConsistentCorners(spec.CornerCols(), &corners, &ids);
  if (static_cast<int>(ids.size()) < options.min_charuco_corners) {
    d.problem = std::to_string(ids.size()) + " ChArUco corners in view (at least " +
                std::to_string(options.min_charuco_corners) + " needed)";
    return d;
  }
  // interpolateCornersCharuco leaves its corners where the markers' homography puts them (half a
  // pixel off on a clean image); refine them as a chessboard's.
  RefineCorners(grey, corners, 0, options.subpix_half_window_px,
                0.9 * (1.0 - spec.marker_m / spec.square_m) / 2);
  // A corner interpolated from one marker starts further off; where the refinement did not reach
  // the true corner it now disagrees with its refined neighbours by more than the noise.
  KeepConsistentCorners(spec.CornerCols(), &corners, &ids, 0.12);
  if (static_cast<int>(ids.size()) < options.min_charuco_corners) {
    d.problem = std::to_string(ids.size()) + " ChArUco corners agree with their neighbours (at " +
                "least " + std::to_string(options.min_charuco_corners) + " needed)";
    return d;
  }
  d.image_points = corners;
  d.ids = ids;
  return d;
}

}  // namespace ag::calib
