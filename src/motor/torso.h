// The torso as trajectory formation sees it: an axis-aligned box in the body frame (Kopp & Wachsmuth 2004:
// "checking each guiding stroke for collisions with the torso (approximated by a bounding box)").
#pragma once

#include <Eigen/Core>

namespace coverbal::motor {

using Vec3d = Eigen::Vector3d;

struct TorsoBox {
  Vec3d min = Vec3d::Zero();
  Vec3d max = Vec3d::Zero();

  // Is p inside the box grown by `margin` on every side (strictly inside: a point on the surface is out)?
  bool contains(const Vec3d& p, double margin = 0.0) const;
  // How deep p lies inside the grown box: the distance to its nearest face other than the back (negative
  // or zero when p is outside).
  double depth(const Vec3d& p, double margin = 0.0) const;
  // Does the segment a-b pass through the grown box? If so, *enter and *leave (when given) receive the
  // segment parameters in [0, 1] of its part inside.
  bool intersects(const Vec3d& a, const Vec3d& b, double margin = 0.0, double* enter = nullptr,
                  double* leave = nullptr) const;
  // The point outside the grown box nearest to p through one of its faces other than the back (-z): the
  // wrist goes around the torso in front, beside or above it, never behind. p itself when already outside.
  Vec3d push_out(const Vec3d& p, double margin) const;
  // A via point that takes the wrist from a to b around the box grown by `margin`: the point m (on or near
  // the segment, inside the box) moved out across one face or one edge (two adjacent faces, not the back)
  // to `offset` beyond the box, chosen so that neither a-via nor via-b passes through the grown box, the
  // shortest such detour. When none clears both pieces, m pushed out through its nearest face.
  Vec3d detour(const Vec3d& a, const Vec3d& b, const Vec3d& m, double margin, double offset) const;
};

}  // namespace coverbal::motor
