#include "motor/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "../support/alloc_counter.h"
#include "../support/builtin.h"
#include "../support/json_mutations.h"
#include "common/embedded_data.h"
#include "common/error.h"
#include "kinematics.h"
#include "scenes.h"

namespace coverbal::motor {
namespace {

using testing::kChestRight;
using testing::Sampled;

const TrajectoryParams& params() { return builtin::trajectory_params(); }

Trajectory form(const HandState& start, const std::vector<GuidingStroke>& strokes) {
  Trajectory t;
  const FormStatus status = form_trajectory(params(), start, strokes, t);
  EXPECT_EQ(status, FormStatus::kOk) << to_string(status) << ": " << validate_strokes(start, strokes);
  return t;
}

Sampled sampled(const Trajectory& t) {
  return testing::sample([&](double x) { return t.position(x); }, t.start_time(), t.end_time());
}

// Peaks of the speed within each ballistic segment (between successive breakpoints).
std::vector<int> peaks_per_segment(const Trajectory& t, const Sampled& s) {
  const auto v = s.speed();
  std::vector<int> n;
  const auto b = t.breakpoints();
  for (std::size_t i = 0; i + 1 < b.size(); ++i) {
    n.push_back(static_cast<int>(testing::speed_peaks(v, s.index(b[i]), s.index(b[i + 1])).size()));
  }
  return n;
}

// g linear and c curvilinear strokes, alternating, wandering counter-clockwise (seen from the front) around
// an ellipse in front of the chest; the curves bulge outwards, with the flow of the movement.
std::vector<GuidingStroke> mixed(int g, int c, double t0 = 0.0) {
  std::vector<GuidingStroke> s;
  double t = t0;
  for (int i = 0; i < g + c; ++i) {
    t += 0.4;
    const double a = 1.3 * i;
    const Vec3d p = kChestRight + Vec3d(0.12 * std::cos(a), 0.1 * std::sin(a), 0.04 * std::sin(2 * a));
    s.push_back(GuidingStroke::linear(p, t));
  }
  // Make exactly c of them curvilinear: the first c at odd positions, then from the back.
  int left = c;
  for (int i = 1; i < g + c && left > 0; i += 2, --left) s[i].kind = StrokeKind::kCurvilinear;
  for (int i = g + c - 1; i >= 0 && left > 0; --i) {
    if (s[i].kind == StrokeKind::kLinear) {
      s[i].kind = StrokeKind::kCurvilinear;
      --left;
    }
  }
  for (auto& x : s) {
    if (x.kind == StrokeKind::kCurvilinear) {
      x.normal = Vec3d::UnitZ();
      x.form = CurveForm::kRightC;
    }
  }
  return s;
}

TEST(Trajectory, RefusesInvalidInput) {
  Trajectory t(4);
  const HandState start{0.0, kChestRight, Vec3d::Zero()};
  EXPECT_EQ(form_trajectory(params(), start, {}, t), FormStatus::kInvalidStrokes);
  EXPECT_TRUE(t.empty());
  const std::vector<GuidingStroke> backwards = {GuidingStroke::linear(kChestRight + Vec3d(0.1, 0, 0), -1.0)};
  EXPECT_EQ(form_trajectory(params(), start, backwards, t), FormStatus::kInvalidStrokes);
  EXPECT_TRUE(t.empty());
  EXPECT_EQ(form_trajectory(params(), start, mixed(5, 0), t), FormStatus::kTooManyStrokes);
  EXPECT_TRUE(t.empty());
  EXPECT_STRNE(to_string(FormStatus::kSingular), "?");
  // And a valid one in the same object afterwards.
  EXPECT_EQ(form_trajectory(params(), start, mixed(2, 2), t), FormStatus::kOk);
  EXPECT_FALSE(t.empty());
}

TEST(Trajectory, ConstraintAndControlPointCountsAreThePapers) {
  for (auto [g, c] : {std::pair{1, 0}, {0, 1}, {2, 1}, {1, 3}, {5, 5}, {10, 0}, {0, 10}}) {
    const Trajectory t = form({0.0, kChestRight, Vec3d::Zero()}, mixed(g, c));
    ASSERT_EQ(t.circumventions(), 0);
    const auto pc = t.position_constraints();
    const auto breakpoints = std::count_if(pc.begin(), pc.end(), [](const auto& p) { return p.breakpoint; });
    EXPECT_EQ(static_cast<int>(pc.size()), 3 * c + g + 1) << g << " " << c;
    EXPECT_EQ(breakpoints, c + g + 1);
    EXPECT_EQ(static_cast<int>(t.velocity_constraints().size()), c + g + 1);
    EXPECT_EQ(static_cast<int>(t.breakpoints().size()), c + g + 1);
    // 4c + 2g + 6 knots, so 4c + 2g + 2 control points p_0 .. p_n, n = 4c + 2g + 1: as many as constraints.
    EXPECT_EQ(static_cast<int>(t.spline().knots().size()), 4 * c + 2 * g + 6);
    EXPECT_EQ(static_cast<int>(t.spline().control_points().size()), 4 * c + 2 * g + 2);
    // Interior knots: double at interior breakpoints, single at the inner points (n - 3 of them).
    const auto k = t.spline().knots();
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(k[i], t.start_time());
      EXPECT_EQ(k[k.size() - 1 - i], t.end_time());
    }
    for (std::size_t i = 1; i + 1 < t.breakpoints().size(); ++i) {
      EXPECT_EQ(std::count(k.begin(), k.end(), t.breakpoints()[i]), 2);
    }
    for (const auto& p : pc) {
      if (!p.breakpoint) {
        EXPECT_EQ(std::count(k.begin(), k.end(), p.time), 1);
      }
    }
  }
}

TEST(Trajectory, SingleLinearStrokeHasOneBellShapedSpeedProfile) {
  const HandState start{0.0, kChestRight, Vec3d::Zero()};
  const Trajectory t = form(start, {GuidingStroke::linear(kChestRight + Vec3d(0.25, 0.12, 0.05), 0.6)});
  const Sampled s = sampled(t);
  const auto v = s.speed();
  const auto peaks = testing::speed_peaks(v, 0, s.size() - 1);
  ASSERT_EQ(peaks.size(), 1u);
  const double tp = s.time(peaks[0]);
  EXPECT_GT(tp, 0.3 * 0.6);
  EXPECT_LT(tp, 0.7 * 0.6);
  double mean = 0;
  for (double x : v) mean += x;
  mean /= v.size();
  EXPECT_GE(v[peaks[0]] / mean, 1.4);
  EXPECT_LE(v[peaks[0]] / mean, 2.2);
  // Straight: every sample on the chord.
  const Vec3d d = (t.strokes()[0].end_position - start.position).normalized();
  for (const auto& x : s.x) EXPECT_LT((x - start.position - (x - start.position).dot(d) * d).norm(), 1e-9);
  EXPECT_GE(testing::log_dimensionless_jerk(s, 0, s.size() - 1), -6.0);
}

TEST(Trajectory, Figure5CurvilinearStrokesHaveOnePeakPerSegment) {
  const HandState start{0.0, kChestRight, Vec3d::Zero()};
  const Vec3d end = kChestRight + Vec3d(0.25, 0.05, 0.0);
  struct Case {
    CurveForm form;
    double curvature, roundness, skewness;
  };
  for (const Case& c : {Case{CurveForm::kLeftC, 0.6, 0, 0}, Case{CurveForm::kRightC, 1.0, 0, 0},
                        Case{CurveForm::kLeftC, 0.3, 0, 0}, Case{CurveForm::kLeftS, 0.8, 0, 0},
                        Case{CurveForm::kRightS, 1.0, 0, 0}, Case{CurveForm::kLeftC, 0.8, -0.5, 0},
                        Case{CurveForm::kLeftC, 0.8, 0.5, 0}, Case{CurveForm::kRightC, 0.8, 0, 0.5}}) {
    const Trajectory t =
        form(start,
             {GuidingStroke::curve(end, 0.7, Vec3d::UnitZ(), c.form, c.curvature, c.roundness, c.skewness)});
    const Sampled s = sampled(t);
    EXPECT_EQ(peaks_per_segment(t, s), std::vector<int>{1}) << to_string(c.form) << " " << c.curvature;
    EXPECT_GE(testing::log_dimensionless_jerk(s, 0, s.size() - 1), -6.0) << to_string(c.form);
    // Planar: every sample in the plane through the chord with the given normal.
    for (const auto& x : s.x) EXPECT_NEAR((x - start.position).z(), 0.0, 1e-9);
  }
  // A sequence of curves (a C, an S, a line): one peak in each segment.
  const Trajectory t =
      form(start, {GuidingStroke::curve(end, 0.6, Vec3d::UnitZ(), CurveForm::kLeftC, 0.7),
                   GuidingStroke::curve(end + Vec3d(0, 0.2, 0), 1.2, Vec3d::UnitZ(), CurveForm::kRightS),
                   GuidingStroke::linear(kChestRight, 1.8)});
  EXPECT_EQ(peaks_per_segment(t, sampled(t)), (std::vector<int>{1, 1, 1}));
}

TEST(Trajectory, EveryCurveShapeKeepsOneBellShapedSpeedProfile) {
  // The whole parameter range of curvilinear strokes: one speed peak and a smooth speed profile each.
  const HandState start{0.0, kChestRight, Vec3d::Zero()};
  const Vec3d end = kChestRight + Vec3d(0.3, 0.0, 0.0);
  double worst = 0.0;
  for (CurveForm shape : {CurveForm::kLeftC, CurveForm::kRightC, CurveForm::kLeftS, CurveForm::kRightS}) {
    for (double curvature : {0.2, 0.6, 1.0}) {
      for (double roundness : {-1.0, 0.0, 1.0}) {
        for (double skewness : {-1.0, 0.0, 1.0}) {
          const Trajectory t = form(
              start, {GuidingStroke::curve(end, 0.8, Vec3d::UnitZ(), shape, curvature, roundness, skewness)});
          const Sampled s = sampled(t);
          EXPECT_EQ(peaks_per_segment(t, s), std::vector<int>{1})
              << to_string(shape) << " " << curvature << " " << roundness << " " << skewness;
          worst = std::min(worst, testing::log_dimensionless_jerk(s, 0, s.size() - 1));
        }
      }
    }
  }
  EXPECT_GE(worst, -6.0);
}

TEST(Trajectory, Figure7CircleHasThreePeaksWithDropsAtTheBreakpoints) {
  const auto circle = testing::figure7_circle();
  const Trajectory t = form(circle.start, circle.strokes);
  const Sampled s = sampled(t);
  const auto v = s.speed();
  const auto peaks = testing::speed_peaks(v, 0, s.size() - 1);
  ASSERT_EQ(peaks.size(), 3u);
  EXPECT_EQ(peaks_per_segment(t, s), (std::vector<int>{1, 1, 1}));
  // At each interior breakpoint the speed drops well below both neighbouring peaks, but does not stop.
  for (int i = 1; i <= 2; ++i) {
    const double vb = v[s.index(t.breakpoints()[i])];
    EXPECT_GT(vb, 0.05);
    EXPECT_LT(vb, 0.8 * v[peaks[i - 1]]);
    EXPECT_LT(vb, 0.8 * v[peaks[i]]);
  }
  // Round: the nearest sample to the centre at least 0.95 of the farthest one's distance.
  const Vec3d center(-0.12, 1.25, 0.35);
  double nearest = 1.0, farthest = 0.0;
  for (const auto& x : s.x) {
    nearest = std::min(nearest, (x - center).norm());
    farthest = std::max(farthest, (x - center).norm());
  }
  EXPECT_GE(nearest / farthest, 0.95);
}

// A preparation leads into its stroke (GuidingStroke::lead_in): the stroke begins along its own direction, so
// a linear one is straight from its first sample, while the movement stays C1 and keeps its speed dip at
// the join; without lead_in the hand enters along the bisector of both directions and the line bows.
TEST(Trajectory, APreparationLeadsIntoItsStrokeAlongTheStroke) {
  const HandState rest{0.0, Vec3d(-0.2, 0.9, 0.1), Vec3d::Zero()};
  const Vec3d a = kChestRight, b = kChestRight + Vec3d(0.3, 0.0, 0.0);
  for (const bool lead_in : {true, false}) {
    GuidingStroke prep = preparatory_stroke(params(), a, 0.6);
    EXPECT_TRUE(prep.lead_in);
    prep.lead_in = lead_in;
    const Trajectory t = form(rest, {prep, GuidingStroke::linear(b, 1.1)});
    const Vec3d along = (b - a).normalized();
    double deviation = 0.0;
    for (double x = 0.6; x <= 1.1; x += 0.01) {
      const Vec3d d = t.position(x) - a;
      deviation = std::max(deviation, (d - d.dot(along) * along).norm());
    }
    const Vec3d v = t.velocity(0.6);
    if (lead_in) {
      EXPECT_LT(deviation, 1e-9);
      EXPECT_GT(v.norm(), 0.05);
      EXPECT_NEAR(v.normalized().dot(along), 1.0, 1e-9);
    } else {
      EXPECT_GT(deviation, 0.005);
    }
    // C1 at the join either way.
    EXPECT_LT((t.velocity(0.6 - 1e-7) - t.velocity(0.6 + 1e-7)).norm(), 1e-4);
  }
}

TEST(Trajectory, MeetsEveryConstraintAndIsC1) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0), dur(0.15, 0.6);
  const CurveForm forms[] = {CurveForm::kLeftC, CurveForm::kRightC, CurveForm::kLeftS, CurveForm::kRightS};
  int run = 0;
  for (int trial = 0; trial < 30; ++trial) {
    HandState start{u(rng), kChestRight, Vec3d(u(rng), u(rng), u(rng)) * 0.3};
    std::vector<GuidingStroke> strokes;
    double t = start.time;
    const int n = 1 + trial % 8;
    for (int i = 0; i < n; ++i) {
      t += dur(rng);
      const Vec3d p = kChestRight + Vec3d(0.15 * u(rng), 0.15 * u(rng), 0.08 * u(rng));
      if (rng() % 2) {
        strokes.push_back(GuidingStroke::linear(p, t, 0.5 + 0.5 * (1 + u(rng))));
      } else {
        strokes.push_back(GuidingStroke::curve(p, t, Vec3d(u(rng), 1.0, u(rng)), forms[rng() % 4],
                                               0.2 + 0.4 * (1 + u(rng)), 0.9 * u(rng), 0.9 * u(rng)));
      }
    }
    if (!validate_strokes(start, strokes).empty()) continue;
    ++run;
    const Trajectory tr = form(start, strokes);
    for (const auto& p : tr.position_constraints())
      EXPECT_LT((tr.position(p.time) - p.position).norm(), 1e-4);
    for (const auto& v : tr.velocity_constraints()) {
      EXPECT_LT((tr.spline().evaluate(v.time, 1) - v.velocity).norm(), 1e-7);
    }
    EXPECT_LT((tr.spline().evaluate(start.time, 1) - start.velocity).norm(), 1e-9);
    EXPECT_LT(tr.velocity(tr.end_time() - 1e-12).norm(), 1e-6);
    // No frame-to-frame velocity change beyond what the curve's largest acceleration allows.
    const Sampled s = sampled(tr);
    EXPECT_LE(testing::max_velocity_step(s), tr.spline().max_acceleration() * s.dt * (1 + 1e-6) + 1e-9);
    // And at every breakpoint, from both sides.
    for (double b : tr.breakpoints()) {
      EXPECT_LT((tr.spline().evaluate(b - 1e-9, 1) - tr.spline().evaluate(b + 1e-9, 1)).norm(), 1e-5);
    }
  }
  EXPECT_GE(run, 20);  // the random sequences are mostly valid: the test checks something
}

