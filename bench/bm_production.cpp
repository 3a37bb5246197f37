// Production benchmarks: planning one chunk (gesture and face, TTS excluded), rendering utterances of 4 and
// 40 chunks (cost linear in length, peak memory), and the whole Figure 2 render (CPU time).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "model.h"
#include "murml/reader.h"
#include "murml/resolver.h"
#include "production/chunk_plan.h"
#include "render/render.h"
#include "speech/recent.h"
#include "speech/synthesizer.h"

namespace coverbal {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string figure2_path() { return std::string(COVERBAL_SOURCE_DIR) + "/examples/figure2.xml"; }

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// Planning Figure 2's second chunk once its phrase is synthesized: the gesture planner, the synchrony and
// the face plan (the InPrep work besides the TTS).
void BM_PlanChunk(benchmark::State& state) {
  auto read = murml::parse(read_file(figure2_path()), "figure2.xml", bench::model().vocabulary);
  const auto seg = production::segment(read.utterance);
  const auto resolved = murml::resolve(read.utterance, bench::model().body_vocabulary);
  const auto& chunk = seg.chunks[1];
  const speech::Phrase phrase = speech::synthesize(production::phrase_request(chunk, {}));
  const auto& params = bench::model().production;
  for (auto _ : state) {
    std::vector<production::PlannedGesture> gestures;
    for (int g : chunk.gestures) {
      production::PlannedGesture pg;
      pg.plan = production::plan_gesture(resolved.gestures[0], g, params, bench::model().body_vocabulary);
      pg.timing = production::synchronize(pg.plan, seg.affiliates[g], phrase, params);
      gestures.push_back(std::move(pg));
    }
    const face::PlacedPhrase placed{&phrase, 0.0};
    auto face = face::FacePlan::build(bench::model().face, bench::model().skeleton,
                                      std::span<const face::PlacedPhrase>(&placed, 1));
    benchmark::DoNotOptimize(gestures);
    benchmark::DoNotOptimize(face);
  }
}
BENCHMARK(BM_PlanChunk)->Unit(benchmark::kMicrosecond);

// An utterance of n chunks, each a phrase with a two-handed gesture (Figure 2's second chunk, repeated).
std::filesystem::path chunks_file(int n) {
  std::ostringstream spec, gestures;
  for (int k = 0; k < n; ++k) {
    spec << "and make it <time id=\"a" << k << "\"/> this big <time id=\"b" << k << "\""
         << (k + 1 < n ? " chunkborder=\"true\"" : "") << "/>\n";
    gestures
        << "<behaviorspec id=\"g" << k << "\"><gesture><affiliate onset=\"a" << k << "\" end=\"b" << k
        << "\" focus=\"this\"/><constraints><symmetrical dominant=\"right_arm\" symmetry=\"SymMS\"><parallel>"
        << "<static slot=\"HandShape\" value=\"BSflat\"/><static slot=\"PalmOrientation\" value=\"DirL\"/>"
        << "<static slot=\"ExtFingerOrientation\" value=\"DirA\"/>"
        << "<static slot=\"HandLocation\" value=\""
        << (k % 2 ? "LocChest LocCenterRight LocNorm" : "LocShoulder LocPeripheryRight LocFar")
        << "\"/></parallel></symmetrical></constraints></gesture></behaviorspec>\n";
  }
  const auto path = std::filesystem::temp_directory_path() / ("coverbal-bench-" + std::to_string(n) + ".xml");
  std::ofstream(path) << "<definition><utterance><specification>\n"
                      << spec.str() << "</specification>\n"
                      << gestures.str() << "</utterance></definition>\n";
  return path;
}

void BM_RenderChunks(benchmark::State& state) {
  const auto path = chunks_file(static_cast<int>(state.range(0)));
  render::RenderOptions o;
  double seconds = 0.0;
  for (auto _ : state) {
    speech::recent_phrases().clear();  // synthesized as a fresh process would
    const auto r = render::perform(path, o);
    if (r.status != 0) state.SkipWithError(r.message.c_str());
    seconds = r.recording.duration();
    benchmark::DoNotOptimize(r);
  }
  state.counters["chunks"] = static_cast<double>(state.range(0));
  state.counters["utterance_s"] = seconds;
  state.counters["peak_rss_MB"] = peak_rss_mb();
}
BENCHMARK(BM_RenderChunks)->Arg(4)->Arg(40)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// `coverbal render examples/figure2.xml -o DIR`: everything, files included.
void BM_RenderFigure2(benchmark::State& state) {
  const auto out =
      std::filesystem::temp_directory_path() / ("coverbal-bench-fig2-" + std::to_string(::getpid()));
  render::RenderOptions o;
  for (auto _ : state) {
    std::filesystem::remove_all(out);
    speech::recent_phrases().clear();  // synthesized as a fresh process would
    const auto r = render::render(figure2_path(), out, o);
    if (r.status != 0) state.SkipWithError(r.message.c_str());
    benchmark::DoNotOptimize(r);
  }
  std::filesystem::remove_all(out);
  state.counters["peak_rss_MB"] = peak_rss_mb();
}
BENCHMARK(BM_RenderFigure2)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

}  // namespace
}  // namespace coverbal
