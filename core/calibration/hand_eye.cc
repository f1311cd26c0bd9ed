#include "core/calibration/hand_eye.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "core/geometry/rotation.h"
#include "core/geometry/stereo_cameras.h"

namespace ag::calib {
namespace {

// The parameters fitted: each camera's offset and mounting rotation, the baseline and
// vergence_forward_m (kShared), then each board station's pose in the base frame (rotation
// vector, translation).
constexpr int kShared = 14;
using Params = Eigen::VectorXd;
using Boards = std::map<int, Eigen::Isometry3d>;  // by station

Eigen::Matrix3d FromRotationVector(const Eigen::Vector3d& r) {
  const double a = r.norm();
  return a > 0.0 ? Eigen::AngleAxisd(a, r / a).matrix() : Eigen::Matrix3d::Identity();
}

Eigen::Vector3d ToRotationVector(const Eigen::Matrix3d& m) {
  const Eigen::AngleAxisd aa(m);
  return aa.angle() * aa.axis();
}

Params Pack(const HeadGeometry& g, const Boards& boards) {
  Params p(kShared + 6 * boards.size());
  p.segment<3>(0) = g.left_camera_offset_m;
  p.segment<3>(3) = g.left_camera_rotation;
  p.segment<3>(6) = g.right_camera_offset_m;
  p.segment<3>(9) = g.right_camera_rotation;
  p(12) = g.baseline_m;
  p(13) = g.vergence_forward_m;
  int i = kShared;
  for (const auto& [station, b] : boards) {
    p.segment<3>(i) = ToRotationVector(b.linear());
    p.segment<3>(i + 3) = b.translation();
    i += 6;
  }
  return p;
}

HeadGeometry GeometryOf(const Params& p, HeadGeometry g) {
  g.left_camera_offset_m = p.segment<3>(0);
  g.left_camera_rotation = p.segment<3>(3);
  g.right_camera_offset_m = p.segment<3>(6);
  g.right_camera_rotation = p.segment<3>(9);
  g.baseline_m = p(12);
  g.vergence_forward_m = p(13);
  return g;
}

Eigen::Isometry3d BoardAt(const Params& p, int index) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = FromRotationVector(p.segment<3>(kShared + 6 * index));
  t.translation() = p.segment<3>(kShared + 6 * index + 3);
  return t;
}

Boards BoardsOf(const Params& p, const Boards& layout) {
  Boards out;
  int i = 0;
  for (const auto& entry : layout) out[entry.first] = BoardAt(p, i++);
  return out;
}

// With the focal lengths refined too, the last 4 parameters are fx, fy of the left and of the
// right camera.
constexpr int kIntrinsics = 2;

std::array<CameraIntrinsics, 2> IntrinsicsOf(const Params& p, int at,
                                             std::array<CameraIntrinsics, 2> k) {
  if (at < 0) return k;
  for (int e = 0; e < 2; ++e) {
    k[e].fx = p(at + kIntrinsics * e);
    k[e].fy = p(at + kIntrinsics * e + 1);
  }
  return k;
}

// One view's reprojection residuals (x, y per corner) with its joint reading corrected by
// `correction`; a corner that does not project (behind the camera, beyond the distortion's fold)
// counts 50 px.
Eigen::VectorXd ViewResiduals(const KinematicView& v, const HeadKinematics& kin,
                              const CameraIntrinsics& k, const Eigen::Isometry3d& base_from_board,
                              const Eigen::Vector4d& correction) {
  const JointState q = JointState::FromVector(v.joints.AsVector() + correction);
  const Eigen::Isometry3d camera_from_board =
      kin.WorldFromCamera(q, v.eye).inverse() * base_from_board;
  Eigen::VectorXd r(2 * v.image_points.size());
  for (std::size_t c = 0; c < v.image_points.size(); ++c) {
    const cv::Point3f& o = v.object_points[c];
    const auto px = k.Project(camera_from_board * Eigen::Vector3d(o.x, o.y, o.z));
    r(2 * c) = px ? px->x() - v.image_points[c].x : 50.0;
    r(2 * c + 1) = px ? px->y() - v.image_points[c].y : 50.0;
  }
  return r;
}

// Every view's residuals, with the readings as read.
Eigen::VectorXd Residuals(const std::vector<KinematicView>& views,
                          const std::array<CameraIntrinsics, 2>& k, const HeadGeometry& g,
                          const Boards& boards) {
  std::size_t n = 0;
  for (const auto& v : views) n += v.image_points.size();
  if (!g.Check()) return Eigen::VectorXd::Constant(2 * n, 50.0);
  const HeadKinematics kin(g);
  Eigen::VectorXd r(2 * n);
  Eigen::Index at = 0;
  for (const auto& v : views) {
    const Eigen::VectorXd rv = ViewResiduals(v, kin, k[static_cast<int>(v.eye)],
                                             boards.at(v.station), Eigen::Vector4d::Zero());
    r.segment(at, rv.size()) = rv;
    at += rv.size();
  }
  return r;
}

double Rms(const Eigen::VectorXd& r) {
  return r.size() ? std::sqrt(r.squaredNorm() / (r.size() / 2)) : 0.0;
}

cv::Mat CameraMatrix(const CameraIntrinsics& k) {
  return (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
}

Eigen::Isometry3d FromRvecTvec(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat rm;
  cv::Rodrigues(rvec, rm);
  Eigen::Matrix3d r;
  cv::cv2eigen(rm, r);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  return t;
}

// The board's pose in one view's camera, by PnP with the camera's intrinsics.
std::optional<Eigen::Isometry3d> CameraFromBoard(const KinematicView& v,
                                                 const CameraIntrinsics& k) {
  if (v.image_points.size() < 6) return std::nullopt;
  const cv::Mat dist = (cv::Mat_<double>(1, 5) << k.k1, 0, 0, 0, 0);
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(v.object_points, v.image_points, CameraMatrix(k), dist, rvec, tvec, false,
                    cv::SOLVEPNP_IPPE))
    return std::nullopt;
  cv::solvePnPRefineLM(v.object_points, v.image_points, CameraMatrix(k), dist, rvec, tvec);
  return FromRvecTvec(rvec, tvec);
}

// One camera's mount from cv::calibrateHandEye on the nominal chain: the vergence frame is the
// "gripper", the head's base the "robot base", the board the "target".
std::optional<Eigen::Isometry3d> HandEyeStart(const std::vector<const KinematicView*>& views,
                                              const std::vector<Eigen::Isometry3d>& cam_from_board,
                                              const HeadKinematics& nominal) {
  std::vector<cv::Mat> r_g2b, t_g2b, r_t2c, t_t2c;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const Eigen::Isometry3d b_from_v = nominal.WorldFromVergence(views[i]->joints, views[i]->eye);
    cv::Mat r, t, rc, tc;
    cv::eigen2cv(Eigen::Matrix3d(b_from_v.linear()), r);
    cv::eigen2cv(Eigen::Vector3d(b_from_v.translation()), t);
    cv::eigen2cv(Eigen::Matrix3d(cam_from_board[i].linear()), rc);
    cv::eigen2cv(Eigen::Vector3d(cam_from_board[i].translation()), tc);
    r_g2b.push_back(r), t_g2b.push_back(t), r_t2c.push_back(rc), t_t2c.push_back(tc);
  }
  cv::Mat r_c2g, t_c2g;
  try {
    cv::calibrateHandEye(r_g2b, t_g2b, r_t2c, t_t2c, r_c2g, t_c2g, cv::CALIB_HAND_EYE_TSAI);
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  if (r_c2g.empty() || !cv::checkRange(r_c2g) || !cv::checkRange(t_c2g)) return std::nullopt;
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
  cv::cv2eigen(r_c2g, r);
  cv::cv2eigen(t_c2g, t);
  Eigen::Isometry3d v_from_c = Eigen::Isometry3d::Identity();
  v_from_c.linear() = r;
  v_from_c.translation() = t;
  return v_from_c;
}

// Views taken at the same joint reading of the same station share one correction of it.
std::vector<int> GroupByJoints(const std::vector<KinematicView>& views, int* count) {
  std::map<std::array<double, 5>, int> index;
  std::vector<int> of_view;
  for (const auto& v : views) {
    const Eigen::Vector4d q = v.joints.AsVector();
    const auto it = index.emplace(std::array<double, 5>{double(v.station), q(0), q(1), q(2), q(3)},
                                  static_cast<int>(index.size()));
    of_view.push_back(it.first->second);
  }
  *count = static_cast<int>(index.size());
  return of_view;
}

// Levenberg-Marquardt over the shared parameters, the boards' poses and, when joint_weight > 0, a
// correction of every joint reading held near zero by a prior of weight joint_weight (px per
// rad). The normal equations are assembled per view: a view's residuals depend on the shared
// parameters, its station's board and its own reading's correction only. Returns the iterations.
// With `intrinsics_at` >= 0 the parameters end with both cameras' focal lengths (IntrinsicsOf),
// refined with the rest; `k0` gives their start and the rest of the intrinsics.
int Refine(const std::vector<KinematicView>& views, const std::array<CameraIntrinsics, 2>& k0,
           const HeadGeometry& nominal, const Boards& layout, int max_iterations,
           double joint_weight, int intrinsics_at, double focal_weight_rel, Params* p,
           std::vector<Eigen::Vector4d>* corrections) {
  // The focal lengths' prior: held to the given ones with a weight of focal_weight_rel px of
  // residual per relative change (corner sigma over the focal length's relative sigma).
  std::vector<std::pair<int, double>> focal;  // parameter, given value
  if (intrinsics_at >= 0)
    for (int e = 0; e < 2; ++e) {
      focal.emplace_back(intrinsics_at + kIntrinsics * e, k0[e].fx);
      focal.emplace_back(intrinsics_at + kIntrinsics * e + 1, k0[e].fy);
    }
  auto focal_cost = [&](const Params& x) {
    double c = 0.0;
    for (const auto& [i, f0] : focal) {
      const double w = focal_weight_rel / f0;
      c += w * w * (x(i) - f0) * (x(i) - f0);
    }
    return c;
  };
  int states = 0;
  const std::vector<int> state_of = GroupByJoints(views, &states);
  corrections->assign(states, Eigen::Vector4d::Zero());
  std::map<int, int> board_index;
  for (const auto& entry : layout) board_index.emplace(entry.first, board_index.size());
  const int globals = static_cast<int>(p->size());
  const int free_states = joint_weight > 0.0 ? states : 0;
  const int n = globals + 4 * free_states;
  auto cost_of = [&](const Params& x, const std::vector<Eigen::Vector4d>& dq) {
    const HeadGeometry g = GeometryOf(x, nominal);
    if (!g.Check()) return std::numeric_limits<double>::infinity();
    const HeadKinematics kin(g);
    const std::array<CameraIntrinsics, 2> k = IntrinsicsOf(x, intrinsics_at, k0);
    double c = 0.0;
    for (std::size_t v = 0; v < views.size(); ++v)
      c += ViewResiduals(views[v], kin, k[static_cast<int>(views[v].eye)],
                         BoardAt(x, board_index.at(views[v].station)), dq[state_of[v]])
               .squaredNorm();
    for (const auto& d : dq) c += joint_weight * joint_weight * d.squaredNorm();
    c += focal_cost(x);
    return c;
  };
  double cost = cost_of(*p, *corrections), lambda = 1e-3;
  const double h = 1e-6;
  int it = 0;
  for (; it < max_iterations; ++it) {
    const HeadKinematics kin(GeometryOf(*p, nominal));
    const std::array<CameraIntrinsics, 2> k = IntrinsicsOf(*p, intrinsics_at, k0);
    std::vector<std::optional<HeadKinematics>> plus(kShared), minus(kShared);
    for (int j = 0; j < kShared; ++j) {
      Params xp = *p, xm = *p;
      xp(j) += h, xm(j) -= h;
      const HeadGeometry gp = GeometryOf(xp, nominal), gm = GeometryOf(xm, nominal);
      if (gp.Check()) plus[j].emplace(gp);
      if (gm.Check()) minus[j].emplace(gm);
    }
    Eigen::MatrixXd hess = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd grad = Eigen::VectorXd::Zero(n);
    for (std::size_t v = 0; v < views.size(); ++v) {
      const KinematicView& view = views[v];
      const CameraIntrinsics& ki = k[static_cast<int>(view.eye)];
      const Eigen::Vector4d& dq = (*corrections)[state_of[v]];
      const int b = board_index.at(view.station);
      const Eigen::Isometry3d board = BoardAt(*p, b);
      const Eigen::VectorXd r = ViewResiduals(view, kin, ki, board, dq);
      // Columns: the shared parameters, this station's board, this reading's correction, this
      // camera's focal lengths.
      Eigen::MatrixXd jac(r.size(), kShared + 10 + kIntrinsics);
      std::vector<int> index;
      for (int j = 0; j < kShared; ++j) {
        index.push_back(j);
        jac.col(j).setZero();
        if (plus[j] && minus[j])
          jac.col(j) = (ViewResiduals(view, *plus[j], ki, board, dq) -
                        ViewResiduals(view, *minus[j], ki, board, dq)) /
                       (2.0 * h);
      }
      for (int j = 0; j < 6; ++j) {
        const int g = kShared + 6 * b + j;
        index.push_back(g);
        Params xp = *p, xm = *p;
        xp(g) += h, xm(g) -= h;
        jac.col(kShared + j) = (ViewResiduals(view, kin, ki, BoardAt(xp, b), dq) -
                                ViewResiduals(view, kin, ki, BoardAt(xm, b), dq)) /
                               (2.0 * h);
      }
      int cols = kShared + 6;
      if (free_states) {
        for (int j = 0; j < 4; ++j) {
          index.push_back(globals + 4 * state_of[v] + j);
          Eigen::Vector4d dp = dq, dm = dq;
          dp(j) += h, dm(j) -= h;
          jac.col(kShared + 6 + j) = (ViewResiduals(view, kin, ki, board, dp) -
                                      ViewResiduals(view, kin, ki, board, dm)) /
                                     (2.0 * h);
        }
        cols += 4;
      }
      if (intrinsics_at >= 0) {
        const int e = static_cast<int>(view.eye);
        for (int j = 0; j < kIntrinsics; ++j) {
          const int g = intrinsics_at + kIntrinsics * e + j;
          index.push_back(g);
          Params xp = *p, xm = *p;
          const double hj = 1e-4;  // px
          xp(g) += hj, xm(g) -= hj;
          jac.col(cols) = (ViewResiduals(view, kin, IntrinsicsOf(xp, intrinsics_at, k0)[e], board,
                                         dq) -
                           ViewResiduals(view, kin, IntrinsicsOf(xm, intrinsics_at, k0)[e], board,
                                         dq)) /
                          (2.0 * hj);
          ++cols;
        }
      }
      const Eigen::MatrixXd jl = jac.leftCols(cols);
      const Eigen::MatrixXd jtj = jl.transpose() * jl;
      const Eigen::VectorXd jtr = jl.transpose() * r;
      for (int a = 0; a < cols; ++a) {
        grad(index[a]) += jtr(a);
        for (int c = 0; c < cols; ++c) hess(index[a], index[c]) += jtj(a, c);
      }
    }
    for (int s = 0; s < free_states; ++s) {
      hess.block<4, 4>(globals + 4 * s, globals + 4 * s).diagonal().array() +=
          joint_weight * joint_weight;
      grad.segment<4>(globals + 4 * s) += joint_weight * joint_weight * (*corrections)[s];
    }
    for (const auto& [i, f0] : focal) {
      const double w = focal_weight_rel / f0;
      hess(i, i) += w * w;
      grad(i) += w * w * ((*p)(i) - f0);
    }
    bool improved = false;
    double gain = 0.0;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      Eigen::MatrixXd a = hess;
      a.diagonal() += lambda * hess.diagonal() + Eigen::VectorXd::Constant(n, 1e-12);
      const Eigen::VectorXd step = -a.ldlt().solve(grad);
      const Params x = *p + step.head(globals);
      std::vector<Eigen::Vector4d> dq = *corrections;
      for (int s = 0; s < free_states; ++s) dq[s] += step.segment<4>(globals + 4 * s);
      const double c = cost_of(x, dq);
      if (c < cost) {
        gain = cost - c;
        *p = x, *corrections = dq, cost = c;
        lambda = std::max(lambda / 4.0, 1e-9);
        improved = true;
      } else {
        lambda *= 8.0;
      }
    }
    if (!improved || gain < 1e-10 * cost) break;
  }
  return it;
}

