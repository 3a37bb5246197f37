#include "ik/arm_ik.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "../support/builtin.h"
#include "../support/json_mutations.h"
#include "common/embedded_data.h"
#include "common/error.h"
#include "ik/arm_sampling.h"

namespace coverbal::ik {
namespace {

using body::kDegToRad;
using body::kPi;

struct Fixture {
  const body::Skeleton& s = builtin::skeleton();
  const ArmParameters& p = builtin::arm_parameters();
  ArmModel right = ArmModel::build(s, Arm::kRight, builtin::arm_parameters());
  ArmModel left = ArmModel::build(s, Arm::kLeft, builtin::arm_parameters());
  body::Pose pose{s};
  std::vector<body::Transform> model = std::vector<body::Transform>(s.size());
  body::Transform torso;

  Fixture() {
    body::local_to_model(s, pose, model);
    torso = model[right.torso];
  }

  // FK of the whole body with the IK's output: the wrist's position and the hand's orientation.
  body::Transform hand(const ArmModel& arm) {
    body::local_to_model(s, pose, model);
    return model[arm.wrist];
  }

  float worst_violation() { return body::worst_violation(s, pose.local).radians; }
};

TEST(ArmIk, SamplesAreWithinLimitsAndReachTheirGoal) {
  Fixture f;
  std::mt19937 rng(1);
  for (int n = 0; n < 200; ++n) {
    const ArmSample a = sample_arm(f.right, f.p, f.torso, rng);
    f.pose = body::Pose(f.s);
    f.pose.local[f.right.clavicle] = a.clavicle;
    f.pose.local[f.right.shoulder] = a.shoulder;
    f.pose.local[f.right.elbow] = a.elbow;
    f.pose.local[f.right.wrist] = a.wrist;
    EXPECT_LE(f.worst_violation(), 1e-4f);
    const body::Transform h = f.hand(f.right);
    EXPECT_LT((h.translation - a.goal.wrist_position).norm(), 1e-5f);
    EXPECT_LT(body::rotation_distance(h.rotation, a.goal.hand_orientation), 1e-4f);
  }
}

TEST(ArmIk, RejectsAMismatchedPoseSpan) {
  Fixture f;
  std::vector<Quat> few(3, Quat::Identity());
  ArmGoal g;
  g.wrist_position = Vec3(-0.2f, 1.2f, 0.3f);
  const ArmSolution sol = solve_arm(f.right, f.p, f.torso, g, few);
  EXPECT_EQ(few[0].coeffs(), Quat::Identity().coeffs());
  EXPECT_EQ(sol.status, kInvalidGoal);
  EXPECT_FALSE(sol.reached());
}

TEST(ArmIk, NonFiniteGoalsLeaveThePoseUntouched) {
  Fixture f;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const std::vector<Quat> before = f.pose.local;
  for (int k = 0; k < 5; ++k) {
    ArmGoal g;
    g.wrist_position = Vec3(-0.2f, 1.2f, 0.3f);
    g.has_orientation = true;
    if (k == 0) g.wrist_position.x() = nan;
    if (k == 1) g.wrist_position.z() = inf;
    if (k == 2) g.hand_orientation = Quat(nan, 0, 0, 0);
    if (k == 3) g.swivel = inf;
    if (k == 4) g.previous_swivel = -inf;
    const ArmSolution sol = solve_arm(f.right, f.p, f.torso, g, f.pose.local);
    EXPECT_EQ(sol.status, kInvalidGoal) << k;
    EXPECT_FALSE(sol.reached()) << k;
    for (std::size_t j = 0; j < before.size(); ++j) ASSERT_EQ(f.pose.local[j].coeffs(), before[j].coeffs());
  }
  body::Transform bad = f.torso;
  bad.translation.y() = nan;
  ArmGoal g;
  g.wrist_position = Vec3(-0.2f, 1.2f, 0.3f);
  EXPECT_EQ(solve_arm(f.right, f.p, bad, g, f.pose.local).status, kInvalidGoal);
}

TEST(ArmIk, AnyMaximumSwivelStepGivesAFiniteSolveWithinLimits) {
  // The tracking walks from the previous swivel in strides: a huge or NaN step must neither loop for long
  // nor convert an out-of-range float to int.
  Fixture f;
  for (const float step : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                           1e30f, 1e3f, 0.0f, -1.0f}) {
    ArmGoal g;
    g.wrist_position = f.torso.translation + Vec3(-0.25f, 0.05f, 0.35f);
    g.previous_swivel = 0.3f;
    g.max_swivel_step = step;
    const ArmSolution sol = solve_arm(f.right, f.p, f.torso, g, f.pose.local);
    EXPECT_NE(sol.status & kInvalidGoal, kInvalidGoal) << step;
    EXPECT_TRUE(std::isfinite(sol.swivel)) << step;
    EXPECT_LE(f.worst_violation(), 1e-4f) << step;
  }
}

TEST(ArmIk, TheModelTakesItsSwivelReferenceFromTheGivenParameters) {
  const body::Skeleton& s = builtin::skeleton();
  ArmParameters p = builtin::arm_parameters();
  p.reference_elbow = Vec3(1.0f, 0.0f, 0.0f);
  const ArmModel standard = ArmModel::build(s, Arm::kRight, builtin::arm_parameters());
  const ArmModel custom = ArmModel::build(s, Arm::kRight, p);
  EXPECT_GT((standard.reference_elbow - custom.reference_elbow).norm(), 0.1f);
}

TEST(ArmIk, ReachesTenThousandFeasibleGoalsWithinLimits) {
  Fixture f;
  std::mt19937 rng(2024);
  int tried = 0, reached = 0, exact_orientation = 0;
  float worst_position = 0.0f, worst_violation = 0.0f;
  for (const ArmModel* arm : {&f.right, &f.left}) {
    for (int n = 0, of_arm = 0; n < 6000 && of_arm < 5000; ++n) {
      const ArmSample sample = sample_arm(*arm, f.p, f.torso, rng);
      if (!sample.consistent) continue;
      ++of_arm;
      const ArmGoal& g = sample.goal;
      ++tried;
      f.pose = body::Pose(f.s);
      const ArmSolution sol = solve_arm(*arm, f.p, f.torso, g, f.pose.local);
      const body::Transform h = f.hand(*arm);
      const float position_error = (h.translation - g.wrist_position).norm();
      worst_violation = std::max(worst_violation, f.worst_violation());
      ASSERT_TRUE(std::isfinite(position_error));
      if (sol.reached()) {
        ++reached;
        worst_position = std::max(worst_position, position_error);
        EXPECT_NEAR(sol.position_error, position_error, 1e-5f);
      }
      if (body::rotation_distance(h.rotation, g.hand_orientation) < 1e-3f) ++exact_orientation;
    }
  }
  EXPECT_EQ(tried, 10000);
  // Every goal is reachable by construction: the solver must find a swivel for it.
  EXPECT_GE(reached, tried * 995 / 1000) << "reached " << reached << " of " << tried;
  EXPECT_LE(worst_position, 1e-4f);  // 0.1 mm
  EXPECT_GE(exact_orientation, tried * 99 / 100) << exact_orientation << " of " << tried;
  EXPECT_LE(worst_violation, 1e-4f);
}

TEST(ArmIk, RandomGestureSpaceTargetsAreReachedOrHonestlyRefused) {
  Fixture f;
  std::mt19937 rng(99);
  const Vec3 shoulder = f.s.rest_positions()[f.right.shoulder];
  // The gesture space in front of the right half of the body: hips to head, across to the far side.
  std::uniform_real_distribution<float> x(shoulder.x() - 0.45f, 0.25f), y(0.85f, 1.75f), z(0.05f, 0.60f);
  int reached = 0, within_reach = 0, total = 10000;
  float worst_position = 0.0f, worst_violation = 0.0f;
  for (int n = 0; n < total; ++n) {
    ArmGoal g;
    g.wrist_position = Vec3(x(rng), y(rng), z(rng));
    f.pose = body::Pose(f.s);
    const ArmSolution sol = solve_arm(f.right, f.p, f.torso, g, f.pose.local);
    worst_violation = std::max(worst_violation, f.worst_violation());
    const float err = (f.hand(f.right).translation - g.wrist_position).norm();
    ASSERT_TRUE(std::isfinite(err));
    if (!(sol.status & kOutOfReach)) ++within_reach;
    if (sol.reached()) {
      ++reached;
      worst_position = std::max(worst_position, err);
    } else if (!(sol.status & kOutOfReach)) {
      // Refused for the shoulder's limits: check no swivel at all would have kept the shoulder inside.
      ArmGoal probe = g;
      bool any = false;
      for (int k = 0; k < 720 && !any; ++k) {
        probe.swivel = -kPi + static_cast<float>(k) * kPi / 360.0f;
        body::Pose q(f.s);
        const ArmSolution s2 = solve_arm(f.right, f.p, f.torso, probe, q.local);
        any = !(s2.status & kShoulderLimited);
      }
      EXPECT_FALSE(any) << "a feasible swivel was missed for " << g.wrist_position.transpose();
    }
  }
  EXPECT_LE(worst_position, 1e-4f);
  EXPECT_LE(worst_violation, 1e-4f);
  // Most of the box within the arm's length is reachable within the shoulder's limits.
  EXPECT_GE(reached, within_reach * 95 / 100) << reached << " of " << within_reach;
  EXPECT_GE(within_reach, total / 2);
}

TEST(ArmIk, OutOfReachGivesTheNearestPoseAndSaysSo) {
  Fixture f;
  const Vec3 shoulder = f.s.rest_positions()[f.right.shoulder];
  for (const Vec3& target : {Vec3(shoulder + Vec3(-0.3f, 0.1f, 2.0f)), Vec3(shoulder), Vec3(0, 0, 0),
                             Vec3(shoulder + Vec3(0.0f, 0.0f, 0.01f)), Vec3(1e6f, 1e6f, 1e6f)}) {
    ArmGoal g;
    g.wrist_position = target;
    g.has_orientation = true;
    g.hand_orientation = Quat(body::axis_angle(Vec3::UnitX(), 3.0f));
    f.pose = body::Pose(f.s);
    const ArmSolution sol = solve_arm(f.right, f.p, f.torso, g, f.pose.local);
    EXPECT_FALSE(sol.status == kReached) << target.transpose();
    EXPECT_TRUE(std::isfinite(sol.position_error) && std::isfinite(sol.orientation_error));
    for (const Quat& q : f.pose.local) EXPECT_TRUE(q.coeffs().allFinite());
    EXPECT_LE(f.worst_violation(), 1e-4f);
  }
  // Far in front: the arm stretches straight towards the target.
  ArmGoal g;
  g.wrist_position = shoulder + Vec3(-0.1f, 0.0f, 3.0f);
  f.pose = body::Pose(f.s);
  const ArmSolution sol = solve_arm(f.right, f.p, f.torso, g, f.pose.local);
  EXPECT_TRUE(sol.status & kOutOfReach);
  const auto& model = f.model;
  f.hand(f.right);
  const Vec3 reach_dir =
      (model[f.right.wrist].translation - model[f.right.shoulder].translation).normalized();
  EXPECT_GT(reach_dir.dot((g.wrist_position - model[f.right.shoulder].translation).normalized()), 0.999f);
  EXPECT_NEAR((model[f.right.wrist].translation - model[f.right.shoulder].translation).norm(),
              f.right.reach(), 1e-3f);
}

TEST(ArmIk, AGivenSwivelPlacesTheElbow) {
  Fixture f;
  ArmGoal g;
  g.wrist_position = f.s.rest_positions()[f.right.shoulder] + Vec3(-0.05f, -0.15f, 0.35f);
  float last_height = -1.0f;
  for (const float deg : {0.0f, 20.0f, 40.0f, 60.0f}) {
    g.swivel = deg * kDegToRad;
    f.pose = body::Pose(f.s);
    const ArmSolution sol = solve_arm(f.right, f.p, f.torso, g, f.pose.local);
    ASSERT_TRUE(sol.status == kReached) << deg;
    EXPECT_NEAR(sol.swivel, g.swivel, 1e-6f);
    f.hand(f.right);
    const Vec3 elbow = f.model[f.right.elbow].translation;
    // Positive swivel raises the elbow outwards: the right elbow moves to -x and up.
    if (last_height > -1.0f) {
      EXPECT_GT(elbow.y(), last_height);
    }
    last_height = elbow.y();
    EXPECT_LT((f.model[f.right.wrist].translation - g.wrist_position).norm(), 1e-4f);
  }
}

TEST(ArmIk, SwivelOfEquationOne) {
  Fixture f;
  const ArmModel& arm = f.right;
  // Hanging arm (h < d_min): lambda = 0, so no swivel.
  EXPECT_EQ(estimate_swivel(arm, f.p, Vec3(0, -0.52f, 0.1f), Vec3::Zero()), 0.0f);
  // Raised in front and to the side: the elbow turns outwards, more as the hand rises (lambda ramps up).
  const float mid = estimate_swivel(arm, f.p, Vec3(-0.15f, -0.25f, 0.35f), Vec3::Zero());
  const float high = estimate_swivel(arm, f.p, Vec3(-0.15f, 0.05f, 0.35f), Vec3::Zero());
  EXPECT_GT(mid, 0.0f);
  EXPECT_GT(high, mid);
  EXPECT_LT(high, 90.0f * kDegToRad);
  // The left arm mirrors the right.
  const float left = estimate_swivel(f.left, f.p, Vec3(0.15f, 0.05f, 0.35f), Vec3::Zero());
  EXPECT_NEAR(left, high, 1e-5f);
  // phi_G: a hand axis pointing across the body pulls the swivel towards aligning the forearm with it.
  const Vec3 d(-0.1f, -0.1f, 0.4f);
  const float plain = estimate_swivel(arm, f.p, d, Vec3::Zero());
  const float across = estimate_swivel(arm, f.p, d, Vec3(1, 0, 0));
  const float outward = estimate_swivel(arm, f.p, d, Vec3(-1, 0, 0));
  EXPECT_NE(across, plain);
  EXPECT_GT(across, outward);  // a forearm pointing across the body needs the elbow out
}

// Follows a figure eight in front of the chest in 1 mm steps and returns the largest joint change of a step.
float worst_step_along_path(Fixture& f, bool with_orientation, int* not_reached, int* orientation_limited) {
  const Vec3 center = f.s.rest_positions()[f.right.shoulder] + Vec3(-0.05f, -0.2f, 0.35f);
  std::vector<Quat> previous;
  const int steps = 2000;
  float worst_step = 0.0f;
  float swivel = std::numeric_limits<float>::quiet_NaN();
  *not_reached = 0;
  *orientation_limited = 0;
  for (int i = 0; i <= steps; ++i) {
    const float t = 2.0f * kPi * static_cast<float>(i) / steps;
    ArmGoal g;
    g.wrist_position = center + Vec3(0.15f * std::sin(t), 0.12f * std::sin(2 * t), 0.08f * std::cos(t));
    // Figure 2's right hand: fingers forward, palm to the left, turning a little with the path.
    g.has_orientation = with_orientation;
    g.hand_orientation = body::axis_angle(Vec3::UnitY(), 0.2f * std::sin(t)) *
                         body::axis_angle(Vec3::UnitX(), -kPi / 2 + 0.2f * std::cos(t));
    g.previous_swivel = swivel;  // frame by frame, as the motor layer drives it
    g.max_swivel_step = 0.5f * kDegToRad;
    f.pose = body::Pose(f.s);
    const ArmSolution sol = solve_arm(f.right, f.p, f.torso, g, f.pose.local);
    swivel = sol.swivel;
    if (!sol.reached()) ++*not_reached;
    if (sol.status & kOrientationLimited) ++*orientation_limited;
    EXPECT_LE(f.worst_violation(), 1e-4f);
    if (!previous.empty()) {
      for (int j : {f.right.clavicle, f.right.shoulder, f.right.elbow, f.right.wrist}) {
        worst_step = std::max(worst_step, body::rotation_distance(previous[j], f.pose.local[j]));
      }
    }
    previous = f.pose.local;
  }
  return worst_step;
}

TEST(ArmIk, SmallTargetChangesGiveSmallJointChanges) {
  Fixture f;
  int missed = 0, limited = 0;
  // The path moves about 1 mm per step; no joint may jump (a flip would be tens of degrees). Where the
  // wrist's limits rule out the hand orientation, the nearest one is taken, continuously too.
  EXPECT_LT(worst_step_along_path(f, false, &missed, &limited), 1.0f * kDegToRad);
  EXPECT_EQ(missed, 0);
  EXPECT_EQ(limited, 0);
  EXPECT_LT(worst_step_along_path(f, true, &missed, &limited), 1.0f * kDegToRad);
  EXPECT_EQ(missed, 0);
  EXPECT_LT(limited, 2000 / 4);
}

TEST(ArmIk, StandardParametersAreReadFromData) {
  const ArmParameters& p = builtin::arm_parameters();
  EXPECT_GT(p.d_max, p.d_min);
  EXPECT_NEAR(p.theta_R, 1.10f, 1e-6f);
  EXPECT_THROW(ArmParameters::from_json("{}"), Error);
  EXPECT_THROW(ArmParameters::from_json("not json"), Error);
  // Values that would give NaN (0/0 in the clavicle's smoothstep, a zero or degenerate swivel reference).
  const std::string good(data::file("ik/arm.json"));
  EXPECT_NO_THROW(ArmParameters::from_json(good));
  const nlohmann::json doc = nlohmann::json::parse(good);
  nlohmann::json bad = doc;
  bad["clavicle"]["elevation_to"] = bad["clavicle"]["elevation_from"];
  EXPECT_THROW(ArmParameters::from_json(bad.dump()), Error);
  bad = doc;
  bad["clavicle"]["protraction_to"] = bad["clavicle"]["protraction_from"];
  EXPECT_THROW(ArmParameters::from_json(bad.dump()), Error);
  bad = doc;
  bad["swivel"]["reference_elbow"] = {0, 0, 0};
  EXPECT_THROW(ArmParameters::from_json(bad.dump()), Error);
  bad = doc;
  bad["swivel"]["reference_elbow"] = bad["swivel"]["reference_direction"];
  EXPECT_THROW(ArmParameters::from_json(bad.dump()), Error);
  bad = doc;
  bad["swivel"]["reference_direction"] = {0, 0, 0};
  EXPECT_THROW(ArmParameters::from_json(bad.dump()), Error);
}

}  // namespace
}  // namespace coverbal::ik

