// Stop closures found in the audio, without espeak-ng.
#include "speech/closures.h"

#include <gtest/gtest.h>

namespace coverbal::speech {
namespace {

Phoneme phoneme(std::int64_t start) {
  Phoneme p;
  p.symbol = "x";
  p.start = start;
  p.end = start;
  p.closure = start;
  return p;
}

TEST(Closures, NeverPrecedeThePhonemeBefore) {
  // 8 kHz: windows of 20 samples. A stop released at 110, 5 samples after the phoneme before starts (at
  // 105): the release's window starts at 100, before that phoneme, which must not get a negative length.
  const std::vector<std::int16_t> samples(1000, 1000);
  std::vector<Phoneme> phonemes = {phoneme(0), phoneme(105), phoneme(110)};
  find_closures(samples, 8000, {false, false, true}, phonemes);
  EXPECT_GE(phonemes[2].closure, phonemes[1].start);
  EXPECT_LE(phonemes[2].closure, phonemes[2].start);
}

TEST(Closures, SilenceBeforeAReleaseIsTheClosure) {
  // Loud, then 300 silent samples before the release at 600: the closure starts where the silence does.
  std::vector<std::int16_t> samples(1000, 1000);
  for (int k = 300; k < 600; ++k) samples[k] = 0;
  std::vector<Phoneme> phonemes = {phoneme(0), phoneme(200), phoneme(600)};
  find_closures(samples, 8000, {false, false, true}, phonemes);
  EXPECT_EQ(phonemes[2].closure, 300);
  // A closure already known is kept.
  phonemes[2].closure = 550;
  find_closures(samples, 8000, {false, false, true}, phonemes);
  EXPECT_EQ(phonemes[2].closure, 550);
}

}  // namespace
}  // namespace coverbal::speech
