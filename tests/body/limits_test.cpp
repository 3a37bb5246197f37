#include "body/limits.h"

#include <gtest/gtest.h>

#include <random>

#include "../support/builtin.h"
#include "body/skeleton.h"
#include "common/error.h"

namespace coverbal::body {
namespace {

// A square cone about straight down: 30 degrees towards +x, -x, +z, -z, with twist narrowing at +x.
ReachCone square_cone() {
  auto tilt = [](float deg, Vec3 h) {
    const float t = deg * kDegToRad;
    return Vec3(std::sin(t) * h.x(), -std::cos(t), std::sin(t) * h.z());
  };
  const std::array<Vec3, 4> b = {tilt(30, Vec3(1, 0, 0)), tilt(30, Vec3(0, 0, 1)), tilt(30, Vec3(-1, 0, 0)),
                                 tilt(30, Vec3(0, 0, -1))};
  // Counter-clockwise about -y seen from outside: check and reverse as the data does.
  std::array<Vec3, 4> ordered = b;
  if (Vec3(0, -1, 0).cross(b[0]).dot(b[1]) < 0) std::reverse(ordered.begin(), ordered.end());
  const std::array<AngleRange, 4> twist = {AngleRange{-0.2f, 0.2f}, AngleRange{-1.0f, 1.0f},
                                           AngleRange{-1.0f, 1.0f}, AngleRange{-1.0f, 1.0f}};
  std::array<AngleRange, 4> t = twist;
  if (ordered[0] != b[0]) {
    // keep the narrow range on the +x direction
    for (int i = 0; i < 4; ++i)
      t[i] = ordered[i].x() > 0.4f ? AngleRange{-0.2f, 0.2f} : AngleRange{-1.0f, 1.0f};
  }
  return ReachCone(Vec3(0, -1, 0), Vec3(0, -1, 0), AngleRange{-1.0f, 1.0f}, ordered, t);
}

Vec3 tilt_dir(float deg, float azimuth_deg) {
  const float t = deg * kDegToRad, a = azimuth_deg * kDegToRad;
  return Vec3(std::sin(t) * std::cos(a), -std::cos(t), std::sin(t) * std::sin(a));
}

TEST(ReachCone, RejectsBadPolygons) {
  const std::array<Vec3, 2> two = {Vec3(1, -1, 0).normalized(), Vec3(-1, -1, 0).normalized()};
  const std::array<AngleRange, 2> t2{};
  EXPECT_THROW(ReachCone(Vec3(0, -1, 0), Vec3(0, -1, 0), {}, two, t2), Error);
  // Clockwise order is rejected.
  std::array<Vec3, 4> b = {tilt_dir(30, 0), tilt_dir(30, 90), tilt_dir(30, 180), tilt_dir(30, 270)};
  const std::array<AngleRange, 4> t4{};
  const bool ccw = Vec3(0, -1, 0).cross(b[0]).dot(b[1]) > 0;
  if (ccw) std::reverse(b.begin(), b.end());
  EXPECT_THROW(ReachCone(Vec3(0, -1, 0), Vec3(0, -1, 0), {}, b, t4), Error);
  // An axis outside the cone is rejected.
  std::reverse(b.begin(), b.end());
  EXPECT_THROW(ReachCone(Vec3(1, 0, 0), Vec3(0, -1, 0), {}, b, t4), Error);
  EXPECT_NO_THROW(ReachCone(Vec3(0, -1, 0), Vec3(0, -1, 0), {}, b, t4));
  // A pentagram's order: every step counter-clockwise, but twice round the center.
  const float sense = ccw ? 1.0f : -1.0f;
  std::array<Vec3, 5> star{};
  for (int i = 0; i < 5; ++i) star[i] = tilt_dir(30, sense * 144.0f * static_cast<float>(i));
  const std::array<AngleRange, 5> t5{};
  EXPECT_THROW(ReachCone(Vec3(0, -1, 0), Vec3(0, -1, 0), {}, star, t5), Error);
  std::array<Vec3, 5> pentagon{};
  for (int i = 0; i < 5; ++i) pentagon[i] = tilt_dir(30, sense * 72.0f * static_cast<float>(i));
  EXPECT_NO_THROW(ReachCone(Vec3(0, -1, 0), Vec3(0, -1, 0), {}, pentagon, t5));
}

TEST(ReachCone, DirectionsInsideOutsideAndOnTheBoundary) {
  const ReachCone c = square_cone();
  EXPECT_TRUE(c.contains(Vec3(0, -1, 0)));
  for (float az = 0; az < 360; az += 15) {
    EXPECT_TRUE(c.contains(tilt_dir(20, az))) << az;   // inside every way round
    EXPECT_FALSE(c.contains(tilt_dir(45, az))) << az;  // outside every way round
    EXPECT_GT(c.outside_angle(tilt_dir(45, az)), 0.0f);
  }
  EXPECT_TRUE(c.contains(tilt_dir(30, 0)));  // a boundary vertex
  // The middle of an edge of a square cone lies a little closer to the center than its vertices.
  EXPECT_TRUE(c.contains(tilt_dir(22, 45)));
  EXPECT_FALSE(c.contains(tilt_dir(24, 45)));
  // The nearest inside direction of an outside one lies on the boundary, at the right angle.
  const Vec3 out = tilt_dir(50, 0);
  const Vec3 in = c.nearest_inside(out);
  EXPECT_NEAR(angle_between(in, tilt_dir(30, 0)), 0.0f, 1e-4f);
  EXPECT_NEAR(c.outside_angle(out), 20.0f * kDegToRad, 1e-4f);
  EXPECT_TRUE(c.contains(in, 1e-5f));
  // Opposite the center.
  EXPECT_FALSE(c.contains(Vec3(0, 1, 0)));
  EXPECT_TRUE(c.contains(c.nearest_inside(Vec3(0, 1, 0)), 1e-5f));
}

TEST(ReachCone, TwistVariesOverTheCone) {
  const ReachCone c = square_cone();
  const AngleRange at_center = c.twist_range(Vec3(0, -1, 0));
  EXPECT_NEAR(at_center.min, -1.0f, 1e-5f);
  EXPECT_NEAR(at_center.max, 1.0f, 1e-5f);
  const AngleRange at_narrow = c.twist_range(tilt_dir(30, 0));
  EXPECT_NEAR(at_narrow.max, 0.2f, 1e-4f);
  const AngleRange halfway = c.twist_range(tilt_dir(15, 0));
  EXPECT_GT(halfway.max, 0.2f);
  EXPECT_LT(halfway.max, 1.0f);
  EXPECT_NEAR(c.twist_range(tilt_dir(30, 90)).max, 1.0f, 1e-4f);
  // Twist at several swings: compose and decompose agree, and the limits act on the twist.
  for (float swing : {0.0f, 10.0f, 16.0f, 20.0f}) {
    for (float az : {0.0f, 60.0f, 135.0f, 250.0f}) {
      const Vec3 d = tilt_dir(swing, az);
      for (float tw : {-0.9f, -0.1f, 0.0f, 0.15f, 0.9f}) {
        const Quat q = c.compose(d, tw);
        EXPECT_LT(angle_between(q * c.axis(), d), 1e-5f);
        EXPECT_NEAR(c.twist(q, d), tw, 1e-5f);
        const AngleRange r = c.twist_range(d);
        EXPECT_EQ(c.violation(q) <= 1e-6f, r.contains(tw)) << swing << " " << az << " " << tw;
      }
    }
  }
}

TEST(ReachCone, ClampGivesTheNearestRotationWithinTheLimits) {
  const ReachCone c = square_cone();
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int n = 0; n < 2000; ++n) {
    Quat q(u(rng), u(rng), u(rng), u(rng));
    if (q.norm() < 0.1f) continue;
    q.normalize();
    const Quat k = c.clamp(q);
    EXPECT_LE(c.violation(k), 1e-4f);
    if (c.violation(q) == 0.0f) {
      EXPECT_LT(rotation_distance(q, k), 1e-6f);
    }
  }
}

TEST(EulerLimit, DecomposesEveryOrder) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.2f, 1.2f);
  const std::array<std::array<std::uint8_t, 3>, 6> orders = {
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& order : orders) {
    EulerLimit e;
    e.axis = order;
    for (int n = 0; n < 200; ++n) {
      const std::array<float, 3> a = {u(rng), u(rng), u(rng)};
      const Quat q = e.rotation(a);
      const auto b = e.angles(q);
      EXPECT_LT(rotation_distance(q, e.rotation(b)), 1e-4f);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-3f);
    }
  }
}

