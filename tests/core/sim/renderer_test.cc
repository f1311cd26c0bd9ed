#include "core/sim/renderer.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "core/geometry/head_ik.h"
#include "core/geometry/rotation.h"
#include "tests/support/test_util.h"

namespace ag::sim {
namespace {

struct MarkerScene {
  Mesh ball;
  Mesh wall = MakeQuad(6.0f, 6.0f, 1536.0f, 1536.0f);
  Texture white = SolidTexture(cv::Scalar(250, 250, 250));
  Texture bricks = BrickTexture(256, cv::Scalar(70, 90, 150), cv::Scalar(190, 195, 200), 3);
  std::vector<Eigen::Vector3d> points;
  std::vector<Instance> instances;

  explicit MarkerScene(const std::vector<Eigen::Vector3d>& p, float radius_m = 0.015f)
      : ball(MakeEllipsoid({radius_m, radius_m, radius_m}, 16, 24)), points(p) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      Instance in;
      in.mesh = &ball;
      in.material.texture = &white;
      in.world_from_object.translation() = p[i].cast<float>();
      in.id = static_cast<std::uint16_t>(10 + i);
      instances.push_back(in);
    }
    Instance w;
    w.mesh = &wall;
    w.material.texture = &bricks;
    w.world_from_object.linear() = RotY(kPi).cast<float>();
    w.world_from_object.translation() = Eigen::Vector3f(0, 1.2f, 4.0f);
    w.id = 1;
    instances.push_back(w);
  }
};

// Brightness-weighted centroid of a white marker on black, over the pixels within 2 px of the
// pixels carrying `id` (the window takes in the edge pixels that distortion's bilinear resampling
// blends); nullopt if the id is absent.
std::optional<Eigen::Vector2d> Centroid(const cv::Mat& bgr, const cv::Mat& ids, std::uint16_t id,
                                        int* count) {
  cv::Mat mask = ids == id, window;
  *count = cv::countNonZero(mask);
  if (*count == 0) return std::nullopt;
  cv::dilate(mask, window, cv::Mat(), cv::Point(-1, -1), 2);
  Eigen::Vector2d sum(0, 0);
  double total = 0;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      if (!window.at<uchar>(y, x)) continue;
      const double w = bgr.at<cv::Vec3b>(y, x)[1];
      sum += w * Eigen::Vector2d(x, y);
      total += w;
    }
  return sum / total;
}

