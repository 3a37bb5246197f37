// Speech benchmarks: espeak-ng synthesis of one intonation phrase (its realtime factor: seconds of audio
// per second of wall time), and splitting long text into phrases (linear in its length).
#include <benchmark/benchmark.h>

#include "speech/split.h"
#include "speech/synthesizer.h"

namespace {

using namespace coverbal::speech;

PhraseRequest figure2_chunk2(const char* voice) {
  PhraseRequest r;
  r.voice = voice;
  if (std::string(voice) == "de") {
    for (const char* w : {"und", "mach", "es", "so", "groß."}) r.tokens.push_back(Token::word(w));
  } else {
    for (const char* w : {"and", "make", "it"}) r.tokens.push_back(Token::word(w));
    r.tokens.push_back(Token::mark("t2"));
    for (const char* w : {"this", "big."}) r.tokens.push_back(Token::word(w));
    r.tokens.push_back(Token::mark("t3"));
  }
  r.focus = 3;
  return r;
}

void BM_SynthesizePhrase(benchmark::State& state) {
  const PhraseRequest r = figure2_chunk2(state.range(0) == 0 ? "en" : "de");
  double audio_seconds = 0.0;
  for (auto _ : state) {
    const Phrase p = espeak().synthesize(r);  // the synthesis itself, never a recent phrase
    audio_seconds += p.duration();
    benchmark::DoNotOptimize(p.nucleus);
  }
  // Audio seconds per wall second: the realtime factor.
  state.counters["realtime"] = benchmark::Counter(audio_seconds, benchmark::Counter::kIsRate);
  state.SetLabel(state.range(0) == 0 ? "en" : "de");
}
BENCHMARK(BM_SynthesizePhrase)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_SplitPhrases(benchmark::State& state) {
  PhraseRequest r;
  const char* words[] = {"the", "bar", "is", "big,", "and", "this", "one", "is", "small."};
  for (int i = 0; i < state.range(0); ++i) r.tokens.push_back(Token::word(words[i % 9]));
  for (auto _ : state) benchmark::DoNotOptimize(split_phrases(r, 40).size());
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_SplitPhrases)->RangeMultiplier(10)->Range(1000, 100000)->Complexity(benchmark::oN);

}  // namespace
