#include "core/sim/person_model.h"

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/util/check.h"

namespace ag::sim {
namespace {

constexpr float kPiF = 3.14159265358979f;

// Landmarks of the face photo (resources/faces/astronaut.png, 512x512), found by dlib's 68-point
// shape predictor on the photo itself: `activegaze-cli landmarks --image
// resources/faces/astronaut.png --upsample 1`. Texel coordinates (x right, y down).
const float kRightEyeContour[6][2] = {{195.25f, 101.25f}, {200.25f, 97.75f},  {206.75f, 98.75f},
                                      {212.25f, 103.75f}, {206.25f, 104.25f}, {199.75f, 103.75f}};
const float kLeftEyeContour[6][2] = {{237.25f, 105.25f}, {243.25f, 100.25f}, {249.75f, 100.25f},
                                     {254.75f, 104.25f}, {249.75f, 106.25f}, {243.25f, 106.25f}};
const float kMouthRightTexel[2] = {199.75f, 138.75f};  // landmark 48
const float kMouthLeftTexel[2] = {245.75f, 140.75f};   // landmark 54

constexpr double kMetresPerTexel = 0.0015;  // interpupillary 42.9 texels -> 64 mm
// Hair region of the photo used for the back of the head.
const cv::Rect2f kHairPatch(200.0f, 30.0f, 50.0f, 30.0f);

Eigen::Vector2d Centroid(const float pts[6][2]) {
  Eigen::Vector2d c(0, 0);
  for (int i = 0; i < 6; ++i) c += Eigen::Vector2d(pts[i][0], pts[i][1]);
  return c / 6.0;
}

// The similarity between head-frame (x, y) and photo texels: the eyes' midpoint maps to the head
// origin and the photo's slight roll is removed, so that the eyes are level in the head frame.
struct PhotoMap {
  Eigen::Vector2d centre_texel;
  double cos_roll, sin_roll;
  Eigen::Vector2d ToTexel(double x, double y) const {
    // Head x (person's left) is image right; head y up is image up (-v).
    const double tx = x / kMetresPerTexel, ty = -y / kMetresPerTexel;
    return centre_texel +
           Eigen::Vector2d(cos_roll * tx - sin_roll * ty, sin_roll * tx + cos_roll * ty);
  }
  Eigen::Vector2d ToHead(const Eigen::Vector2d& t) const {
    const Eigen::Vector2d d = t - centre_texel;
    const double tx = cos_roll * d.x() + sin_roll * d.y(),
                 ty = -sin_roll * d.x() + cos_roll * d.y();
    return {tx * kMetresPerTexel, -ty * kMetresPerTexel};
  }
};

// Eyeball texture in polar form: the pupil at the centre (the eyeball's +z pole), the angle from
// the pole proportional to the radius, the back pole on the rim.
Texture MakeEyeTexture() {
  const int n = 128;
  cv::Mat img(n, n, CV_8UC3, cv::Scalar(222, 228, 234));
  const double c = (n - 1) / 2.0, per_rad = (n / 2.0) / 3.14159265;
  const double iris = 0.62 * per_rad, pupil = 0.24 * per_rad, limbus = 0.07 * per_rad;  // radians
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double dx = x - c, dy = y - c, r = std::hypot(dx, dy);
      const double streak = 0.85 + 0.15 * std::sin(24.0 * std::atan2(dy, dx));
      cv::Vec3b& px = img.at<cv::Vec3b>(y, x);
      if (r < pupil) {
        px = cv::Vec3b(15, 15, 18);
      } else if (r < iris - limbus) {
        px = cv::Vec3b(static_cast<uchar>(45 * streak), static_cast<uchar>(85 * streak),
                       static_cast<uchar>(115 * streak));
      } else if (r < iris) {
        px = cv::Vec3b(35, 50, 60);
      }
    }
  return Texture(img, cv::Mat(), false);
}

Eigen::Vector2f PolarEyeUv(const Eigen::Vector3f& p) {
  const Eigen::Vector3f d = p.normalized();
  const float theta = std::acos(std::max(-1.0f, std::min(1.0f, d.z())));
  const float phi = std::atan2(d.y(), d.x());
  const float r = 64.0f * theta / kPiF;
  return {63.5f + r * std::cos(phi), 63.5f - r * std::sin(phi)};
}

cv::Scalar MeanColour(const cv::Mat& img, const cv::Rect& r) { return cv::mean(img(r)); }

}  // namespace

