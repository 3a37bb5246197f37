#include "body/limits.h"

#include <string>

#include "common/error.h"

namespace coverbal::body {

float HingeLimit::violation(const Quat& q) const {
  // Rotation off the axis (swing) counts fully, as does angle outside the range.
  const float a = angle(q);
  const float off_axis = rotation_distance(q, rotation(a));
  return off_axis + range.excess(a);
}

namespace {

Quat basis_rotation(int axis, float angle) { return axis_angle(Vec3::Unit(axis), angle); }

}  // namespace

std::array<float, 3> EulerLimit::angles(const Quat& q) const {
  // R = R_i(a) R_j(b) R_k(c) with i, j, k distinct; s = +1 for cyclic (i, j, k), -1 otherwise.
  const int i = axis[0], j = axis[1], k = axis[2];
  const float s = ((j - i + 3) % 3 == 1) ? 1.0f : -1.0f;
  const Mat3 m = q.toRotationMatrix();
  const float sb = clampf(s * m(i, k), -1.0f, 1.0f);
  std::array<float, 3> out{};
  out[1] = std::asin(sb);
  if (std::abs(sb) < 0.99999f) {
    out[0] = std::atan2(-s * m(j, k), m(k, k));
    out[2] = std::atan2(-s * m(i, j), m(i, i));
  } else {
    // Gimbal lock: put the whole remaining rotation into the first angle.
    out[0] = std::atan2(s * m(k, j), m(j, j));
    out[2] = 0.0f;
  }
  return out;
}

Quat EulerLimit::rotation(std::span<const float> a) const {
  Quat q = Quat::Identity();
  for (int n = 0; n < 3; ++n) {
    const float v = n < static_cast<int>(a.size()) ? a[n] : 0.0f;
    if (v != 0.0f) q = q * basis_rotation(axis[n], v);
  }
  return q;
}

float EulerLimit::violation(const Quat& q) const {
  const auto a = angles(q);
  float excess = 0.0f;
  for (int n = 0; n < count; ++n) excess += range[n].excess(a[n]);
  // Rotation about locked axes shows as the distance to the nearest rotation with only the free angles.
  std::array<float, 3> free{};
  for (int n = 0; n < count; ++n) free[n] = a[n];
  return excess + rotation_distance(q, rotation(free));
}

Quat EulerLimit::clamp(const Quat& q) const {
  const auto a = angles(q);
  std::array<float, 3> c{};
  for (int n = 0; n < count; ++n) c[n] = range[n].clamp(a[n]);
  return rotation(c);
}

ReachCone::ReachCone(const Vec3& axis, const Vec3& center, AngleRange center_twist,
                     std::span<const Vec3> boundary, std::span<const AngleRange> boundary_twist)
    : axis_(axis.normalized()), center_(center.normalized()), center_twist_(center_twist) {
  if (boundary.size() < 3 || boundary.size() > kMaxBoundary || boundary.size() != boundary_twist.size()) {
    throw Error("reach cone: needs 3 to 16 boundary directions, each with a twist range");
  }
  n_ = static_cast<int>(boundary.size());
  for (int i = 0; i < n_; ++i) {
    boundary_[i] = boundary[i].normalized();
    boundary_twist_[i] = boundary_twist[i];
    if (boundary_twist[i].min > boundary_twist[i].max) throw Error("reach cone: twist range with min > max");
  }
  if (center_twist.min > center_twist.max) throw Error("reach cone: center twist range with min > max");
  for (int i = 0; i < n_; ++i) {
    const Vec3& a = boundary_[i];
    const Vec3& b = boundary_[(i + 1) % n_];
    const Vec3 e = a.cross(b);
    if (center_.dot(e) <= 1e-3f || center_.cross(a).dot(b) <= 1e-3f) {
      throw Error("reach cone: boundary direction " + std::to_string(i) +
                  " is not counter-clockwise about the center within a hemisphere");
    }
    edge_normal_[i] = e.normalized();
    wedge_normal_[i] = center_.cross(a);
    Mat3 m;
    m.col(0) = center_;
    m.col(1) = a;
    m.col(2) = b;
    sector_inverse_[i] = m.inverse();
  }
  // Each step is counter-clockwise; together they must go round the center once (a star polygon, such as a
  // pentagram's order, goes round twice and its sectors overlap).
  float turn = 0.0f;
  for (int i = 0; i < n_; ++i) {
    const Vec3 a = boundary_[i] - boundary_[i].dot(center_) * center_;
    const Vec3 b = boundary_[(i + 1) % n_] - boundary_[(i + 1) % n_].dot(center_) * center_;
    turn += std::atan2(center_.dot(a.cross(b)), a.dot(b));
  }
  if (std::abs(turn - 2.0f * kPi) > 1e-2f) {
    throw Error("reach cone: the boundary directions must go round the center exactly once");
  }
  // The cap about the center that no edge's great circle cuts lies inside the polygon.
  float radius = kPi;
  common_twist_ = center_twist_;
  for (int i = 0; i < n_; ++i) {
    radius = std::min(radius, std::asin(clampf(center_.dot(edge_normal_[i]), -1.0f, 1.0f)));
    common_twist_.min = std::max(common_twist_.min, boundary_twist_[i].min);
    common_twist_.max = std::min(common_twist_.max, boundary_twist_[i].max);
  }
  inscribed_cos_ = std::cos(std::max(0.0f, radius) * 0.999f);
  if (center_.dot(axis_) < -0.999f) throw Error("reach cone: the axis is opposite the center");
  center_from_axis_ = shortest_rotation(axis_, center_);
  twist_axis_ = center_from_axis_.w() * axis_ - axis_.cross(center_from_axis_.vec());
  twist_offset_ = center_from_axis_.vec().dot(axis_);
  if (!contains(axis_, 1e-4f)) throw Error("reach cone: the rest direction (axis) lies outside the cone");
}

int ReachCone::sector(const Vec3& d, Vec3* weights, int hint) const {
  if (hint >= 0 && hint < n_) {
    const Vec3 w = sector_inverse_[hint] * d;
    if (w.y() >= 0.0f && w.z() >= 0.0f) {
      if (weights) *weights = w;
      return hint;
    }
  }
  // d lies in wedge i when it is past boundary direction i but not past i + 1 (counter-clockwise about the
  // center); the barycentric weights then confirm it (both boundary weights non-negative).
  float past_first = wedge_normal_[0].dot(d);
  float past = past_first;
  for (int i = 0; i < n_; ++i) {
    const float past_next = i + 1 < n_ ? wedge_normal_[i + 1].dot(d) : past_first;
    if (past >= 0.0f && past_next <= 0.0f) {
      const Vec3 w = sector_inverse_[i] * d;
      if (w.y() >= -1e-6f && w.z() >= -1e-6f) {
        if (weights) *weights = w;
        return i;
      }
    }
    past = past_next;
  }
  // Only directions (nearly) opposite the center fall through the wedges' sign test.
  for (int i = 0; i < n_; ++i) {
    const Vec3 w = sector_inverse_[i] * d;
    if (w.y() >= -1e-6f && w.z() >= -1e-6f) {
      if (weights) *weights = w;
      return i;
    }
  }
  return -1;
}

bool ReachCone::admits(const Quat& q) const {
  const Vec3 d = q * axis_;
  if (d.dot(center_) >= inscribed_cos_ && common_twist_.min <= common_twist_.max) {
    const float t = twist(q, d);
    if (t >= common_twist_.min && t <= common_twist_.max) return true;
  }
  Vec3 w;
  const int i = sector(d, &w);
  if (i < 0 || w.x() < 0.0f) return false;
  w = w.cwiseMax(0.0f);
  w /= w.sum();
  const AngleRange& a = boundary_twist_[i];
  const AngleRange& b = boundary_twist_[(i + 1) % n_];
  const float t = twist(q, d);
  return t >= w.x() * center_twist_.min + w.y() * a.min + w.z() * b.min &&
         t <= w.x() * center_twist_.max + w.y() * a.max + w.z() * b.max;
}

bool ReachCone::contains(const Vec3& d, float tolerance) const {
  Vec3 w;
  const int i = sector(d, &w);
  if (i >= 0 && w.x() >= 0.0f) return true;
  return tolerance > 0.0f && outside_angle(d) <= tolerance;
}

Vec3 ReachCone::nearest_inside(const Vec3& d) const {
  Vec3 w;
  const int s = sector(d, &w);
  if (s >= 0 && w.x() >= 0.0f) return d;
  Vec3 best = boundary_[0];
  float best_dot = -2.0f;
  for (int i = 0; i < n_; ++i) {
    const Vec3& a = boundary_[i];
    const Vec3& b = boundary_[(i + 1) % n_];
    if (a.dot(d) > best_dot) {
      best_dot = a.dot(d);
      best = a;
    }
    const Vec3& n = edge_normal_[i];
    Vec3 p = d - d.dot(n) * n;
    const float len = p.norm();
    if (len < 1e-7f) continue;
    p /= len;
    if (a.cross(p).dot(n) >= 0.0f && p.cross(b).dot(n) >= 0.0f && p.dot(d) > best_dot) {
      best_dot = p.dot(d);
      best = p;
    }
  }
  return best;
}

float ReachCone::outside_angle(const Vec3& d) const {
  const Vec3 p = nearest_inside(d);
  return p == d ? 0.0f : angle_between(p, d);
}

AngleRange ReachCone::twist_range(const Vec3& d_in) const {
  Vec3 w;
  int i = sector(d_in, &w);
  if (i < 0 || w.x() < 0.0f) {
    i = sector(nearest_inside(d_in), &w);
    if (i < 0) return center_twist_;
  }
  w = w.cwiseMax(0.0f);
  const float sum = w.sum();
  if (sum <= 0.0f) return center_twist_;
  w /= sum;
  const AngleRange& a = boundary_twist_[i];
  const AngleRange& b = boundary_twist_[(i + 1) % n_];
  return {w.x() * center_twist_.min + w.y() * a.min + w.z() * b.min,
          w.x() * center_twist_.max + w.y() * a.max + w.z() * b.max};
}

float ReachCone::twist(const Quat& q, const Vec3& direction) const {
  // The twist of frame^-1 * q about the axis, frame = S * C with S the shortest rotation from the center to
  // the direction and C = center_from_axis_. Only the scalar part and the part along the axis of
  // C^-1 * (S^-1 * q) are needed (twist_axis_ and twist_offset_ hold C's share of them), and the angle is
  // scale-invariant: S is left unnormalized.
  const float w_s = 1.0f + center_.dot(direction);
  const Quat s = w_s < 1e-6f ? shortest_rotation(center_, direction) : [&] {
    const Vec3 c = center_.cross(direction);
    return Quat(w_s, c.x(), c.y(), c.z());
  }();
  const Quat r = s.conjugate() * q;
  const float w = center_from_axis_.w() * r.w() + center_from_axis_.vec().dot(r.vec());
  const float along = r.vec().dot(twist_axis_) - r.w() * twist_offset_;
  return w >= 0.0f ? 2.0f * fast_atan2(along, w) : 2.0f * fast_atan2(-along, -w);
}

Quat ReachCone::compose(const Vec3& direction, float twist) const {
  return shortest_rotation(center_, direction) * center_from_axis_ * axis_angle(axis_, twist);
}

float ReachCone::margin(const Quat& q, int* sector_hint) const {
  const Vec3 d = q * axis_;
  Vec3 w;
  const int i = sector(d, &w, sector_hint ? *sector_hint : -1);
  if (sector_hint) *sector_hint = i;
  if (i < 0) return -1.0f;
  const float swing = w.x();
  // Clearly outside the cone: the twist cannot matter to the sign, and callers only need the value to be
  // continuous near the boundary.
  if (swing < -0.05f) return swing;
  const Vec3 v = w.cwiseMax(0.0f) / w.cwiseMax(0.0f).sum();
  const AngleRange& a = boundary_twist_[i];
  const AngleRange& b = boundary_twist_[(i + 1) % n_];
  const float t = twist(q, d);
  const float lo = v.x() * center_twist_.min + v.y() * a.min + v.z() * b.min;
  const float hi = v.x() * center_twist_.max + v.y() * a.max + v.z() * b.max;
  return std::min(swing, std::min(t - lo, hi - t));
}

float ReachCone::violation(const Quat& q) const {
  const Vec3 d = q * axis_;
  const Vec3 inside = nearest_inside(d);
  const float swing_out = inside == d ? 0.0f : angle_between(inside, d);
  const Quat q_in = swing_out > 0.0f ? shortest_rotation(d, inside) * q : q;
  return swing_out + twist_range(inside).excess(twist(q_in, inside));
}

Quat ReachCone::clamp(const Quat& q) const {
  const Vec3 d = q * axis_;
  const Vec3 inside = nearest_inside(d);
  Quat q_in = inside == d ? q : shortest_rotation(d, inside) * q;
  const float t = twist(q_in, inside);
  const AngleRange r = twist_range(inside);
  if (r.contains(t)) return q_in;
  return compose(inside, r.clamp(t));
}

}  // namespace coverbal::body