std::vector<double> ViewRms(const std::vector<KinematicView>& views,
                            const std::array<CameraIntrinsics, 2>& k, const HeadGeometry& g,
                            const Boards& boards) {
  std::vector<double> out;
  for (const auto& v : views) out.push_back(Rms(Residuals({v}, k, g, boards)));
  return out;
}

}  // namespace

HandEyeResult CalibrateHandEye(const std::vector<KinematicView>& all,
                               const std::array<CameraIntrinsics, 2>& intrinsics,
                               const HeadGeometry& nominal, const HandEyeOptions& options) {
  if (!options.Check()) throw std::invalid_argument("invalid hand-eye options");
  if (!nominal.Check()) throw std::invalid_argument("invalid nominal head geometry");
  const HeadKinematics nominal_kin(nominal);
  HandEyeResult result;
  result.geometry = nominal;
  std::vector<KinematicView> views;
  std::vector<Eigen::Isometry3d> pnp;  // per view kept: the board in its camera
  for (const auto& v : all) {
    if (!v.joints.AllFinite()) {
      result.dropped.emplace_back(v.name, "the joint reading is not finite");
      continue;
    }
    const auto pose = CameraFromBoard(v, intrinsics[static_cast<int>(v.eye)]);
    if (!pose) {
      result.dropped.emplace_back(v.name, "too few corners for the board's pose");
      continue;
    }
    views.push_back(v);
    pnp.push_back(*pose);
  }
  // The station seen most starts the hand-eye problem (cv::calibrateHandEye needs one still
  // target).
  std::map<int, int> per_station;
  for (const auto& v : views) ++per_station[v.station];
  int first = views.empty() ? 0 : views.front().station;
  for (const auto& [station, count] : per_station)
    if (count > per_station[first]) first = station;
  for (int e = 0; e < 2; ++e) {
    const char* name = e == 0 ? "left" : "right";
    std::vector<const KinematicView*> eye_views;
    std::vector<Eigen::Isometry3d> eye_pnp;
    double pan_lo = 1e9, pan_hi = -1e9, tilt_lo = 1e9, tilt_hi = -1e9;
    int count = 0;
    for (std::size_t i = 0; i < views.size(); ++i) {
      if (static_cast<int>(views[i].eye) != e) continue;
      ++count;
      const JointState& q = views[i].joints;
      pan_lo = std::min(pan_lo, q.pan_rad), pan_hi = std::max(pan_hi, q.pan_rad);
      tilt_lo = std::min(tilt_lo, q.tilt_rad), tilt_hi = std::max(tilt_hi, q.tilt_rad);
      if (views[i].station != first) continue;
      eye_views.push_back(&views[i]);
      eye_pnp.push_back(pnp[i]);
    }
    if (count < options.min_views_per_camera)
      throw std::runtime_error(std::string("kinematic calibration: the ") + name + " camera has " +
                               std::to_string(count) + " views of the board, at least " +
                               std::to_string(options.min_views_per_camera) +
                               " are needed: keep the board in view of both cameras while the "
                               "head pans, tilts and verges");
    // The hand-eye problem needs rotations about two different axes: pan and tilt both varied.
    if (pan_hi - pan_lo < DegToRad(2.0) || tilt_hi - tilt_lo < DegToRad(2.0))
      throw std::runtime_error(std::string("kinematic calibration: the ") + name +
                               " camera's views span " + std::to_string(RadToDeg(pan_hi - pan_lo)) +
                               " deg of pan and " + std::to_string(RadToDeg(tilt_hi - tilt_lo)) +
                               " deg of tilt: both must vary by 2 deg or more");
    const auto v_from_c =
        eye_views.size() >= 3 ? HandEyeStart(eye_views, eye_pnp, nominal_kin) : std::nullopt;
    if (!v_from_c) continue;  // the refinement starts from the nominal mount
    const Eigen::Matrix3d mount =
        v_from_c->linear() * Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();
    const Eigen::Vector3d rotation = ToRotationVector(mount);
    if (rotation.norm() > DegToRad(30.0) || v_from_c->translation().norm() > 0.5) continue;
    (e == 0 ? result.geometry.left_camera_offset_m : result.geometry.right_camera_offset_m) =
        v_from_c->translation();
    (e == 0 ? result.geometry.left_camera_rotation : result.geometry.right_camera_rotation) =
        rotation;
  }
  // Each board's start: its first view's PnP pose carried to the base frame by the start chain.
  const HeadKinematics start_kin(result.geometry);
  Boards boards;
  for (std::size_t i = 0; i < views.size(); ++i)
    if (!boards.count(views[i].station))
      boards[views[i].station] = start_kin.WorldFromCamera(views[i].joints, views[i].eye) * pnp[i];
  Params p = Pack(result.geometry, boards);
  int intrinsics_at = -1;
  if (options.refine_focal) {
    intrinsics_at = static_cast<int>(p.size());
    p.conservativeResize(p.size() + 2 * kIntrinsics);
    for (int e = 0; e < 2; ++e) {
      const CameraIntrinsics& k = intrinsics[e];
      p.segment<kIntrinsics>(intrinsics_at + kIntrinsics * e) << k.fx, k.fy;
    }
  }
  result.start_rms_px = Rms(Residuals(views, intrinsics, result.geometry, boards));
  const double joint_weight = options.joint_reading_sigma_rad > 0.0
                                  ? options.corner_sigma_px / options.joint_reading_sigma_rad
                                  : 0.0;
  const double focal_weight = options.corner_sigma_px / options.focal_sigma_rel;
  std::vector<Eigen::Vector4d> corrections;
  result.iterations = Refine(views, intrinsics, nominal, boards, options.max_iterations,
                             joint_weight, intrinsics_at, focal_weight, &p, &corrections);

  // Views far worse than the rest: dropped, and the fit repeated once from where it is.
  std::vector<double> rms = ViewRms(views, IntrinsicsOf(p, intrinsics_at, intrinsics),
                                    GeometryOf(p, nominal), BoardsOf(p, boards));
  std::vector<double> sorted = rms;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double bound = std::max(1.0, options.outlier_factor * sorted[sorted.size() / 2]);
  std::vector<KinematicView> kept;
  for (std::size_t i = 0; i < views.size(); ++i) {
    if (rms[i] > bound) {
      char why[96];
      std::snprintf(why, sizeof why, "reprojects at %.2f px, above %.2f px", rms[i], bound);
      result.dropped.emplace_back(views[i].name, why);
    } else {
      kept.push_back(views[i]);
    }
  }
  if (kept.size() < views.size()) {
    views = std::move(kept);
    result.iterations += Refine(views, intrinsics, nominal, boards, options.max_iterations,
                                joint_weight, intrinsics_at, focal_weight, &p, &corrections);
  }
  result.geometry = GeometryOf(p, nominal);
  result.base_from_board = BoardsOf(p, boards);
  result.intrinsics = IntrinsicsOf(p, intrinsics_at, intrinsics);
  // The RMS as the engine will see it: through the readings as read (no corrections) and the
  // given intrinsics (the camera files'), not the refined focal lengths.
  result.rms_px = Rms(Residuals(views, intrinsics, result.geometry, result.base_from_board));
  result.view_rms_px = ViewRms(views, intrinsics, result.geometry, result.base_from_board);
  for (int e = 0; e < 2; ++e) {
    std::vector<KinematicView> eye_views;
    for (const auto& v : views)
      if (static_cast<int>(v.eye) == e) eye_views.push_back(v);
    result.camera_rms_px[e] =
        Rms(Residuals(eye_views, intrinsics, result.geometry, result.base_from_board));
  }
  for (const auto& v : views) result.views_used.push_back(v.name);
  double sq = 0.0;
  for (const auto& d : corrections) sq += d.squaredNorm();
  result.joint_correction_rms_deg =
      corrections.empty() ? 0.0 : RadToDeg(std::sqrt(sq / (4.0 * corrections.size())));
  if (!result.geometry.Check())
    throw std::runtime_error("kinematic calibration: the fit left the physical range "
                             "(a camera turned by more than 30 deg): check --board and the joint "
                             "readings");
  return result;
}

