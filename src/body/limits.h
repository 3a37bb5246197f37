// Joint limits: angle ranges for hinge and Euler joints, reach cones with varying twist limits for the
// shoulder and wrist (Wilhelms & Van Gelder, "Fast and easy reach-cone joint limits", 2001).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>

#include "body/math.h"

namespace coverbal::body {

enum class LimitKind : std::uint8_t { kFree, kHinge, kEuler, kReachCone };

struct AngleRange {
  float min = 0.0f;  // radians
  float max = 0.0f;
  bool contains(float a, float tolerance = 0.0f) const {
    return a >= min - tolerance && a <= max + tolerance;
  }
  // Angles live on the circle: outside the range, the nearer bound is the one the shorter way round
  // (an elbow's [0, 145] degrees clamps -179 degrees to 145, not 0). NaN stays NaN.
  float clamp(float a) const {
    if (contains(a)) return a;
    return std::abs(wrap_angle(min - a)) <= std::abs(wrap_angle(a - max)) ? min : max;
  }
  float excess(float a) const {
    if (contains(a)) return 0.0f;
    return std::min(std::abs(wrap_angle(min - a)), std::abs(wrap_angle(a - max)));
  }
};

// One rotational degree of freedom about a fixed unit axis of the joint's parent frame.
struct HingeLimit {
  Vec3 axis = Vec3::UnitX();
  AngleRange range;

  float angle(const Quat& q) const { return twist_angle(q, axis); }
  Quat rotation(float angle) const { return axis_angle(axis, angle); }
  float violation(const Quat& q) const;
  Quat clamp(const Quat& q) const { return rotation(range.clamp(angle(q))); }
};

// One to three Euler angles about the parent frame's coordinate axes, applied in order:
// R = R_axis[0](a0) * R_axis[1](a1) * R_axis[2](a2). Axes beyond `count` are locked at zero.
struct EulerLimit {
  int count = 3;
  std::array<std::uint8_t, 3> axis = {2, 0, 1};  // 0 x, 1 y, 2 z; all three distinct
  std::array<AngleRange, 3> range{};

  // The three angles of q in this order (Tait-Bryan decomposition), free ones first.
  std::array<float, 3> angles(const Quat& q) const;
  Quat rotation(std::span<const float> angles) const;  // missing angles are zero
  float violation(const Quat& q) const;
  Quat clamp(const Quat& q) const;
};

// A reach cone: the joint's bone axis (its rest direction in the parent frame) may point anywhere inside a
// spherical polygon of boundary directions around a center direction; the twist about the bone may vary
// over the cone, given at the center and at each boundary direction and interpolated barycentrically in
// the sector between them. Twist is measured from a frame carried from the center along the great circle
// to the current direction, so it is smooth everywhere inside the cone (its only singularity, the direction
// opposite the center, lies outside).
class ReachCone {
 public:
  static constexpr int kMaxBoundary = 16;

  ReachCone() = default;
  // Validates the polygon (throws coverbal::Error): 3..16 directions, counter-clockwise about the center,
  // every sector smaller than a hemisphere, the center inside, the axis inside.
  ReachCone(const Vec3& axis, const Vec3& center, AngleRange center_twist, std::span<const Vec3> boundary,
            std::span<const AngleRange> boundary_twist);

  const Vec3& axis() const { return axis_; }
  const Vec3& center() const { return center_; }
  int boundary_size() const { return n_; }
  const Vec3& boundary(int i) const { return boundary_[i]; }
  AngleRange boundary_twist(int i) const { return boundary_twist_[i]; }
  AngleRange center_twist() const { return center_twist_; }

  // Is the unit direction inside (or on) the polygon, allowing `tolerance` radians outside?
  bool contains(const Vec3& d, float tolerance = 0.0f) const;
  // 0 inside; otherwise the angle to the nearest boundary direction.
  float outside_angle(const Vec3& d) const;
  // The unit direction inside the polygon nearest to d (d itself when inside).
  Vec3 nearest_inside(const Vec3& d) const;
  // The twist range at direction d, interpolated over the sector holding d (d is clamped into the cone).
  AngleRange twist_range(const Vec3& d) const;

  // Swing-twist decomposition of a joint rotation: its swing direction q * axis and its twist.
  float twist(const Quat& q, const Vec3& direction) const;
  Quat compose(const Vec3& direction, float twist) const;

  // Is q within the limits (direction inside the cone, twist within its range there)? The fast test of the
  // per-frame paths: one sector lookup, no projection.
  bool admits(const Quat& q) const;
  // A signed, continuous measure of how far inside the limits q is: > 0 inside, < 0 outside, 0 on the
  // boundary (the smaller of the center's barycentric weight in the direction's sector and the radians
  // to the nearer twist limit). Root-finding on it locates limit boundaries quickly.
  // `sector_hint` (in/out) is the sector to try first, as found by the previous call: successive calls on
  // nearby rotations then skip the search.
  float margin(const Quat& q, int* sector_hint = nullptr) const;
  float violation(const Quat& q) const;  // radians outside the cone plus radians outside the twist range
  Quat clamp(const Quat& q) const;       // the nearest rotation within the limits (swing first, then twist)

 private:
  // The sector holding d and its barycentric weights (center, boundary i, boundary i+1); -1 if none.
  int sector(const Vec3& d, Vec3* weights, int hint = -1) const;

  Vec3 axis_ = -Vec3::UnitY();
  Vec3 center_ = -Vec3::UnitY();
  Quat center_from_axis_ = Quat::Identity();
  // For twist(): (C^-1 * r) along the axis = r.vec . twist_axis_ - r.w * twist_offset_, C =
  // center_from_axis_.
  Vec3 twist_axis_ = -Vec3::UnitY();
  float twist_offset_ = 0.0f;
  AngleRange center_twist_;
  int n_ = 0;
  std::array<Vec3, kMaxBoundary> boundary_{};
  std::array<AngleRange, kMaxBoundary> boundary_twist_{};
  std::array<Vec3, kMaxBoundary> edge_normal_{};     // unit b_i x b_{i+1}, towards the center
  std::array<Vec3, kMaxBoundary> wedge_normal_{};    // center x b_i: d is past boundary i when positive
  std::array<Mat3, kMaxBoundary> sector_inverse_{};  // inverse of [center, b_i, b_{i+1}]
  // Fast acceptance: every direction within the inscribed cap (cos of its radius about the center) is
  // inside, and every twist within the intersection of all twist ranges is allowed everywhere.
  float inscribed_cos_ = 1.0f;
  AngleRange common_twist_;
};

}  // namespace coverbal::body