TEST(Trajectory, CurveWhoseEndsTheTorsoAvoidanceMergesBecomesLinear) {
  // Two stroke ends inside the torso box, apart only in depth near its front face: the avoidance moves both
  // to the same point in front of it, leaving the curvilinear second stroke without a chord. Its inner
  // points would be NaN (chord / length); the curve must stay finite instead.
  const TorsoBox& box = params().torso;
  const Vec3d c = 0.5 * (box.min + box.max);
  const Vec3d p1(c.x(), c.y(), box.max.z() - 0.01), p2(c.x(), c.y(), box.max.z() - 0.02);
  ASSERT_EQ(box.push_out(p1, params().clearance), box.push_out(p2, params().clearance));
  const HandState start{0.0, kChestRight + Vec3d(0.0, 0.0, 0.3), Vec3d::Zero()};
  const std::vector<GuidingStroke> strokes = {
      GuidingStroke::linear(p1, 0.5), GuidingStroke::curve(p2, 1.0, Vec3d::UnitY(), CurveForm::kLeftC)};
  ASSERT_EQ(validate_strokes(start, strokes), "");
  Trajectory t;
  ASSERT_EQ(form_trajectory(params(), start, strokes, t), FormStatus::kOk);
  ASSERT_EQ(t.strokes().size(), 2u);
  EXPECT_EQ(t.strokes()[1].kind, StrokeKind::kLinear);
  for (const auto& p : t.position_constraints()) EXPECT_TRUE(p.position.allFinite());
  for (double x = t.start_time(); x <= t.end_time() + 0.1; x += 0.01) {
    Vec3d pos, vel;
    t.evaluate(x, &pos, &vel);
    ASSERT_TRUE(pos.allFinite() && vel.allFinite()) << x;
  }
}

