// BML benchmarks: timing a block of 10 behaviours (issue 11: BM_ScheduleBmlBlock ≤ 50 µs).
#include <benchmark/benchmark.h>
#include <coverbal/engine.h>

#include <limits>
#include <string>
#include <vector>

#include "bml/schedule.h"
#include "speech/recent.h"

namespace coverbal::bml {
namespace {

SyncRef ref(std::string behavior, std::string sync, double offset = 0.0) {
  return SyncRef{"", std::move(behavior), std::move(sync), offset, {}};
}

// A speech with four marks and nine behaviours tied to it and to each other, as a dialogue system sends
// them: gestures and nods on the marks, a gaze over the whole speech, a face lexeme on a gesture's stroke.
void BM_ScheduleBmlBlock(benchmark::State& state) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Block block;
  block.id = "bml1";
  Behavior speech;
  speech.kind = BehaviorKind::kSpeech;
  speech.id = "speech1";
  for (const char* m : {"s1", "s2", "s3", "s4"}) speech.text.push_back({TextItem::Kind::kSync, m, {}});
  block.behaviors.push_back(speech);
  std::vector<Layout> layouts = {
      Layout{{{0.4, 0.4, 0.4}, {0.8, 0.8, 0.8}, {0.7, 0.7, 0.7}, {0.9, 0.9, 0.9}, {0.6, 0.6, 0.6}}}};
  const Layout motion{{{0.4, 0.2, 1.0},
                       {0.0, 0.0, kInf},
                       {0.15, 0.15, 0.15},
                       {0.15, 0.15, 0.15},
                       {0.0, 0.0, kInf},
                       {0.5, 0.3, 1.0}}};
  const Layout gaze{{{0.3, 0.2, 0.6}, {0.0, 0.0, kInf}, {0.3, 0.2, 0.6}}};
  const Layout face{{{0.2, 0.1, 0.5}, {0.0, 0.0, kInf}, {0.3, 0.2, 0.6}}};
  const auto add = [&](BehaviorKind kind, std::string id, std::vector<SyncAttribute> timing,
                       const Layout& l) {
    Behavior b;
    b.kind = kind;
    b.id = std::move(id);
    b.timing = std::move(timing);
    block.behaviors.push_back(std::move(b));
    layouts.push_back(l);
  };
  add(BehaviorKind::kGesture, "g1", {{"stroke", ref("speech1", "s1")}}, motion);
  add(BehaviorKind::kGesture, "g2", {{"stroke", ref("speech1", "s3")}, {"end", ref("speech1", "end")}},
      motion);
  add(BehaviorKind::kHead, "nod1", {{"stroke", ref("speech1", "s2")}}, motion);
  add(BehaviorKind::kHead, "nod2", {{"start", ref("nod1", "end", 0.2)}}, motion);
  add(BehaviorKind::kGaze, "gaze1", {{"start", ref("speech1", "start")}, {"end", ref("speech1", "end")}},
      gaze);
  add(BehaviorKind::kFaceLexeme, "smile", {{"attackPeak", ref("g1", "stroke")}}, face);
  add(BehaviorKind::kFaceLexeme, "brows", {{"start", ref("speech1", "s4")}, {"end", ref("g2", "relax")}},
      face);
  add(BehaviorKind::kGesture, "g3", {{"start", ref("g1", "end")}}, motion);
  add(BehaviorKind::kGesture, "g4", {}, motion);
  block.constraints.push_back(Synchronize{{ref("g4", "stroke"), ref("nod2", "stroke")}, {}});
  for (auto _ : state) {
    Schedule s = schedule(block, layouts);
    benchmark::DoNotOptimize(s);
  }
  state.counters["behaviours"] = static_cast<double>(block.behaviors.size());
}
BENCHMARK(BM_ScheduleBmlBlock);

}  // namespace
}  // namespace coverbal::bml

namespace coverbal {
namespace {

constexpr const char* kPerformedBlock = R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1">
  <speech id="speech1"><text>Good evening <sync id="s1"/> ladies and gentlemen, and <sync id="s2"/> welcome.</text></speech>
  <gesture id="beat1" lexeme="BEAT" stroke="speech1:s1"/>
  <head id="nod1" lexeme="NOD" start="speech1:s2"/>
  <gesture id="offer1" lexeme="OFFER" mode="BOTH_HANDS" stroke="speech1:s2"/>
</bml>)";

// Engine::submit_bml of a block with speech, two gestures and a nod: read, the speech synthesized for its
// layout, planned, scheduled twice, translated and validated (the caller's thread's share of a block).
void BM_SubmitBmlBlock(benchmark::State& state) {
  const auto model = Model::builtin();
  for (auto _ : state) {
    speech::recent_phrases().clear();  // its speech synthesized, as for a block never sent before
    Engine engine(model);
    benchmark::DoNotOptimize(engine.submit_bml(kPerformedBlock, "bench.xml"));
  }
}
BENCHMARK(BM_SubmitBmlBlock)->Unit(benchmark::kMillisecond);

// A frame of an engine performing that block, its feedback followed (the whole performance at 60 fps,
// divided by its frames: speech, movements and feedback together).
void BM_BmlBlockFrame(benchmark::State& state) {
  const auto model = Model::builtin();
  long frames = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Engine engine(model);
    engine.submit_bml(kPerformedBlock, "bench.xml");
    state.ResumeTiming();
    while (!engine.idle() && engine.time() < 30.0) {
      engine.advance(1.0 / 60.0);
      benchmark::DoNotOptimize(engine.poll_events());
      ++frames;
    }
  }
  state.SetItemsProcessed(frames);
}
BENCHMARK(BM_BmlBlockFrame)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace coverbal
