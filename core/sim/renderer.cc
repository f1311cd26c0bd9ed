#include "core/sim/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/util/check.h"

namespace ag::sim {
namespace {

// A clipped, camera-space vertex with its attributes.
struct ClipVertex {
  Eigen::Vector3f p;  // camera frame
  float u, v, light;
};

ClipVertex Lerp(const ClipVertex& a, const ClipVertex& b, float t) {
  return {a.p + t * (b.p - a.p), a.u + t * (b.u - a.u), a.v + t * (b.v - a.v),
          a.light + t * (b.light - a.light)};
}

// Sutherland-Hodgman against z = near; returns the number of output vertices (0, 3 or 4).
int ClipNear(const std::array<ClipVertex, 3>& in, float near, std::array<ClipVertex, 4>* out) {
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % 3];
    const bool a_in = a.p.z() >= near, b_in = b.p.z() >= near;
    if (a_in) (*out)[n++] = a;
    if (a_in != b_in) (*out)[n++] = Lerp(a, b, (near - a.p.z()) / (b.p.z() - a.p.z()));
  }
  return n;
}

// Sensor noise: a table of Gaussian noise (grey levels, rounded) for one sigma, generated once,
// read from a per-frame offset that the seed picks. Adding it is a saturating byte add the compiler
// vectorises; a full float RNG per sample cost more than the rasterisation.
constexpr std::size_t kNoiseWindows = 1u << 20;

// Adds noise read from `table` at an offset the seed picks.
void AddNoise(cv::Mat* img, const std::vector<std::int16_t>& table, std::uint64_t seed) {
  CHECK(img->isContinuous());
  const std::size_t n = img->total() * img->channels();
  CHECK(table.size() >= kNoiseWindows + n);
  std::uint64_t s = (seed + 1) * 0x9E3779B97F4A7C15ull;
  s ^= s >> 31;
  const std::int16_t* __restrict noise = table.data() + (s % kNoiseWindows);
  uchar* __restrict p = img->ptr<uchar>();
  // 16-bit saturating arithmetic so the compiler vectorises the loop.
  for (std::size_t i = 0; i < n; ++i) {
    std::int16_t v = static_cast<std::int16_t>(p[i] + noise[i]);
    v = v < 0 ? 0 : v;
    v = v > 255 ? 255 : v;
    p[i] = static_cast<uchar>(v);
  }
}

}  // namespace

// Sensor noise: a table of rounded Gaussian noise for one sigma, generated once per renderer and
// read from a per-frame offset that the seed picks. Adding it is a saturating add the compiler
// vectorises; drawing a float Gaussian per sample cost a third of the whole frame.
const std::vector<std::int16_t>& Renderer::NoiseTable(double sigma, std::size_t samples) {
  if (noise_sigma_ != sigma || noise_table_.size() < kNoiseWindows + samples) {
    noise_table_.resize(kNoiseWindows + std::max<std::size_t>(samples, 640 * 480 * 3));
    std::uint64_t s = 0x9E3779B97F4A7C15ull;
    auto next = [&] {
      s ^= s << 13, s ^= s >> 7, s ^= s << 17;
      return (static_cast<double>(s >> 11) + 0.5) / 9007199254740992.0;
    };
    for (std::size_t i = 0; i + 1 < noise_table_.size(); i += 2) {
      const double r = sigma * std::sqrt(-2.0 * std::log(next()));
      const double a = 2.0 * 3.14159265358979 * next();
      noise_table_[i] =
          static_cast<std::int16_t>(std::lround(std::clamp(r * std::cos(a), -255.0, 255.0)));
      noise_table_[i + 1] =
          static_cast<std::int16_t>(std::lround(std::clamp(r * std::sin(a), -255.0, 255.0)));
    }
    noise_sigma_ = sigma;
  }
  return noise_table_;
}

void Renderer::AddSensorNoise(cv::Mat* bgr, double sigma, std::uint64_t seed) {
  THROW_CHECK_MSG(bgr->type() == CV_8UC3 && bgr->isContinuous(),
                  "sensor noise needs a continuous BGR image");
  AddNoise(bgr, NoiseTable(sigma, bgr->total() * 3), seed);
}

