#include "speech/hold.h"

#include <algorithm>
#include <cmath>

namespace coverbal::speech {

void insert_silence(Phrase& p, std::int64_t at, std::int64_t n) {
  const auto size = static_cast<std::int64_t>(p.samples.size());
  at = std::clamp<std::int64_t>(at, 0, size);
  if (n <= 0) return;
  const auto later = [&](std::int64_t& t) {
    if (t >= at) t += n;
  };
  const auto ends_later = [&](std::int64_t& t) {
    if (t > at) t += n;
  };
  p.samples.insert(p.samples.begin() + at, static_cast<std::size_t>(n), std::int16_t{0});
  // A pause that begins at `at`, or a phoneme `at` falls inside, holds the silence; else a pause is added.
  bool held = false;
  for (Phoneme& ph : p.phonemes) {
    if (ph.closure >= at && !(ph.pause && ph.closure == at && !held)) {
      ph.start += n;
      ph.closure += n;
      ph.end += n;
    } else if (ph.end > at || (ph.pause && ph.closure == at)) {
      ph.end += n;
      held = true;
    }
  }
  if (!held) {
    Phoneme silence;
    silence.symbol = "_";
    silence.start = at;
    silence.end = at + n;
    silence.closure = at;
    silence.pause = true;
    const auto where = std::find_if(p.phonemes.begin(), p.phonemes.end(),
                                    [&](const Phoneme& ph) { return ph.closure >= at + n; });
    const auto index = static_cast<int>(where - p.phonemes.begin());
    p.phonemes.insert(where, silence);
    // The syllables' vowels after it move one place on.
    for (Syllable& s : p.syllables) {
      if (s.nucleus_phoneme >= index) ++s.nucleus_phoneme;
    }
  }
  for (Word& w : p.words) {
    later(w.start);
    ends_later(w.end);
  }
  for (Syllable& s : p.syllables) {
    later(s.start);
    ends_later(s.end);
  }
  for (Mark& m : p.marks) later(m.sample);
  if (p.nucleus >= 0) later(p.nucleus);
  later(p.last_event);
}

void hold_marks(Phrase& p, std::span<const Token> tokens, std::span<const MarkTime> marks) {
  if (p.sample_rate <= 0) return;
  // Less than a millisecond late is on time.
  const std::int64_t tolerance = p.sample_rate / 1000;
  const auto words = static_cast<int>(p.words.size());
  for (const MarkTime& target : marks) {
    const auto mark =
        std::find_if(p.marks.begin(), p.marks.end(), [&](const Mark& m) { return m.id == target.id; });
    if (mark == p.marks.end()) continue;
    int before = 0;  // words before the mark
    for (const Token& t : tokens) {
      if (!t.is_word() && t.text == target.id) break;
      if (t.is_word()) ++before;
    }
    // Where the mark is, but not inside the word before it (whose last phoneme may hold the mark): after
    // that word; after the last word, at the phrase's end.
    const auto size = static_cast<std::int64_t>(p.samples.size());
    const std::int64_t at = before == 0      ? mark->sample
                            : before >= words ? size
                                              : std::max(mark->sample, p.words[before - 1].end);
    const auto want = static_cast<std::int64_t>(std::llround(target.at * p.sample_rate));
    if (want - std::max(at, mark->sample) <= tolerance) continue;
    insert_silence(p, at, want - at);
    mark->sample = want;
  }
}

}  // namespace coverbal::speech
