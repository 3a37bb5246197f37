#include "motor/torso.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coverbal::motor {
namespace {

// The faces a detour may pass through: +x, -x, +y, -y, +z (the back, -z, is not one of them).
struct Face {
  int axis;
  bool upper;
};
constexpr Face kFaces[] = {{0, true}, {0, false}, {1, true}, {1, false}, {2, true}};

}  // namespace

bool TorsoBox::contains(const Vec3d& p, double margin) const {
  for (int i = 0; i < 3; ++i) {
    if (!(p[i] > min[i] - margin && p[i] < max[i] + margin)) return false;
  }
  return true;
}

double TorsoBox::depth(const Vec3d& p, double margin) const {
  if (!contains(p, margin)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (const Face& f : kFaces) {
    d = std::min(d, f.upper ? max[f.axis] + margin - p[f.axis] : p[f.axis] - (min[f.axis] - margin));
  }
  return d;
}

bool TorsoBox::intersects(const Vec3d& a, const Vec3d& b, double margin, double* enter, double* leave) const {
  // Slab clipping of the segment a + s (b - a), s in [0, 1].
  double s0 = 0.0, s1 = 1.0;
  const Vec3d d = b - a;
  for (int i = 0; i < 3; ++i) {
    const double lo = min[i] - margin, hi = max[i] + margin;
    if (std::abs(d[i]) < 1e-15) {
      if (!(a[i] > lo && a[i] < hi)) return false;
      continue;
    }
    double t0 = (lo - a[i]) / d[i], t1 = (hi - a[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    s0 = std::max(s0, t0);
    s1 = std::min(s1, t1);
    if (!(s0 < s1)) return false;
  }
  if (enter) *enter = s0;
  if (leave) *leave = s1;
  return true;
}

Vec3d TorsoBox::push_out(const Vec3d& p, double margin) const {
  if (!contains(p, margin)) return p;
  double best = std::numeric_limits<double>::infinity();
  Vec3d out = p;
  for (const Face& f : kFaces) {
    const double plane = f.upper ? max[f.axis] + margin : min[f.axis] - margin;
    const double d = std::abs(plane - p[f.axis]);
    if (d < best) {
      best = d;
      out = p;
      out[f.axis] = plane;
    }
  }
  return out;
}

Vec3d TorsoBox::detour(const Vec3d& a, const Vec3d& b, const Vec3d& m, double margin, double offset) const {
  constexpr int kFaceCount = sizeof(kFaces) / sizeof(kFaces[0]);
  double best = std::numeric_limits<double>::infinity();
  Vec3d via = push_out(m, offset);
  auto place = [&](Vec3d& v, const Face& f) {
    v[f.axis] = f.upper ? max[f.axis] + offset : min[f.axis] - offset;
  };
  auto consider = [&](const Vec3d& v) {
    if (intersects(a, v, margin) || intersects(v, b, margin)) return;
    const double cost = (v - a).norm() + (b - v).norm();
    if (cost < best) {
      best = cost;
      via = v;
    }
  };
  for (int i = 0; i < kFaceCount; ++i) {
    Vec3d v = m;
    place(v, kFaces[i]);
    consider(v);
    for (int j = i + 1; j < kFaceCount; ++j) {
      if (kFaces[j].axis == kFaces[i].axis) continue;  // opposite faces make no edge
      Vec3d e = v;
      place(e, kFaces[j]);
      consider(e);
    }
  }
  return via;
}

}  // namespace coverbal::motor