const Renderer::DistortionMap& Renderer::MapFor(const CameraIntrinsics& k) {
  const std::vector<double> key = {double(k.width), double(k.height), k.fx, k.fy, k.cx, k.cy, k.k1};
  auto it = maps_.find(key);
  if (it != maps_.end()) return it->second;
  if (maps_.size() > 64) maps_.clear();  // zooming continuously: keep the cache bounded
  DistortionMap m;
  m.map_x.create(k.height, k.width, CV_32F);
  m.map_y.create(k.height, k.width, CV_32F);
  // Ideal pixel (pinhole, same focal lengths and principal point) seen by each distorted pixel.
  float min_x = 0, min_y = 0, max_x = k.width - 1.0f, max_y = k.height - 1.0f;
  for (int y = 0; y < k.height; ++y) {
    for (int x = 0; x < k.width; ++x) {
      const auto ideal = k.Undistort(k.PixelToNormalised({double(x), double(y)}));
      float ix = -1e6f, iy = -1e6f;
      if (ideal) {
        ix = static_cast<float>(k.fx * ideal->x() + k.cx);
        iy = static_cast<float>(k.fy * ideal->y() + k.cy);
        min_x = std::min(min_x, ix), max_x = std::max(max_x, ix);
        min_y = std::min(min_y, iy), max_y = std::max(max_y, iy);
      }
      m.map_x.at<float>(y, x) = ix;
      m.map_y.at<float>(y, x) = iy;
    }
  }
  // The pinhole canvas covers every ideal pixel needed (barrel distortion sees wider than the
  // image).
  const int ox = static_cast<int>(std::ceil(-min_x)) + 1,
            oy = static_cast<int>(std::ceil(-min_y)) + 1;
  m.pinhole = k;
  m.pinhole.k1 = 0.0;
  m.pinhole.cx += ox;
  m.pinhole.cy += oy;
  m.pinhole.width = static_cast<int>(std::ceil(max_x)) + ox + 2;
  m.pinhole.height = static_cast<int>(std::ceil(max_y)) + oy + 2;
  m.map_x += ox;
  m.map_y += oy;
  return maps_.emplace(key, std::move(m)).first->second;
}

RenderResult Renderer::Render(const std::vector<Instance>& scene, const CameraIntrinsics& camera,
                              const Eigen::Isometry3d& world_from_camera, const Lighting& lighting,
                              const RenderOptions& options) {
  THROW_CHECK_MSG(camera.Check(), "invalid camera intrinsics for rendering");
  THROW_CHECK_MSG(world_from_camera.matrix().allFinite(), "camera pose is not finite");
  RenderResult out;
  const bool distorted = camera.k1 != 0.0;
  const CameraIntrinsics pinhole = distorted ? MapFor(camera).pinhole : camera;
  Rasterise(scene, pinhole, world_from_camera, lighting, options, options.want_ids);
  if (distorted) {
    const DistortionMap& m = MapFor(camera);
    cv::remap(colour_, out.bgr, m.map_x, m.map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
              options.background);
    // Depth and ids: nearest canvas pixel (explicit rounding; these are labels, not colours).
    if (options.want_depth) out.depth = cv::Mat(camera.height, camera.width, CV_32F, cv::Scalar(0));
    if (options.want_ids) out.ids = cv::Mat(camera.height, camera.width, CV_16U, cv::Scalar(0));
    if (options.want_depth || options.want_ids) {
      for (int y = 0; y < camera.height; ++y) {
        for (int x = 0; x < camera.width; ++x) {
          const int cx = static_cast<int>(std::lround(m.map_x.at<float>(y, x)));
          const int cy = static_cast<int>(std::lround(m.map_y.at<float>(y, x)));
          if (cx < 0 || cy < 0 || cx >= inv_z_.cols || cy >= inv_z_.rows) continue;
          if (options.want_depth) {
            const float w = inv_z_.at<float>(cy, cx);
            out.depth.at<float>(y, x) = w > 0 ? 1.0f / w : 0.0f;
          }
          if (options.want_ids) out.ids.at<std::uint16_t>(y, x) = ids_.at<std::uint16_t>(cy, cx);
        }
      }
    }
  } else {
    out.bgr = colour_.clone();
    if (options.want_depth) {
      out.depth = cv::Mat(inv_z_.size(), CV_32F);
      for (int i = 0; i < inv_z_.rows * inv_z_.cols; ++i) {
        const float w = inv_z_.ptr<float>()[i];
        out.depth.ptr<float>()[i] = w > 0 ? 1.0f / w : 0.0f;
      }
    }
    if (options.want_ids) out.ids = ids_.clone();
  }
  if (options.noise_sigma > 0) AddSensorNoise(&out.bgr, options.noise_sigma, options.noise_seed);
  return out;
}