TEST(Trajectory, DegenerateCurvesHaveFiniteInnerPoints) {
  const GuidingStroke s = GuidingStroke::curve(Vec3d(0.1, 0.2, 0.3), 1.0, Vec3d::UnitY(), CurveForm::kLeftS);
  EXPECT_FALSE(curve_well_posed(s.end_position, s));
  for (const Vec3d& q : curve_inner_points(s.end_position, s, 0.6)) EXPECT_EQ(q, s.end_position);
  const GuidingStroke along = GuidingStroke::curve(Vec3d(0, 0.2, 0), 1.0, Vec3d::UnitY(), CurveForm::kLeftC);
  EXPECT_FALSE(curve_well_posed(Vec3d::Zero(), along));
  for (const Vec3d& q : curve_inner_points(Vec3d::Zero(), along, 0.6)) EXPECT_TRUE(q.allFinite());
}

TEST(Trajectory, NonFiniteConstraintsAreRejected) {
  CubicBSpline spline;
  const double knots[] = {0, 0, 0, 0, 1, 1, 1, 1};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const SplineConstraint rows[] = {
      {0.0, 0, Vec3d::Zero()}, {0.0, 1, Vec3d::Zero()}, {1.0, 0, Vec3d(nan, 0, 0)}, {1.0, 1, Vec3d::Zero()}};
  EXPECT_FALSE(spline.interpolate(knots, rows));
  EXPECT_TRUE(spline.empty());
  EXPECT_STRNE(to_string(FormStatus::kNonFinite), "?");
}