TEST(EulerLimit, LockedAxesAndRangesAreEnforced) {
  EulerLimit e;
  e.count = 2;
  e.axis = {2, 0, 1};
  e.range = {AngleRange{-0.2f, 1.5f}, AngleRange{-0.3f, 0.3f}, AngleRange{}};
  const std::array<float, 3> ok = {1.0f, 0.2f, 0.0f};
  EXPECT_LE(e.violation(e.rotation(ok)), 1e-5f);
  const std::array<float, 3> over = {1.7f, 0.0f, 0.0f};
  EXPECT_NEAR(e.violation(e.rotation(over)), 0.2f, 1e-4f);
  const std::array<float, 3> locked = {0.5f, 0.0f, 0.4f};  // rotation about the locked y axis
  EXPECT_GT(e.violation(e.rotation(locked)), 0.3f);
  const Quat c = e.clamp(e.rotation(locked));
  EXPECT_LE(e.violation(c), 1e-5f);
}

TEST(Math, FastAtan2MatchesLibm) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  float worst = 0.0f;
  for (int n = 0; n < 200000; ++n) {
    const float y = u(rng), x = u(rng);
    worst =
        std::max(worst, std::abs(fast_atan2(y, x) - static_cast<float>(std::atan2(double(y), double(x)))));
  }
  EXPECT_LT(worst, 4e-7f);
  EXPECT_EQ(fast_atan2(0.0f, 0.0f), 0.0f);
  EXPECT_NEAR(fast_atan2(1.0f, 0.0f), kPi / 2, 1e-7f);
  EXPECT_NEAR(fast_atan2(0.0f, -1.0f), kPi, 1e-6f);
  EXPECT_NEAR(fast_atan2(-1e-30f, -1.0f), -kPi, 1e-6f);
  EXPECT_NEAR(fast_atan2(1e30f, 1e-30f), kPi / 2, 1e-7f);
}