double KinematicRmsPx(const std::vector<KinematicView>& views,
                      const std::array<CameraIntrinsics, 2>& intrinsics,
                      const HeadGeometry& geometry, const Boards& base_from_board) {
  for (const auto& v : views)
    if (!base_from_board.count(v.station)) return std::numeric_limits<double>::quiet_NaN();
  return Rms(Residuals(views, intrinsics, geometry, base_from_board));
}

KinematicValidation ValidateKinematics(const std::vector<KinematicView>& left,
                                       const std::vector<KinematicView>& right,
                                       const std::array<CameraIntrinsics, 2>& intrinsics,
                                       const HeadGeometry& geometry,
                                       const Boards& base_from_board) {
  KinematicValidation out;
  const HeadKinematics kin(geometry);
  double epi = 0.0, tri = 0.0;
  for (std::size_t i = 0; i < std::min(left.size(), right.size()); ++i) {
    const KinematicView& l = left[i];
    const KinematicView& r = right[i];
    if ((l.joints.AsVector() - r.joints.AsVector()).cwiseAbs().maxCoeff() > 1e-9 ||
        l.station != r.station || !base_from_board.count(l.station))
      continue;
    const Eigen::Isometry3d& board = base_from_board.at(l.station);
    const StereoCameras cams =
        StereoCameras::FromHead(kin, l.joints, intrinsics[0], intrinsics[1]);
    const Eigen::Isometry3d right_from_left = cams.world_from_right.inverse() * cams.world_from_left;
    std::map<std::pair<float, float>, cv::Point2f> right_by_object;
    for (std::size_t c = 0; c < r.image_points.size(); ++c)
      right_by_object[{r.object_points[c].x, r.object_points[c].y}] = r.image_points[c];
    bool any = false;
    for (std::size_t c = 0; c < l.image_points.size(); ++c) {
      const auto it = right_by_object.find({l.object_points[c].x, l.object_points[c].y});
      if (it == right_by_object.end()) continue;
      const Eigen::Vector2d lp(l.image_points[c].x, l.image_points[c].y);
      const Eigen::Vector2d rp(it->second.x, it->second.y);
      const auto ray_l = intrinsics[0].Unproject(lp);
      const auto ray_r = intrinsics[1].Unproject(rp);
      const auto point = cams.Triangulate(lp, rp);
      if (!ray_l || !ray_r || !point) continue;
      // The epipolar plane through the right centre holds the left ray; the right ray's angle
      // to it, times the right focal length, is the pixel distance to the epipolar line.
      const Eigen::Vector3d t = right_from_left.translation();
      const Eigen::Vector3d d = right_from_left.linear() * *ray_l;
      const Eigen::Vector3d normal = t.cross(d).normalized();
      const double angle = std::asin(std::clamp(normal.dot(ray_r->normalized()), -1.0, 1.0));
      epi += std::pow(angle * intrinsics[1].fx, 2);
      const cv::Point3f& o = l.object_points[c];
      tri += (point->point - board * Eigen::Vector3d(o.x, o.y, o.z))
                 .squaredNorm();
      ++out.points;
      any = true;
    }
    out.pairs += any;
  }
  if (out.points) {
    out.epipolar_rms_px = std::sqrt(epi / out.points);
    out.triangulation_rms_m = std::sqrt(tri / out.points);
  }
  return out;
}

MountError CameraMountError(const HeadGeometry& got, const HeadGeometry& want, Eye eye) {
  const HeadKinematics a(got), b(want);
  const JointState zero;
  const Eigen::Isometry3d ta = a.WorldFromTilt(zero).inverse() * a.WorldFromCamera(zero, eye);
  const Eigen::Isometry3d tb = b.WorldFromTilt(zero).inverse() * b.WorldFromCamera(zero, eye);
  MountError e;
  e.rotation_deg =
      RadToDeg(Eigen::AngleAxisd(got.VergenceFromCamera(eye).linear().transpose() *
                                 want.VergenceFromCamera(eye).linear())
                   .angle());
  e.translation_m = (ta.translation() - tb.translation()).norm();
  return e;
}

}  // namespace ag::calib
