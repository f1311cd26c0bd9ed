// CPU rasteriser for the simulator: textured triangle meshes, z-buffer, perspective-correct texture
// coordinates, ambient + directional Lambert lighting (per vertex), alpha holes, the camera model's
// intrinsics and radial distortion (core/geometry), and sensor noise. No GPU or display; fully
// deterministic: the same scene, camera and seed give bit-identical images.
// A Renderer holds scratch buffers and a distortion-map cache: one per thread.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/geometry/camera_model.h"
#include "core/sim/mesh.h"
#include "core/sim/texture.h"

namespace ag::sim {

struct Material {
  const Texture* texture = nullptr;                // required
  Eigen::Vector3f tint = Eigen::Vector3f::Ones();  // multiplies the texture (BGR)
  float ambient = 0.55f;                           // light on surfaces facing away from the lamp
  float diffuse = 0.55f;                           // added for surfaces facing the lamp
};

struct Instance {
  const Mesh* mesh = nullptr;
  Material material;
  Eigen::Isometry3f world_from_object = Eigen::Isometry3f::Identity();
  std::uint16_t id = 0;  // written to the id buffer (0 = background)
};

struct Lighting {
  Eigen::Vector3f direction_to_light = Eigen::Vector3f(0.3f, 0.8f, -0.5f).normalized();  // world
  float intensity = 1.0f;  // multiplies every surface's light (a dim or a bright room)
};

struct RenderOptions {
  float near_m = 0.01f;                            // near clipping plane, m
  cv::Scalar background = cv::Scalar(40, 40, 40);  // BGR where nothing is drawn
  double noise_sigma = 0.0;                        // Gaussian sensor noise, grey levels (0 = off)
  std::uint64_t noise_seed = 0;                    // seeds the noise (vary per frame and camera)
  bool want_depth = false;  // fill RenderResult::depth (camera z, m; 0 = empty)
  bool want_ids = false;    // fill RenderResult::ids (Instance::id per pixel)
};

struct RenderResult {
  cv::Mat bgr;    // CV_8UC3
  cv::Mat depth;  // CV_32FC1, when requested
  cv::Mat ids;    // CV_16UC1, when requested
};

class Renderer {
 public:
  RenderResult Render(const std::vector<Instance>& scene, const CameraIntrinsics& camera,
                      const Eigen::Isometry3d& world_from_camera, const Lighting& lighting,
                      const RenderOptions& options);
  // Adds the Gaussian sensor noise Render applies (for images composed after rendering).
  void AddSensorNoise(cv::Mat* bgr, double sigma, std::uint64_t seed);

 private:
  struct DistortionMap {
    CameraIntrinsics pinhole;  // the undistorted render: same focal lengths, larger canvas
    cv::Mat map_x, map_y;      // distorted pixel -> pinhole canvas pixel
  };
  const DistortionMap& MapFor(const CameraIntrinsics& camera);
  const std::vector<std::int16_t>& NoiseTable(double sigma, std::size_t samples);
  void Rasterise(const std::vector<Instance>& scene, const CameraIntrinsics& pinhole,
                 const Eigen::Isometry3d& world_from_camera, const Lighting& lighting,
                 const RenderOptions& options, bool want_ids);

  // Scratch buffers, reused between frames.
  cv::Mat colour_;  // CV_8UC3
  cv::Mat inv_z_;   // CV_32F: 1/z of the nearest surface (0 = empty)
  cv::Mat ids_;     // CV_16U
  std::vector<Eigen::Vector3f> cam_points_;
  std::vector<float> light_;
  std::vector<std::size_t> order_;
  std::vector<std::int16_t> noise_table_;
  double noise_sigma_ = -1.0;
  std::map<std::vector<double>, DistortionMap> maps_;
};

}  // namespace ag::sim
