#include "core/sim/texture.h"

#include <cmath>
#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/util/check.h"

namespace ag::sim {

Texture::Texture(cv::Mat bgr, cv::Mat alpha, bool repeat)
    : bgr_(std::move(bgr)), alpha_(std::move(alpha)), repeat_(repeat) {
  THROW_CHECK_MSG(bgr_.type() == CV_8UC3 && !bgr_.empty(),
                  "texture must be a non-empty 8-bit BGR image");
  THROW_CHECK_MSG(alpha_.empty() || (alpha_.type() == CV_8UC1 && alpha_.size() == bgr_.size()),
                  "texture alpha must be 8-bit and the size of the image");
  packed_.resize(bgr_.total());
  for (int y = 0; y < bgr_.rows; ++y) {
    const uchar* row = bgr_.ptr<uchar>(y);
    for (int x = 0; x < bgr_.cols; ++x)
      packed_[static_cast<std::size_t>(y) * bgr_.cols + x] =
          row[3 * x] | (row[3 * x + 1] << 8) | (static_cast<std::uint32_t>(row[3 * x + 2]) << 16);
  }
  inv_w_ = 1.0f / static_cast<float>(bgr_.cols);
  inv_h_ = 1.0f / static_cast<float>(bgr_.rows);
}

Texture SolidTexture(const cv::Scalar& bgr) { return Texture(cv::Mat(4, 4, CV_8UC3, bgr)); }

Texture CheckerTexture(int size, int squares, const cv::Scalar& a, const cv::Scalar& b) {
  cv::Mat img(size, size, CV_8UC3, a);
  const int s = size / squares;
  for (int i = 0; i < squares; ++i)
    for (int j = 0; j < squares; ++j)
      if ((i + j) % 2) img(cv::Rect(j * s, i * s, s, s)).setTo(b);
  return Texture(img);
}

Texture StripeTexture(int width, int height, int stripes, const cv::Scalar& a,
                      const cv::Scalar& b) {
  cv::Mat img(height, width, CV_8UC3, a);
  const int s = width / (2 * stripes);
  for (int i = 0; i < stripes; ++i) img(cv::Rect((2 * i + 1) * s, 0, s, height)).setTo(b);
  return Texture(img);
}

Texture NoiseTexture(int size, const cv::Scalar& base, double contrast, double scale_px,
                     std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  // Sum of octaves of random grids resized smoothly, wrapping so the texture tiles.
  cv::Mat acc(size, size, CV_32F, cv::Scalar(0));
  double amplitude = 1.0, total = 0.0;
  for (double cell = scale_px; cell >= 2.0; cell /= 2.0, amplitude *= 0.55) {
    const int n = std::max(2, static_cast<int>(size / cell));
    cv::Mat grid(n, n, CV_32F);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) grid.at<float>(i, j) = u(rng);
    cv::Mat tiled, up;
    cv::copyMakeBorder(grid, tiled, 1, 1, 1, 1, cv::BORDER_WRAP);
    const double f = static_cast<double>(size) / n;
    cv::resize(tiled, up, cv::Size(), f, f, cv::INTER_CUBIC);
    const int off = static_cast<int>(std::round(f));
    acc += amplitude * up(cv::Rect(off, off, size, size));
    total += amplitude;
  }
  acc /= total;
  cv::Mat img(size, size, CV_8UC3);
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) {
      const float k = 1.0f + static_cast<float>(contrast) * 1.6f * acc.at<float>(i, j);
      for (int c = 0; c < 3; ++c)
        img.at<cv::Vec3b>(i, j)[c] = cv::saturate_cast<uchar>(base[c] * k);
    }
  return Texture(img);
}

Texture BrickTexture(int size, const cv::Scalar& brick, const cv::Scalar& mortar,
                     std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> shade(0.8, 1.15);
  cv::Mat img(size, size, CV_8UC3, mortar);
  const int rows = 8, cols = 4, bh = size / rows, bw = size / cols, m = std::max(1, size / 64);
  for (int r = 0; r < rows; ++r) {
    const int offset = (r % 2) * bw / 2;
    for (int c = -1; c < cols; ++c) {
      const double k = shade(rng);
      cv::Rect rect(c * bw + offset + m, r * bh + m, bw - 2 * m, bh - 2 * m);
      rect &= cv::Rect(0, 0, size, size);
      if (rect.area() > 0) img(rect).setTo(brick * k);
    }
  }
  Texture noise = NoiseTexture(size, cv::Scalar(128, 128, 128), 0.3, 8.0, seed + 1);
  cv::Mat out;
  cv::multiply(img, noise.Image(), out, 1.0 / 128.0);
  return Texture(out);
}

Texture WoodTexture(int size, std::uint64_t seed, const cv::Scalar& colour) {
  Texture noise = NoiseTexture(size, cv::Scalar(128, 128, 128), 1.0, 32.0, seed);
  cv::Mat img(size, size, CV_8UC3);
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) {
      const double n = noise.Image().at<cv::Vec3b>(i, j)[0] / 128.0 - 1.0;
      const double ring = 0.5 + 0.5 * std::sin(2 * 3.14159265 * (j * 12.0 / size + 2.0 * n));
      // Rings from 0.75 to 1.0 of the grain's brightest, which is `colour` / 0.875 (the mean).
      const double k = 0.75 + 0.25 * ring;
      img.at<cv::Vec3b>(i, j) = cv::Vec3b(cv::saturate_cast<uchar>(colour[0] / 0.875 * k),
                                          cv::saturate_cast<uchar>(colour[1] / 0.875 * k),
                                          cv::saturate_cast<uchar>(colour[2] / 0.875 * k));
    }
  return Texture(img);
}

Texture LoadTexture(const std::string& path) {
  cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  THROW_CHECK_MSG(!img.empty(), path << ": cannot read texture image");
  return Texture(img, cv::Mat(), false);
}

}  // namespace ag::sim