TEST(Trajectory, InteriorVelocitiesFollowEquations2To4) {
  // A right-angle corner: nu from Eq. 2, r = 1 - (pi/2)/pi = 1/2 (Eq. 3), speed k nu r^(1/3) (Eq. 4), along
  // the chord from the previous to the next point (the paper) or the bisector of the two directions.
  const Vec3d a(0, 0, 0), b(0.2, 0, 0), c(0.2, 0.1, 0);
  const double nu = 0.5 * (0.2 / 0.5 + 0.1 / 0.5);
  const Vec3d chord = segmentation_velocity(a, 0.0, b, 0.5, c, 1.0, 1.5, Tangent::kChord);
  const Vec3d bisector = segmentation_velocity(a, 0.0, b, 0.5, c, 1.0, 1.5, Tangent::kBisector);
  for (const Vec3d& v : {chord, bisector}) EXPECT_NEAR(v.norm(), 1.5 * nu * std::cbrt(0.5), 1e-12);
  EXPECT_LT((chord.normalized() - (c - a).normalized()).norm(), 1e-12);
  EXPECT_LT((bisector.normalized() - Vec3d(1, 1, 0).normalized()).norm(), 1e-12);
  // Equally long neighbours: chord and bisector agree.
  const Vec3d c2(0.2, 0.2, 0);
  EXPECT_LT((segmentation_velocity(a, 0, b, 0.5, c2, 1, 1, Tangent::kChord) -
             segmentation_velocity(a, 0, b, 0.5, c2, 1, 1, Tangent::kBisector))
                .norm(),
            1e-12);
  // Straight on: r = 1; a reversal or a rest: zero.
  EXPECT_NEAR(segmentation_velocity(a, 0.0, b, 0.5, 2 * b, 1.0, 1.0).norm(), 0.4, 1e-12);
  EXPECT_EQ(segmentation_velocity(a, 0.0, b, 0.5, a, 1.0, 1.0), Vec3d::Zero());
  EXPECT_EQ(segmentation_velocity(a, 0.0, b, 0.5, b, 1.0, 1.0), Vec3d::Zero());

  // In a formed trajectory: start and end at rest, the interior breakpoint by Eq. 4 with the mean gain.
  const HandState start{0.0, kChestRight, Vec3d::Zero()};
  const std::vector<GuidingStroke> s = {GuidingStroke::linear(kChestRight + b, 0.5, 1.0),
                                        GuidingStroke::linear(kChestRight + c, 1.0, 2.0)};
  const Trajectory t = form(start, s);
  ASSERT_EQ(t.velocity_constraints().size(), 3u);
  EXPECT_EQ(t.velocity_constraints()[0].velocity, Vec3d::Zero());
  EXPECT_EQ(t.velocity_constraints()[2].velocity, Vec3d::Zero());
  EXPECT_LT((t.velocity_constraints()[1].velocity - segmentation_velocity(a, 0, b, 0.5, c, 1.0, 1.5)).norm(),
            1e-12);
  // An explicit end velocity wins over the estimate.
  auto given = s;
  given[0].end_velocity = Vec3d(0.1, 0.2, 0.0);
  const Trajectory g = form(start, given);
  EXPECT_LT((g.velocity(0.5) - Vec3d(0.1, 0.2, 0.0)).norm(), 1e-9);
}