std::shared_ptr<const PersonModel> PersonModel::Build(const std::string& path) {
  std::shared_ptr<PersonModel> m(new PersonModel());
  const Texture photo = LoadTexture(path);
  THROW_CHECK_MSG(photo.Width() == 512 && photo.Height() == 512,
                  path << ": expected the 512x512 face photo the feature coordinates refer to");

  PhotoMap map;
  const Eigen::Vector2d right = Centroid(kRightEyeContour), left = Centroid(kLeftEyeContour);
  map.centre_texel = 0.5 * (right + left);
  const double roll = std::atan2(left.y() - right.y(), left.x() - right.x());
  map.cos_roll = std::cos(roll);
  map.sin_roll = std::sin(roll);

  // Head ellipsoid placed so that the eyeball centres, 1 mm behind the surface, are at z = 0.
  m->head_semi_axes_ = Eigen::Vector3d(0.077, 0.122, 0.100);
  const double yc = 0.012;
  const Eigen::Vector2d right_xy = map.ToHead(right), left_xy = map.ToHead(left);
  auto depth = [&](const Eigen::Vector2d& xy) {  // front surface height above the centre plane
    const Eigen::Vector3d& s = m->head_semi_axes_;
    const double q = 1.0 - std::pow(xy.x() / s.x(), 2) - std::pow((xy.y() - yc) / s.y(), 2);
    return s.z() * std::sqrt(std::max(0.0, q));
  };
  const double zc = -depth(right_xy) + m->eye_radius_m_ + 0.001;
  m->head_centre_ = Eigen::Vector3d(0.0, yc, zc);
  auto on_surface = [&](const Eigen::Vector2d& xy) {
    return Eigen::Vector3d(xy.x(), xy.y(), zc + depth(xy));
  };
  m->right_eye_centre_ = Eigen::Vector3d(right_xy.x(), right_xy.y(), 0.0);
  m->left_eye_centre_ = Eigen::Vector3d(left_xy.x(), left_xy.y(), 0.0);
  auto texel = [](const float p[2]) { return Eigen::Vector2d(p[0], p[1]); };
  m->features_[kRightEyeOuter] = on_surface(map.ToHead(texel(kRightEyeContour[0])));
  m->features_[kRightEyeInner] = on_surface(map.ToHead(texel(kRightEyeContour[3])));
  m->features_[kLeftEyeInner] = on_surface(map.ToHead(texel(kLeftEyeContour[0])));
  m->features_[kLeftEyeOuter] = on_surface(map.ToHead(texel(kLeftEyeContour[3])));
  m->features_[kMouthRight] = on_surface(map.ToHead(texel(kMouthRightTexel)));
  m->features_[kMouthLeft] = on_surface(map.ToHead(texel(kMouthLeftTexel)));

  // Face texture with the eye apertures cut out (sub-texel polygon fill, 4 fractional bits).
  cv::Mat alpha(512, 512, CV_8UC1, cv::Scalar(255));
  for (const auto* contour : {kRightEyeContour, kLeftEyeContour}) {
    std::vector<cv::Point> poly;
    for (int i = 0; i < 6; ++i)
      poly.emplace_back(cvRound(contour[i][0] * 16), cvRound(contour[i][1] * 16));
    cv::fillPoly(alpha, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(0), cv::LINE_8, 4);
  }
  m->face = Texture(photo.Image().clone(), alpha, false);
  m->hair = Texture(photo.Image()(cv::Rect(kHairPatch)).clone(), cv::Mat(), true);
  const cv::Scalar skin = MeanColour(photo.Image(), cv::Rect(192, 118, 12, 10));  // right cheek
  m->skin = SolidTexture(skin);
  m->socket_skin = SolidTexture(skin * 0.6 + cv::Scalar(0, 0, 30));
  m->eye = MakeEyeTexture();
  m->shirt = NoiseTexture(128, cv::Scalar(120, 80, 50), 0.25, 16.0, 77);  // blue-grey, not skin

  const Eigen::Vector3f semi = m->head_semi_axes_.cast<float>();
  const Eigen::Vector3f centre = m->head_centre_.cast<float>();
  auto front_uv = [map, centre](const Eigen::Vector3f& p, const Eigen::Vector3f&) {
    const Eigen::Vector2d t = map.ToTexel(p.x() + centre.x(), p.y() + centre.y());
    return Eigen::Vector2f(static_cast<float>(t.x()), static_cast<float>(t.y()));
  };
  auto back_uv = [semi](const Eigen::Vector3f& p, const Eigen::Vector3f&) {
    return Eigen::Vector2f(kHairPatch.width * (0.5f + 0.5f * p.x() / semi.x()),
                           kHairPatch.height * (0.5f - 0.5f * p.y() / semi.y()));
  };
  m->head_front = MakeEllipsoidPart(semi, 40, 40, -kPiF / 2, kPiF / 2, front_uv);
  m->head_back = MakeEllipsoidPart(semi, 16, 20, kPiF / 2, 3 * kPiF / 2, back_uv);
  for (auto* mesh : {&m->head_front, &m->head_back})
    for (auto& v : mesh->vertices) v.position += centre;
  const float r = static_cast<float>(m->eye_radius_m_);
  m->eyeball =
      MakeEllipsoid({r, r, r}, 16, 24,
                    [](const Eigen::Vector3f& p, const Eigen::Vector3f&) { return PolarEyeUv(p); });
  m->socket = MakeEllipsoid({0.017f, 0.008f, 0.006f}, 8, 16);
  for (auto& v : m->socket.vertices) v.position.z() -= 0.004f;
  m->neck = MakeCylinder(0.048f, 0.20f, 16, 64, 64);  // top just under the chin
  m->torso = MakeBox({0.40f, 0.55f, 0.24f}, 200.0f);
  m->upper_arm = MakeCylinder(0.045f, 0.30f, 12, 64, 64);
  m->forearm = MakeCylinder(0.038f, 0.28f, 12, 64, 64);
  m->hand = MakeEllipsoid({0.042f, 0.055f, 0.022f}, 8, 12);
  m->thigh = MakeCylinder(0.075f, 0.45f, 12, 64, 64);
  m->shin = MakeCylinder(0.06f, 0.45f, 12, 64, 64);
  m->trousers = NoiseTexture(128, cv::Scalar(60, 55, 50), 0.2, 16.0, 78);
  return m;
}

}  // namespace ag::sim
