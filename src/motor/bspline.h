// Non-uniform cubic B-splines in R^3 over clamped (non-periodic) knot vectors, built by interpolating
// position and velocity constraints with one banded linear solve (Morasso & Mussa-Ivaldi 1982, as used by
// Kopp & Wachsmuth 2004, "Calculating a Parametric Curve"). Time is seconds (double), positions metres.
//
// After the solve the curve is stored per knot span as a cubic polynomial in local time, so evaluating
// position, velocity, acceleration and jerk is a span search plus Horner's rule and allocates nothing.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

namespace coverbal::motor {

using Vec3d = Eigen::Vector3d;

inline constexpr int kSplineDegree = 3;
inline constexpr int kSplineOrder = kSplineDegree + 1;

// One interpolation condition: the curve's `derivative`-th derivative (0 position, 1 velocity) at `time`.
struct SplineConstraint {
  double time = 0.0;
  int derivative = 0;
  Vec3d value = Vec3d::Zero();
};

// Values and derivatives of the four cubic basis functions that are nonzero on knot span `span`
// (t_span <= t < t_span+1) at time t: out[k][j] is the k-th derivative (k = 0..max_derivative, the rest
// zero) of N_{span-3+j}. Repeated knots are allowed (their zero-length terms drop out).
void cubic_basis(std::span<const double> knots, int span, double t, std::array<std::array<double, 4>, 4>& out,
                 int max_derivative = 3);

// The span index s with knots[s] <= t < knots[s+1] among the spans of nonzero length, t clamped into the
// curve's domain [knots[3], knots[n+1]] (the last span is closed on the right).
int find_span(std::span<const double> knots, double t);

class CubicBSpline {
 public:
  // Reserves room for curves of up to `max_controls` control points, so that later interpolations within
  // that size allocate nothing.
  void reserve(int max_controls);

  // Solves for the control points that make the curve over `knots` (clamped: first and last four equal,
  // nondecreasing, no interior knot of multiplicity above 3) meet every constraint. The constraints must be
  // as many as the control points (knots.size() - 4), sorted by time, each inside the domain. Returns false
  // (the curve left empty) when the counts do not match, the system is singular or the solution is not
  // finite (a non-finite constraint value).
  bool interpolate(std::span<const double> knots, std::span<const SplineConstraint> constraints);

  bool empty() const { return span_start_.empty(); }
  double start_time() const { return knots_.empty() ? 0.0 : knots_[kSplineDegree]; }
  double end_time() const { return knots_.empty() ? 0.0 : knots_[knots_.size() - kSplineOrder]; }
  std::span<const double> knots() const { return knots_; }
  std::span<const Vec3d> control_points() const { return controls_; }

  // The `derivative`-th derivative (0..3) at time t, clamped into [start_time, end_time]. At a knot the
  // value of the span starting there is taken (the curve is C1, so position and velocity agree either side).
  Vec3d evaluate(double t, int derivative = 0) const;
  // Position and velocity at once.
  void evaluate(double t, Vec3d* position, Vec3d* velocity) const;
  // The position at t for a caller walking forward in time: `span` (start at 0) is advanced to the span
  // holding t, so a sweep of samples costs no search.
  Vec3d position_forward(double t, int& span) const;

  // The nonempty spans in time order: span i covers [span_start(i), span_start(i + 1)) (the last one up to
  // end_time()) and lies within the axis-aligned box of its four control points (the convex hull property).
  int span_count() const { return static_cast<int>(span_start_.size()); }
  double span_start(int i) const { return span_start_[i]; }
  const std::array<Vec3d, 2>& span_bounds(int i) const { return span_bounds_[i]; }
  double span_end(int i) const { return i + 1 < span_count() ? span_start_[i + 1] : end_time(); }
  // Span i as a cubic in local time tau = t - span_start(i): c[0] + c[1] tau + c[2] tau^2 + c[3] tau^3.
  const std::array<Vec3d, 4>& span_polynomial(int i) const { return coefficients_[i]; }

  // The largest acceleration magnitude over the whole curve: acceleration is linear on each span, so its
  // maximum is at a span end.
  double max_acceleration() const;

 private:
  int span_index(double t) const;  // into span_start_

  std::vector<double> knots_;
  std::vector<Vec3d> controls_;
  // Each nonempty span as a cubic in local time tau = t - span_start_[i]: c0 + c1 tau + c2 tau^2 + c3 tau^3.
  std::vector<double> span_start_;
  std::vector<std::array<Vec3d, 4>> coefficients_;
  std::vector<std::array<Vec3d, 2>> span_bounds_;  // min, max of each span's control points
  // Scratch of the banded solve (rows of the band, right-hand sides).
  std::vector<std::array<double, 10>> band_;
  std::vector<Vec3d> rhs_;
  std::vector<std::array<Vec3d, 4>> derivative_controls_;  // P^(k)_i, k = 0..3
};

}  // namespace coverbal::motor
