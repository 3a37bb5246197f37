// A phrase held to timed marks (speech/hold.h): silence before a mark so that it falls at its time, the
// rest of the phrase moved by exactly as much, sample-exact, on real synthesis.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "speech/hold.h"
#include "speech/synthesizer.h"

namespace coverbal::speech {
namespace {

PhraseRequest hello_world() {
  PhraseRequest r;
  r.tokens = {Token::word("Hello"), Token::mark("s1"), Token::word("world."), Token::mark("end")};
  return r;
}

// The phonemes tile the phrase: each ends where the next one's closure begins, the last at the end of the
// audio or before it.
void expect_tiled(const Phrase& p) {
  for (std::size_t k = 0; k + 1 < p.phonemes.size(); ++k)
    EXPECT_EQ(p.phonemes[k].end, p.phonemes[k + 1].closure) << k;
  ASSERT_FALSE(p.phonemes.empty());
  EXPECT_LE(p.phonemes.back().end, static_cast<std::int64_t>(p.samples.size()));
}

TEST(HoldMarks, AMarkTimedLaterPausesAfterTheWordBeforeItAndTheRestMovesWithIt) {
  const PhraseRequest request = hello_world();
  const Phrase natural = synthesize(request);
  Phrase held = natural;
  const double s1 = natural.seconds(*natural.mark("s1")) + 0.2;
  const double end = natural.duration() + 0.2 + 0.3;
  const std::vector<MarkTime> marks = {{"s1", s1}, {"end", end}};
  hold_marks(held, request.tokens, marks);
  const int sr = natural.sample_rate;
  // Each mark exactly at its time; the phrase as long as its end asks.
  EXPECT_EQ(*held.mark("s1"), std::llround(s1 * sr));
  EXPECT_EQ(*held.mark("end"), std::llround(end * sr));
  EXPECT_EQ(static_cast<std::int64_t>(held.samples.size()), std::llround(end * sr));
  // "Hello" is where the voice said it, "world." as much later as the pause before s1.
  const std::int64_t pause = std::llround(s1 * sr) - std::max(natural.words[0].end, *natural.mark("s1"));
  EXPECT_EQ(held.words[0].start, natural.words[0].start);
  EXPECT_EQ(held.words[0].end, natural.words[0].end);
  EXPECT_EQ(held.words[1].start, natural.words[1].start + pause);
  EXPECT_EQ(held.words[1].end, natural.words[1].end + pause);
  EXPECT_GT(held.words[1].start, *held.mark("s1") - 1);
  // The pause is silent, and the words' audio is the voice's, moved.
  const std::int64_t from = std::max(natural.words[0].end, *natural.mark("s1"));
  for (std::int64_t k = from; k < from + pause; ++k) ASSERT_EQ(held.samples[static_cast<std::size_t>(k)], 0);
  for (std::int64_t k = natural.words[1].start; k < natural.words[1].end; ++k) {
    ASSERT_EQ(held.samples[static_cast<std::size_t>(k + pause)], natural.samples[static_cast<std::size_t>(k)]);
  }
  // Syllables, the nucleus and the end of the voice's events moved too; pause phonemes hold the silence.
  ASSERT_EQ(held.syllables.size(), natural.syllables.size());
  EXPECT_EQ(held.syllables.back().start, natural.syllables.back().start + pause);
  EXPECT_EQ(held.nucleus, natural.nucleus + pause);
  EXPECT_GT(held.last_event, natural.last_event + pause);
  for (const Syllable& s : held.syllables) EXPECT_FALSE(held.phonemes[s.nucleus_phoneme].pause);
  expect_tiled(held);
}

TEST(HoldMarks, AMarkTheVoiceSaysLateEnoughStaysWhereItIs) {
  const PhraseRequest request = hello_world();
  const Phrase natural = synthesize(request);
  Phrase held = natural;
  const std::vector<MarkTime> marks = {{"s1", natural.seconds(*natural.mark("s1")) - 0.05},
                                       {"nope", 3.0}};
  hold_marks(held, request.tokens, marks);
  EXPECT_EQ(held.samples, natural.samples);
  EXPECT_EQ(*held.mark("s1"), *natural.mark("s1"));
}

TEST(HoldMarks, SilenceInsideAPauseGrowsItInsteadOfAddingOne) {
  Phrase p = synthesize(hello_world());
  const auto pause = std::find_if(p.phonemes.begin(), p.phonemes.end(), [](const Phoneme& ph) { return ph.pause; });
  ASSERT_NE(pause, p.phonemes.end());
  const std::size_t count = p.phonemes.size();
  const std::int64_t end = pause->end;
  insert_silence(p, pause->closure, 100);
  EXPECT_EQ(p.phonemes.size(), count);
  EXPECT_EQ(p.phonemes[static_cast<std::size_t>(pause - p.phonemes.begin())].end, end + 100);
  expect_tiled(p);
}

}  // namespace
}  // namespace coverbal::speech