TEST(HingeLimit, OneAxisOnly) {
  HingeLimit h;
  h.axis = Vec3(-1, 0, 0);
  h.range = {0.0f, 2.5f};
  EXPECT_NEAR(h.angle(h.rotation(1.2f)), 1.2f, 1e-5f);
  EXPECT_LE(h.violation(h.rotation(1.2f)), 1e-5f);
  EXPECT_NEAR(h.violation(h.rotation(-0.3f)), 0.3f, 1e-4f);
  EXPECT_GT(h.violation(axis_angle(Vec3::UnitY(), 0.2f)), 0.19f);
  EXPECT_NEAR(h.angle(h.clamp(h.rotation(2.9f))), 2.5f, 1e-5f);
  // Angles are on the circle: outside the range, the bound the shorter way round.
  HingeLimit elbow;
  elbow.range = {0.0f, 145.0f * kDegToRad};
  EXPECT_NEAR(elbow.angle(elbow.clamp(elbow.rotation(-179.0f * kDegToRad))), 145.0f * kDegToRad, 1e-4f);
  EXPECT_NEAR(elbow.angle(elbow.clamp(elbow.rotation(-20.0f * kDegToRad))), 0.0f, 1e-4f);
  EXPECT_NEAR(elbow.violation(elbow.rotation(-179.0f * kDegToRad)), 36.0f * kDegToRad, 1e-3f);
  EXPECT_EQ(elbow.range.excess(1.0f), 0.0f);
}

TEST(StandardLimits, InterpolationStaysWithinEveryJointsLimits) {
  const Skeleton& s = builtin::skeleton();
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int j = 1; j < s.size(); ++j) {
    for (int n = 0; n < 50; ++n) {
      const Quat a = s.clamp(j, Quat(1.0f + u(rng), u(rng), u(rng), u(rng)).normalized());
      const Quat b = s.clamp(j, Quat(1.0f + u(rng), u(rng), u(rng), u(rng)).normalized());
      for (float t : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
        const Quat q = s.interpolate(j, a, b, t);
        EXPECT_LE(s.violation(j, q), 1e-4f) << s.name(j);
      }
      EXPECT_LT(rotation_distance(s.interpolate(j, a, b, 0.0f), a), 2e-3f) << s.name(j);
      EXPECT_LT(rotation_distance(s.interpolate(j, a, b, 1.0f), b), 2e-3f) << s.name(j);
    }
  }
}

TEST(StandardLimits, ShoulderConeMatchesHumanRanges) {
  const Skeleton& s = builtin::skeleton();
  for (const char* side : {"r", "l"}) {
    const ReachCone& c = s.cone(s.require(std::string(side) + "_shoulder"));
    const float out = side[0] == 'r' ? -1.0f : 1.0f;                     // lateral direction of this side
    EXPECT_TRUE(c.contains(Vec3(0, -1, 0)));                             // hanging
    EXPECT_TRUE(c.contains(Vec3(0, 0, 1)));                              // forward
    EXPECT_TRUE(c.contains(Vec3(out, 0, 0)));                            // sideways
    EXPECT_TRUE(c.contains(Vec3(0, 1, 0.1f).normalized()));              // overhead
    EXPECT_TRUE(c.contains(Vec3(-out * 0.5f, 0, 0.85f).normalized()));   // across the chest
    EXPECT_FALSE(c.contains(Vec3(-out, 0, 0)));                          // through the body
    EXPECT_FALSE(c.contains(Vec3(0, 0, -1)));                            // straight back
    EXPECT_FALSE(c.contains(Vec3(-out * 0.7f, -0.7f, 0).normalized()));  // into the hip
  }
  const ReachCone& w = s.cone(s.require("r_wrist"));
  EXPECT_TRUE(w.contains(Vec3(0, -1, 0)));
  EXPECT_TRUE(w.contains(Vec3(std::sin(1.2f), -std::cos(1.2f), 0)));   // flexion towards the palm (+x)
  EXPECT_FALSE(w.contains(Vec3(0, -std::cos(0.7f), std::sin(0.7f))));  // 40 degrees radial is too far
}

}  // namespace
}  // namespace coverbal::body
