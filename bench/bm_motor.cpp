// Motor benchmarks: forming a wrist trajectory from guiding strokes (the work an LMP does in the frame it
// activates), and one agent's whole frame.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "model.h"
#include "motor/agent.h"
#include "motor/trajectory.h"

namespace coverbal::motor {
namespace {

// n strokes, alternately linear and curvilinear, wandering around an ellipse in front of the chest (clear
// of the torso, so the cost is that of steps 3-5 plus the torso checks).
std::vector<GuidingStroke> gesture(int n) {
  const Vec3d center(-0.15, 1.20, 0.35);
  std::vector<GuidingStroke> s;
  for (int i = 0; i < n; ++i) {
    const double a = 1.3 * (i + 1);
    const Vec3d p = center + Vec3d(0.12 * std::cos(a), 0.1 * std::sin(a), 0.04 * std::sin(2 * a));
    const double t = 0.4 * (i + 1);
    s.push_back(i % 2 == 0 ? GuidingStroke::linear(p, t)
                           : GuidingStroke::curve(p, t, Vec3d::UnitZ(), CurveForm::kRightC, 0.6));
  }
  return s;
}

void BM_FormTrajectory(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto strokes = gesture(n);
  const HandState start{0.0, Vec3d(-0.15 + 0.12, 1.20, 0.35), Vec3d::Zero()};
  const TrajectoryParams& params = bench::model().trajectory;
  Trajectory t(2 * n + 8);
  for (auto _ : state) {
    const FormStatus status = form_trajectory(params, start, strokes, t);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(t.spline().control_points().data());
  }
  if (form_trajectory(params, start, strokes, t) != FormStatus::kOk) state.SkipWithError("formation failed");
  state.counters["strokes"] = n;
  state.counters["control_points"] = static_cast<double>(t.spline().control_points().size());
  state.counters["circumventions"] = t.circumventions();
}
BENCHMARK(BM_FormTrajectory)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);

// One agent gesturing with both arms, hands and head at once: each arm draws circles (curvilinear strokes)
// for the whole scene with its hand orientation, hand shape (and, on the left, swivel) keyed all along, the
// head shifts its gaze; every LMP is interpolating in nearly every frame.
struct Scene {
  static constexpr double kLength = 6.0;  // seconds of gesturing
  std::vector<GuidingStroke> strokes[2];
  std::vector<OrientationKey> orientation[2];
  std::vector<HandShapeKey> hand[2];
  std::vector<SwivelKey> swivel;
  std::vector<HeadKey> head;

  explicit Scene(const body::Skeleton& s) {
    for (int a = 0; a < 2; ++a) {
      const double side = a == 0 ? -1.0 : 1.0;  // right arm on -x
      const Vec3d center(0.14 * side, 1.22, 0.33);
      const double r = 0.1;
      for (int k = 1; k <= 30; ++k) {
        const double angle = (90.0 + 120.0 * k) * 3.14159265358979 / 180.0;
        strokes[a].push_back(
            GuidingStroke::curve(center + Vec3d(r * std::cos(angle), r * std::sin(angle), 0.0),
                                 1.0 + 0.16 * k, Vec3d::UnitZ(), CurveForm::kRightC, 0.6667));
      }
      for (int k = 0; k < kMaxKeys; ++k) {
        const double t = 1.0 + 0.3 * k;
        const float w = 0.3f * std::sin(0.7f * k);
        // Fingers ahead, turning a little from key to key (body-frame rotations from the rest orientation).
        orientation[a].push_back(
            {t, body::axis_angle(body::Vec3::UnitY(), w) * body::axis_angle(body::Vec3::UnitX(), -1.8f + w)});
        HandShapeKey h{t, {}};
        for (int j = 0; j < kHandJoints; ++j) {
          const int joint = s.require(std::string(a == 0 ? "r_" : "l_") + std::string(kHandJointNames[j]));
          const float f = 0.25f + 0.2f * std::sin(0.9f * k + j);
          if (s.limit(joint).kind == body::LimitKind::kHinge) {
            h.shape[j] = s.hinge(joint).rotation(f * s.hinge(joint).range.max);
          } else {
            const float angle[1] = {f * s.euler(joint).range[0].max};
            h.shape[j] = s.euler(joint).rotation(angle);
          }
        }
        hand[a].push_back(h);
        if (a == 1) swivel.push_back({t, 0.3f + 0.2f * std::sin(0.5f * k)});
      }
    }
    for (int k = 0; k < kMaxKeys; ++k) {
      head.push_back(
          {0.8 + 0.33 * k, body::Vec3(0.3f * std::sin(0.8f * k), 0.1f * std::cos(0.6f * k), 1.0f)});
    }
  }