TEST(RendererTest, RenderedPointsAppearWhereTheCameraModelProjectsThem) {
  // Markers around a fixation point 1.3 m ahead of a head at 1.2 m height, seen at several joint
  // states and zooms (and with radial distortion): each marker's image centroid must match the
  // projection of its centre. Markers are sized to ~7 px image radius at every zoom. Tolerance
  // 0.25 px: the centroid of a sampled disc of ~150 px is good to ~0.1 px; perspective shifts a
  // sphere's image centroid from its centre's projection by under 0.01 px at these sizes.
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();
  world_from_base.translation() = Eigen::Vector3d(0, 1.2, 0);
  const HeadKinematics kin(HeadGeometry::Default(), world_from_base);
  int checked = 0;
  for (const double k1 : {0.0, -0.12}) {
    for (const double zoom : {1.0, 2.5, 5.0}) {
      for (const Eigen::Vector3d& fix :
           {Eigen::Vector3d(0.0, 1.3, 1.3), Eigen::Vector3d(0.35, 1.0, 1.1),
            Eigen::Vector3d(-0.3, 1.45, 1.6)}) {
        const IkResult ik = SolveFixationIk(kin, fix);
        ASSERT_TRUE(ik.ok()) << ik.message;
        ZoomCameraModel model = DefaultZoomCamera();
        model.k1_by_zoom = {{1.0, k1}};
        const CameraIntrinsics k = model.AtZoom(zoom);
        const double spread = 0.25 / zoom;
        const float radius = static_cast<float>(7.0 * fix.z() / k.fx);
        MarkerScene scene({fix, fix + Eigen::Vector3d(spread, 0.5 * spread, 0.0),
                           fix + Eigen::Vector3d(-spread, -0.6 * spread, 0.1)},
                          radius);
        scene.instances.pop_back();  // no wall: white markers on black for the centroid
        for (auto& in : scene.instances) in.material.ambient = 1.0f, in.material.diffuse = 0.0f;
        Renderer renderer;
        RenderOptions options;
        options.want_ids = true;
        options.background = cv::Scalar(0, 0, 0);
        for (Eye eye : {Eye::kLeft, Eye::kRight}) {
          const Eigen::Isometry3d world_from_camera = kin.WorldFromCamera(ik.joints, eye);
          const RenderResult r =
              renderer.Render(scene.instances, k, world_from_camera, Lighting(), options);
          for (std::size_t i = 0; i < scene.points.size(); ++i) {
            const auto px = k.Project(world_from_camera.inverse() * scene.points[i]);
            ASSERT_TRUE(px);
            int count = 0;
            const auto c = Centroid(r.bgr, r.ids, static_cast<std::uint16_t>(10 + i), &count);
            if (!k.InImage(*px) || px->x() < 25 || px->y() < 25 || px->x() > k.width - 25 ||
                px->y() > k.height - 25)
              continue;
            ASSERT_TRUE(c) << "marker " << i << " not rendered";
            EXPECT_GT(count, 100);
            EXPECT_LT((*c - *px).norm(), 0.25)
                << "k1 " << k1 << " zoom " << zoom << " marker " << i << " centroid "
                << c->transpose() << " projected " << px->transpose();
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 40);
}

TEST(RendererTest, SameSceneAndSeedGiveBitIdenticalImages) {
  MarkerScene scene({{0.0, 1.2, 1.0}, {0.1, 1.1, 1.2}});
  CameraIntrinsics k;
  k.k1 = -0.05;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  pose.translation() = Eigen::Vector3d(0.0, 1.2, 0.0);
  RenderOptions options;
  options.noise_sigma = 3.0;
  options.noise_seed = 42;
  Renderer a, b;
  const cv::Mat first = a.Render(scene.instances, k, pose, Lighting(), options).bgr;
  const cv::Mat again = a.Render(scene.instances, k, pose, Lighting(), options).bgr;
  const cv::Mat other = b.Render(scene.instances, k, pose, Lighting(), options).bgr;
  EXPECT_EQ(cv::norm(first, again, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(first, other, cv::NORM_INF), 0.0);
  options.noise_seed = 43;  // a different frame gets different noise
  const cv::Mat next = a.Render(scene.instances, k, pose, Lighting(), options).bgr;
  EXPECT_GT(cv::norm(first, next, cv::NORM_INF), 0.0);
  // The noise has the requested spread: std of the difference of two frames is sigma * sqrt(2),
  // within 10% (saturation at 0/255 only lowers it on the few clipped pixels).
  cv::Mat diff;
  cv::subtract(first, next, diff, cv::noArray(), CV_32F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(diff.reshape(1), mean, stddev);
  EXPECT_NEAR(stddev[0], 3.0 * std::sqrt(2.0), 0.1 * 3.0 * std::sqrt(2.0));
}

TEST(RendererTest, GeometryBehindTheCameraIsClippedNotMirrored) {
  // A floor quad running from behind the camera to far ahead: only its front part may appear, in
  // the lower half of the image (below the horizon), and every depth is beyond the near plane.
  Mesh floor = MakeQuad(6.0f, 20.0f, 1536.0f, 5120.0f);
  Texture tex = CheckerTexture(256, 8, cv::Scalar(255, 255, 255), cv::Scalar(0, 0, 0));
  Instance in;
  in.mesh = &floor;
  in.material.texture = &tex;
  in.world_from_object.linear() = RotX(-kPi / 2).cast<float>();
  in.id = 5;
  CameraIntrinsics k;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  pose.translation() = Eigen::Vector3d(0, 1.0, 0);
  RenderOptions options;
  options.want_ids = true;
  options.want_depth = true;
  Renderer renderer;
  const RenderResult r = renderer.Render({in}, k, pose, Lighting(), options);
  int upper = 0, lower = 0;
  for (int y = 0; y < k.height; ++y)
    for (int x = 0; x < k.width; ++x) {
      if (r.ids.at<std::uint16_t>(y, x) != 5) continue;
      (y < k.cy ? upper : lower)++;
      EXPECT_GE(r.depth.at<float>(y, x), options.near_m);
    }
  EXPECT_EQ(upper, 0);
  EXPECT_GT(lower, k.width * k.height / 3);
}

TEST(RendererTest, AlphaHolesShowWhatIsBehind) {
  Mesh quad = MakeQuad(1.0f, 1.0f, 64.0f, 64.0f);
  cv::Mat alpha(64, 64, CV_8UC1, cv::Scalar(255));
  alpha(cv::Rect(16, 16, 32, 32)).setTo(0);
  Texture front(cv::Mat(64, 64, CV_8UC3, cv::Scalar(0, 0, 255)), alpha, false);
  Texture back = SolidTexture(cv::Scalar(255, 0, 0));
  Instance a, b;
  a.mesh = b.mesh = &quad;
  a.material.texture = &front;
  b.material.texture = &back;
  a.world_from_object.translation() = Eigen::Vector3f(0, 0, 1.0f);
  b.world_from_object.translation() = Eigen::Vector3f(0, 0, 1.5f);
  for (Instance* i : {&a, &b}) i->world_from_object.linear() = RotY(kPi).cast<float>();
  a.id = 1, b.id = 2;
  CameraIntrinsics k;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  RenderOptions options;
  options.want_ids = true;
  Renderer renderer;
  const RenderResult r = renderer.Render({a, b}, k, pose, Lighting(), options);
  EXPECT_EQ(r.ids.at<std::uint16_t>(120, 160), 2);        // centre: through the hole
  EXPECT_EQ(r.ids.at<std::uint16_t>(120, 160 + 120), 1);  // near the edge: the front quad
}

}  // namespace
}  // namespace ag::sim
