// The small rotation vocabulary every body job shares: vectors, quaternions, swing-twist decomposition.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace coverbal::body {

using Vec3 = Eigen::Vector3f;
using Quat = Eigen::Quaternionf;
using Mat3 = Eigen::Matrix3f;

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kDegToRad = kPi / 180.0f;
inline constexpr float kRadToDeg = 180.0f / kPi;

// Wraps an angle into (-pi, pi].
inline float wrap_angle(float a) {
  if (a > -kPi && a <= kPi) return a;  // the common case, without a division
  a = std::remainder(a, 2.0f * kPi);
  return a <= -kPi ? a + 2.0f * kPi : a;
}

inline float clampf(float v, float lo, float hi) { return v < lo ? lo : (v > hi ? hi : v); }

// atan2 to within 1.3e-7 rad (float precision), several times cheaper than libm's: an odd minimax
// polynomial of degree 15 for atan on [0, 1], folded into the octants. atan2(0, 0) = 0.
inline float fast_atan2(float y, float x) {
  const float ax = std::abs(x), ay = std::abs(y);
  const float hi = ax > ay ? ax : ay;
  if (hi == 0.0f) return 0.0f;
  const float t = (ax > ay ? ay : ax) / hi;
  const float t2 = t * t;
  float a = -0.004054548f;
  a = a * t2 + 0.0218628936f;
  a = a * t2 - 0.0559122434f;
  a = a * t2 + 0.0964219209f;
  a = a * t2 - 0.13908628f;
  a = a * t2 + 0.199465655f;
  a = a * t2 - 0.333298608f;
  a = a * t2 + 0.999999336f;
  a *= t;
  if (ay > ax) a = 1.57079632679f - a;
  if (x < 0.0f) a = 3.14159265359f - a;
  return y < 0.0f ? -a : a;
}

// Angle in [0, pi] between unit vectors, robust near 0 and pi (atan2 of |a x b| and a.b).
inline float angle_between(const Vec3& a, const Vec3& b) { return fast_atan2(a.cross(b).norm(), a.dot(b)); }

// The shortest rotation taking unit vector `from` to unit vector `to`. Where they are opposite, any
// half turn about an axis perpendicular to `from` (callers keep away from that case).
inline Quat shortest_rotation(const Vec3& from, const Vec3& to) {
  const float w = 1.0f + from.dot(to);
  if (w < 1e-6f) {
    Vec3 axis = std::abs(from.x()) < 0.9f ? Vec3::UnitX().cross(from) : Vec3::UnitY().cross(from);
    axis.normalize();
    return Quat(0.0f, axis.x(), axis.y(), axis.z());
  }
  const Vec3 c = from.cross(to);
  return Quat(w, c.x(), c.y(), c.z()).normalized();
}

// Signed angle of the twist of q about the unit axis a (the swing-twist decomposition q = swing * twist).
inline float twist_angle(const Quat& q, const Vec3& a) {
  const float s = q.vec().dot(a);
  // q and -q are the same rotation: taking w >= 0 puts the angle in [-pi, pi] without wrapping.
  return q.w() >= 0.0f ? 2.0f * fast_atan2(s, q.w()) : 2.0f * fast_atan2(-s, -q.w());
}

inline Quat axis_angle(const Vec3& unit_axis, float angle) {
  const float h = 0.5f * angle;
  const float s = std::sin(h);
  return Quat(std::cos(h), unit_axis.x() * s, unit_axis.y() * s, unit_axis.z() * s);
}

// Rotation angle in [0, pi] of the relative rotation between two unit quaternions.
// Computed from the relative rotation's vector part: acos of a dot product loses float precision near 0.
inline float rotation_distance(const Quat& a, const Quat& b) {
  const Quat r = a.conjugate() * b;
  return 2.0f * fast_atan2(r.vec().norm(), std::abs(r.w()));
}

}  // namespace coverbal::body
