// Motor benchmarks: forming a wrist trajectory from guiding strokes (the work an LMP does in the frame it
// activates), and one agent's whole frame.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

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
  const TrajectoryParams& params = TrajectoryParams::standard();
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

}  // namespace
}  // namespace coverbal::motor
