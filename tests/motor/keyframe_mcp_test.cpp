// Keyframed postures (motor/keyframe_mcp.h): the frames' sampling, linear and monotone cubic, and the MCP
// that plays them over what the other programs write.
#include "motor/keyframe_mcp.h"

#include <gtest/gtest.h>

#include <span>
#include <vector>

#include "../support/alloc_counter.h"
#include "../support/builtin.h"
#include "common/error.h"

namespace coverbal::motor {
namespace {

using body::Quat;
using body::Vec3;

KeyframedPosture posture(int id, spec::KeyframeMode mode, std::span<const int> joints,
                         std::span<const double> times, std::span<const Quat> rotations, double in = 0.0,
                         double out = 0.0) {
  KeyframedPosture p;
  p.id = id;
  p.mode = mode;
  p.joints = joints;
  p.times = times;
  p.rotations = rotations;
  p.blend_in = in;
  p.blend_out = out;
  return p;
}

float value_at(spec::KeyframeMode mode, const std::vector<double>& times, const std::vector<float>& v,
               double t) {
  const KeyframeSample s = sample_keyframes(times, t);
  return keyframe_value(mode, s, v[s.before], v[s.a], v[s.b], v[s.after]);
}

TEST(Keyframes, PassThroughEveryFrameAndHoldTheEnds) {
  const std::vector<double> times = {1.0, 1.5, 3.0, 3.2};
  const std::vector<float> v = {0.0f, 0.8f, 0.2f, 1.0f};
  for (const auto mode : {spec::KeyframeMode::kLinear, spec::KeyframeMode::kSpline}) {
    for (std::size_t k = 0; k < times.size(); ++k)
      EXPECT_NEAR(value_at(mode, times, v, times[k]), v[k], 1e-5f);
    EXPECT_EQ(value_at(mode, times, v, 0.0), 0.0f);  // before the first frame: the first
    EXPECT_EQ(value_at(mode, times, v, 9.0), 1.0f);  // after the last: the last
  }
  EXPECT_NEAR(value_at(spec::KeyframeMode::kLinear, times, v, 1.25), 0.4f, 1e-6f);
}

TEST(Keyframes, TheSplineIsMonotoneBetweenFramesAndFlatOnAPlateau) {
  // An expression's shape: rise, hold, fall. A Catmull-Rom curve would bulge above the plateau.
  const std::vector<double> times = {0.0, 0.3, 0.8, 1.1};
  const std::vector<float> v = {0.0f, 0.6f, 0.6f, 0.0f};
  float previous = 0.0f;
  for (double t = 0.0; t <= 1.1; t += 0.01) {
    const float x = value_at(spec::KeyframeMode::kSpline, times, v, t);
    EXPECT_LE(x, 0.6f + 1e-6f) << t;
    EXPECT_GE(x, -1e-6f) << t;
    if (t > 0.3 && t < 0.8) {
      EXPECT_NEAR(x, 0.6f, 1e-6f) << t;
    }
    if (t <= 0.3) {
      EXPECT_GE(x, previous - 1e-6f) << t;  // rises without a dip
    }
    previous = x;
  }
  // Smooth through a frame of a monotone run: no kink (the slopes either side agree).
  const std::vector<double> run_t = {0.0, 1.0, 2.0};
  const std::vector<float> run = {0.0f, 1.0f, 3.0f};
  const float h = 1e-3f;
  const float left = (value_at(spec::KeyframeMode::kSpline, run_t, run, 1.0) -
                      value_at(spec::KeyframeMode::kSpline, run_t, run, 1.0 - h)) /
                     h;
  const float right = (value_at(spec::KeyframeMode::kSpline, run_t, run, 1.0 + h) -
                       value_at(spec::KeyframeMode::kSpline, run_t, run, 1.0)) /
                      h;
  EXPECT_NEAR(left, right, 0.02f);
}

TEST(KeyframeMcp, BlendsInFromWhereTheJointsArePlaysItsFramesAndBlendsOut) {
  const auto& s = builtin::skeleton();
  KeyframeMcp mcp(s);
  const int elbow = s.require("l_elbow");
  const Quat held = s.clamp(elbow, body::axis_angle(Vec3::UnitX(), -1.0f));
  const std::vector<int> joints = {elbow};
  const std::vector<double> times = {1.0, 2.0};
  const std::vector<Quat> rotations = {held, Quat::Identity()};
  mcp.add(posture(7, spec::KeyframeMode::kLinear, joints, times, rotations, 0.5, 0.5));
  std::vector<Quat> local(static_cast<std::size_t>(s.size()), Quat::Identity());
  const Quat start = s.clamp(elbow, body::axis_angle(Vec3::UnitX(), -0.3f));
  body::Vec3 root = Vec3::Zero();
  const auto at = [&](double t) {
    local[static_cast<std::size_t>(elbow)] = start;  // what the arm's own program writes every frame
    return mcp.update(t, local, root);
  };
  EXPECT_EQ(at(0.4), s.size());  // not yet: nothing written
  EXPECT_LT(body::rotation_distance(local[elbow], start), 1e-6f);
  EXPECT_EQ(at(0.75), elbow);  // half way in
  const float in = body::rotation_distance(local[elbow], start);
  EXPECT_GT(in, 0.05f);
  EXPECT_LT(in, body::rotation_distance(held, start) - 0.05f);
  at(1.0);
  EXPECT_LT(body::rotation_distance(local[elbow], held), 1e-5f);
  at(2.0);
  EXPECT_LT(body::rotation_distance(local[elbow], Quat::Identity()), 1e-5f);
  EXPECT_TRUE(mcp.active());
  at(2.6);
  EXPECT_LT(body::rotation_distance(local[elbow], start), 1e-6f);  // blended out
  EXPECT_FALSE(mcp.active());
}

TEST(KeyframeMcp, ABlendOverAJointNoOtherProgramWritesFollowsItsCurveNotItsOwnLastFrame) {
  const auto& s = builtin::skeleton();
  KeyframeMcp mcp(s);
  const int knee = s.require("l_knee");
  const Quat bent = s.clamp(knee, body::axis_angle(Vec3::UnitX(), 1.2f));
  const std::vector<int> joints = {knee};
  const std::vector<double> times = {2.0};
  const std::vector<Quat> rotations = {bent};
  mcp.add(posture(1, spec::KeyframeMode::kLinear, joints, times, rotations, 1.0, 0.0));
  std::vector<Quat> local(static_cast<std::size_t>(s.size()), Quat::Identity());
  Vec3 root = Vec3::Zero();
  // Many frames: each sees the knee as the posture left it. Half way through the blend (smoothstep 0.5),
  // the knee is half way, as with one frame.
  for (double t = 0.9; t < 1.5 - 1e-9; t += 1.0 / 240.0) mcp.update(t, local, root);
  mcp.update(1.5, local, root);
  EXPECT_NEAR(body::rotation_distance(local[knee], Quat::Identity()), 0.6f, 0.01f);
}

TEST(KeyframeMcp, RefusesWhatItCannotPlayAndAllocatesNothingPerFrame) {
  const auto& s = builtin::skeleton();
  KeyframeMcp mcp(s);
  const std::vector<int> joints = {s.require("r_elbow")};
  const std::vector<double> times = {1.0, 0.5};
  const std::vector<Quat> two = {Quat::Identity(), Quat::Identity()};
  EXPECT_THROW(mcp.add(posture(1, spec::KeyframeMode::kLinear, joints, times, two)),
               Error);  // times decrease
  const std::vector<double> one_time = {1.0};
  EXPECT_THROW(mcp.add(posture(1, spec::KeyframeMode::kLinear, joints, one_time, two)), Error);  // sizes
  const std::vector<int> unknown = {999};
  const std::vector<Quat> one = {Quat::Identity()};
  EXPECT_THROW(mcp.add(posture(1, spec::KeyframeMode::kLinear, unknown, one_time, one)), Error);
  for (int i = 0; i < KeyframeMcp::kMaxPostures; ++i)
    mcp.add(posture(i, spec::KeyframeMode::kSpline, joints, one_time, one));
  EXPECT_THROW(mcp.add(posture(9, spec::KeyframeMode::kSpline, joints, one_time, one)),
               Error);  // all slots used
  std::vector<Quat> local(static_cast<std::size_t>(s.size()), Quat::Identity());
  Vec3 root = Vec3::Zero();
  mcp.update(0.5, local, root);
  const coverbal::testing::AllocationCounter frames;
  for (double t = 0.5; t < 1.5; t += 1.0 / 60.0) mcp.update(t, local, root);
  EXPECT_EQ(frames.count(), 0u);
}

}  // namespace
}  // namespace coverbal::motor
