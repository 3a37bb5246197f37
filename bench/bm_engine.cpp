// The engine as it runs for days: one engine performing the paper's Figure 2 utterance again and again on
// the simulated clock (the cost of an utterance and of an idle frame at the 100th and the 1,000th: they
// must stay the same, as nothing performed is kept), and the memory of one more idle engine beside a shared
// model.
#include <benchmark/benchmark.h>
#include <coverbal/engine.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace coverbal {
namespace {

std::string figure2() {
  std::ifstream in(std::string(COVERBAL_SOURCE_DIR) + "/examples/figure2.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Wall time of performing one utterance to idle (submit, synthesis on the planner thread, every frame).
double perform(Engine& engine, const std::string& text) {
  const auto start = std::chrono::steady_clock::now();
  if (!engine.submit_murml(text, "figure2.xml").ok()) return -1.0;
  while (!engine.idle()) {
    engine.advance(1.0 / 60.0);
    benchmark::DoNotOptimize(engine.poll_events());
  }
  for (int k = 0; k < 90; ++k) engine.advance(1.0 / 60.0);  // the face relaxes; the utterance is retired
  return seconds_since(start);
}

// The cost of an idle frame (seconds), the median of 200.
double idle_frame(Engine& engine) {
  std::vector<double> frames;
  for (int k = 0; k < 200; ++k) {
    const auto start = std::chrono::steady_clock::now();
    engine.advance(1.0 / 60.0);
    frames.push_back(seconds_since(start));
  }
  return median(frames);
}

// One iteration performs 1,000 utterances; the counters compare the median utterance around the 100th
// (91..110) with the one around the 1,000th (981..1,000), and the idle frame after each.
void BM_LongRunningEngine(benchmark::State& state) {
  const std::string text = figure2();
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) {
    Engine engine;
    std::vector<double> early, late;
    double idle_early = 0.0, idle_late = 0.0;
    for (int k = 1; k <= n; ++k) {
      const double t = perform(engine, text);
      if (t < 0.0) {
        state.SkipWithError("figure2.xml was not accepted");
        return;
      }
      if (k > n / 10 - 10 && k <= n / 10 + 10) early.push_back(t);
      if (k > n - 20) late.push_back(t);
      if (k == n / 10) idle_early = idle_frame(engine);
    }
    idle_late = idle_frame(engine);
    state.counters["utterance_100th_ms"] = 1e3 * median(early);
    state.counters["utterance_1000th_ms"] = 1e3 * median(late);
    state.counters["ratio"] = median(late) / median(early);
    state.counters["idle_frame_100th_us"] = 1e6 * idle_early;
    state.counters["idle_frame_1000th_us"] = 1e6 * idle_late;
    state.counters["simulated_s"] = engine.time();
  }
}
BENCHMARK(BM_LongRunningEngine)->Arg(1000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

long rss_bytes() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  in >> pages >> resident;
  return resident * ::sysconf(_SC_PAGESIZE);
}

// The memory of one more idle engine beside a shared model: the heap it allocates (malloc's count of bytes in
// use, per engine over 64) and the resident memory it adds (the same over 64 engines).
void BM_IdleEngineMemory(benchmark::State& state) {
  const auto model = Model::builtin();
  constexpr int kEngines = 64;
  double heap = 0.0, rss = 0.0;
  for (auto _ : state) {
    std::vector<std::unique_ptr<Engine>> engines;
    engines.reserve(kEngines);
    { Engine warm(model); }  // first-use set-up (the voices' tables) is not the engine's
    malloc_trim(0);
    const std::size_t heap_before = mallinfo2().uordblks;
    const long rss_before = rss_bytes();
    for (int k = 0; k < kEngines; ++k) engines.push_back(std::make_unique<Engine>(model));
    heap = static_cast<double>(mallinfo2().uordblks - heap_before) / kEngines;
    rss = static_cast<double>(rss_bytes() - rss_before) / kEngines;
    benchmark::DoNotOptimize(engines);
  }
  state.counters["heap_KB_per_engine"] = heap / 1024.0;
  state.counters["rss_KB_per_engine"] = rss / 1024.0;
}
BENCHMARK(BM_IdleEngineMemory)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace coverbal
