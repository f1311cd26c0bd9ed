// The zoom centre (CV-head paper, section III-B): while the zoom runs from its widest to its
// narrowest with the head and the board still, every fixed board point moves along a line through
// the zoom centre (radial distortion moves points along the same lines). The centre is the point
// nearest all those lines in the least-squares sense: first the lines' intersection (each line a
// total-least-squares fit), then a Gauss-Newton refinement of the centre and every line's direction
// over all points. Pure functions; thread-safe.
#pragma once

#include <map>
#include <vector>

#include <Eigen/Core>

#include "core/calibration/board.h"

namespace ag::calib {

// One fixed point's image positions through the zoom sweep.
struct ZoomOrbit {
  int id = -1;                          // the board corner it follows
  std::vector<Eigen::Vector2d> points;  // px, in zoom order
};

struct ZoomCentreOptions {
  int min_orbits = 4;            // the paper's "at least four" points
  int min_points_per_orbit = 3;  // an orbit seen at fewer zooms is not used
  double min_extent_px = 5.0;    // an orbit shorter than this gives no direction
  bool Check() const;
};

struct ZoomCentreFit {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  std::vector<int> orbit_ids;             // the orbits used
  std::vector<double> orbit_residual_px;  // RMS distance of each orbit's points to its line
  double rms_px = 0.0;                    // over all points
  int orbits_rejected = 0;                // too short or seen too rarely
};

// Throws std::runtime_error when fewer than `min_orbits` orbits are usable or the lines are
// (nearly) parallel, so that their intersection is not determined.
ZoomCentreFit FitZoomCentre(const std::vector<ZoomOrbit>& orbits,
                            const ZoomCentreOptions& options = {});

// Orbits from board detections made at successive zooms (corner id -> positions).
std::vector<ZoomOrbit> OrbitsFromDetections(const std::vector<BoardDetection>& by_zoom);

}  // namespace ag::calib
