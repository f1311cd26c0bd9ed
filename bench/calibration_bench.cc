// The calibration's cost at 320x240 and 640x480, on one core, beside baselines measured in the same
// run: the simulator's calibration scene (resources/scenarios/calibration.json, its ChArUco board
// and a chessboard of the same size) at the first N stations (default 20) and the paper's ten
// zooms, with the zoom sweep at station 0.
//   - board detection per frame (what the wizard's live view pays for both images), against the
//     grey conversion of the same frame and OpenCV's own marker detection
//     (cv::aruco::detectMarkers) or chessboard search (cv::findChessboardCorners), and against
//     the frame period at 30 Hz (live feedback needs both images within it);
//   - the whole camera calibration (ten zooms x N views: screening, Zhang per zoom, the zoom
//     centre, the zoom model and its refinement, the held-out folds) against one
//     cv::calibrateCamera of the widest zoom's views.
//   ./build/bench/calibration_bench [--stations N] [--sizes 320,640]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calibration/procedure.h"
#include "core/sim/sim_calibration_capture.h"
#include "core/sim/stereo_rig.h"
#include "core/sim/world.h"

namespace ag {
namespace {

double Ms(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

template <typename F>
double TimeMs(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return Ms(std::chrono::steady_clock::now() - start);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}
double P95(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[std::min(v.size() - 1, v.size() * 95 / 100)];
}

// The first `n` stations of another capture.
class FirstStations : public calib::CalibrationCapture {
 public:
  FirstStations(calib::CalibrationCapture* inner, int n)
      : inner_(inner), n_(std::min(n, inner->StationCount())) {}
  int StationCount() const override { return n_; }
  void GoToStation(int s) override { inner_->GoToStation(s); }
  void SetZoom(double z) override { inner_->SetZoom(z); }
  std::array<cv::Mat, 2> Grab() override { return inner_->Grab(); }

 private:
  calib::CalibrationCapture* inner_;
  int n_;
};

struct Rendered {
  std::vector<cv::Mat> frames;  // left images of every view, in capture order
  calib::Captured captured;
  calib::BoardSpec spec;
};

Rendered Render(int width, const std::string& board, int stations) {
  sim::Scenario s = sim::LoadScenario(std::string(AG_RESOURCE_DIR) + "/scenarios/calibration.json");
  const double scale = width / static_cast<double>(s.width);
  s.width = width;
  s.height = static_cast<int>(std::lround(s.height * scale));
  if (s.camera) {
    s.camera->zoom_centre_px *= scale;
    s.camera->fx_px *= scale;
    s.camera->fy_px *= scale;
  }
  if (!board.empty()) s.calibration_board->board = board;
  const sim::World world(s, std::string(AG_RESOURCE_DIR) + "/faces/astronaut.png");
  sim::SimCalibrationCapture sim(world, sim::InitialJoints(world, sim::ScenarioKinematics(s)));
  FirstStations capture(&sim, stations);
  Rendered r;
  r.spec = calib::ParseBoardSpec(s.calibration_board->board);
  r.captured = calib::CaptureViews(capture, r.spec, calib::CapturePlan(), {},
                                   [&](const calib::CapturedFrame&, const std::array<cv::Mat, 2>& f) {
                                     r.frames.push_back(f[0]);
                                   });
  return r;
}

void DetectionRows(const Rendered& r, const char* name, int width) {
  std::vector<double> grey_ms, own_ms, detect_ms;
  int found = 0;
  cv::Ptr<cv::aruco::Dictionary> dict;
  if (r.spec.kind == calib::BoardKind::kCharuco) {
    // The scenario's dictionary (the only one this bench knows).
    if (r.spec.dictionary != "4X4_50") {
      std::fprintf(stderr, "calibration_bench: expected a 4X4_50 board, got %s\n",
                   r.spec.ToString().c_str());
      std::exit(1);
    }
    dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  }
  for (const cv::Mat& frame : r.frames) {
    cv::Mat grey;
    grey_ms.push_back(TimeMs([&] { cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY); }));
    own_ms.push_back(TimeMs([&] {
      if (dict) {
        std::vector<std::vector<cv::Point2f>> corners;
        std::vector<int> ids;
        cv::aruco::detectMarkers(grey, dict, corners, ids);
      } else {
        std::vector<cv::Point2f> corners;
        cv::findChessboardCorners(grey, cv::Size(r.spec.CornerCols(), r.spec.CornerRows()), corners,
                                  cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE |
                                      cv::CALIB_CB_FAST_CHECK);
      }
    }));
    calib::BoardDetection d;
    detect_ms.push_back(TimeMs([&] { d = calib::DetectBoard(frame, r.spec); }));
    found += d.Found();
  }
  const double g = Median(grey_ms), o = Median(own_ms), d = Median(detect_ms);
  std::printf("%-10s %4d  %-32s %6zu %6d %7.3f %7.3f %7.3f %7.2f %7.1fx %7.2fx %8.1f  %s\n", name,
              width, r.spec.ToString().c_str(), r.frames.size(), found, g, o, d, P95(detect_ms),
              d / g, d / o, 1000.0 / (2 * P95(detect_ms)),
              2 * P95(detect_ms) <= 1000.0 / 30 ? "yes" : "no");
}

void CalibrationRow(const Rendered& r, int width) {
  // The widest zoom's views, for OpenCV's own Zhang (the baseline).
  const calib::ZoomLevelViews& widest = r.captured.left.levels.front();
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  for (const auto& v : widest.views) {
    object.push_back(v.object_points);
    image.push_back(v.image_points);
  }
  cv::Mat k, dist;
  std::vector<cv::Mat> rvecs, tvecs;
  const double opencv_ms = TimeMs([&] {
    cv::calibrateCamera(object, image, r.captured.left.image_size, k, dist, rvecs, tvecs,
                        cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3 | cv::CALIB_ZERO_TANGENT_DIST);
  });
  calib::CameraCalibrationResult result;
  calib::MonoCalibrationOptions options;
  const double ours_ms = TimeMs(
      [&] { result = calib::CalibrateCameraViews(r.captured.left, r.spec, options, 0.0, "left"); });
  int views = 0;
  for (const auto& l : result.zoom.levels) views += static_cast<int>(l.fit.view_names.size());
  std::printf("%4d  %6zu zooms %4d views  %10.1f %10.1f %8.1fx  %8.1f per view\n", width,
              result.zoom.levels.size(), views, opencv_ms, ours_ms, ours_ms / opencv_ms,
              ours_ms / std::max(views, 1));
}

}  // namespace
}  // namespace ag

