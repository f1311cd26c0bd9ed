#include "widgets/calibration_steps.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/util/strict_number.h"

namespace ag {

std::vector<CaptureStep> PlanSteps(const WizardPlan& plan) {
  std::vector<CaptureStep> steps;
  for (int station : plan.stations) {
    for (std::size_t i = 0; i < plan.zooms.size(); ++i)
      steps.push_back({CaptureStep::Kind::kView, station, static_cast<int>(i), plan.zooms[i]});
    if (station == plan.sweep_station && plan.sweep_steps >= 2 && !plan.zooms.empty()) {
      const double lo = plan.zooms.front(), hi = plan.zooms.back();
      for (int k = 0; k < plan.sweep_steps; ++k)
        steps.push_back({CaptureStep::Kind::kSweep, station, k,
                         lo * std::pow(hi / lo, k / double(plan.sweep_steps - 1))});
    }
  }
  for (int station : plan.move_stations) {
    for (int i = 0; i < plan.moves_per_station && !plan.zooms.empty(); ++i)
      steps.push_back({CaptureStep::Kind::kMove, station, i, plan.zooms.front()});
    for (double zoom : plan.check_zooms)
      for (int i = 0; i < plan.checks_per_zoom; ++i)
        steps.push_back({CaptureStep::Kind::kCheck, station, i, zoom});
  }
  return steps;
}

namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    parts.push_back(Trim(text.substr(begin, end - begin)));
    begin = end + 1;
  }
  return parts;
}

int ParseStation(const std::string& s, int station_count) {
  const auto v = ParseStrictDouble(s);
  if (!v || *v != std::floor(*v) || *v < 0 || *v >= station_count)
    throw std::invalid_argument("\"" + s + "\" is not a station: give whole numbers 0-" +
                                std::to_string(station_count - 1));
  return static_cast<int>(*v);
}

}  // namespace

std::vector<int> ParseStationList(const std::string& text, int station_count) {
  if (station_count <= 0) throw std::invalid_argument("the source has no board stations");
  std::vector<int> stations;
  if (Trim(text) == "all" || Trim(text).empty()) {
    for (int s = 0; s < station_count; ++s) stations.push_back(s);
    return stations;
  }
  std::set<int> seen;
  for (const std::string& part : SplitCommas(text)) {
    const auto dash = part.find('-', 1);
    int first, last;
    if (dash == std::string::npos) {
      first = last = ParseStation(part, station_count);
    } else {
      first = ParseStation(Trim(part.substr(0, dash)), station_count);
      last = ParseStation(Trim(part.substr(dash + 1)), station_count);
      if (last < first) throw std::invalid_argument("\"" + part + "\": a range goes up");
    }
    for (int s = first; s <= last; ++s) {
      if (!seen.insert(s).second)
        throw std::invalid_argument("station " + std::to_string(s) + " is listed twice");
      stations.push_back(s);
    }
  }
  return stations;
}

std::vector<double> ParseZoomList(const std::string& text) {
  std::vector<double> zooms;
  for (const std::string& part : SplitCommas(text)) {
    const auto z = ParseStrictDouble(part);
    if (!z || !(*z >= 1.0 && *z <= 100.0) || (!zooms.empty() && *z <= zooms.back()))
      throw std::invalid_argument("\"" + part +
                                  "\": give increasing zoom factors 1-100, e.g. 1, 2, 4");
    zooms.push_back(*z);
  }
  if (zooms.size() > 64) throw std::invalid_argument("at most 64 zooms");
  return zooms;
}

std::string FormatZoomList(const std::vector<double>& zooms) {
  std::ostringstream out;
  out.precision(3);
  for (std::size_t i = 0; i < zooms.size(); ++i) out << (i ? ", " : "") << zooms[i];
  return out.str();
}

double PoseDistance(const calib::ViewPose& a, const calib::ViewPose& b) {
  return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.size - b.size) +
         std::abs(a.skew - b.skew);
}

ViewCollection::ViewCollection(const calib::BoardSpec& spec, const std::vector<double>& zooms)
    : spec_(spec) {
  for (double z : zooms) {
    captured_.left.levels.push_back({z, {}});
    captured_.right.levels.push_back({z, {}});
  }
  for (auto& p : poses_) p.resize(zooms.size());
}

std::optional<calib::ViewPose> ViewCollection::PoseOf(const calib::BoardDetection& detection,
                                                      cv::Size image_size) const {
  if (!detection.Found()) return std::nullopt;
  return calib::MeasureViewPose(calib::MakeView("", detection, spec_), spec_, image_size);
}

