#include "motor/hand.h"

namespace coverbal::motor {

using body::Quat;
using body::Vec3;

Quat hand_orientation(ik::Side side, const Vec3& palm_normal, const Vec3& finger_direction) {
  const Vec3 rest_palm = side == ik::Side::kRight ? Vec3(Vec3::UnitX()) : Vec3(-Vec3::UnitX());
  const Vec3 rest_finger = -Vec3::UnitY();
  Vec3 n = palm_normal.norm() > 1e-6f ? Vec3(palm_normal.normalized()) : rest_palm;
  auto perpendicular = [&](const Vec3& v) { return Vec3(v - v.dot(n) * n); };
  Vec3 f = perpendicular(finger_direction);
  if (f.norm() < 1e-4f) f = perpendicular(rest_finger);
  if (f.norm() < 1e-4f) f = perpendicular(Vec3::UnitZ());
  f.normalize();
  // The rotation taking the rest frame (palm, finger, palm x finger) onto the goal frame.
  body::Mat3 rest, goal;
  rest << rest_palm, rest_finger, rest_palm.cross(rest_finger);
  goal << n, f, n.cross(f);
  return Quat(goal * rest.transpose()).normalized();
}

}  // namespace coverbal::motor
