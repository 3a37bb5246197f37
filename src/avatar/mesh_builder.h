// Internal to src/avatar: assembling a SkinnedMesh from lofted rings (capsules, ellipsoids, the torso) and
// grids (eyelids), with skin weights that blend joints.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "avatar/avatar.h"

namespace coverbal::avatar::detail {

// Up to four joint influences; add() merges a joint already present and keeps the four strongest.
struct Skin {
  std::array<int, 4> joint = {-1, -1, -1, -1};
  std::array<float, 4> weight = {0, 0, 0, 0};

  static Skin of(int j) {
    Skin s;
    s.add(j, 1.0f);
    return s;
  }
  Skin& add(int j, float w);
  // (1 - t) * a + t * b.
  static Skin mix(const Skin& a, const Skin& b, float t);
};

// One cross-section of a loft: the points center + ru cos(a) u + rv sin(a) v (a superellipse for
// exponents above 2). Radii both zero make a pole: one vertex closing the loft.
struct Ring {
  body::Vec3 center;
  body::Vec3 u, v;
  float ru = 0.0f, rv = 0.0f;
  Skin skin;
};

class MeshBuilder {
 public:
  explicit MeshBuilder(SkinnedMesh* mesh) : mesh_(mesh) {}
  SkinnedMesh& mesh() { return *mesh_; }

  std::uint32_t vertex(const body::Vec3& p, const body::Vec3& color, const Skin& skin);
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);

  // Starts a named part; it holds every vertex added until the next begin_part or finish.
  void begin_part(std::string name);

  // A tube through the rings in order, `segments` vertices around, closed wherever a ring is a pole.
  // Faces point away from the ring centers. Two coincident rings in a row make a seam: nothing is spanned
  // between them. Returns the index of its first vertex.
  std::uint32_t loft(std::span<const Ring> rings, int segments, const body::Vec3& color,
                     float exponent = 2.0f);

  // A rows x cols grid of vertices (row-major, already added), triangulated so that faces point along
  // `outward` on average.
  void grid(std::uint32_t first, int rows, int cols, const body::Vec3& outward);

  // A tapered capsule from a to b: radii r0 at a and r1 at b across `width_axis` (any axis when zero),
  // flattened by flatten[i] across the other axis, with rounded ends; skin(s) gives the weights at s in
  // [0, 1] along it.
  template <class SkinAt>
  void capsule(const body::Vec3& a, const body::Vec3& b, float r0, float r1, std::array<float, 2> flatten,
               const body::Vec3& width_axis, const body::Vec3& color, SkinAt skin);

  // An ellipsoid with the given radii along x, y, z.
  void ellipsoid(const body::Vec3& center, const body::Vec3& radii, const body::Vec3& color, const Skin& skin,
                 int segments = 16, int rings = 10);

  // Normals (area-weighted over each vertex's triangles), weights normalized, parts closed.
  void finish();

 private:
  void close_part();
  SkinnedMesh* mesh_;
  bool part_open_ = false;
};

// Linear RGB from an sRGB colour in [0, 1].
body::Vec3 linear_from_srgb(const body::Vec3& srgb);

// Segments around a tube of radius r: about one every 12 mm, 8 to 40.
int segments_for_radius(float r);

// Two unit vectors completing d to a right-handed frame (u, v, d); u is `hint` made perpendicular to d when
// that is possible.
void perpendicular_frame(const body::Vec3& d, const body::Vec3& hint, body::Vec3* u, body::Vec3* v);

template <class SkinAt>
void MeshBuilder::capsule(const body::Vec3& a, const body::Vec3& b, float r0, float r1,
                          std::array<float, 2> flatten, const body::Vec3& width_axis, const body::Vec3& color,
                          SkinAt skin) {
  using body::Vec3;
  Vec3 d = b - a;
  const float length = d.norm();
  d = length > 1e-6f ? Vec3(d / length) : Vec3(Vec3::UnitY());
  Vec3 u, v;
  perpendicular_frame(d, width_axis, &u, &v);
  const int segments = segments_for_radius(std::max(r0, r1));
  const int cap_rings = std::max(r0, r1) > 0.02f ? 4 : 3;
  const int body_rings = std::max(2, static_cast<int>(std::ceil(length / 0.035f))) + 1;
  std::vector<Ring> rings;
  const float cap0 = r0 * std::min(1.0f, flatten[0]);
  const float cap1 = r1 * std::min(1.0f, flatten[1]);
  rings.push_back({a - d * cap0, u, v, 0.0f, 0.0f, skin(0.0f)});
  for (int i = 1; i < cap_rings; ++i) {
    const float phi = 0.5f * body::kPi * static_cast<float>(i) / cap_rings;
    rings.push_back({a - d * (cap0 * std::cos(phi)), u, v, r0 * std::sin(phi),
                     r0 * flatten[0] * std::sin(phi), skin(0.0f)});
  }
  for (int i = 0; i < body_rings; ++i) {
    const float s = static_cast<float>(i) / (body_rings - 1);
    const float r = r0 + (r1 - r0) * s;
    const float f = flatten[0] + (flatten[1] - flatten[0]) * s;
    rings.push_back({a + d * (length * s), u, v, r, r * f, skin(s)});
  }
  for (int i = cap_rings - 1; i >= 1; --i) {
    const float phi = 0.5f * body::kPi * static_cast<float>(i) / cap_rings;
    rings.push_back({b + d * (cap1 * std::cos(phi)), u, v, r1 * std::sin(phi),
                     r1 * flatten[1] * std::sin(phi), skin(1.0f)});
  }
  rings.push_back({b + d * cap1, u, v, 0.0f, 0.0f, skin(1.0f)});
  loft(rings, segments, color);
}

}  // namespace coverbal::avatar::detail