TEST(Trajectory, BisectorTangentKeepsPreparationIntoACircleSmooth) {
  // A preparation from the hanging hand into Figure 7's circle: a sharp turn at the stroke onset between a
  // long stroke and a short curve. The chord leans towards the long preparation, the curve overshoots and
  // its speed dips after the onset; the bisector keeps every segment's speed profile smooth.
  const auto circle = testing::figure7_circle(Vec3d(-0.12, 1.25, 0.35), 0.12, 1.0);
  std::vector<GuidingStroke> strokes = {GuidingStroke::linear(circle.start.position, 1.0)};
  strokes.insert(strokes.end(), circle.strokes.begin(), circle.strokes.end());
  const HandState rest{0.04, Vec3d(-0.19, 0.87, -0.005), Vec3d::Zero()};
  auto worst = [&](Tangent tangent) {
    TrajectoryParams p = params();
    p.tangent = tangent;
    Trajectory t;
    EXPECT_EQ(form_trajectory(p, rest, strokes, t), FormStatus::kOk);
    const Sampled s = sampled(t);
    double w = 0.0;
    for (std::size_t i = 0; i + 1 < t.breakpoints().size(); ++i) {
      w = std::min(w, testing::log_dimensionless_jerk(s, s.index(t.breakpoints()[i]),
                                                      s.index(t.breakpoints()[i + 1])));
    }
    return w;
  };
  EXPECT_GE(worst(Tangent::kBisector), -6.0);
  EXPECT_LT(worst(Tangent::kChord), worst(Tangent::kBisector) - 0.5);
}

