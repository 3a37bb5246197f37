// Guiding strokes (Kopp & Wachsmuth 2004, "Formation of Arm Trajectories", after Morasso & Mussa-Ivaldi
// 1982): the intermediate representation of a continuous wrist movement. Each stroke bridges from one
// segmentation point to the next by stating the wrist's position, time, velocity and velocity gain factor
// at its end; a curvilinear stroke adds the movement plane's normal, its overall form (left/right C,
// left/right S) and optionally its degree of curvature, roundness and skewness.
//
// Positions are metres in the body frame (y up, z forward, x to the agent's left), times seconds.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string>

#include "common/curve_shape.h"

namespace coverbal::motor {

using Vec3d = Eigen::Vector3d;

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class StrokeKind : std::uint8_t { kLinear, kCurvilinear };

// The form of a curvilinear stroke: MURML's curve shape (common/curve_shape.h: names, side, arcs, mirror).
using CurveForm = CurveShape;

struct GuidingStroke {
  StrokeKind kind = StrokeKind::kLinear;
  Vec3d end_position = Vec3d::Zero();
  double end_time = 0.0;
  // The velocity at the end point; NaN components: estimated by Eqs. 2-4 at interior segmentation points,
  // zero at the end of the movement.
  Vec3d end_velocity = Vec3d::Constant(kNaN);
  double gain = kNaN;  // velocity gain factor k; NaN: the default of data/motor/trajectory.json (1)
  // A preparation: at its end the hand already moves along the start tangent of the stroke that follows
  // (the speed still that of Eqs. 2-4), so that stroke begins in its own direction rather than in one bent
  // towards where the preparation came from.
  bool lead_in = false;

  // Curvilinear strokes only.
  Vec3d normal = Vec3d::UnitZ();  // the movement plane's normal (need not be unit or exactly normal)
  CurveForm form = CurveForm::kLeftC;
  double curvature = kNaN;  // (0, 1]: nearly straight .. semicircle; NaN: the default (MURML "extension")
  double roundness = 0.0;   // [-1, 1]: -1 nearly rectangular, 0 round (circular arc), 1 nearly triangular
  double skewness = 0.0;    // [-1, 1]: -1 flattened at the start, 0 symmetric, 1 flattened at the end

  static GuidingStroke linear(const Vec3d& end, double time, double gain = kNaN) {
    GuidingStroke s;
    s.end_position = end;
    s.end_time = time;
    s.gain = gain;
    return s;
  }
  static GuidingStroke curve(const Vec3d& end, double time, const Vec3d& normal, CurveForm form,
                             double curvature = kNaN, double roundness = 0.0, double skewness = 0.0,
                             double gain = kNaN) {
    GuidingStroke s = linear(end, time, gain);
    s.kind = StrokeKind::kCurvilinear;
    s.normal = normal;
    s.form = form;
    s.curvature = curvature;
    s.roundness = roundness;
    s.skewness = skewness;
    return s;
  }
  bool has_end_velocity() const { return end_velocity.allFinite(); }
};

// The wrist's kinematic state at an instant: where a movement phase starts from.
struct HandState {
  double time = 0.0;
  Vec3d position = Vec3d::Zero();
  Vec3d velocity = Vec3d::Zero();
};

// The shortest stroke duration accepted (seconds).
inline constexpr double kMinStrokeDuration = 1e-3;

// Checks a stroke sequence that starts from `start`: finite values, end times increasing by at least
// kMinStrokeDuration, gains positive, curve parameters in range, a curvilinear stroke of nonzero length
// whose plane normal is not parallel to its chord. Returns an empty string when valid, else the first
// problem ("stroke 3: ...").
std::string validate_strokes(const HandState& start, std::span<const GuidingStroke> strokes);
// The same check without allocating: true when valid; otherwise false, and *why (when given) the problem.
bool strokes_valid(const HandState& start, std::span<const GuidingStroke> strokes,
                   std::string* why = nullptr);

// Whether a curvilinear stroke from `start` to stroke.end_position has a curve: a chord of at least
// kMinCurveChord and a plane normal not (nearly) parallel to it. Moving stroke ends (the torso avoidance of
// trajectory formation) can make a valid curvilinear stroke degenerate.
inline constexpr double kMinCurveChord = 1e-4;  // metres
bool curve_well_posed(const Vec3d& start, const GuidingStroke& stroke);

// The share of a curvilinear stroke's length covered at its first inner point (and left at its second):
// the inner points' times are 2/5 and 3/5 of the stroke (the paper), and a cubic B-spline through points at
// these shares of the path gives one bell-shaped speed profile over the whole stroke.
inline constexpr double kInnerArcFraction = 0.36;

// The two inner data points of a curvilinear stroke from `start` (step 3 of trajectory formation): the
// points at kInnerArcFraction and 1 - kInnerArcFraction of the length of its ideal curve. That curve lies
// in the plane through the chord with the stroke's normal: for a C a circular arc of height curvature *
// chord / 2 (central angle 4 atan(curvature): a semicircle at 1, a third of a circle at 0.577); for an S, two
// arcs over the halves of the chord, each of central angle 4 atan(0.369 curvature) (0.45 pi at 1), bulging
// to opposite sides. Roundness blends the arc towards a squarish superellipse (-1) or a triangle (+1) of
// the same height; skewness slides the bulge towards the start (+1, flattening the end) or the end (-1).
// `curvature` is the one to use (the stroke's or the default). A stroke that is not curve_well_posed()
// gets the points of a straight line at those shares of its chord (finite for every finite input).
std::array<Vec3d, 2> curve_inner_points(const Vec3d& start, const GuidingStroke& stroke, double curvature);

}  // namespace coverbal::motor
