// Face benchmarks: sampling the viseme track (all 22 channels and the jaw) once per frame, and building the
// plan from synthesized phrases.
#include <benchmark/benchmark.h>

#include "face/face_plan.h"
#include "model.h"
#include "speech/synthesizer.h"

namespace {

using namespace coverbal;

std::vector<speech::Phrase> phrases() {
  std::vector<speech::Phrase> out;
  for (auto words : {std::vector<const char*>{"And", "now", "take", "the", "bar"},
                     std::vector<const char*>{"and", "make", "it", "this", "big."}}) {
    speech::PhraseRequest r;
    for (const char* w : words) r.tokens.push_back(speech::Token::word(w));
    r.focus = 3;
    out.push_back(speech::synthesize(r));
  }
  return out;
}

void BM_VisemeTrack(benchmark::State& state) {
  static const auto p = phrases();
  const face::PlacedPhrase placed[] = {{&p[0], 0.0}, {&p[1], p[0].duration() + 0.2}};
  const face::Expression e[] = {{"happy", 0.5f, 0.5, 2.0}};
  const face::FacePlan plan = face::FacePlan::build(bench::model().face, bench::model().skeleton, placed, e);
  std::vector<float> w(plan.channel_count());
  float jaw = 0.0f;
  double t = 0.0;
  for (auto _ : state) {
    plan.sample(t, w, &jaw);
    benchmark::DoNotOptimize(w.data());
    benchmark::DoNotOptimize(jaw);
    t += 1.0 / 60.0;
    if (t > plan.duration()) t = 0.0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VisemeTrack);

void BM_FacePlanBuild(benchmark::State& state) {
  static const auto p = phrases();
  const face::PlacedPhrase placed[] = {{&p[0], 0.0}, {&p[1], p[0].duration() + 0.2}};
  for (auto _ : state) {
    const face::FacePlan plan = face::FacePlan::build(bench::model().face, bench::model().skeleton, placed);
    benchmark::DoNotOptimize(plan.duration());
  }
}
BENCHMARK(BM_FacePlanBuild)->Unit(benchmark::kMicrosecond);

}  // namespace
