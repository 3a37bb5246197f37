#include "motor/bspline.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace coverbal::motor {
namespace {

TEST(CubicBSpline, RejectsInvalidInput) {
  CubicBSpline s;
  const std::vector<double> knots = {0, 0, 0, 0, 1, 1, 1, 1};
  std::vector<SplineConstraint> c = {
      {0, 0, Vec3d::Zero()}, {0, 1, Vec3d::Zero()}, {1, 0, Vec3d::Ones()}, {1, 1, Vec3d::Zero()}};
  EXPECT_TRUE(s.interpolate(knots, c));
  EXPECT_FALSE(s.empty());
  // Too few constraints for the control points.
  EXPECT_FALSE(s.interpolate(knots, std::span(c).first(3)));
  EXPECT_TRUE(s.empty());
  // Decreasing knots.
  EXPECT_FALSE(s.interpolate(std::vector<double>{0, 0, 0, 0, 1, 1, 1, 0.5}, c));
  // A constraint outside the domain.
  auto outside = c;
  outside[2].time = 1.5;
  EXPECT_FALSE(s.interpolate(knots, outside));
  // Derivative order beyond velocity.
  auto order = c;
  order[1].derivative = 2;
  EXPECT_FALSE(s.interpolate(knots, order));
  // Singular: two position constraints at the same time for different control points.
  auto twice = c;
  twice[1] = {0, 0, Vec3d::Zero()};
  EXPECT_FALSE(s.interpolate(knots, twice));
  // An empty domain.
  EXPECT_FALSE(s.interpolate(std::vector<double>(8, 0.0), c));
  // Evaluating an empty spline gives zero, never garbage.
  EXPECT_EQ(s.evaluate(0.5), Vec3d::Zero());
}

TEST(CubicBSpline, BasisIsAPartitionOfUnityWithConsistentDerivatives) {
  const std::vector<double> knots = {0, 0, 0, 0, 0.4, 0.4, 0.7, 0.85, 1.2, 1.2, 1.2, 1.2};
  std::array<std::array<double, 4>, 4> b;
  for (double t = 0.0; t <= 1.2; t += 0.01) {
    const int s = find_span(knots, t);
    ASSERT_GE(s, 3);
    ASSERT_LE(knots[s], t + 1e-12);
    cubic_basis(knots, s, t, b);
    double sum = 0, d1 = 0, d2 = 0, d3 = 0;
    for (int j = 0; j < 4; ++j) {
      EXPECT_GE(b[0][j], -1e-12);
      sum += b[0][j];
      d1 += b[1][j];
      d2 += b[2][j];
      d3 += b[3][j];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_NEAR(d1, 0.0, 1e-9);
    EXPECT_NEAR(d2, 0.0, 1e-7);
    EXPECT_NEAR(d3, 0.0, 1e-5);
    // The derivative against a central difference of the values.
    const double h = 1e-6;
    if (t > h && t < 1.2 - h && find_span(knots, t - h) == s && find_span(knots, t + h) == s) {
      std::array<std::array<double, 4>, 4> lo, hi;
      cubic_basis(knots, s, t - h, lo);
      cubic_basis(knots, s, t + h, hi);
      for (int j = 0; j < 4; ++j) EXPECT_NEAR((hi[0][j] - lo[0][j]) / (2 * h), b[1][j], 1e-5);
    }
  }
}

TEST(CubicBSpline, ReproducesACubicPolynomialFromItsConstraints) {
  // Any cubic is a spline over any knot vector: interpolating samples of one gives it back exactly.
  auto f = [](double t) { return Vec3d(1 + 2 * t - t * t * t, 0.5 * t * t, -t + 0.25 * t * t * t); };
  auto df = [](double t) { return Vec3d(2 - 3 * t * t, t, -1 + 0.75 * t * t); };
  const std::vector<double> knots = {0, 0, 0, 0, 0.3, 0.3, 0.45, 0.55, 1, 1, 1, 1};
  const std::vector<SplineConstraint> c = {{0, 0, f(0)},      {0, 1, df(0)},      {0.3, 0, f(0.3)},
                                           {0.3, 1, df(0.3)}, {0.45, 0, f(0.45)}, {0.55, 0, f(0.55)},
                                           {1, 0, f(1)},      {1, 1, df(1)}};
  CubicBSpline s;
  ASSERT_TRUE(s.interpolate(knots, c));
  EXPECT_EQ(s.control_points().size(), 8u);
  for (double t = 0; t <= 1.0; t += 0.05) {
    EXPECT_LT((s.evaluate(t) - f(t)).norm(), 1e-12) << t;
    EXPECT_LT((s.evaluate(t, 1) - df(t)).norm(), 1e-11) << t;
  }
  // Clamped outside the domain.
  EXPECT_LT((s.evaluate(-1.0) - f(0)).norm(), 1e-12);
  EXPECT_LT((s.evaluate(2.0) - f(1)).norm(), 1e-12);
}

TEST(CubicBSpline, DoubleKnotsMakeTheCurveC1AndInterpolateEveryConstraint) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::vector<double> knots = {0, 0, 0, 0, 0.5, 0.5, 0.9, 1.1, 1.5, 1.5, 2, 2, 2, 2};
  std::vector<SplineConstraint> c;
  for (double t : {0.0, 0.5}) {
    c.push_back({t, 0, Vec3d(u(rng), u(rng), u(rng))});
    c.push_back({t, 1, Vec3d(u(rng), u(rng), u(rng))});
  }
  c.push_back({0.9, 0, Vec3d(u(rng), u(rng), u(rng))});
  c.push_back({1.1, 0, Vec3d(u(rng), u(rng), u(rng))});
  for (double t : {1.5, 2.0}) {
    c.push_back({t, 0, Vec3d(u(rng), u(rng), u(rng))});
    c.push_back({t, 1, Vec3d(u(rng), u(rng), u(rng))});
  }
  CubicBSpline s;
  ASSERT_TRUE(s.interpolate(knots, c));
  for (const auto& k : c) EXPECT_LT((s.evaluate(k.time, k.derivative) - k.value).norm(), 1e-10);
  // C1 at every knot: position and velocity agree from both sides.
  for (double t : {0.5, 0.9, 1.1, 1.5}) {
    const double e = 1e-9;
    EXPECT_LT((s.evaluate(t - e) - s.evaluate(t + e)).norm(), 1e-7);
    EXPECT_LT((s.evaluate(t - e, 1) - s.evaluate(t + e, 1)).norm(), 1e-6);
  }
  // The acceleration bound holds at a dense sampling.
  const double amax = s.max_acceleration();
  for (double t = 0; t <= 2.0; t += 0.001) EXPECT_LE(s.evaluate(t, 2).norm(), amax + 1e-9);
}

}  // namespace
}  // namespace coverbal::motor
