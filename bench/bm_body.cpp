// Body benchmarks: forward kinematics of the 57-joint skeleton.
#include <benchmark/benchmark.h>

#include <random>

#include "body/pose.h"
#include "model.h"

namespace coverbal::body {
namespace {

void BM_ForwardKinematics(benchmark::State& state) {
  const Skeleton& s = bench::model().skeleton;
  Pose pose(s);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-0.3f, 0.3f);
  for (auto& q : pose.local) q = Quat(1.0f, u(rng), u(rng), u(rng)).normalized();
  std::vector<Transform> model(s.size());
  for (auto _ : state) {
    local_to_model(s, pose, model);
    benchmark::DoNotOptimize(model.data());
    benchmark::ClobberMemory();
  }
  state.counters["joints"] = s.size();
}
BENCHMARK(BM_ForwardKinematics);

}  // namespace
}  // namespace coverbal::body
