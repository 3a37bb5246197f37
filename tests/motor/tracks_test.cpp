#include "motor/tracks.h"

#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

#include "../support/builtin.h"
#include "body/skeleton.h"
#include "common/error.h"
#include "motor/joint_channels.h"

namespace coverbal::motor {
namespace {

using body::Quat;
using body::Vec3;

TEST(AngleTrack, RefusesInvalidKeys) {
  AngleTrack t;
  t.reset(2);
  const std::array<float, 2> a = {0.1f, 0.2f};
  const std::array<float, 3> wrong = {0, 0, 0};
  EXPECT_TRUE(t.add_key(1.0, a));
  EXPECT_FALSE(t.add_key(1.0, a));  // not after the previous key
  EXPECT_FALSE(t.add_key(0.5, a));
  EXPECT_FALSE(t.add_key(2.0, wrong));  // wrong channel count
  EXPECT_FALSE(t.add_key(NAN, a));
  const std::array<float, 2> bad = {NAN, 0.0f};
  EXPECT_FALSE(t.add_key(3.0, bad));
  for (int k = 1; k < kMaxKeys; ++k) EXPECT_TRUE(t.add_key(1.0 + k, a));
  EXPECT_FALSE(t.add_key(100.0, a));  // full
  std::array<float, 2> out{};
  EXPECT_FALSE(t.evaluate(0.0, out));  // not started
  AngleTrack empty;
  empty.reset(2);
  empty.start(0.0, a, a);
  EXPECT_FALSE(empty.started());
  EXPECT_FALSE(empty.evaluate(0.5, out));
}

TEST(AngleTrack, StartsFromTheLiveStateAndMeetsItsKeys) {
  AngleTrack t;
  t.reset(2);
  const std::array<float, 2> k0 = {1.0f, -0.5f}, k1 = {0.2f, 0.3f};
  t.add_key(1.0, k0);
  t.add_key(2.0, k1);
  const std::array<float, 2> v0 = {0.0f, 0.1f}, r0 = {2.0f, -1.0f};
  t.start(0.4, v0, r0);
  std::array<float, 2> v{}, r{};
  // C1 at the start: the current value and rate.
  t.evaluate(0.4, v, r);
  EXPECT_FLOAT_EQ(v[0], v0[0]);
  const double h = 1e-4;
  std::array<float, 2> a{}, b{};
  t.evaluate(0.4 + h, a);
  t.evaluate(0.4 + 2 * h, b);
  EXPECT_NEAR((a[0] - v0[0]) / h, r0[0], 1e-2);
  EXPECT_NEAR((a[1] - v0[1]) / h, r0[1], 1e-2);
  // The keys at their times, at rest there.
  t.evaluate(1.0, v, r);
  EXPECT_NEAR(v[0], 1.0f, 1e-6);
  EXPECT_NEAR(v[1], -0.5f, 1e-6);
  EXPECT_NEAR(r[0], 0.0f, 1e-5);
  t.evaluate(1.5, v, r);
  EXPECT_NEAR(v[0], 0.6f, 1e-6);            // the minimum-jerk ease is symmetric
  EXPECT_NEAR(r[0], -0.8f * 1.875f, 1e-4);  // peak rate 15/8 of the mean
  t.evaluate(2.0, v);
  EXPECT_NEAR(v[1], 0.3f, 1e-6);
  t.evaluate(9.0, v, r);  // holds the last key
  EXPECT_FLOAT_EQ(v[0], 0.2f);
  EXPECT_FLOAT_EQ(r[0], 0.0f);
  EXPECT_TRUE(t.settled(2.0));
  EXPECT_FALSE(t.settled(1.9));
  // Rates agree with differences of values everywhere.
  for (double x = 0.45; x < 2.0; x += 0.05) {
    t.evaluate(x, v, r);
    t.evaluate(x + h, a);
    EXPECT_NEAR((a[0] - v[0]) / h, r[0], 2e-2) << x;
  }
}

TEST(AngleTrack, KeysDueTooSoonAreReachedAfterTheShortestBlend) {
  AngleTrack t;
  t.reset(1);
  const float k0 = 1.0f, k1 = 2.0f;
  t.add_key(1.0, std::span<const float>(&k0, 1));
  t.add_key(1.01, std::span<const float>(&k1, 1));
  const float v0 = 0.0f, r0 = 0.0f;
  t.start(1.0, std::span<const float>(&v0, 1), std::span<const float>(&r0, 1));
  float v = 0;
  t.evaluate(1.0 + kMinBlend, std::span<float>(&v, 1));
  EXPECT_NEAR(v, 2.0f, 1e-6);  // skipped the past key, reached the last one
  t.shift(1.0);
  EXPECT_DOUBLE_EQ(t.key_time(0), 2.0);
}

TEST(Rotations, ExponentialMapAndJacobian) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  for (int i = 0; i < 50; ++i) {
    const Vec3 v(u(rng), u(rng), u(rng));
    EXPECT_LT((log_map(exp_map(v)) - v).norm(), 1e-4f);
    // d/dt exp(v + t e) at 0 = exp(v) * (J_r(v) e)^, so J_r^-1 of that body rate gives e back.
    const Vec3 e(u(rng), u(rng), u(rng));
    const float h = 1e-3f;
    const Quat a = exp_map(v - h * e), b = exp_map(v + h * e);
    const Vec3 w = log_map(exp_map(v).conjugate() * b) - log_map(exp_map(v).conjugate() * a);
    EXPECT_LT((right_jacobian_inverse(v, w / (2 * h)) - e).norm(), 2e-2f * (1 + e.norm()));
  }
  EXPECT_LT(log_map(Quat::Identity()).norm(), 1e-9f);
  EXPECT_LT((log_map(Quat(-1, 0, 0, 0))).norm(), 1e-9f);  // -q is q
}

TEST(RotationTrack, ContinuesTheAngularVelocityAndMeetsItsKeys) {
  RotationTrack t;
  EXPECT_FALSE(t.add_key(NAN, Quat::Identity()));
  EXPECT_FALSE(t.add_key(1.0, Quat(0, 0, 0, 0)));
  const Quat k0 = body::axis_angle(Vec3::UnitY(), 1.2f),
             k1 = body::axis_angle(Vec3(1, 1, 0).normalized(), -0.7f);
  ASSERT_TRUE(t.add_key(1.0, k0));
  ASSERT_TRUE(t.add_key(1.8, k1));
  EXPECT_FALSE(t.add_key(1.5, k1));
  const Quat q0 = body::axis_angle(Vec3::UnitX(), 0.4f);
  const Vec3 w0(0.5f, -1.0f, 2.0f);
  t.start(0.3, q0, w0);
  Quat q, a;
  t.evaluate(0.3, &q);
  EXPECT_LT(body::rotation_distance(q, q0), 1e-5f);
  const double h = 1e-3;
  t.evaluate(0.3 + h, &a);
  const Vec3 w = log_map(a * q0.conjugate()) / static_cast<float>(h);  // outer-frame angular velocity
  EXPECT_LT((w - w0).norm(), 0.05f * w0.norm());
  t.evaluate(1.0, &q);
  EXPECT_LT(body::rotation_distance(q, k0), 1e-4f);
  t.evaluate(1.8, &q);
  EXPECT_LT(body::rotation_distance(q, k1), 1e-4f);
  t.evaluate(5.0, &q);
  EXPECT_LT(body::rotation_distance(q, k1), 1e-6f);
  // Continuous everywhere: no jump between successive milliseconds.
  Quat prev;
  t.evaluate(0.3, &prev);
  for (double x = 0.301; x < 2.0; x += 0.001) {
    t.evaluate(x, &q);
    EXPECT_LT(body::rotation_distance(prev, q), 0.01f) << x;
    prev = q;
  }
}

TEST(JointChannels, AnglesWithinLimitsRoundTrip) {
  const auto& s = builtin::skeleton();
  const std::array<std::string_view, 1> cone = {"r_wrist"};
  EXPECT_THROW(JointChannels(s, cone), Error);
  const std::array<std::string_view, 1> unknown = {"r_index9"};
  EXPECT_THROW(JointChannels(s, unknown), Error);
  const std::array<std::string_view, 4> names = {"r_thumb1", "r_thumb2", "r_index1", "vc4"};
  const JointChannels c(s, names);
  EXPECT_EQ(c.channels(), 3 + 1 + 2 + 3);
  std::vector<Quat> local(s.size(), Quat::Identity());
  std::array<float, kMaxChannels> a{}, back{};
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  for (int i = 0; i < 100; ++i) {
    for (int k = 0; k < c.channels(); ++k) a[k] = u(rng);
    c.write(a, local);
    for (int j = 0; j < static_cast<int>(c.joints().size()); ++j) {
      const int index = c.joints()[j].index;
      EXPECT_TRUE(s.within_limits(index, local[index], 1e-4f)) << s.name(index);
      EXPECT_LE(body::rotation_distance(c.rotation(j, a), local[index]), 1e-5f) << s.name(index);
    }
    c.clamp(a);
    c.angles(local, back);
    for (int k = 0; k < c.channels(); ++k) EXPECT_NEAR(back[k], a[k], 1e-4f) << k;
  }
}

}  // namespace
}  // namespace coverbal::motor