void Renderer::Rasterise(const std::vector<Instance>& scene, const CameraIntrinsics& k,
                         const Eigen::Isometry3d& world_from_camera, const Lighting& lighting,
                         const RenderOptions& options, bool want_ids) {
  const int w = k.width, h = k.height;
  colour_.create(h, w, CV_8UC3);
  colour_.setTo(options.background);
  inv_z_.create(h, w, CV_32F);
  inv_z_.setTo(0);
  if (want_ids) {
    ids_.create(h, w, CV_16U);
    ids_.setTo(0);
  }
  const Eigen::Isometry3f camera_from_world = world_from_camera.inverse().cast<float>();
  const float fx = static_cast<float>(k.fx), fy = static_cast<float>(k.fy);
  const float cx = static_cast<float>(k.cx), cy = static_cast<float>(k.cy);
  const float near = options.near_m;

  // Front to back by distance to the instance origin, so occluded fragments fail the depth test
  // before any texturing (the wall and floor, far and drawn last, are mostly hidden).
  order_.resize(scene.size());
  for (std::size_t i = 0; i < scene.size(); ++i) order_[i] = i;
  auto near_depth = [&](std::size_t i) {
    const Instance& inst = scene[i];
    return (camera_from_world * inst.world_from_object).translation().norm();
  };
  std::vector<float> depth_key(scene.size());
  for (std::size_t i = 0; i < scene.size(); ++i) depth_key[i] = near_depth(i);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::size_t a, std::size_t b) { return depth_key[a] < depth_key[b]; });

  for (std::size_t index : order_) {
    const Instance& inst = scene[index];
    CHECK(inst.mesh != nullptr && inst.material.texture != nullptr);
    const Mesh& mesh = *inst.mesh;
    const Texture& tex = *inst.material.texture;
    const Eigen::Isometry3f camera_from_object = camera_from_world * inst.world_from_object;
    // Cull instances wholly behind the near plane.
    const Eigen::Vector3f centre = camera_from_object.translation();
    if (centre.z() + mesh.Radius() < near) continue;

    cam_points_.resize(mesh.vertices.size());
    light_.resize(mesh.vertices.size());
    const Eigen::Matrix3f world_rot = inst.world_from_object.linear();
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      cam_points_[i] = camera_from_object * mesh.vertices[i].position;
      const float lambert =
          std::max(0.0f, (world_rot * mesh.vertices[i].normal).dot(lighting.direction_to_light));
      light_[i] = (inst.material.ambient + inst.material.diffuse * lambert) * lighting.intensity;
    }
    const Eigen::Vector3f tint = inst.material.tint;
    const bool has_alpha = tex.HasAlpha();

    for (const auto& tri : mesh.triangles) {
      const Eigen::Vector3f& p0 = cam_points_[tri[0]];
      const Eigen::Vector3f& p1 = cam_points_[tri[1]];
      const Eigen::Vector3f& p2 = cam_points_[tri[2]];
      if (p0.z() < near && p1.z() < near && p2.z() < near) continue;
      // Back-face culling in camera space.
      if ((p1 - p0).cross(p2 - p0).dot(p0) >= 0.0f) continue;
      std::array<ClipVertex, 3> in;
      for (int j = 0; j < 3; ++j) {
        const Vertex& v = mesh.vertices[tri[j]];
        in[j] = {cam_points_[tri[j]], v.uv.x(), v.uv.y(), light_[tri[j]]};
      }
      std::array<ClipVertex, 4> poly;
      int n = 3;
      if (p0.z() < near || p1.z() < near || p2.z() < near) {
        n = ClipNear(in, near, &poly);
      } else {
        poly[0] = in[0], poly[1] = in[1], poly[2] = in[2];
      }
      // Screen-space vertices with perspective-divided attributes.
      float sx[4], sy[4], iz[4], uz[4], vz[4], lz[4];
      for (int j = 0; j < n; ++j) {
        iz[j] = 1.0f / poly[j].p.z();
        sx[j] = fx * poly[j].p.x() * iz[j] + cx;
        sy[j] = fy * poly[j].p.y() * iz[j] + cy;
        uz[j] = poly[j].u * iz[j];
        vz[j] = poly[j].v * iz[j];
        lz[j] = poly[j].light * iz[j];
      }
      for (int f = 1; f + 1 < n; ++f) {
        const int a = 0, b = f, c = f + 1;
        const float area = (sx[b] - sx[a]) * (sy[c] - sy[a]) - (sy[b] - sy[a]) * (sx[c] - sx[a]);
        if (std::abs(area) < 1e-12f) continue;
        const float inv_area = 1.0f / area;
        int x0 = static_cast<int>(std::ceil(std::min({sx[a], sx[b], sx[c]})));
        int x1 = static_cast<int>(std::floor(std::max({sx[a], sx[b], sx[c]})));
        int y0 = static_cast<int>(std::ceil(std::min({sy[a], sy[b], sy[c]})));
        int y1 = static_cast<int>(std::floor(std::max({sy[a], sy[b], sy[c]})));
        x0 = std::max(x0, 0), y0 = std::max(y0, 0);
        x1 = std::min(x1, w - 1), y1 = std::min(y1, h - 1);
        if (x0 > x1 || y0 > y1) continue;
        // Barycentric weights of a and b change by these per pixel step in x.
        const float ea_x = (sy[b] - sy[c]) * inv_area;
        const float eb_x = (sy[c] - sy[a]) * inv_area;
        for (int y = y0; y <= y1; ++y) {
          float* zrow = inv_z_.ptr<float>(y);
          uchar* crow = colour_.ptr<uchar>(y);
          std::uint16_t* irow = want_ids ? ids_.ptr<std::uint16_t>(y) : nullptr;
          const float fyv = static_cast<float>(y);
          const float fx0 = static_cast<float>(x0);
          // Barycentric weights of a and b at (x0, y); c = 1 - a - b. All three are linear in x:
          // intersect their >= 0 half-lines to get this row's span without testing each pixel.
          float ba = ((sx[b] - fx0) * (sy[c] - fyv) - (sy[b] - fyv) * (sx[c] - fx0)) * inv_area;
          float bb = ((sx[c] - fx0) * (sy[a] - fyv) - (sy[c] - fyv) * (sx[a] - fx0)) * inv_area;
          const float ec_x = -ea_x - eb_x;
          float lo = 0.0f, hi = static_cast<float>(x1 - x0);
          const float start[3] = {ba, bb, 1.0f - ba - bb}, slope[3] = {ea_x, eb_x, ec_x};
          for (int e = 0; e < 3; ++e) {
            const float t = -(start[e] + 1e-6f) / slope[e];  // where this weight crosses zero
            if (slope[e] > 0.0f) {
              lo = std::max(lo, t);
            } else if (slope[e] < 0.0f) {
              hi = std::min(hi, t);
            } else if (start[e] < -1e-6f) {
              hi = -1.0f;
            }
          }
          if (hi < lo) continue;
          const int xs = x0 + std::max(0, static_cast<int>(std::ceil(lo)) - 1);
          const int xe = std::min(x1, x0 + static_cast<int>(hi) + 1);
          ba += ea_x * static_cast<float>(xs - x0);
          bb += eb_x * static_cast<float>(xs - x0);
          // Perspective-divided attributes are linear in x: step them by their x-derivatives.
          const float bc0 = 1.0f - ba - bb;
          float wz = ba * iz[a] + bb * iz[b] + bc0 * iz[c];
          float uw = ba * uz[a] + bb * uz[b] + bc0 * uz[c];
          float vw = ba * vz[a] + bb * vz[b] + bc0 * vz[c];
          float lw = ba * lz[a] + bb * lz[b] + bc0 * lz[c];
          const float dwz = ea_x * iz[a] + eb_x * iz[b] + ec_x * iz[c];
          const float duw = ea_x * uz[a] + eb_x * uz[b] + ec_x * uz[c];
          const float dvw = ea_x * vz[a] + eb_x * vz[b] + ec_x * vz[c];
          const float dlw = ea_x * lz[a] + eb_x * lz[b] + ec_x * lz[c];
          for (int x = xs; x <= xe;
               ++x, ba += ea_x, bb += eb_x, wz += dwz, uw += duw, vw += dvw, lw += dlw) {
            const float bc = 1.0f - ba - bb;
            if (ba < -1e-6f || bb < -1e-6f || bc < -1e-6f)
              continue;  // tolerance: no cracks on shared edges
            if (wz <= zrow[x]) continue;
            const float inv_w = 1.0f / wz;
            const float u = uw * inv_w;
            const float v = vw * inv_w;
            if (has_alpha && tex.IsHole(u, v)) continue;
            const float light = lw * inv_w;
            const std::uint32_t texel = tex.SamplePacked(u, v);
            zrow[x] = wz;
            uchar* px = crow + 3 * x;
            const float lb = light * tint(0), lg = light * tint(1), lr = light * tint(2);
            const float vb = static_cast<float>(texel & 0xFF) * lb;
            const float vg = static_cast<float>((texel >> 8) & 0xFF) * lg;
            const float vr = static_cast<float>((texel >> 16) & 0xFF) * lr;
            px[0] = static_cast<uchar>(vb >= 255.0f ? 255.0f : vb + 0.5f);
            px[1] = static_cast<uchar>(vg >= 255.0f ? 255.0f : vg + 0.5f);
            px[2] = static_cast<uchar>(vr >= 255.0f ? 255.0f : vr + 0.5f);
            if (irow) irow[x] = inst.id;
          }
        }
      }
    }
  }
}

}  // namespace ag::sim