  void add_to(Agent& agent) const {
    for (int a = 0; a < 2; ++a) {
      ArmGesture g;
      g.id = a + 1;
      g.start_position = Vec3d(0.14 * (a == 0 ? -1 : 1), 1.32, 0.33);  // the top of its circle
      g.start_time = 1.0;
      g.strokes = strokes[a];
      g.retraction = Retraction::kRest;
      g.hold_until = kLength;
      g.orientation = orientation[a];
      g.hand_shape = hand[a];
      if (a == 1) g.swivel = swivel;
      agent.arm(a == 0 ? spec::Arm::kRight : spec::Arm::kLeft).add(g);
    }
    agent.head().add(HeadGesture{3, 0.5, head});
  }
};

void BM_AgentFrame(benchmark::State& state) {
  const body::Skeleton& s = bench::model().skeleton;
  const Scene scene(s);
  auto agent = std::make_unique<Agent>(s, bench::model().motor, bench::model().trajectory, bench::model().arm,
                                       &bench::model().torso_hull);
  scene.add_to(*agent);
  // Start in the middle of the gesture: from here on every LMP is running.
  double t = 0.0;
  for (; t < 1.2; t += 1.0 / 60.0) agent->update(t);
  const double start = t;
  long frames = 0, reached = 0, limited = 0, contact = 0;
  for (auto _ : state) {
    agent->update(t);
    benchmark::DoNotOptimize(agent->model().data());
    for (spec::Arm side : {spec::Arm::kRight, spec::Arm::kLeft}) {
      const ik::ArmSolution& sol = agent->arm(side).last_solution();
      reached += sol.reached();
      limited += (sol.status & (ik::kSwivelLimited | ik::kOrientationLimited)) != 0;
      contact += (sol.status & ik::kTorsoContact) != 0;
    }
    ++frames;
    t += 1.0 / 240.0;
    if (t > Scene::kLength - 0.2) {  // replay the stroke phase
      state.PauseTiming();
      agent = std::make_unique<Agent>(s, bench::model().motor, bench::model().trajectory, bench::model().arm,
                                      &bench::model().torso_hull);
      scene.add_to(*agent);
      for (t = 0.0; t < start; t += 1.0 / 60.0) agent->update(t);
      state.ResumeTiming();
    }
    MotorEvent e;
    while (agent->events().pop(&e)) benchmark::DoNotOptimize(e);
  }
  state.counters["joints"] = s.size();
  state.counters["torso_contact_pct"] =
      frames ? 50.0 * static_cast<double>(contact) / static_cast<double>(frames) : 0.0;
  state.counters["ik_limited_pct"] =
      frames ? 50.0 * static_cast<double>(limited) / static_cast<double>(frames) : 0.0;
  state.counters["ik_reached_pct"] =
      frames ? 50.0 * static_cast<double>(reached) / static_cast<double>(frames) : 0.0;
  state.counters["agents_at_60fps"] =
      benchmark::Counter(1.0 / 60.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AgentFrame);

}  // namespace
}  // namespace coverbal::motor