TEST(Trajectory, HigherGainsGiveSmootherFasterBreakpoints) {
  const auto circle = testing::figure7_circle();
  double previous = 0.0;
  for (double k : {0.5, 1.0, 1.5}) {
    auto strokes = circle.strokes;
    for (auto& s : strokes) s.gain = k;
    const Trajectory t = form(circle.start, strokes);
    const double vb = t.velocity(t.breakpoints()[1]).norm();
    EXPECT_GT(vb, previous);
    previous = vb;
  }
}

TEST(Trajectory, ContinuesTheHandsCurrentVelocity) {
  // Taking over a moving hand: the curve starts with its velocity (C1 at activation).
  const HandState start{2.0, kChestRight, Vec3d(0.4, -0.2, 0.1)};
  const Trajectory t = form(start, {GuidingStroke::linear(kChestRight + Vec3d(-0.1, 0.2, 0), 2.7)});
  EXPECT_LT((t.velocity(2.0) - start.velocity).norm(), 1e-9);
  EXPECT_LT((t.position(2.0) - start.position).norm(), 1e-12);
  EXPECT_EQ(t.start_time(), 2.0);
  // Holding outside its interval: the end position at rest.
  EXPECT_LT((t.position(5.0) - (kChestRight + Vec3d(-0.1, 0.2, 0))).norm(), 1e-12);
  EXPECT_EQ(t.velocity(5.0), Vec3d::Zero());
  Vec3d p, v;
  t.evaluate(1.0, &p, &v);
  EXPECT_EQ(v, Vec3d::Zero());
  EXPECT_LT((p - start.position).norm(), 1e-12);
}