bool ViewCollection::IsNew(int side, int zoom_index, const calib::ViewPose& pose) const {
  for (const auto& p : poses_[side].at(zoom_index))
    if (PoseDistance(p, pose) <= kNewPoseDistance) return false;
  return true;
}

void ViewCollection::AddView(int side, int zoom_index, int station,
                             const calib::BoardDetection& detection, cv::Size image_size) {
  calib::CameraViews& camera = Camera(side);
  if (camera.image_size.area() == 0) camera.image_size = image_size;
  auto& level = camera.levels.at(zoom_index);
  std::ostringstream name;
  name << (side == 0 ? "left" : "right") << " station " << station << " zoom " << level.zoom;
  calib::CalibrationView view = calib::MakeView(name.str(), detection, spec_);
  view.station = station;
  const std::optional<calib::ViewPose> pose = calib::MeasureViewPose(view, spec_, image_size);
  auto& poses = poses_[side][zoom_index];
  for (std::size_t i = 0; i < level.views.size(); ++i)
    if (level.views[i].station == station) {
      level.views.erase(level.views.begin() + i);
      poses.erase(poses.begin() + i);
      break;
    }
  level.views.push_back(std::move(view));
  // A view without a pose (corners on a line) still counts for the calibration; it is kept at
  // the image centre so that the poses stay in step with the views.
  poses.push_back(pose.value_or(calib::ViewPose{0.5, 0.5, 0.0, 0.0}));
}

void ViewCollection::AddSweep(int side, const calib::BoardDetection& detection,
                              cv::Size image_size) {
  calib::CameraViews& camera = Camera(side);
  if (camera.image_size.area() == 0) camera.image_size = image_size;
  camera.sweep.push_back(detection);
}

namespace {

// The stereo pair of a kinematic view into `sides` (both images' boards found).
bool AddPair(const calib::BoardSpec& spec, int station, const std::string& name,
             const JointState& reading, const std::array<calib::BoardDetection, 2>& detections,
             std::array<std::vector<calib::KinematicView>, 2>* sides) {
  if (!detections[0].Found() || !detections[1].Found()) return false;
  for (int side = 0; side < 2; ++side) {
    calib::KinematicView v;
    v.name = std::string(side == 0 ? "left" : "right") + " station " + std::to_string(station) +
             name;
    v.eye = side == 0 ? Eye::kLeft : Eye::kRight;
    v.station = station;
    v.joints = reading;
    v.image_points = detections[side].image_points;
    v.object_points = detections[side].ObjectPoints(spec);
    (*sides)[side].push_back(std::move(v));
  }
  return true;
}

}  // namespace

bool ViewCollection::AddMove(int station, int index, const JointState& reading,
                             const std::array<calib::BoardDetection, 2>& detections) {
  return AddPair(spec_, station, " joints " + std::to_string(index), reading, detections,
                 &moves_[station]);
}

bool ViewCollection::AddCheck(int station, double zoom, int index, const JointState& reading,
                              const std::array<calib::BoardDetection, 2>& detections) {
  std::ostringstream name;
  name << " zoom " << zoom << " check " << index;
  if (!detections[0].Found() || !detections[1].Found()) return false;
  return AddPair(spec_, station, name.str(), reading, detections, &checks_[{zoom, station}]);
}

int ViewCollection::CheckCount() const {
  int n = 0;
  for (const auto& [key, sides] : checks_) n += static_cast<int>(sides[0].size());
  return n;
}

int ViewCollection::MoveCount() const {
  int n = 0;
  for (const auto& [station, sides] : moves_) n += static_cast<int>(sides[0].size());
  return n;
}

calib::KinematicSet ViewCollection::KinematicViews() const {
  calib::KinematicSet set;
  for (const auto& [station, sides] : moves_)
    calib::AddKinematicStation(station, sides[0], sides[1], &set);
  for (const auto& [key, sides] : checks_)
    calib::AddZoomCheck(key.second, key.first, sides[0], sides[1], &set);
  return set;
}

bool ViewCollection::HasView(int side, int zoom_index, int station) const {
  for (const auto& v : Camera(side).levels.at(zoom_index).views)
    if (v.station == station) return true;
  return false;
}

int ViewCollection::ViewCount(int side, int zoom_index) const {
  return static_cast<int>(Camera(side).levels.at(zoom_index).views.size());
}

calib::Coverage ViewCollection::CoverageAt(int side, int zoom_index) const {
  return calib::MeasureCoverage(poses_[side].at(zoom_index));
}

int ViewCollection::TotalViews() const {
  int n = 0;
  for (int side = 0; side < 2; ++side)
    for (const auto& l : Camera(side).levels) n += static_cast<int>(l.views.size());
  return n;
}

}  // namespace ag