namespace coverbal::ik {
namespace {

// Unknown keys are errors at every level of data/ik/arm.json; wrong types and numbers out of range are
// refused with their path.
TEST(ArmIk, EveryMistakeInTheParametersIsNamed) {
  coverbal::testing::expect_every_mistake_refused(
      data::file("ik/arm.json"), "ik/arm.json", {},
      [](const std::string& text) { ArmParameters::from_json(text, "ik/arm.json"); });
  try {
    std::string text(data::file("ik/arm.json"));
    text.replace(text.find("\"bisections\""), 12, "\"bisection\"");
    ArmParameters::from_json(text, "arm.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "arm.json: search.bisections: missing (is 'bisection' a misspelling?)");
  }
}

}  // namespace
}  // namespace coverbal::ik
namespace coverbal::ik {
namespace {

// The deepest of the elbow and the arm's points (every 10% of the forearm, the upper arm's lower quarter)
// inside the torso, beyond the capsules' radii.
float arm_depth(Fixture& f, const body::TorsoHull& h, const body::TorsoHullPose& hp) {
  body::local_to_model(f.s, f.pose, f.model);
  const Vec3 sh = f.model[f.right.shoulder].translation, el = f.model[f.right.elbow].translation,
             wr = f.model[f.right.wrist].translation;
  float depth = 0.0f;
  for (int k = 0; k <= 9; ++k) {
    const float t = 0.1f * static_cast<float>(k);
    depth = std::max(depth, h.forearm_radius[0] + t * (h.forearm_radius[1] - h.forearm_radius[0]) -
                                hp.clearance(el + t * (wr - el)));
  }
  for (const float t : {0.75f, 0.875f}) {
    depth = std::max(depth, h.upper_arm_radius[0] + t * (h.upper_arm_radius[1] - h.upper_arm_radius[0]) -
                                hp.clearance(sh + t * (el - sh)));
  }
  return depth;
}

TEST(ArmIk, TheSwivelKeepsTheArmOutOfTheTorso) {
  Fixture f;
  const body::TorsoHull h = body::TorsoHull::from_body_json(data::file("avatar/body.json"), f.s);
  body::TorsoHullPose hp(h);
  hp.update(f.model);
  // Hands in front of the stomach, near: Eq. 1's swivel puts the elbow into the torso's side.
  for (const Vec3& w : {Vec3(0.0f, 1.064f, 0.2f), Vec3(-0.05f, 1.0f, 0.2f)}) {
    ArmGoal g;
    g.wrist_position = w;
    f.pose = body::Pose(f.s);
    solve_arm(f.right, f.p, f.torso, g, f.pose.local);
    const float unguarded = arm_depth(f, h, hp);
    g.torso_hull = &hp;
    f.pose = body::Pose(f.s);
    const ArmSolution sol = solve_arm(f.right, f.p, f.torso, g, f.pose.local);
    EXPECT_TRUE(sol.reached());
    EXPECT_FALSE(sol.status & kTorsoContact);
    EXPECT_GT(unguarded, 0.04f);
    EXPECT_LE(sol.penetration, f.p.collision_contact + 1e-4f);
    EXPECT_LE(arm_depth(f, h, hp), f.p.collision_contact + 0.005f);
    EXPECT_GT(sol.swivel, sol.requested_swivel);  // the elbow raised outwards
    EXPECT_LE(f.worst_violation(), 1e-4f);
  }
  // Across the body to the left of the stomach: the shoulder allows no swivel out of the chest.
  ArmGoal g;
  g.wrist_position = Vec3(0.152f, 1.064f, 0.189f);
  g.torso_hull = &hp;
  const ArmSolution sol = solve_arm(f.right, f.p, f.torso, g, f.pose.local);
  EXPECT_TRUE(sol.status & kTorsoContact);
  EXPECT_GT(sol.penetration, f.p.collision_contact);
  EXPECT_TRUE(sol.reached());
}

TEST(TorsoHull, DepthIsTheClearanceBeyondARadius) {
  // depth() skips the ring's shape far from the axis: the same numbers as the clearance everywhere, in a
  // turned and leaning torso, including points just beyond the rings' widest radius.
  const body::Skeleton& s = builtin::skeleton();
  const body::TorsoHull h = body::TorsoHull::from_body_json(data::file("avatar/body.json"), s);
  body::Pose pose(s);
  pose.local[s.require("vl3")] = body::axis_angle(Vec3(0.3f, 1.0f, 0.2f).normalized(), 0.4f);
  std::vector<body::Transform> model(static_cast<std::size_t>(s.size()));
  body::local_to_model(s, pose, model);
  body::TorsoHullPose hp(h);
  hp.update(model);
  float widest = 0.0f;
  for (const auto& r : h.rings) widest = std::max(widest, r.max_radius);
  const Vec3 centre = model[s.require("vl3")].translation;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> angle(-kPi, kPi), height(-0.45f, 0.35f), around(0.0f, 1.6f);
  int inside = 0, skipped = 0;
  for (int i = 0; i < 20000; ++i) {
    const float a = angle(rng), r = around(rng) * widest;
    const Vec3 p = centre + Vec3(r * std::cos(a), height(rng), r * std::sin(a));
    const float radius = 0.01f * static_cast<float>(i % 6);
    const float expected = std::max(0.0f, radius - hp.clearance(p));
    ASSERT_NEAR(hp.depth(p, radius), expected, 1e-6f) << p.transpose() << " radius " << radius;
    inside += expected > 0.0f;
    skipped += r > widest + radius;
  }
  EXPECT_GT(inside, 2000);
  EXPECT_GT(skipped, 2000);
}

TEST(TorsoHull, ReadsTheAvatarsTorsoAndNamesWhatIsWrong) {
  const body::Skeleton& s = builtin::skeleton();
  const body::TorsoHull h = body::TorsoHull::from_body_json(data::file("avatar/body.json"), s);
  EXPECT_GE(h.rings.size(), 2u);
  EXPECT_GT(h.upper_arm_radius[0], h.forearm_radius[1]);
  nlohmann::json doc = nlohmann::json::parse(data::file("avatar/body.json"));
  auto fails = [&](const nlohmann::json& d, const std::string& message) {
    try {
      body::TorsoHull::from_body_json(d.dump(), s);
      ADD_FAILURE() << "accepted: " << message;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  nlohmann::json d = doc;
  d["torso"]["rings"][1]["joint"] = "nowhere";
  fails(d, "torso.rings[1].joint: the skeleton has no joint 'nowhere'");
  d = doc;
  std::swap(d["torso"]["rings"][2], d["torso"]["rings"][3]);
  fails(d, "torso.rings[3]: must lie above the ring before it");
  d = doc;
  d["torso"]["rings"][0]["radii"] = {0.1, 0.0};
  fails(d, "torso.rings[0].radii: must be positive");
  d = doc;
  for (auto& c : d["capsules"]) {
    if (c["from"] == "{s}_elbow") c["from"] = "{s}_shoulder";
  }
  fails(d, "capsules: has no capsule from {s}_elbow to {s}_wrist");
}

}  // namespace
}  // namespace coverbal::ik
