#include "speech/closures.h"

#include <algorithm>
#include <cmath>

namespace coverbal::speech {

void find_closures(const std::vector<std::int16_t>& samples, int sample_rate, const std::vector<bool>& stops,
                   std::vector<Phoneme>& phonemes) {
  const std::int64_t window = std::max(1, sample_rate / 400);
  const auto windows = static_cast<std::int64_t>(samples.size()) / window;
  if (windows < 2) return;
  std::vector<float> rms(windows);
  for (std::int64_t w = 0; w < windows; ++w) {
    double e = 0.0;
    for (std::int64_t k = w * window; k < (w + 1) * window; ++k) e += double(samples[k]) * samples[k];
    rms[w] = static_cast<float>(std::sqrt(e / window));
  }
  std::vector<float> sorted = rms;
  std::nth_element(sorted.begin(), sorted.begin() + windows * 95 / 100, sorted.end());
  const float quiet = 0.12f * sorted[windows * 95 / 100];
  const std::int64_t longest = sample_rate / 10;
  for (std::size_t i = 1; i < phonemes.size(); ++i) {
    Phoneme& p = phonemes[i];
    if (!stops[i] || p.closure < p.start) continue;  // not a stop, or its closure is known
    const std::int64_t floor = std::max(phonemes[i - 1].start + window, p.start - longest);
    std::int64_t w = p.start / window - 1;
    while (w >= 0 && w * window >= floor && rms[w] < quiet) --w;
    // Within the window of the release the candidate can precede the phoneme before: never before its start.
    p.closure = std::max(phonemes[i - 1].start, std::min(p.start, (w + 1) * window));
  }
}

}  // namespace coverbal::speech
