// The motor control programs run in a whole agent, sampled at 240 Hz: the wrist as forward kinematics puts
// it after IK, the events, the joints' limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "../support/alloc_counter.h"
#include "../support/builtin.h"
#include "../support/json_mutations.h"
#include "common/embedded_data.h"
#include "common/error.h"
#include "kinematics.h"
#include "motor/agent.h"
#include "scenes.h"

namespace coverbal::motor {
namespace {

using body::Quat;
using body::Vec3;
using spec::Arm;
using testing::Sampled;

constexpr double kDt = 1.0 / testing::kRate;

// What a run of an agent shows.
struct Recording {
  Sampled right, left;  // wrist positions by forward kinematics
  std::vector<MotorEvent> events;
  double max_acceleration = 0.0;  // over every trajectory that drove a wrist
  float worst_violation = 0.0f;
  float worst_ik_error = 0.0f;  // metres between the commanded and the reached wrist
  bool always_reached = true;
  int outside_box = 0, frames = 0;
  float worst_joint_step = 0.0f;  // radians an arm joint turned between two frames (after the run's first)
};

// Steps the agent from t0 to t1 at 240 Hz, and at the extra times given (sorted in).
void record(Agent& agent, double t0, double t1, Recording& r, std::vector<double> extra = {}) {
  std::vector<double> times;
  for (int k = 0; t0 + k * kDt <= t1 + 1e-9; ++k) times.push_back(t0 + k * kDt);
  r.right.t0 = r.left.t0 = t0;
  const auto& box = builtin::trajectory_params().torso;
  std::sort(extra.begin(), extra.end());
  std::size_t e = 0;
  std::vector<Quat> previous;
  for (double t : times) {
    for (; e < extra.size() && extra[e] < t; ++e) agent.update(extra[e]);
    agent.update(t);
    if (!previous.empty()) {
      for (Arm side : {Arm::kRight, Arm::kLeft}) {
        const ik::ArmModel& a = agent.arm(side).arm();
        for (int j : {a.clavicle, a.shoulder, a.elbow, a.wrist}) {
          r.worst_joint_step =
              std::max(r.worst_joint_step, body::rotation_distance(previous[j], agent.pose().local[j]));
        }
      }
    }
    previous = agent.pose().local;
    r.right.x.push_back(agent.wrist_position(Arm::kRight));
    r.left.x.push_back(agent.wrist_position(Arm::kLeft));
    for (Arm side : {Arm::kRight, Arm::kLeft}) {
      const ArmMcp& arm = agent.arm(side);
      if (const Trajectory* tr = arm.active_trajectory()) {
        r.max_acceleration = std::max(r.max_acceleration, tr->spline().max_acceleration());
        r.always_reached &= arm.last_solution().reached();
        r.worst_ik_error =
            std::max(r.worst_ik_error,
                     static_cast<float>((agent.wrist_position(side) - arm.hand_state().position).norm()));
      }
      r.outside_box += !box.contains(agent.wrist_position(side));
    }
    r.worst_violation =
        std::max(r.worst_violation, body::worst_violation(agent.skeleton(), agent.pose().local).radians);
    ++r.frames;
  }
  MotorEvent ev;
  while (agent.events().pop(&ev)) r.events.push_back(ev);
}

// The events of a gesture and limb in order, as "phase+" / "phase-".
std::vector<std::string> trace(const Recording& r, int gesture, Limb limb = Limb::kRightArm) {
  std::vector<std::string> out;
  for (const auto& e : r.events) {
    if (e.gesture == gesture && e.limb == limb)
      out.push_back(std::string(to_string(e.phase)) + (e.start ? "+" : "-"));
  }
  return out;
}

const MotorEvent* find(const Recording& r, int gesture, Phase phase, bool start,
                       Limb limb = Limb::kRightArm) {
  for (const auto& e : r.events) {
    if (e.gesture == gesture && e.phase == phase && e.start == start && e.limb == limb) return &e;
  }
  return nullptr;
}

// Hand orientations (body frame, from the rest orientation: palm towards the thigh, fingers down): the palm
// still facing left (+x), the fingers turned about x to point ahead and slightly up, or up and ahead with
// the hand a little turned.
const Quat kFingersAhead = body::axis_angle(Vec3::UnitX(), -1.86f);
const Quat kFingersUp = body::axis_angle(Vec3::UnitY(), 0.3f) * body::axis_angle(Vec3::UnitX(), -2.6f);

// Figure 7's circle for the right hand, stroke onset at t_s, held until `hold`.
struct CircleGesture {
  testing::Circle circle;
  ArmGesture gesture;
};
CircleGesture circle_gesture(int id, double t_s, double hold, Retraction retraction = Retraction::kRest,
                             Vec3d center = Vec3d(-0.12, 1.25, 0.35)) {
  CircleGesture c{testing::figure7_circle(center, 0.12, t_s), {}};
  c.gesture.id = id;
  c.gesture.start_position = c.circle.start.position;
  c.gesture.start_time = t_s;
  c.gesture.strokes = c.circle.strokes;
  c.gesture.hold_until = hold;
  c.gesture.retraction = retraction;
  return c;
}

// A static gesture (Figure 2's kind): the hand held at x.
ArmGesture static_gesture(int id, const Vec3d& x, double t_s, double hold, Retraction retraction) {
  ArmGesture g;
  g.id = id;
  g.start_position = x;
  g.start_time = t_s;
  g.hold_until = hold;
  g.retraction = retraction;
  return g;
}

TEST(ArmMcp, RefusesInvalidGestures) {
  ArmMcp mcp(builtin::skeleton(), Arm::kRight, builtin::motor_params(), builtin::trajectory_params(),
             builtin::arm_parameters());
  auto c = circle_gesture(1, 1.0, 2.8);
  ArmGesture g = c.gesture;
  g.start_position.x() = NAN;
  EXPECT_THROW(mcp.add(g), Error);
  g = c.gesture;
  g.start_time = 2.0;  // after its strokes' ends
  EXPECT_THROW(mcp.add(g), Error);
  g = c.gesture;
  g.hold_until = NAN;
  EXPECT_THROW(mcp.add(g), Error);
  std::vector<GuidingStroke> many(ArmMcp::kMaxStrokes + 1, GuidingStroke::linear(Vec3d(0, 1.2, 0.3), 2.0));
  for (std::size_t i = 0; i < many.size(); ++i) many[i].end_time = 2.0 + 0.1 * i;
  g = c.gesture;
  g.strokes = many;
  EXPECT_THROW(mcp.add(g), Error);
  const std::vector<OrientationKey> backwards = {{1.2, Quat::Identity()}, {1.1, Quat::Identity()}};
  g = c.gesture;
  g.orientation = backwards;
  EXPECT_THROW(mcp.add(g), Error);
  HandShapeKey bad{1.0, {}};
  bad.shape.fill(Quat::Identity());
  bad.shape[4] = Quat(0, 0, 0, 0);
  const std::vector<HandShapeKey> hands = {bad};
  g = c.gesture;
  g.hand_shape = hands;
  EXPECT_THROW(mcp.add(g), Error);
  try {
    g = c.gesture;
    g.id = 7;
    g.strokes = std::span(c.circle.strokes).first(1);
    std::vector<GuidingStroke> curve = {c.circle.strokes[0]};
    curve[0].normal = curve[0].end_position - c.gesture.start_position;  // parallel to the chord
    g.strokes = curve;
    mcp.add(g);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("gesture 7: stroke 1: movement plane normal"), std::string::npos)
        << e.what();
  }
  // Valid ones fill the slots in order; then no more.
  for (int i = 0; i < ArmMcp::kMaxGestures; ++i) {
    mcp.add(static_gesture(10 + i, Vec3d(-0.1, 1.2, 0.3), 1.0 + i, 1.5 + i, Retraction::kNone));
  }
  EXPECT_EQ(mcp.pending_count(), ArmMcp::kMaxGestures);
  EXPECT_THROW(mcp.add(static_gesture(20, Vec3d(-0.1, 1.2, 0.3), 9.0, 9.5, Retraction::kRest)), Error);
  mcp.clear_pending();
  EXPECT_EQ(mcp.pending_count(), 0);
  // Out of order: a gesture must start after those added before it.
  mcp.add(static_gesture(30, Vec3d(-0.1, 1.2, 0.3), 3.0, 3.5, Retraction::kRest));
  EXPECT_THROW(mcp.add(static_gesture(31, Vec3d(-0.1, 1.2, 0.3), 2.0, 2.5, Retraction::kRest)), Error);
}

TEST(ArmMcp, GestureRunsThroughItsPhasesFromRest) {
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  auto c = circle_gesture(1, 1.0, 2.8);
  const std::vector<OrientationKey> orientation = {{1.0, kFingersAhead}, {2.5, kFingersUp}};
  c.gesture.orientation = orientation;
  agent.arm(Arm::kRight).add(c.gesture);
  EXPECT_EQ(agent.arm(Arm::kRight).state(1), GestureState::kPending);
  Recording r;
  record(agent, 0.0, 4.5, r);
  EXPECT_EQ(trace(r, 1), (std::vector<std::string>{"preparation+", "preparation-", "stroke+", "stroke-",
                                                   "hold+", "hold-", "retraction+", "retraction-"}));
  // Stroke onset and end at their planned times (exactly: they are the trajectory's breakpoints).
  EXPECT_DOUBLE_EQ(find(r, 1, Phase::kStroke, true)->time, 1.0);
  EXPECT_DOUBLE_EQ(find(r, 1, Phase::kStroke, false)->time, 2.5);
  EXPECT_DOUBLE_EQ(find(r, 1, Phase::kRetraction, true)->time, 2.8);
  EXPECT_EQ(find(r, 1, Phase::kPreparation, true)->delay, 0.0);
  EXPECT_EQ(agent.arm(Arm::kRight).state(1), GestureState::kDone);
  // The wrist where the strokes put it, at their times (frames fall on them).
  EXPECT_LT((r.right.x[r.right.index(1.0)] - c.circle.start.position).norm(), 1e-4);
  for (const auto& s : c.circle.strokes)
    EXPECT_LT((r.right.x[r.right.index(s.end_time)] - s.end_position).norm(), 1e-4);
  // Back at rest.
  const Vec3d rest = builtin::motor_params().retraction_target(Arm::kRight, Retraction::kRest, Vec3d::Zero());
  EXPECT_LT((r.right.x.back() - rest).norm(), 1e-4);
  // The hand orientation keys are met (the wrist admits them).
  EXPECT_TRUE(r.always_reached);
  EXPECT_LT(r.worst_ik_error, 1e-4f);
  EXPECT_LE(r.worst_violation, 1e-3f);
  EXPECT_EQ(r.outside_box, 2 * r.frames);
  // Velocity continuous everywhere, the activation included: no frame-to-frame change beyond what the
  // trajectories' largest acceleration allows.
  EXPECT_LE(testing::max_velocity_step(r.right), r.max_acceleration * kDt * 1.02 + 1e-3);
  // The left arm never moved; the arm's joints turned smoothly (under 0.03 rad per 1/240 s, 7 rad/s) after
  // the first frame, which puts the arms from the skeleton's rest pose into the IK's rest posture.
  for (const auto& x : r.left.x) EXPECT_LT((x - r.left.x.front()).norm(), 1e-6);
  EXPECT_LT(r.worst_joint_step, 0.03f);
}

TEST(ArmMcp, RetractionStartsAtTheExactHoldEnd) {
  // The hold ends between two frames: hold end and retraction start are stamped at its exact time, and the
  // retraction runs from the held position at rest from then on (C1 with the hold).
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  const double hold = 2.8 + 0.4 * kDt;
  auto c = circle_gesture(1, 1.0, hold);
  agent.arm(Arm::kRight).add(c.gesture);
  Recording r;
  record(agent, 0.0, 4.5, r);
  ASSERT_NE(find(r, 1, Phase::kHold, false), nullptr);
  ASSERT_NE(find(r, 1, Phase::kRetraction, true), nullptr);
  EXPECT_EQ(find(r, 1, Phase::kHold, false)->time, hold);
  EXPECT_EQ(find(r, 1, Phase::kRetraction, true)->time, hold);
  EXPECT_LE(testing::max_velocity_step(r.right), r.max_acceleration * kDt * 1.02 + 1e-3);
}

TEST(ArmMcp, PositionConstraintsMetAtTheirTimesThroughIkAndFk) {
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  auto c = circle_gesture(1, 1.0, 2.8);
  agent.arm(Arm::kRight).add(c.gesture);
  // First find the constraint times (the preparation's activation depends on the log law), then run again
  // stepping exactly onto each.
  Agent probe(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  probe.arm(Arm::kRight).add(c.gesture);
  std::vector<PositionConstraint> constraints;
  for (double t = 0.0; t < 2.7; t += kDt) {
    probe.update(t);
    const Trajectory* tr = probe.arm(Arm::kRight).active_trajectory();
    if (probe.arm(Arm::kRight).state(1) == GestureState::kPreparation && constraints.empty()) {
      constraints.assign(tr->position_constraints().begin(), tr->position_constraints().end());
    }
  }
  // Start, preparation end (and any circumventing via point), three curves: 3c + g + 1.
  ASSERT_GE(constraints.size(), 1u + 1u + 3u * 3u);
  for (const auto& p : constraints) {
    while (agent.arm(Arm::kRight).hand_state().time < p.time - 1e-12) {
      agent.update(std::min(p.time, agent.arm(Arm::kRight).hand_state().time + kDt));
    }
    EXPECT_LT((agent.wrist_position(Arm::kRight) - p.position).norm(), 1e-4) << p.time;
  }
}

TEST(ArmMcp, PreparationActivatesItselfByTheLogarithmicLaw) {
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  const Vec3d x_s(-0.05, 1.3, 0.4);
  agent.arm(Arm::kRight).add(static_gesture(3, x_s, 2.0, 2.5, Retraction::kRest));
  // The arm starts in its rest posture.
  const Vec3d x0 = builtin::motor_params().retraction_target(Arm::kRight, Retraction::kRest, Vec3d::Zero());
  Recording r;
  record(agent, 0.0, 2.2, r);
  const MotorEvent* start = find(r, 3, Phase::kPreparation, true);
  ASSERT_NE(start, nullptr);
  const double T = preparation_duration(builtin::trajectory_params(), x0, x_s);
  // The first frame at which now + T reaches the stroke onset.
  EXPECT_GE(start->time + T, 2.0 - 1e-9);
  EXPECT_LT(start->time + T, 2.0 + kDt);
  EXPECT_DOUBLE_EQ(find(r, 3, Phase::kPreparation, false)->time, 2.0);
  EXPECT_LT((r.right.x[r.right.index(2.0)] - x_s).norm(), 1e-4);
  // The static gesture holds at x_s.
  EXPECT_LT((r.right.x.back() - x_s).norm(), 1e-4);
  EXPECT_EQ(agent.arm(Arm::kRight).state(3), GestureState::kHold);
}

TEST(ArmMcp, NextPreparationCutsOffTheRetractionC1) {
  // Co-articulation: the second gesture's preparation takes over the retraction of the first in mid-flight.
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  auto first = circle_gesture(1, 1.0, 2.6);
  agent.arm(Arm::kRight).add(first.gesture);
  Recording r;
  record(agent, 0.0, 2.75, r);  // the retraction runs
  EXPECT_EQ(agent.arm(Arm::kRight).state(1), GestureState::kRetraction);
  const Vec3d moving = agent.arm(Arm::kRight).hand_state().velocity;
  EXPECT_GT(moving.norm(), 0.05);
  // Planned while the first one executes: onset soon enough that it must take over the retraction.
  auto second = circle_gesture(2, 3.2, 4.9, Retraction::kRest, Vec3d(-0.08, 1.18, 0.32));
  agent.arm(Arm::kRight).add(second.gesture);
  Recording r2;
  record(agent, 2.75 + kDt, 6.5, r2);
  EXPECT_EQ(trace(r2, 1), (std::vector<std::string>{"retraction-"}));
  const MotorEvent* cut = find(r2, 1, Phase::kRetraction, false);
  ASSERT_NE(cut, nullptr);
  EXPECT_TRUE(cut->interrupted);
  const MotorEvent* takeover = find(r2, 2, Phase::kPreparation, true);
  ASSERT_NE(takeover, nullptr);
  EXPECT_DOUBLE_EQ(takeover->time, cut->time);
  EXPECT_EQ(trace(r2, 2), (std::vector<std::string>{"preparation+", "preparation-", "stroke+", "stroke-",
                                                    "hold+", "hold-", "retraction+", "retraction-"}));
  // C1 through the takeover: both runs joined, no velocity step beyond the accelerations.
  Sampled all = r.right;
  all.x.insert(all.x.end(), r2.right.x.begin(), r2.right.x.end());
  const double amax = std::max(r.max_acceleration, r2.max_acceleration);
  EXPECT_LE(testing::max_velocity_step(all), amax * kDt * 1.02 + 1e-3);
  // And the hand was moving at the takeover (a real test of C1, not of a start from rest).
  const int k = all.index(takeover->time);
  EXPECT_GT(all.velocity(k).norm(), 0.05);
  EXPECT_TRUE(r2.always_reached);
  EXPECT_LE(r2.worst_violation, 1e-3f);
  EXPECT_EQ(r2.outside_box, 2 * r2.frames);
  EXPECT_LT(r2.worst_joint_step, 0.03f);  // the joints too: no jump at the takeover
}

TEST(ArmMcp, DirectTransitionFromAHoldAndLateGestures) {
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  ArmMcp& arm = agent.arm(Arm::kRight);
  arm.add(static_gesture(1, Vec3d(-0.15, 1.25, 0.35), 1.0, 1.6, Retraction::kNone));
  arm.add(static_gesture(2, Vec3d(-0.05, 1.1, 0.35), 2.2, 2.6, Retraction::kInterimRest));
  Recording r;
  record(agent, 0.0, 1.7, r);
  // No retraction: the hold lasts until the next preparation takes over.
  EXPECT_EQ(arm.state(1), GestureState::kHold);
  EXPECT_EQ(arm.state(2), GestureState::kPending);
  const Vec3d far(-0.25, 1.35, 0.3);
  Recording r2;
  record(agent, 1.7 + kDt, 4.5, r2);
  EXPECT_EQ(trace(r2, 1), (std::vector<std::string>{"hold-"}));
  // Not interrupted: without a retraction the hold is planned to last until the next gesture takes over.
  EXPECT_FALSE(r2.events.front().interrupted);
  EXPECT_DOUBLE_EQ(r2.events.front().time, find(r2, 2, Phase::kPreparation, true)->time);
  EXPECT_EQ(trace(r2, 2).back(), "retraction-");
  const Vec3d interim =
      builtin::motor_params().retraction_target(Arm::kRight, Retraction::kInterimRest, Vec3d::Zero());
  EXPECT_LT((r2.right.x.back() - interim).norm(), 1e-4);
  arm.add(static_gesture(3, far, 4.5 + 0.05, 5.0, Retraction::kRest));
  Recording r3;
  record(agent, 4.5 + kDt, 6.0, r3);
  const MotorEvent* late = find(r3, 3, Phase::kPreparation, true);
  ASSERT_NE(late, nullptr);
  EXPECT_GT(late->delay, 0.0);
  const MotorEvent* onset = find(r3, 3, Phase::kStroke, true);
  // Late, the preparation still takes the log law's time (up to a tenth less): never a faster one.
  const double law =
      preparation_duration(builtin::trajectory_params(), r3.right.x[r3.right.index(late->time)], far);
  EXPECT_GE(onset->time - late->time,
            std::max(builtin::trajectory_params().min_preparation, 0.9 * law) - 1e-6);
  EXPECT_LE(onset->time - late->time, law + 1e-6);
  EXPECT_LT((r3.right.x[r3.right.index(onset->time)] - far).norm(), 2e-3);  // onset between frames
  Sampled all = r.right;
  for (const Recording* x : {&r2, &r3}) all.x.insert(all.x.end(), x->right.x.begin(), x->right.x.end());
  EXPECT_LE(testing::max_velocity_step(all),
            std::max({r.max_acceleration, r2.max_acceleration, r3.max_acceleration}) * kDt * 1.02 + 1e-3);
}

TEST(ArmMcp, RetractionAroundTheTorsoAddsTheFinalPeak) {
  // Figure 8: a circle on the left of the chest for the right hand; its retraction to the right hip would
  // cross the torso, a circumventing stroke takes it round, with a small final speed peak.
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  auto c = circle_gesture(1, 1.2, 2.7, Retraction::kRest, Vec3d(0.0, 1.25, 0.25));
  agent.arm(Arm::kRight).add(c.gesture);
  Recording r;
  int circumventions = 0;
  double t_retraction = 0.0;
  for (double t = 0.0; t <= 4.5; t += kDt) {
    agent.update(t);
    r.right.x.push_back(agent.wrist_position(Arm::kRight));
    const Trajectory* tr = agent.arm(Arm::kRight).active_trajectory();
    if (tr && agent.arm(Arm::kRight).state(1) == GestureState::kRetraction) {
      circumventions = tr->circumventions();
      if (t_retraction == 0.0) t_retraction = t;
    }
    EXPECT_FALSE(builtin::trajectory_params().torso.contains(agent.wrist_position(Arm::kRight))) << t;
  }
  EXPECT_GE(circumventions, 1);
  const auto v = r.right.speed();
  const auto peaks = testing::speed_peaks(v, r.right.index(t_retraction), r.right.size() - 1);
  EXPECT_EQ(static_cast<int>(peaks.size()), circumventions + 1);
}

TEST(ArmMcp, HandShapeAndSwivelLmps) {
  const auto& s = builtin::skeleton();
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  ArmGesture g = static_gesture(1, Vec3d(-0.15, 1.2, 0.35), 1.0, 2.0, Retraction::kRest);
  // A fist-like shape: every finger flexed half its range.
  HandShapeKey fist{1.0, {}};
  for (int j = 0; j < kHandJoints; ++j) {
    const int joint = s.require("r_" + std::string(kHandJointNames[j]));
    if (s.limit(joint).kind == body::LimitKind::kHinge) {
      fist.shape[j] = s.hinge(joint).rotation(0.5f * s.hinge(joint).range.max);
    } else {
      const auto& e = s.euler(joint);
      const float a[1] = {0.5f * e.range[0].max};
      fist.shape[j] = e.rotation(a);
    }
  }
  const std::vector<HandShapeKey> hand = {fist};
  const std::vector<SwivelKey> swivel = {{1.0, 0.5f}, {1.8, 0.2f}};
  g.hand_shape = hand;
  g.swivel = swivel;
  agent.arm(Arm::kRight).add(g);
  float swivel_at_1 = 0.0f, swivel_at_18 = 0.0f;
  float worst = 0.0f;
  int hits = 0;  // frames on the keys: the checks below ran
  for (double t = 0.0; t <= 3.5 + 1e-9; t += kDt) {
    agent.update(t);
    if (std::abs(t - 1.0) < 1e-9) {
      ++hits;
      swivel_at_1 = agent.arm(Arm::kRight).last_solution().swivel;
      for (int j = 0; j < kHandJoints; ++j) {
        const int joint = s.require("r_" + std::string(kHandJointNames[j]));
        EXPECT_LT(body::rotation_distance(agent.pose().local[joint], fist.shape[j]), 1e-3f)
            << kHandJointNames[j];
      }
    }
    if (std::abs(t - 1.8) < 1e-9) {
      ++hits;
      swivel_at_18 = agent.arm(Arm::kRight).last_solution().swivel;
    }
    worst = std::max(worst, body::worst_violation(s, agent.pose().local).radians);
  }
  EXPECT_EQ(hits, 2);
  EXPECT_NEAR(swivel_at_1, 0.5f, 1e-3f);
  EXPECT_NEAR(swivel_at_18, 0.2f, 1e-3f);
  // The retraction relaxed the fingers and the wrist to rest.
  for (int j = 0; j < kHandJoints; ++j) {
    const int joint = s.require("r_" + std::string(kHandJointNames[j]));
    EXPECT_LT(body::rotation_distance(agent.pose().local[joint], Quat::Identity()), 1e-4f);
  }
  EXPECT_LE(worst, 1e-3f);
}

TEST(ArmMcp, OrientationLmpReachesItsKeysAndStaysContinuous) {
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  auto c = circle_gesture(1, 1.0, 2.8);
  const Quat k0 = kFingersAhead, k1 = kFingersUp;
  const std::vector<OrientationKey> orientation = {{1.0, k0}, {2.5, k1}};
  c.gesture.orientation = orientation;
  agent.arm(Arm::kRight).add(c.gesture);
  const int wrist = agent.arm(Arm::kRight).arm().wrist;
  Quat previous = Quat::Identity();
  float worst_step = 0.0f;
  int hits = 0;  // frames on the keys: the checks below ran
  for (double t = 0.0; t <= 4.5; t += kDt) {
    agent.update(t);
    const Quat hand = agent.model()[wrist].rotation;
    if (t > 0.0) worst_step = std::max(worst_step, body::rotation_distance(previous, hand));
    previous = hand;
    if (std::abs(t - 1.0) < 1e-9) {
      ++hits;
      EXPECT_LT(body::rotation_distance(hand, k0), 2e-3f);
    }
    if (std::abs(t - 2.5) < 1e-9) {
      ++hits;
      EXPECT_LT(body::rotation_distance(hand, k1), 2e-3f);
    }
  }
  EXPECT_EQ(hits, 2);
  // No jump of the hand's orientation between frames (about 3 degrees at most at 240 Hz).
  EXPECT_LT(worst_step, 0.05f);
  EXPECT_LT(body::rotation_distance(agent.pose().local[wrist], Quat::Identity()), 1e-4f);  // retracted
}

TEST(HeadMcp, GazeKeysWithinLimits) {
  const auto& s = builtin::skeleton();
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  const std::vector<HeadKey> keys = {{1.0, Vec3(0.3f, 0.1f, 1.0f)},
                                     {1.6, Vec3(-0.4f, -0.1f, 1.0f)},
                                     {2.2, Vec3(0, 0, 1), body::axis_angle(Vec3::UnitX(), 0.25f)}};
  HeadGesture g{5, 0.6, keys};
  agent.head().add(g);
  EXPECT_THROW(agent.head().add(HeadGesture{6, 1.5, keys}), Error);  // after its first key
  EXPECT_THROW(agent.head().add(HeadGesture{6, 3.0, {}}), Error);
  const int l_eye = s.require("l_eyeball_joint");
  float worst = 0.0f;
  int hits = 0;  // frames on the keys: the checks below ran
  for (double t = 0.0; t <= 3.0; t += kDt) {
    agent.update(t);
    worst = std::max(worst, body::worst_violation(s, agent.pose().local).radians);
    if (std::abs(t - 1.0) < 1e-9 || std::abs(t - 1.6) < 1e-9) {
      ++hits;
      // The eye looks along the gaze (these gazes are within the joints' reach).
      const Vec3 gaze = keys[std::abs(t - 1.0) < 1e-9 ? 0 : 1].gaze.normalized();
      const Vec3 eye = agent.model()[l_eye].rotation * Vec3::UnitZ();
      EXPECT_LT(body::angle_between(eye, gaze), 0.02f) << t;
    }
  }
  EXPECT_EQ(hits, 2);
  EXPECT_LE(worst, 1e-3f);
  std::vector<std::string> phases;
  MotorEvent e;
  while (agent.events().pop(&e)) {
    if (e.limb == Limb::kHead) phases.push_back(std::string(to_string(e.phase)) + (e.start ? "+" : "-"));
  }
  EXPECT_EQ(phases, (std::vector<std::string>{"preparation+", "preparation-", "stroke+", "stroke-"}));
}

TEST(HeadMcp, GesturesNotBegunMayBeAddedInAnyOrderButNoneBeforeTheOneRunning) {
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  const std::vector<HeadKey> late = {{2.0, Vec3(-0.3f, 0.0f, 1.0f)}};
  const std::vector<HeadKey> early = {{1.0, Vec3(0.3f, 0.0f, 1.0f)}};
  agent.head().add(HeadGesture{1, 1.5, late});
  EXPECT_NO_THROW(agent.head().add(HeadGesture{2, 0.5, early}));  // due first, added second
  agent.update(0.0);
  agent.update(0.6);
  EXPECT_THROW(agent.head().add(HeadGesture{3, 0.4, early}), Error);  // before the one running began
  std::vector<int> started;
  for (double t = 0.6; t <= 2.5; t += kDt) agent.update(t);
  MotorEvent e;
  while (agent.events().pop(&e)) {
    if (e.limb == Limb::kHead && e.start && e.phase == Phase::kPreparation) started.push_back(e.gesture);
  }
  EXPECT_EQ(started, (std::vector<int>{2, 1}));
}

// The model direction of a joint's z axis (an eye's line of sight) and a joint's yaw in the body frame.
Vec3 forward_of(const Agent& agent, int joint) { return agent.model()[joint].rotation * Vec3::UnitZ(); }
float yaw_of(const Agent& agent, int joint) {
  const Vec3 f = forward_of(agent, joint);
  return std::atan2(f.x(), f.z());
}

TEST(HeadMcp, EachInfluenceLevelTurnsMoreOfTheBodyAndTheEyesStillLookAtTheGaze) {
  const auto& s = builtin::skeleton();
  const int l_eye = s.require("l_eyeball_joint"), skull = s.require("skullbase"), chest = s.require("vt1"),
            pelvis_up = s.require("vl3");
  const Vec3 gaze = Vec3(0.7f, -0.15f, 1.0f).normalized();  // to the agent's left, a little down: 35 degrees
  struct Turn {
    float eye_error, head, chest, lumbar;
  };
  std::vector<Turn> turns;
  for (int i = 0; i < kGazeInfluences; ++i) {
    Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
                builtin::arm_parameters());
    const std::vector<HeadKey> keys = {{1.0, gaze}};
    agent.head().add(HeadGesture{1, 0.2, keys, static_cast<GazeInfluence>(i)});
    float worst = 0.0f;
    for (double t = 0.0; t <= 1.2; t += kDt) {
      agent.update(t);
      worst = std::max(worst, body::worst_violation(s, agent.pose().local).radians);
    }
    EXPECT_LE(worst, 1e-3f) << i;
    turns.push_back({body::angle_between(forward_of(agent, l_eye), gaze), yaw_of(agent, skull),
                     yaw_of(agent, chest), yaw_of(agent, pelvis_up)});
  }
  const auto at = [&](GazeInfluence i) { return turns[static_cast<int>(i)]; };
  for (int i = 0; i < kGazeInfluences; ++i) EXPECT_LT(turns[i].eye_error, 0.03f) << i;
  // EYES: nothing else turns; HEAD and NECK: the head, not the torso; SHOULDER: the chest, not the lumbar
  // spine; WAIST and WHOLE: both, WHOLE the most.
  EXPECT_NEAR(at(GazeInfluence::kEyes).head, 0.0f, 1e-4f);
  EXPECT_GT(at(GazeInfluence::kHead).head, 0.2f);
  EXPECT_NEAR(at(GazeInfluence::kNeck).chest, 0.0f, 1e-4f);
  EXPECT_GT(at(GazeInfluence::kShoulder).chest, 0.05f);
  EXPECT_NEAR(at(GazeInfluence::kShoulder).lumbar, 0.0f, 1e-4f);
  EXPECT_GT(at(GazeInfluence::kWaist).lumbar, 0.05f);
  EXPECT_GT(at(GazeInfluence::kWaist).chest, at(GazeInfluence::kShoulder).chest);
  EXPECT_GE(at(GazeInfluence::kWhole).chest, at(GazeInfluence::kWaist).chest);
  EXPECT_GT(at(GazeInfluence::kWhole).head, at(GazeInfluence::kNeck).head - 1e-4f);
}

TEST(HeadMcp, LateActivationKeepsItsEventsInOrder) {
  // Frames far apart: the gesture (start 0.6, first key 1.0) activates only at 1.2, past its first key.
  // Its preparation cannot end before it started.
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  const std::vector<HeadKey> keys = {{1.0, Vec3(0.3f, 0.1f, 1.0f)}, {1.1, Vec3(-0.2f, 0.0f, 1.0f)}};
  agent.head().add(HeadGesture{7, 0.6, keys});
  agent.update(0.0);
  agent.update(1.2);
  agent.update(1.3);
  std::vector<MotorEvent> head;
  MotorEvent e;
  while (agent.events().pop(&e)) {
    if (e.limb == Limb::kHead) head.push_back(e);
  }
  ASSERT_EQ(head.size(), 4u);
  EXPECT_EQ(head[0].phase, Phase::kPreparation);
  EXPECT_TRUE(head[0].start);
  EXPECT_EQ(head[0].time, 1.2);
  for (std::size_t i = 1; i < head.size(); ++i) EXPECT_GE(head[i].time, head[i - 1].time) << i;
}

TEST(ArmMcp, FramesAMicrosecondApartGiveNoRateSpike) {
  // The body turns 0.01 rad between two frames 1 us apart. Differenced over that gap the hand would turn at
  // 10^4 rad/s, and the orientation LMP activating next would start from that rate: the hand would jump.
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  Recording warmup;
  record(agent, 0.0, 0.5, warmup);
  agent.mutable_pose().local[0] = body::axis_angle(Vec3::UnitY(), 0.01f) * agent.pose().local[0];
  agent.update(0.5 + 1e-6);
  auto c = circle_gesture(1, 0.7, 1.5);
  const std::vector<OrientationKey> orientation = {{0.7, kFingersAhead}};
  c.gesture.orientation = orientation;
  agent.arm(Arm::kRight).add(c.gesture);
  const ik::ArmModel& a = agent.arm(Arm::kRight).arm();
  std::vector<Quat> previous = agent.pose().local;
  float worst_step = 0.0f;
  for (int k = 1; k <= 120; ++k) {
    agent.update(0.5 + k * kDt);
    for (int j : {a.clavicle, a.shoulder, a.elbow, a.wrist})
      worst_step = std::max(worst_step, body::rotation_distance(previous[j], agent.pose().local[j]));
    previous = agent.pose().local;
    if (k == 1) {
      EXPECT_NE(agent.arm(Arm::kRight).state(1), GestureState::kPending);  // activated at once
    }
  }
  EXPECT_LT(worst_step, 0.05f);
}

TEST(Agent, RandomGesturesStayWithinLimitsAndOutOfTheTorso) {
  // Random gestures on both arms, some aimed into the torso, at irregular frame times: nothing breaks, no
  // joint leaves its limits, the wrist never enters the torso box, and every gesture's events come in the
  // order of its phases.
  const auto& box = builtin::trajectory_params().torso;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const CurveForm forms[] = {CurveForm::kLeftC, CurveForm::kRightC, CurveForm::kLeftS, CurveForm::kRightS};
  for (int trial = 0; trial < 6; ++trial) {
    Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
                builtin::arm_parameters());
    double t = 0.0, next = 0.5;
    int id = 0;
    std::vector<MotorEvent> events;
    float worst = 0.0f;
    bool finite = true;
    int inside = 0, commanded_inside = 0, unreached = 0, frames = 0;
    while (t < 12.0) {
      if (t >= next) {
        for (Arm side : {Arm::kRight, Arm::kLeft}) {
          ArmMcp& arm = agent.arm(side);
          if (arm.pending_count() > 0) continue;
          const double sx = side == Arm::kRight ? -1.0 : 1.0;
          // The gesture space in front of the body, one target in ten aimed into the torso.
          auto point = [&] {
            if (u(rng) < 0.1) return Vec3d(0.2 * u(rng) - 0.1, 1.0 + 0.4 * u(rng), 0.1 * u(rng));
            return Vec3d(sx * (0.35 * u(rng) - 0.1), 0.95 + 0.5 * u(rng), 0.12 + 0.3 * u(rng));
          };
          std::vector<GuidingStroke> strokes;
          const Vec3d x_s = point();
          double ts = next + 0.3 + u(rng);
          const double t_s = ts;
          Vec3d from = x_s;
          const int n = static_cast<int>(4 * u(rng));
          for (int k = 0; k < n; ++k) {
            ts += 0.15 + 0.5 * u(rng);
            const Vec3d p = point();
            if (u(rng) < 0.5 && (p - from).norm() > 0.02) {
              strokes.push_back(GuidingStroke::curve(p, ts, Vec3d(u(rng) - 0.5, u(rng) - 0.5, 1.0),
                                                     forms[rng() % 4], 0.1 + 0.9 * u(rng), 2 * u(rng) - 1,
                                                     2 * u(rng) - 1));
            } else {
              strokes.push_back(GuidingStroke::linear(p, ts, 0.5 + u(rng)));
            }
            from = p;
          }
          ArmGesture g = static_gesture(++id, x_s, t_s, ts + u(rng), static_cast<Retraction>(rng() % 3));
          g.strokes = strokes;
          if (!validate_strokes({t_s, x_s, Vec3d::Zero()}, strokes).empty()) continue;
          arm.add(g);
        }
        next += 1.0 + 2.0 * u(rng);
      }
      t += (0.5 + u(rng)) / 60.0;
      agent.update(t);
      for (const auto& q : agent.pose().local) finite &= q.coeffs().allFinite();
      worst = std::max(worst, body::worst_violation(agent.skeleton(), agent.pose().local).radians);
      for (Arm side : {Arm::kRight, Arm::kLeft}) {
        const bool reached = agent.arm(side).last_solution().reached();
        ++frames;
        unreached += !reached;
        // Where the IK reaches its goal the wrist is where the trajectory puts it: never in the torso.
        inside += reached && box.contains(agent.wrist_position(side));
        commanded_inside += box.contains(agent.arm(side).hand_state().position);
      }
      MotorEvent e;
      while (agent.events().pop(&e)) events.push_back(e);
    }
    EXPECT_TRUE(finite) << trial;
    EXPECT_LE(worst, 1e-3f) << trial;
    EXPECT_EQ(inside, 0) << trial;
    EXPECT_EQ(commanded_inside, 0) << trial;
    EXPECT_LT(unreached, frames / 8) << trial;  // only targets at the edge of the arm's reach
    // Per gesture: starts and ends alternate and follow the order of the phases.
    for (int g = 1; g <= id; ++g) {
      for (Limb limb : {Limb::kRightArm, Limb::kLeftArm}) {
        int phase = -1;
        bool open = false;
        for (const auto& e : events) {
          if (e.gesture != g || e.limb != limb) continue;
          if (e.start) {
            EXPECT_FALSE(open) << g;
            EXPECT_GT(static_cast<int>(e.phase), phase) << g;
            phase = static_cast<int>(e.phase);
            open = true;
          } else {
            EXPECT_TRUE(open) << g;
            EXPECT_EQ(static_cast<int>(e.phase), phase) << g;
            open = false;
          }
        }
      }
    }
  }
}

