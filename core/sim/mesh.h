// Triangle meshes for the simulator: vertices with normals and texture coordinates (in texels of
// the mesh's texture), and builders for the shapes the virtual world is made of. Object frame
// conventions: y up; shapes are centred on their origin unless a builder says otherwise.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace ag::sim {

struct Vertex {
  Eigen::Vector3f position;
  Eigen::Vector3f normal;  // unit, outward
  Eigen::Vector2f uv;      // texture coordinates in texels (u right, v down)
};

struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside

  void Append(const Mesh& other);
  // Bounding sphere radius about the origin (for culling).
  float Radius() const;
};

// Maps a point and normal on a surface (object frame) to texture coordinates.
using UvFunction =
    std::function<Eigen::Vector2f(const Eigen::Vector3f& p, const Eigen::Vector3f& n)>;

// Ellipsoid with semi-axes (a, b, c) along (x, y, z); `rings` latitude bands, `segments`
// longitudes. Texture coordinates from `uv` (default: longitude/latitude over a 256x256 texture).
Mesh MakeEllipsoid(const Eigen::Vector3f& semi_axes, int rings, int segments,
                   const UvFunction& uv = {});
// Part of an ellipsoid between two longitudes (radians; longitude 0 faces +z, pi/2 faces +x), with
// its own vertices, so that two parts can carry different texture mappings without a smeared seam.
Mesh MakeEllipsoidPart(const Eigen::Vector3f& semi_axes, int rings, int segments, float lon_start,
                       float lon_end, const UvFunction& uv);
// Axis-aligned box of full size (w, h, d); each face mapped over `texels_per_m`.
Mesh MakeBox(const Eigen::Vector3f& size, float texels_per_m);
// Closed cylinder, axis along y, from y = 0 to y = height; side texture wraps once around a texture
// of `texture_width` texels; caps use the texture's centre.
Mesh MakeCylinder(float radius, float height, int segments, float texture_width,
                  float texture_height);
// Rectangle in the object's x-y plane facing +z, full size (w, h), texture over (tw, th) texels.
Mesh MakeQuad(float width, float height, float texture_width, float texture_height);

}  // namespace ag::sim