TEST(Trajectory, PreparationFollowsTheLogarithmicLaw) {
  const auto& p = params();
  const Vec3d x(-0.2, 0.9, 0.05), xs = kChestRight;
  const double d = (x - xs).norm();
  EXPECT_NEAR(preparation_duration(p, x, xs), p.log_law_c * std::log(d + 1.0), 1e-12);
  EXPECT_EQ(preparation_duration(p, xs, xs), 0.0);
  EXPECT_EQ(preparation_duration(p, xs, xs + Vec3d(1e-4, 0, 0)), p.min_preparation);
  // Longer movements take longer, but less than proportionally.
  const double t1 = preparation_duration(p, xs, xs + Vec3d(0.2, 0, 0));
  const double t2 = preparation_duration(p, xs, xs + Vec3d(0.4, 0, 0));
  EXPECT_GT(t2, t1);
  EXPECT_LT(t2, 2 * t1);
  const GuidingStroke prep = preparatory_stroke(p, xs, 1.5);
  EXPECT_EQ(prep.kind, StrokeKind::kLinear);
  EXPECT_EQ(prep.end_position, xs);
  EXPECT_EQ(prep.end_time, 1.5);
}

TEST(Trajectory, CircumventsTheTorso) {
  const auto& box = params().torso;
  // A retraction from in front of the left chest to beside the right hip: the straight line passes
  // through the torso (Figure 8's case).
  const Vec3d from(0.12, 1.25, 0.2), to(-0.21, 0.92, 0.04);
  ASSERT_TRUE(box.intersects(from, to));
  const HandState start{0.0, from, Vec3d::Zero()};
  const Trajectory t = form(start, {GuidingStroke::linear(to, 0.8)});
  EXPECT_TRUE(t.collision_free());
  EXPECT_GE(t.circumventions(), 1);
  const Sampled s = sampled(t);
  for (int k = 0; k < s.size(); ++k)
    EXPECT_FALSE(box.contains(s.x[k])) << s.time(k) << " " << s.x[k].transpose();
  // The end is still reached at its time.
  EXPECT_LT((t.position(0.8) - to).norm(), 1e-4);
  // Circumventing strokes are linear guiding strokes like any other.
  for (std::size_t i = 0; i < t.strokes().size(); ++i) {
    if (t.origins()[i] == StrokeOrigin::kCircumvention) {
      EXPECT_EQ(t.strokes()[i].kind, StrokeKind::kLinear);
    }
  }

  // A circle drawn partly into the chest, and a target inside it: the wrist stays out.
  auto circle = testing::figure7_circle(Vec3d(0.0, 1.2, 0.16), 0.12);
  const Trajectory c = form(circle.start, circle.strokes);
  for (const auto& x : sampled(c).x) EXPECT_FALSE(box.contains(x));
  const Trajectory inside = form(start, {GuidingStroke::linear(Vec3d(0.0, 1.2, 0.0), 0.6)});
  for (const auto& x : sampled(inside).x) EXPECT_FALSE(box.contains(x));
  EXPECT_EQ(inside.displaced_points(), 1);
  EXPECT_EQ(t.displaced_points(), 0);
  EXPECT_GT(inside.position(0.6).z(), box.max.z());
}

TEST(Trajectory, LogDimensionlessJerkOfEveryBallisticSegment) {
  std::vector<std::pair<HandState, std::vector<GuidingStroke>>> scenes;
  const auto circle = testing::figure7_circle();
  scenes.emplace_back(circle.start, circle.strokes);
  scenes.emplace_back(HandState{0.0, kChestRight, Vec3d::Zero()}, mixed(4, 4));
  scenes.emplace_back(HandState{0.0, Vec3d(0.12, 1.25, 0.2), Vec3d::Zero()},
                      std::vector<GuidingStroke>{GuidingStroke::linear(Vec3d(-0.21, 0.92, 0.04), 0.8)});
  for (const auto& [start, strokes] : scenes) {
    const Trajectory t = form(start, strokes);
    const Sampled s = sampled(t);
    const auto b = t.breakpoints();
    for (std::size_t i = 0; i + 1 < b.size(); ++i) {
      const int from = s.index(b[i]), to = s.index(b[i + 1]);
      if (to - from < 8) continue;  // too few samples for third differences
      EXPECT_GE(testing::log_dimensionless_jerk(s, from, to), -6.0) << "segment " << i;
    }
  }
}