TEST(Agent, FramesAllocateNothing) {
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  auto a = circle_gesture(1, 1.0, 2.6);
  auto b = circle_gesture(2, 3.2, 4.9, Retraction::kRest, Vec3d(-0.08, 1.18, 0.32));
  ArmGesture left = static_gesture(3, Vec3d(0.15, 1.2, 0.35), 1.5, 3.0, Retraction::kInterimRest);
  const std::vector<HeadKey> keys = {{1.0, Vec3(0.3f, 0.1f, 1.0f)}, {2.0, Vec3(0, 0, 1)}};
  agent.arm(Arm::kRight).add(a.gesture);
  agent.arm(Arm::kLeft).add(left);
  agent.head().add(HeadGesture{4, 0.5, keys});
  agent.update(0.0);
  coverbal::testing::AllocationCounter counter;
  for (double t = kDt; t < 2.75; t += kDt) agent.update(t);
  const auto during_first = counter.count();
  agent.arm(Arm::kRight).add(b.gesture);  // set-up: may allocate (it does not need to)
  coverbal::testing::AllocationCounter second;
  for (double t = 2.75; t < 6.5; t += kDt) agent.update(t);
  EXPECT_EQ(during_first, 0u);
  EXPECT_EQ(second.count(), 0u);
  EXPECT_EQ(agent.arm(Arm::kRight).state(2), GestureState::kDone);
}

