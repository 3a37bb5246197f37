#include "motor/guiding_stroke.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

namespace coverbal::motor {
namespace {

const HandState kStart{0.0, Vec3d(0, 1.2, 0.3), Vec3d::Zero()};
const Vec3d kEnd(0.2, 1.2, 0.3);
const Vec3d kFront = Vec3d::UnitZ();

std::string problem(std::vector<GuidingStroke> s, HandState start = kStart) {
  return validate_strokes(start, s);
}

bool mentions(const std::string& message, const char* what) {
  return message.find(what) != std::string::npos;
}

TEST(GuidingStroke, ValidationNamesEveryProblem) {
  EXPECT_EQ(problem({GuidingStroke::linear(kEnd, 0.5)}), "");
  EXPECT_EQ(problem({GuidingStroke::curve(kEnd, 0.5, kFront, CurveForm::kLeftS, 1.0, -1.0, 1.0, 2.0)}), "");

  HandState bad = kStart;
  bad.velocity.x() = std::nan("");
  EXPECT_TRUE(mentions(problem({GuidingStroke::linear(kEnd, 0.5)}, bad), "start state"));
  bad = kStart;
  bad.time = INFINITY;
  EXPECT_TRUE(mentions(problem({GuidingStroke::linear(kEnd, 0.5)}, bad), "start state"));

  EXPECT_TRUE(mentions(problem({GuidingStroke::linear(Vec3d(NAN, 0, 0), 0.5)}), "stroke 1: end position"));
  EXPECT_TRUE(mentions(problem({GuidingStroke::linear(kEnd, 0.0)}), "stroke 1: end time"));
  EXPECT_TRUE(
      mentions(problem({GuidingStroke::linear(kEnd, 0.5), GuidingStroke::linear(kStart.position, 0.4)}),
               "stroke 2: end time"));
  EXPECT_TRUE(mentions(problem({GuidingStroke::linear(kEnd, 0.5, -1.0)}), "gain"));
  EXPECT_TRUE(mentions(problem({GuidingStroke::linear(kEnd, 0.5, 0.0)}), "gain"));
  GuidingStroke partial = GuidingStroke::linear(kEnd, 0.5);
  partial.end_velocity = Vec3d(1, NAN, 0);
  EXPECT_TRUE(mentions(problem({partial}), "end velocity"));
  partial.end_velocity = Vec3d(1, INFINITY, 0);
  EXPECT_TRUE(mentions(problem({partial}), "end velocity"));

  EXPECT_TRUE(mentions(problem({GuidingStroke::curve(kStart.position, 0.5, kFront, CurveForm::kLeftC)}),
                       "distinct start and end"));
  EXPECT_TRUE(mentions(problem({GuidingStroke::curve(kEnd, 0.5, Vec3d::Zero(), CurveForm::kLeftC)}),
                       "normal is zero"));
  EXPECT_TRUE(
      mentions(problem({GuidingStroke::curve(kEnd, 0.5, Vec3d::UnitX(), CurveForm::kLeftC)}), "parallel"));
  EXPECT_TRUE(
      mentions(problem({GuidingStroke::curve(kEnd, 0.5, kFront, CurveForm::kLeftC, 0.0)}), "curvature"));
  EXPECT_TRUE(
      mentions(problem({GuidingStroke::curve(kEnd, 0.5, kFront, CurveForm::kLeftC, 1.5)}), "curvature"));
  EXPECT_TRUE(
      mentions(problem({GuidingStroke::curve(kEnd, 0.5, kFront, CurveForm::kLeftC, 0.5, 2.0)}), "roundness"));
  EXPECT_TRUE(mentions(problem({GuidingStroke::curve(kEnd, 0.5, kFront, CurveForm::kLeftC, 0.5, 0.0, -1.5)}),
                       "skewness"));
  GuidingStroke kind = GuidingStroke::linear(kEnd, 0.5);
  kind.kind = static_cast<StrokeKind>(7);
  EXPECT_TRUE(mentions(problem({kind}), "kind"));
}

// Chord coordinates of a point: along the chord (0 start, 1 end) and towards the mover's left (normal x
// chord), in chord lengths.
Eigen::Vector2d chord_coordinates(const Vec3d& s, const Vec3d& e, const Vec3d& n, const Vec3d& p) {
  const Vec3d along = (e - s).normalized(), left = n.normalized().cross(along);
  const double l = (e - s).norm();
  return {(p - s).dot(along) / l, (p - s).dot(left) / l};
}

TEST(GuidingStroke, CurveInnerPointsLieOnTheIdealArc) {
  const Vec3d s = kStart.position, e = kEnd;
  const double f = kInnerArcFraction;
  // A semicircle (curvature 1) on the chord as diameter: the points at f and 1 - f of its length.
  const auto p = curve_inner_points(s, GuidingStroke::curve(e, 0.5, kFront, CurveForm::kLeftC), 1.0);
  const Vec3d center = 0.5 * (s + e);
  for (const auto& q : p) {
    EXPECT_NEAR((q - center).norm(), 0.1, 1e-12);
    EXPECT_NEAR((q - center).dot(kFront), 0.0, 1e-12);  // in the movement plane
  }
  const double pi = std::numbers::pi;
  const auto c0 = chord_coordinates(s, e, kFront, p[0]), c1 = chord_coordinates(s, e, kFront, p[1]);
  EXPECT_NEAR(c0.x(), 0.5 - 0.5 * std::cos(f * pi), 1e-12);
  EXPECT_NEAR(c1.x(), 0.5 + 0.5 * std::cos(f * pi), 1e-12);
  EXPECT_NEAR(c0.y(), 0.5 * std::sin(f * pi), 1e-12);  // left of motion: +y for motion +x seen from +z
  EXPECT_NEAR(c1.y(), c0.y(), 1e-12);
  EXPECT_GT(p[0].y(), s.y());

  // RightC mirrors it; lower curvature flattens it; curvature -> 0 approaches the chord.
  const auto r = curve_inner_points(s, GuidingStroke::curve(e, 0.5, kFront, CurveForm::kRightC), 1.0);
  EXPECT_NEAR(chord_coordinates(s, e, kFront, r[0]).y(), -c0.y(), 1e-12);
  const auto flat = curve_inner_points(s, GuidingStroke::curve(e, 0.5, kFront, CurveForm::kLeftC), 0.3);
  EXPECT_LT(chord_coordinates(s, e, kFront, flat[0]).y(), 0.5 * c0.y());
  EXPECT_GT(chord_coordinates(s, e, kFront, flat[0]).y(), 0.0);
  const auto line = curve_inner_points(s, GuidingStroke::curve(e, 0.5, kFront, CurveForm::kLeftC), 1e-9);
  EXPECT_NEAR(chord_coordinates(s, e, kFront, line[0]).x(), f, 1e-6);
  EXPECT_NEAR(chord_coordinates(s, e, kFront, line[0]).y(), 0.0, 1e-6);

  // A 120-degree arc (extent 1/sqrt(3): its height over the chord is that times half the chord): the points
  // at f of the arc's angle from its start, on its circle.
  const auto third =
      curve_inner_points(s, GuidingStroke::curve(e, 0.5, kFront, CurveForm::kLeftC), 1.0 / std::sqrt(3.0));
  const double radius = 0.1 / std::sin(pi / 3.0);
  const Vec3d c3 = center - radius * std::cos(pi / 3.0) * Vec3d::UnitY();
  EXPECT_NEAR((third[0] - c3).norm(), radius, 1e-12);
  const Vec3d u = (s - c3).normalized(), w = (third[0] - c3).normalized();
  EXPECT_NEAR(std::acos(u.dot(w)), f * 2.0 * pi / 3.0, 1e-9);

  // Every extent: the circle through the start, the end and an inner point rises extent * chord / 2 over the
  // chord (docs/murml.md), and both inner points lie on it.
  for (const double extent : {0.1, 0.3, 0.5, 0.577, 0.8, 1.0}) {
    const auto p = curve_inner_points(s, GuidingStroke::curve(e, 0.5, kFront, CurveForm::kLeftC), extent);
    const Eigen::Vector2d q = chord_coordinates(s, e, kFront, p[0]),
                          q1 = chord_coordinates(s, e, kFront, p[1]);
    // In chord units: the circle's centre (0.5, k) through (0, 0), (1, 0) and q.
    const double k = (q.x() * q.x() - q.x() + q.y() * q.y()) / (2.0 * q.y());
    const double r = std::sqrt(0.25 + k * k);
    EXPECT_NEAR(r + k, extent * 0.5, 1e-9) << extent;  // the height at the middle, over half the chord 0.5
    EXPECT_NEAR(std::hypot(q1.x() - 0.5, q1.y() - k), r, 1e-9) << extent;
  }

  // A normal not quite perpendicular to the chord still gives points in the plane through the chord.
  const Vec3d tilted = (kFront + 0.3 * Vec3d::UnitX()).normalized();
  const auto t = curve_inner_points(s, GuidingStroke::curve(e, 0.5, tilted, CurveForm::kLeftC), 1.0);
  for (const auto& q : t) EXPECT_NEAR((q - center).norm(), 0.1, 1e-12);
}

TEST(GuidingStroke, SFormsBulgeToBothSides) {
  const Vec3d s = kStart.position, e = kEnd;
  const auto l = curve_inner_points(s, GuidingStroke::curve(e, 0.5, kFront, CurveForm::kLeftS), 1.0);
  const auto r = curve_inner_points(s, GuidingStroke::curve(e, 0.5, kFront, CurveForm::kRightS), 1.0);
  const auto l0 = chord_coordinates(s, e, kFront, l[0]), l1 = chord_coordinates(s, e, kFront, l[1]);
  EXPECT_GT(l0.y(), 0.05);
  EXPECT_LT(l1.y(), -0.05);
  EXPECT_LT(l0.x(), 0.5);
  EXPECT_NEAR(l0.x() + l1.x(), 1.0, 1e-12);  // point-symmetric about the chord's midpoint
  EXPECT_NEAR(l0.y(), -l1.y(), 1e-12);
  EXPECT_NEAR(chord_coordinates(s, e, kFront, r[0]).y(), -l0.y(), 1e-12);
  // The first point lies on the first half's arc (through the start and the chord's midpoint).
  const Vec3d m = 0.5 * (s + e);
  const Vec3d c = (s + m) / 2 - Vec3d::UnitY() * (0.05 / std::tan(0.45 * std::numbers::pi / 2));
  EXPECT_NEAR((l[0] - c).norm(), (s - c).norm(), 1e-12);
  EXPECT_NEAR((m - c).norm(), (s - c).norm(), 1e-12);
}

TEST(GuidingStroke, RoundnessAndSkewnessReshapeTheCurve) {
  const Vec3d s = kStart.position, e = kEnd;
  auto at = [&](CurveForm form, double roundness, double skewness) {
    const auto p =
        curve_inner_points(s, GuidingStroke::curve(e, 0.5, kFront, form, 0.8, roundness, skewness), 0.8);
    return std::array<Eigen::Vector2d, 2>{chord_coordinates(s, e, kFront, p[0]),
                                          chord_coordinates(s, e, kFront, p[1])};
  };
  for (CurveForm form : {CurveForm::kLeftC, CurveForm::kLeftS}) {
    const auto round = at(form, 0, 0), rect = at(form, -1, 0), tri = at(form, 1, 0);
    // Rectangular: the path rises steeply and stays high, so its points lie farther from the chord;
    // triangular: straight towards the apex, so they lie nearer to it.
    EXPECT_GT(std::abs(rect[0].y()), std::abs(round[0].y()) + 0.005);
    EXPECT_LT(std::abs(tri[0].y()), std::abs(round[0].y()) - 0.005);
    if (form == CurveForm::kLeftC) {
      // and the first third of a rectangular C's length ends nearer its start, of a triangular one farther.
      EXPECT_LT(rect[0].x(), round[0].x() - 0.01);
      EXPECT_GT(tri[0].x(), round[0].x() + 0.005);
    }
    // Symmetric shapes stay point- (S) or mirror- (C) symmetric.
    for (const auto& q : {round, rect, tri}) EXPECT_NEAR(q[0].x() + q[1].x(), 1.0, 1e-9);
  }
  // Skewness 1 (flattened at the end) pulls the bulge towards the start, -1 towards the end.
  const auto round = at(CurveForm::kLeftC, 0, 0), early = at(CurveForm::kLeftC, 0, 1),
             late = at(CurveForm::kLeftC, 0, -1);
  EXPECT_GT(early[0].y(), round[0].y() + 0.01);
  EXPECT_LT(early[1].y(), round[1].y() - 0.01);
  EXPECT_LT(late[0].y(), round[0].y() - 0.01);
  EXPECT_NEAR(early[0].x() + late[1].x(), 1.0, 1e-9);  // mirror images
  for (const auto& q : {early, late}) {
    EXPECT_GT(q[0].x(), 0.0);
    EXPECT_LT(q[1].x(), 1.0);
    EXPECT_LT(q[0].x(), q[1].x());  // still in order along the chord
  }
}

// The mirror rule of curve shapes (common/curve_shape.h) is the geometry's: a stroke reflected at a plane
// (start, end and normal) with its shape mirrored passes the reflected inner points; reflected at two planes
// with its shape kept, too.
TEST(GuidingStroke, AReflectedCurveWithTheMirroredShapeIsTheMirrorImage) {
  const Vec3d s(0.1, 1.2, 0.3), e(-0.2, 1.3, 0.38), n(0.2, 0.1, 1.0);
  const auto reflect = [](Vec3d v, std::initializer_list<int> axes) {
    for (const int a : axes) v[a] = -v[a];
    return v;
  };
  for (const std::initializer_list<int> axes :
       {std::initializer_list<int>{0}, {1}, {2}, {0, 1}, {0, 2}, {0, 1, 2}}) {
    for (const CurveForm form : curve_shapes()) {
      for (const double roundness : {-0.7, 0.0, 0.6}) {
        const auto p = curve_inner_points(s, GuidingStroke::curve(e, 0.5, n, form, 0.7, roundness, 0.4), 0.7);
        const CurveForm image = reflected(form, static_cast<int>(axes.size()));
        const auto q = curve_inner_points(
            reflect(s, axes),
            GuidingStroke::curve(reflect(e, axes), 0.5, reflect(n, axes), image, 0.7, roundness, 0.4), 0.7);
        for (int k = 0; k < 2; ++k) {
          EXPECT_LT((q[k] - reflect(p[k], axes)).norm(), 1e-12) << to_string(form) << " " << axes.size();
        }
        // The unmirrored shape would bulge the other way: the rule is not vacuous.
        if (axes.size() % 2 == 1) {
          const auto wrong = curve_inner_points(
              reflect(s, axes),
              GuidingStroke::curve(reflect(e, axes), 0.5, reflect(n, axes), form, 0.7, roundness, 0.4), 0.7);
          EXPECT_GT((wrong[0] - reflect(p[0], axes)).norm(), 0.01) << to_string(form);
        }
      }
    }
  }
}

}  // namespace
}  // namespace coverbal::motor
