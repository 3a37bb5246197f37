// MURML benchmarks: reading and resolving the whole shared corpus (issue 3: under 50 ms), and its parts.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "model.h"
#include "murml/reader.h"
#include "murml/resolver.h"

namespace coverbal::murml {
namespace {

// The files the corpus tests read: examples/*.us, gestures/*.xml and the BML test cases' MURML.
std::vector<std::filesystem::path> corpus_files() {
  const std::filesystem::path corpus = std::filesystem::path(COVERBAL_SHARED_DIR) / "corpus";
  std::vector<std::filesystem::path> files;
  const auto add = [&](const std::filesystem::path& dir, const std::string& ext) {
    if (!std::filesystem::is_directory(dir)) return;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() == ext) files.push_back(e.path());
    }
  };
  add(corpus / "asap-murml" / "examples", ".us");
  add(corpus / "asap-murml" / "gestures", ".xml");
  add(corpus / "bml-realizer-tester" / "testcases" / "bml-1" / "murml", ".xml");
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> corpus_texts(const std::vector<std::filesystem::path>& files) {
  std::vector<std::string> texts;
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    texts.push_back(s.str());
  }
  return texts;
}

// From the files on disk to resolved gestures: what `coverbal check` does for the whole corpus.
void BM_ReadCorpus(benchmark::State& state) {
  const auto files = corpus_files();
  if (files.empty()) {
    state.SkipWithError("no corpus in COVERBAL_SHARED_DIR");
    return;
  }
  bench::model().body_vocabulary;  // built once per process, as in any program
  std::size_t bytes = 0;
  for (const auto& f : files) bytes += std::filesystem::file_size(f);
  int gestures = 0;
  for (auto _ : state) {
    gestures = 0;
    for (const auto& f : files) {
      const auto read = parse_file(f, bench::model().vocabulary);
      const auto resolved = resolve(read.utterance, bench::model().body_vocabulary);
      gestures += static_cast<int>(resolved.gestures.size());
      benchmark::DoNotOptimize(resolved.gestures.data());
    }
  }
  state.counters["files"] = static_cast<double>(files.size());
  state.counters["gestures"] = gestures;
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}
BENCHMARK(BM_ReadCorpus)->Unit(benchmark::kMillisecond);

// Reading alone, from memory.
void BM_ParseCorpus(benchmark::State& state) {
  const auto texts = corpus_texts(corpus_files());
  std::size_t bytes = 0;
  for (const auto& t : texts) bytes += t.size();
  for (auto _ : state) {
    for (const auto& t : texts) {
      const auto read = parse(t, "corpus.xml", bench::model().vocabulary);
      benchmark::DoNotOptimize(read.utterance.gestures.data());
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}
BENCHMARK(BM_ParseCorpus)->Unit(benchmark::kMillisecond);

// Resolving alone: the symbols, hand shapes, symmetry and keyframes of every gesture.
void BM_ResolveCorpus(benchmark::State& state) {
  std::vector<spec::Utterance> utterances;
  for (const auto& t : corpus_texts(corpus_files()))
    utterances.push_back(parse(t, "corpus.xml", bench::model().vocabulary).utterance);
  const BodyVocabulary& vocabulary = bench::model().body_vocabulary;
  for (auto _ : state) {
    for (const auto& u : utterances) {
      const auto resolved = resolve(u, vocabulary);
      benchmark::DoNotOptimize(resolved.gestures.data());
    }
  }
}
BENCHMARK(BM_ResolveCorpus)->Unit(benchmark::kMillisecond);

// Hostile size: N constraints on one line (32000 are 2 MB, under the 4 MiB limit). Locating every node on one
// long line must not make the reader quadratic: the complexity fit should say O(N).
void BM_ParseOneLongLine(benchmark::State& state) {
  std::string text = "<murml-description><parallel>";
  for (int i = 0; i < state.range(0); ++i) {
    text += "<static slot=\"HandLocation\" value=\"LocChest LocCenterRight LocNorm\"/>";
  }
  text += "</parallel></murml-description>";
  for (auto _ : state) {
    const auto read = parse(text, "long.xml", bench::model().vocabulary);
    benchmark::DoNotOptimize(read.utterance.gestures.data());
  }
  state.SetComplexityN(state.range(0));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseOneLongLine)
    ->RangeMultiplier(4)
    ->Range(2000, 32000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();

// One hand shape expression to the 15 finger joint rotations of a hand.
void BM_ResolveHandShape(benchmark::State& state) {
  const BodyVocabulary& vocabulary = bench::model().body_vocabulary;
  SymbolProblems problems;
  for (auto _ : state) {
    auto h = vocabulary.hand_shape("BSflat (FBround all o) (ThCpart o)", spec::Arm::kLeft, problems);
    benchmark::DoNotOptimize(h);
  }
}
BENCHMARK(BM_ResolveHandShape);

// Building the vocabulary on a skeleton (once per body).
void BM_BuildBodyVocabulary(benchmark::State& state) {
  const body::Skeleton& skeleton = bench::model().skeleton;
  const Vocabulary& vocabulary = bench::model().vocabulary;
  for (auto _ : state) {
    auto b = BodyVocabulary::build(skeleton, vocabulary);
    benchmark::DoNotOptimize(&b);
  }
}
BENCHMARK(BM_BuildBodyVocabulary)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace coverbal::murml
