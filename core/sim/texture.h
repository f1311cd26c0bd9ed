// Textures for the simulator's renderer: an 8-bit BGR image with an optional alpha mask (texels
// with alpha < 128 are holes: the surface is not drawn there), sampled bilinearly in texel
// coordinates, repeating or clamped at the edges. Procedural generators make the world's materials;
// all are deterministic given their seed. Immutable after construction; thread-safe to share.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace ag::sim {

class Texture {
 public:
  Texture() = default;
  // `bgr` must be CV_8UC3; `alpha` empty or CV_8UC1 of the same size.
  Texture(cv::Mat bgr, cv::Mat alpha = cv::Mat(), bool repeat = true);

  // Bilinear sample at texel coordinates (u right, v down; texel centres at integers), packed as
  // 0x00RRGGBB. Inline, with 8-bit weights on two channels per multiply: the renderer's inner loop.
  std::uint32_t SamplePacked(float u, float v) const {
    int u0, u1, v0, v1;
    float au, av;
    Index(u, inv_w_, bgr_.cols, &u0, &u1, &au);
    Index(v, inv_h_, bgr_.rows, &v0, &v1, &av);
    const std::uint32_t* r0 = packed_.data() + static_cast<std::size_t>(v0) * bgr_.cols;
    const std::uint32_t* r1 = packed_.data() + static_cast<std::size_t>(v1) * bgr_.cols;
    const std::uint32_t fu = static_cast<std::uint32_t>(au * 256.0f);
    const std::uint32_t fv = static_cast<std::uint32_t>(av * 256.0f);
    return Lerp(Lerp(r0[u0], r0[u1], fu), Lerp(r1[u0], r1[u1], fu), fv);
  }
  // The same as floats, BGR 0..255.
  Eigen::Vector3f Sample(float u, float v) const {
    const std::uint32_t t = SamplePacked(u, v);
    return {static_cast<float>(t & 0xFF), static_cast<float>((t >> 8) & 0xFF),
            static_cast<float>((t >> 16) & 0xFF)};
  }
  // True when the surface is a hole at (u, v) (the alpha texel containing the point).
  bool IsHole(float u, float v) const {
    if (alpha_.empty()) return false;
    int u0, u1, v0, v1;
    float au, av;
    Index(u + 0.5f, inv_w_, alpha_.cols, &u0, &u1, &au);
    Index(v + 0.5f, inv_h_, alpha_.rows, &v0, &v1, &av);
    return alpha_.ptr<uchar>(v0)[u0] < 128;
  }
  bool HasAlpha() const { return !alpha_.empty(); }
  int Width() const { return bgr_.cols; }
  int Height() const { return bgr_.rows; }
  const cv::Mat& Image() const { return bgr_; }

 private:
  // Per-byte a + (b - a) f / 256 for f in [0, 256], two bytes per 32-bit multiply.
  static std::uint32_t Lerp(std::uint32_t a, std::uint32_t b, std::uint32_t f) {
    const std::uint32_t g = 256 - f;
    const std::uint32_t rb = (((a & 0x00FF00FFu) * g + (b & 0x00FF00FFu) * f) >> 8) & 0x00FF00FFu;
    const std::uint32_t ga =
        (((a >> 8) & 0x00FF00FFu) * g + ((b >> 8) & 0x00FF00FFu) * f) & 0xFF00FF00u;
    return rb | ga;
  }
  // floor() without a libm call (the baseline x86-64 target has no SSE4.1 round instruction).
  static float FastFloor(float x) {
    const float t = static_cast<float>(static_cast<int>(x));
    return t > x ? t - 1.0f : t;
  }
  // Integer texel pair around coordinate x and the weight of the second one, wrapped or clamped.
  void Index(float x, float inv_n, int n, int* i0, int* i1, float* frac) const {
    if (repeat_) {
      x -= static_cast<float>(n) * FastFloor(x * inv_n);  // into [0, n)
      int i = static_cast<int>(x);
      if (i >= n) i = n - 1;
      *frac = x - static_cast<float>(i);
      *i0 = i;
      *i1 = i + 1 == n ? 0 : i + 1;
    } else {
      if (x <= 0.0f) {
        *i0 = *i1 = 0;
        *frac = 0.0f;
        return;
      }
      if (x >= static_cast<float>(n - 1)) {
        *i0 = *i1 = n - 1;
        *frac = 0.0f;
        return;
      }
      const int i = static_cast<int>(x);
      *frac = x - static_cast<float>(i);
      *i0 = i;
      *i1 = i + 1;
    }
  }

  cv::Mat bgr_;
  std::vector<std::uint32_t> packed_;  // bgr_ as 0x00RRGGBB, row-major
  cv::Mat alpha_;
  bool repeat_ = true;
  float inv_w_ = 1.0f, inv_h_ = 1.0f;
};

// Procedural materials (size in texels; colours BGR 0..255).
Texture SolidTexture(const cv::Scalar& bgr);
Texture CheckerTexture(int size, int squares, const cv::Scalar& a, const cv::Scalar& b);
Texture StripeTexture(int width, int height, int stripes, const cv::Scalar& a, const cv::Scalar& b);
// Smooth value noise over a base colour: `contrast` 0..1, `scale_px` feature size.
Texture NoiseTexture(int size, const cv::Scalar& base, double contrast, double scale_px,
                     std::uint64_t seed);
// Bricks with mortar lines and per-brick shade variation.
Texture BrickTexture(int size, const cv::Scalar& brick, const cv::Scalar& mortar,
                     std::uint64_t seed);
// Wood grain (for the table).
// Wood grain of this mean colour (BGR; the default is the table's light oak).
Texture WoodTexture(int size, std::uint64_t seed,
                    const cv::Scalar& colour = cv::Scalar(52.5, 91.875, 131.25));

// Loads an image file as a clamped texture; throws CheckError naming the file if unreadable.
Texture LoadTexture(const std::string& path);

}  // namespace ag::sim
