// Arm IK benchmarks: coverbal's analytic solver (limits on, swivel by Eq. 1), frame-to-frame tracking, and
// orocos-kdl's numeric ChainIkSolverPos_LMA on the same 7-DOF chain and the same goals, with both accuracies.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "ik/arm_ik.h"
#include "ik/arm_sampling.h"
#include "model.h"

#ifdef COVERBAL_HAVE_KDL
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#endif

namespace coverbal::ik {
namespace {

struct Goals {
  const body::Skeleton& s = bench::model().skeleton;
  const ArmParameters& p = bench::model().arm;
  ArmModel arm = ArmModel::build(s, Arm::kRight, p);
  body::Transform torso;
  body::TorsoHullPose hull{bench::model().torso_hull};  // the torso the arm stays out of, as engines solve
  std::vector<ArmSample> samples;

  Goals() {
    body::Pose pose(s);
    std::vector<body::Transform> model(s.size());
    body::local_to_model(s, pose, model);
    torso = model[arm.torso];
    hull.update(model);
    std::mt19937 rng(42);
    while (samples.size() < 1024) {
      ArmSample a = sample_arm(arm, p, torso, rng);
      if (a.consistent) samples.push_back(a);
    }
  }
  static const Goals& get() {
    static const Goals g;
    return g;
  }
};

void report_accuracy(benchmark::State& state, double sum_pos, double max_pos, double sum_rot, int n,
                     int failed) {
  state.counters["pos_err_mean_mm"] = 1e3 * sum_pos / n;
  state.counters["pos_err_max_mm"] = 1e3 * max_pos;
  state.counters["rot_err_mean_deg"] = sum_rot / n * 180.0 / 3.14159265358979;
  state.counters["unreached_pct"] = 100.0 * failed / n;
}

// The solver alone (range(0) = 0, comparable with KDL's below, which knows no torso) and as engines solve,
// keeping the arm out of the avatar's torso (range(0) = 1).
void BM_ArmIK(benchmark::State& state) {
  const Goals& g = Goals::get();
  const body::TorsoHullPose* hull = state.range(0) != 0 ? &g.hull : nullptr;
  body::Pose pose(g.s);
  std::size_t i = 0;
  for (auto _ : state) {
    ArmGoal goal = g.samples[i++ & 1023].goal;
    goal.torso_hull = hull;
    const ArmSolution sol = solve_arm(g.arm, g.p, g.torso, goal, pose.local);
    benchmark::DoNotOptimize(sol);
    benchmark::DoNotOptimize(pose.local.data());
  }
  // Accuracy over the goal set (outside the timed loop).
  double sum_pos = 0, max_pos = 0, sum_rot = 0;
  int failed = 0, searched = 0, contact = 0;
  for (const ArmSample& a : g.samples) {
    ArmGoal goal = a.goal;
    goal.torso_hull = hull;
    const ArmSolution sol = solve_arm(g.arm, g.p, g.torso, goal, pose.local);
    if (sol.status & kTorsoContact) ++contact;
    sum_pos += sol.position_error;
    max_pos = std::max<double>(max_pos, sol.position_error);
    sum_rot += sol.orientation_error;
    if (!sol.reached() || (sol.status & kOrientationLimited)) ++failed;
    if (sol.status & kSwivelLimited) ++searched;
  }
  report_accuracy(state, sum_pos, max_pos, sum_rot, 1024, failed);
  state.counters["swivel_searched_pct"] = 100.0 * searched / 1024;
  if (hull) state.counters["torso_contact_pct"] = 100.0 * contact / 1024;
}
BENCHMARK(BM_ArmIK)->ArgName("torso")->Arg(0)->Arg(1);

// The per-frame case: each goal a small step from the last (a wrist path at 60 fps), the previous
// frame's swivel as the hint.
void BM_ArmIK_Tracking(benchmark::State& state) {
  const Goals& g = Goals::get();
  body::Pose pose(g.s);
  const Vec3 center = g.s.rest_positions()[g.arm.shoulder] + Vec3(-0.05f, -0.2f, 0.35f);
  std::vector<ArmGoal> path(600);
  for (std::size_t k = 0; k < path.size(); ++k) {
    const float t = 2.0f * body::kPi * static_cast<float>(k) / static_cast<float>(path.size());
    path[k].wrist_position = center + Vec3(0.15f * std::sin(t), 0.12f * std::sin(2 * t), 0.08f * std::cos(t));
    path[k].has_orientation = true;
    path[k].hand_orientation = body::axis_angle(Vec3::UnitY(), 0.2f * std::sin(t)) *
                               body::axis_angle(Vec3::UnitX(), -body::kPi / 2 + 0.2f * std::cos(t));
  }
  float swivel = std::numeric_limits<float>::quiet_NaN();
  std::size_t i = 0;
  for (auto _ : state) {
    ArmGoal goal = path[i++ % path.size()];
    goal.previous_swivel = swivel;
    goal.torso_hull = &g.hull;
    const ArmSolution sol = solve_arm(g.arm, g.p, g.torso, goal, pose.local);
    swivel = sol.swivel;
    benchmark::DoNotOptimize(pose.local.data());
  }
}
BENCHMARK(BM_ArmIK_Tracking);

#ifdef COVERBAL_HAVE_KDL
// The same arm as a KDL chain from the shoulder: 3 revolute shoulder axes, the elbow hinge, 3 wrist axes.
struct KdlArm {
  KDL::Chain chain;
  std::vector<KDL::Frame> goals;  // in the shoulder's parent (clavicle) frame, as coverbal's solver sees them
  KdlArm() {
    const Goals& g = Goals::get();
    const auto& a = g.arm;
    using KDL::Joint;
    using KDL::Segment;
    using KDL::Vector;
    chain.addSegment(Segment(Joint(Joint::RotZ)));
    chain.addSegment(Segment(Joint(Joint::RotX)));
    chain.addSegment(Segment(Joint(Joint::RotY), KDL::Frame(Vector(0, -a.upper_length, 0))));
    chain.addSegment(Segment(
        Joint(Vector(0, 0, 0), Vector(a.hinge_axis.x(), a.hinge_axis.y(), a.hinge_axis.z()), Joint::RotAxis),
        KDL::Frame(Vector(0, -a.forearm_length, 0))));
    chain.addSegment(Segment(Joint(Joint::RotZ)));
    chain.addSegment(Segment(Joint(Joint::RotX)));
    chain.addSegment(Segment(Joint(Joint::RotY)));
    for (const ArmSample& s : g.samples) {
      const Quat c = g.torso.rotation * s.clavicle;
      const Vec3 shoulder =
          g.torso.translation + g.torso.rotation * a.clavicle_offset + c * a.shoulder_offset;
      const Vec3 p = c.conjugate() * (s.goal.wrist_position - shoulder);
      const Quat r = (c.conjugate() * s.goal.hand_orientation).normalized();
      goals.emplace_back(KDL::Rotation::Quaternion(r.x(), r.y(), r.z(), r.w()),
                         KDL::Vector(p.x(), p.y(), p.z()));
    }
  }
};

// Argument: -log10 of LMA's tolerance on the weighted squared task error. 12 makes its accuracy match
// coverbal's (positions within about a micrometre); 5 is KDL's default (about 3 mm).
void BM_ArmIK_KDL(benchmark::State& state) {
  static const KdlArm kdl;
  Eigen::Matrix<double, 6, 1> weights;
  weights << 1, 1, 1, 0.1, 0.1, 0.1;
  KDL::ChainIkSolverPos_LMA solver(kdl.chain, weights, std::pow(10.0, -static_cast<double>(state.range(0))),
                                   500);
  KDL::JntArray q_init(7), q_out(7);
  std::size_t i = 0;
  for (auto _ : state) {
    solver.CartToJnt(q_init, kdl.goals[i++ & 1023], q_out);
    benchmark::DoNotOptimize(q_out.data.data());
  }
  KDL::ChainFkSolverPos_recursive fk(kdl.chain);
  double sum_pos = 0, max_pos = 0, sum_rot = 0;
  int failed = 0;
  for (const KDL::Frame& goal : kdl.goals) {
    const int rc = solver.CartToJnt(q_init, goal, q_out);
    KDL::Frame reached;
    fk.JntToCart(q_out, reached);
    const double pos = (reached.p - goal.p).Norm();
    const KDL::Rotation d = reached.M.Inverse() * goal.M;
    KDL::Vector axis;
    const double angle = d.GetRotAngle(axis);
    sum_pos += pos;
    max_pos = std::max(max_pos, pos);
    sum_rot += std::abs(angle);
    if (rc < 0 || pos > 1e-4) ++failed;
  }
  report_accuracy(state, sum_pos, max_pos, sum_rot, 1024, failed);
  state.counters["joint_limits"] = 0;  // LMA knows none: its solutions may leave the human range
}
BENCHMARK(BM_ArmIK_KDL)->Arg(12)->Arg(5);
#endif

}  // namespace
}  // namespace coverbal::ik