TEST(Trajectory, FormingAgainAllocatesNothing) {
  Trajectory t;
  const auto circle = testing::figure7_circle();
  const auto strokes = mixed(6, 6);
  const HandState start{0.0, kChestRight, Vec3d::Zero()};
  ASSERT_EQ(form_trajectory(params(), start, strokes, t), FormStatus::kOk);
  coverbal::testing::AllocationCounter counter;
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(form_trajectory(params(), start, strokes, t), FormStatus::kOk);
    ASSERT_EQ(form_trajectory(params(), circle.start, circle.strokes, t), FormStatus::kOk);
    ASSERT_EQ(form_trajectory(params(), HandState{0.0, Vec3d(0.12, 1.25, 0.2), Vec3d::Zero()},
                              std::vector<GuidingStroke>{}, t),
              FormStatus::kInvalidStrokes);
    Vec3d p, v;
    t.evaluate(0.3, &p, &v);
  }
  EXPECT_EQ(counter.count(), 0u);
}

TEST(TrajectoryParams, ReadsAndChecksItsFile) {
  const auto& s = builtin::skeleton();
  const auto& p = params();
  EXPECT_GT(p.log_law_c, 0.0);
  // The torso box holds the spine and lies between the hanging arms.
  const Vec3d chest = s.rest_positions()[s.require("vt6")].cast<double>();
  EXPECT_TRUE(p.torso.contains(chest));
  EXPECT_FALSE(p.torso.contains(s.rest_positions()[s.require("r_wrist")].cast<double>(), p.clearance));
  EXPECT_FALSE(p.torso.contains(s.rest_positions()[s.require("l_elbow")].cast<double>(), p.clearance));

  const std::string good(data::file("motor/trajectory.json"));
  auto broken = [&](const std::string& from, const std::string& to) {
    std::string j = good;
    const auto at = j.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    j.replace(at, from.size(), to);
    return j;
  };
  EXPECT_THROW(TrajectoryParams::from_json("{", s), Error);
  EXPECT_THROW(TrajectoryParams::from_json("[]", s), Error);
  EXPECT_THROW(TrajectoryParams::from_json(broken("\"c\": 2.0", "\"c\": -1"), s), Error);
  EXPECT_THROW(TrajectoryParams::from_json(broken("\"c\": 2.0", "\"k\": 2.0"), s), Error);
  EXPECT_THROW(TrajectoryParams::from_json(broken("\"vc4\"", "\"nose\""), s), Error);
  EXPECT_THROW(TrajectoryParams::from_json(broken("\"tangent\": \"bisector\"", "\"tangent\": \"curve\""), s),
               Error);
  EXPECT_EQ(
      TrajectoryParams::from_json(broken("\"tangent\": \"bisector\"", "\"tangent\": \"chord\""), s).tangent,
      Tangent::kChord);
  EXPECT_THROW(TrajectoryParams::from_json(broken("[0.125, 0.0, 0.07]", "[0.125, 0.0]"), s), Error);
  EXPECT_THROW(TrajectoryParams::from_json(broken("[0.125, 0.0, 0.07]", "[-0.2, 0.0, 0.07]"), s), Error);
  // A zero (or too short) shortest preparation could drop gestures as already at their start.
  for (const char* d : {"0", "0.005"}) {
    try {
      TrajectoryParams::from_json(broken("\"min_duration\": 0.12", std::string("\"min_duration\": ") + d), s,
                                  "x.json");
      ADD_FAILURE() << d;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("x.json: log_law.min_duration: must be at least 0.01 s"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(TrajectoryParams::from_json(broken("\"min_duration\": 0.12", "\"min_duration\": 0.01"), s)
                .min_preparation,
            0.01);
  try {
    TrajectoryParams::from_json(broken("\"curvature\": 0.6", "\"curvature\": 3"), s, "x.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.json: curvature"), std::string::npos) << e.what();
  }
}

// Unknown keys at every level of data/motor/trajectory.json are errors; wrong types and numbers out of range
// are refused with their path.
TEST(TrajectoryParams, EveryMistakeInTheParametersIsNamed) {
  const body::Skeleton skeleton = body::Skeleton::from_json(data::file("skeleton.json"));
  coverbal::testing::expect_every_mistake_refused(
      data::file("motor/trajectory.json"), "motor/trajectory.json", {},
      [&](const std::string& text) { TrajectoryParams::from_json(text, skeleton, "motor/trajectory.json"); });
}

}  // namespace
}  // namespace coverbal::motor
