// Stop closures found in the audio, for the espeak-ng backend (separate from it so that it can be tested
// without a voice).
#pragma once

#include <cstdint>
#include <vector>

#include "speech/phrase.h"

namespace coverbal::speech {

// Inside a word espeak-ng reports a stop at its release too, and its closure (silence, then the burst) is
// counted in the phoneme before. Found from the audio: going back from the release while 2.5 ms windows
// stay below 12% of the phrase's loud level (its 95th-percentile window), at most 100 ms. Sets the closure
// of each phoneme i > 0 with stops[i] whose closure is not known yet (closure == start), always within
// [phonemes[i - 1].start, phonemes[i].start]: the phoneme before keeps a non-negative length.
void find_closures(const std::vector<std::int16_t>& samples, int sample_rate, const std::vector<bool>& stops,
                   std::vector<Phoneme>& phonemes);

}  // namespace coverbal::speech