TEST(Agent, LogDimensionlessJerkOfEveryBallisticSegmentThroughIk) {
  Agent agent(builtin::skeleton(), builtin::motor_params(), builtin::trajectory_params(),
              builtin::arm_parameters());
  auto c = circle_gesture(1, 1.0, 2.8);
  agent.arm(Arm::kRight).add(c.gesture);
  std::vector<double> breakpoints;
  const Trajectory* last = nullptr;
  Recording r;
  for (double t = 0.0; t <= 4.5; t += kDt) {
    agent.update(t);
    r.right.x.push_back(agent.wrist_position(Arm::kRight));
    const Trajectory* tr = agent.arm(Arm::kRight).active_trajectory();
    if (tr && tr != last)
      breakpoints.insert(breakpoints.end(), tr->breakpoints().begin(), tr->breakpoints().end());
    last = tr;
  }
  std::sort(breakpoints.begin(), breakpoints.end());
  int segments = 0;
  for (std::size_t i = 0; i + 1 < breakpoints.size(); ++i) {
    const int from = r.right.index(breakpoints[i]), to = r.right.index(breakpoints[i + 1]);
    double mean = 0.0;
    for (int k = from; k <= to; ++k) mean += r.right.velocity(k).norm() / (to - from + 1);
    if (to - from < 8 || mean < 0.01) continue;  // a hold is no movement
    ++segments;
    EXPECT_GE(testing::log_dimensionless_jerk(r.right, from, to), -6.0) << breakpoints[i];
  }
  EXPECT_GE(segments, 5);  // preparation, three curves, retraction
}