int main(int argc, char** argv) {
  int stations = 20;
  std::vector<int> sizes = {320, 640};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--stations") && i + 1 < argc) {
      stations = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--sizes") && i + 1 < argc) {
      sizes.clear();
      for (const char* p = argv[++i]; *p;) {
        sizes.push_back(std::atoi(p));
        while (*p && *p != ',') ++p;
        if (*p == ',') ++p;
      }
    } else {
      std::fprintf(stderr, "usage: calibration_bench [--stations N] [--sizes 320,640]\n");
      return 2;
    }
  }
  if (stations < 1 || sizes.empty()) return 2;
  cv::setNumThreads(1);  // one core
  std::printf("Board detection per frame, one image (ms, median over the frames; ratios of "
              "medians; live: both images' p95 within a 30 Hz frame)\n");
  std::printf("%-10s %4s  %-32s %6s %6s %7s %7s %7s %7s %8s %8s %8s  %s\n", "board", "px", "spec",
              "frames", "found", "grey", "opencv", "ours", "p95", "/grey", "/opencv", "pairs/s",
              "live");
  std::vector<ag::Rendered> charuco;
  for (int w : sizes) {
    charuco.push_back(ag::Render(w, "", stations));
    ag::DetectionRows(charuco.back(), "charuco", w);
    const ag::Rendered chess = ag::Render(w, "chessboard:10x7:0.045", stations);
    ag::DetectionRows(chess, "chessboard", w);
  }
  std::printf("\nCamera calibration of the left camera's ChArUco views (ms, one run each)\n");
  std::printf("%4s  %-24s  %10s %10s %9s\n", "px", "views", "opencv 1x", "all zooms", "ratio");
  for (std::size_t i = 0; i < sizes.size(); ++i) ag::CalibrationRow(charuco[i], sizes[i]);
  return 0;
}
