// Guiding-stroke sequences written in code, after the paper's figures, shared by the motor tests (and,
// through the same numbers, by the figures and benchmarks).
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "motor/guiding_stroke.h"

namespace coverbal::motor::testing {

// In front of the right half of the chest, 35 cm forward: clear of the torso box.
inline const Vec3d kChestRight(-0.15, 1.20, 0.35);

// Figure 7: a circle of radius r in the frontal plane (normal +z) around `center`, drawn counter-clockwise
// seen from the front by three curvilinear strokes of 120 degrees each, starting at its top.
struct Circle {
  HandState start;
  std::vector<GuidingStroke> strokes;
};
inline Circle figure7_circle(const Vec3d& center = Vec3d(-0.12, 1.25, 0.35), double r = 0.12, double t0 = 0.0,
                             double stroke_duration = 0.5) {
  Circle c;
  auto point = [&](double deg) {
    const double a = deg * std::numbers::pi / 180.0;
    return Vec3d(center.x() + r * std::cos(a), center.y() + r * std::sin(a), center.z());
  };
  c.start = {t0, point(90), Vec3d::Zero()};
  // Counter-clockwise about +z the centre lies on the mover's left (normal x direction): the arcs bulge
  // right.
  for (int k = 1; k <= 3; ++k) {
    c.strokes.push_back(GuidingStroke::curve(
        point(90 + 120 * k), t0 + k * stroke_duration, Vec3d::UnitZ(), CurveForm::kRightC,
        std::tan(std::numbers::pi / 6.0)));  // 120-degree arcs  // 120-degree arcs
  }
  return c;
}

}  // namespace coverbal::motor::testing
