// speech::RecentPhrases: a request made again is served the phrase kept, bounded by count and bytes.
#include "speech/recent.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace coverbal::speech {
namespace {

// A synthesizer that counts its calls and gives each request a phrase of its own (its samples say which
// call made it) with `samples` samples; one whose first word is "fail" throws.
class Counting final : public Synthesizer {
 public:
  explicit Counting(std::size_t samples = 100) : samples_(samples) {}
  Phrase synthesize(const PhraseRequest& request) override {
    const int call = ++calls;
    if (!request.tokens.empty() && request.tokens[0].text == "fail") throw std::runtime_error("no");
    Phrase p;
    p.sample_rate = 22050;
    p.voice = request.voice;
    p.samples.assign(samples_, static_cast<std::int16_t>(call));
    return p;
  }
  std::atomic<int> calls{0};

 private:
  std::size_t samples_;
};

PhraseRequest words(std::initializer_list<const char*> ws) {
  PhraseRequest r;
  for (const char* w : ws) r.tokens.push_back(Token::word(w));
  return r;
}

TEST(RecentPhrases, ARequestMadeAgainIsServedWithoutSynthesis) {
  Counting synth;
  RecentPhrases recent(synth, {});
  const Phrase a = recent.synthesize(words({"hello", "there"}));
  const Phrase b = recent.synthesize(words({"hello", "there"}));
  EXPECT_EQ(synth.calls, 1);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(recent.counts().hits, 1u);
  EXPECT_EQ(recent.counts().misses, 1u);
  EXPECT_EQ(recent.counts().phrases, 1u);
  EXPECT_EQ(recent.counts().bytes, 200u);
}

TEST(RecentPhrases, EveryFieldThatChangesTheSynthesisMakesAnotherRequest) {
  Counting synth;
  RecentPhrases recent(synth, {});
  PhraseRequest base = words({"ab", "c"});
  std::vector<PhraseRequest> variants(7, base);
  variants[1].voice = "de";
  variants[2].rate = 200;
  variants[3].continues = true;
  variants[4].focus = 1;
  variants[5] = words({"a", "bc"});  // the same letters, other words
  variants[6].tokens[1] = Token::mark("c");
  for (const PhraseRequest& r : variants) recent.synthesize(r);
  EXPECT_EQ(synth.calls, 7);
  for (const PhraseRequest& r : variants) recent.synthesize(r);
  EXPECT_EQ(synth.calls, 7);
  // Words holding what a key might separate fields with do not collide either.
  recent.synthesize(words({"w1:x"}));
  recent.synthesize(words({"w1", "x"}));
  EXPECT_EQ(synth.calls, 9);
}

TEST(RecentPhrases, TheLeastRecentlyUsedGoFirstPastTheCount) {
  Counting synth;
  RecentPhrases recent(synth, {.phrases = 2, .bytes = 1 << 20});
  recent.synthesize(words({"one"}));
  recent.synthesize(words({"two"}));
  recent.synthesize(words({"one"}));    // used: "two" is now the oldest
  recent.synthesize(words({"three"}));  // "two" dropped
  EXPECT_EQ(recent.counts().phrases, 2u);
  const int before = synth.calls;
  recent.synthesize(words({"one"}));
  EXPECT_EQ(synth.calls, before);
  recent.synthesize(words({"two"}));
  EXPECT_EQ(synth.calls, before + 1);
}

TEST(RecentPhrases, TheAudioKeptStaysWithinItsBytes) {
  Counting synth(1000);  // 2,000 bytes a phrase
  RecentPhrases recent(synth, {.phrases = 100, .bytes = 5000});
  for (const char* w : {"a", "b", "c", "d", "e"}) recent.synthesize(words({w}));
  EXPECT_EQ(recent.counts().phrases, 2u);
  EXPECT_LE(recent.counts().bytes, 5000u);
  // A phrase larger than everything kept is given, not kept.
  RecentPhrases small(synth, {.phrases = 100, .bytes = 1000});
  EXPECT_EQ(small.synthesize(words({"big"})).samples.size(), 1000u);
  EXPECT_EQ(small.counts().phrases, 0u);
}

TEST(RecentPhrases, AFailedSynthesisIsNotKept) {
  Counting synth;
  RecentPhrases recent(synth, {});
  EXPECT_THROW(recent.synthesize(words({"fail"})), std::runtime_error);
  EXPECT_THROW(recent.synthesize(words({"fail"})), std::runtime_error);
  EXPECT_EQ(synth.calls, 2);
  EXPECT_EQ(recent.counts().phrases, 0u);
}

TEST(RecentPhrases, ManyThreadsAtOnceGetTheirOwnPhrases) {
  Counting synth;
  RecentPhrases recent(synth, {.phrases = 8, .bytes = 1 << 20});
  std::vector<std::thread> threads;
  std::atomic<int> wrong{0};
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < 500; ++k) {
        const std::string w = std::to_string((k * 7 + t) % 12);
        const Phrase p = recent.synthesize(words({w.c_str()}));
        if (p.samples.size() != 100) ++wrong;
      }
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(wrong, 0);
  EXPECT_LE(recent.counts().phrases, 8u);
  EXPECT_EQ(recent.counts().hits + recent.counts().misses, 2000u);
}

}  // namespace
}  // namespace coverbal::speech