TEST(MotorEvents, LimbsAreTheArmsAndTheHead) {
  for (const Arm a : {Arm::kRight, Arm::kLeft}) {
    EXPECT_EQ(arm_of(limb_of(a)), a);
    EXPECT_EQ(to_string(limb_of(a)), spec::to_string(a));  // named as the arm's scope
  }
  EXPECT_EQ(arm_of(Limb::kHead), std::nullopt);
  EXPECT_EQ(to_string(Limb::kHead), "head");
  EXPECT_EQ(to_string(Limb::kRightArm), "right_arm");
  EXPECT_NE(limb_of(Arm::kRight), limb_of(Arm::kLeft));
}

// data/motor/mcp.json loads; unknown keys at every level of it are errors, wrong types and numbers out of
// range are refused with their path.
TEST(MotorParams, EveryMistakeInTheParametersIsNamed) {
  const MotorParams p = MotorParams::from_json(data::file("motor/mcp.json"), "motor/mcp.json");
  EXPECT_EQ(p.rest_wrist, Vec3d(-0.2, 0.89, 0.03));
  EXPECT_EQ(p.retraction_c, 2.2);
  coverbal::testing::expect_every_mistake_refused(
      data::file("motor/mcp.json"), "motor/mcp.json", {},
      [](const std::string& text) { MotorParams::from_json(text, "motor/mcp.json"); });
}

}  // namespace
}  // namespace coverbal::motor
