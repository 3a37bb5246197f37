#include "speech/phonology.h"

#include <algorithm>

namespace coverbal::speech {
namespace {

bool stress_mark(char c) { return c == '\'' || c == ',' || c == '%' || c == '='; }

// How far ahead a phoneme is looked for when the transcription and the events disagree.
constexpr std::size_t kResyncWindow = 12;

}  // namespace

int align_stress(std::string_view t, std::span<Phoneme> phonemes) {
  std::size_t at = 0;
  int missed = 0;
  for (Phoneme& p : phonemes) {
    // Stress written since the last phoneme; a word boundary clears it.
    Stress pending = Stress::kUnstressed;
    auto skip_marks = [&] {
      while (at < t.size() && (stress_mark(t[at]) || t[at] == ' ' || t[at] == '\n')) {
        if (t[at] == '\'')
          pending = Stress::kPrimary;
        else if (t[at] == ',')
          pending = Stress::kSecondary;
        else if (t[at] == ' ' || t[at] == '\n')
          pending = Stress::kUnstressed;
        ++at;
      }
    };
    skip_marks();
    if (p.symbol.empty()) continue;
    if (t.substr(at).starts_with(p.symbol)) {
      at += p.symbol.size();
    } else if (p.pause) {
      continue;  // pauses espeak-ng adds at clause ends are not always transcribed
    } else {
      // Resynchronise: look a little further on (the transcription may hold a pause the events lack).
      const std::size_t found = t.substr(at, kResyncWindow + p.symbol.size()).find(p.symbol);
      if (found == std::string_view::npos) {
        if (p.syllabic) ++missed;
        continue;
      }
      pending = Stress::kUnstressed;
      for (std::size_t k = at; k < at + found; ++k) {
        if (t[k] == '\'')
          pending = Stress::kPrimary;
        else if (t[k] == ',')
          pending = Stress::kSecondary;
        else if (t[k] == ' ')
          pending = Stress::kUnstressed;
      }
      at += found + p.symbol.size();
    }
    if (p.syllabic) p.stress = pending;
  }
  return missed;
}

std::vector<Syllable> syllabify(std::span<const Phoneme> phonemes) {
  std::vector<Syllable> out;
  const int n = static_cast<int>(phonemes.size());
  int i = 0;
  while (i < n) {
    if (phonemes[i].word < 0) {
      ++i;
      continue;
    }
    // The run of phonemes of one word.
    const int word = phonemes[i].word;
    int last = i;
    while (last + 1 < n && phonemes[last + 1].word == word) ++last;
    std::vector<int> vowels;
    for (int k = i; k <= last; ++k) {
      if (phonemes[k].syllabic) vowels.push_back(k);
    }
    for (std::size_t v = 0; v < vowels.size(); ++v) {
      int first = v == 0 ? i : std::max(vowels[v - 1] + 1, vowels[v] - 1);
      int end = v + 1 == vowels.size() ? last : std::max(vowels[v], vowels[v + 1] - 2);
      out.push_back(
          Syllable{phonemes[first].start, phonemes[end].end, phonemes[vowels[v]].stress, word, vowels[v]});
    }
    i = last + 1;
  }
  return out;
}

void find_accents(Phrase& phrase, std::optional<int> focus) {
  phrase.accents.clear();
  phrase.nucleus = -1;
  const auto& syl = phrase.syllables;
  for (int s = 0; s < static_cast<int>(syl.size()); ++s) {
    if (syl[s].stress == Stress::kPrimary) phrase.accents.push_back(Accent{s, false});
  }
  int nucleus = -1;
  if (focus) {
    for (int s = 0; s < static_cast<int>(syl.size()); ++s) {
      if (syl[s].word == *focus && (nucleus < 0 || syl[s].stress > syl[nucleus].stress)) nucleus = s;
    }
  }
  if (nucleus < 0 && !phrase.accents.empty()) nucleus = phrase.accents.back().syllable;
  if (nucleus < 0) {
    // No primary stress at all: the last of the strongest syllables.
    for (int s = 0; s < static_cast<int>(syl.size()); ++s) {
      if (nucleus < 0 || syl[s].stress >= syl[nucleus].stress) nucleus = s;
    }
  }
  if (nucleus < 0) return;
  auto it = std::find_if(phrase.accents.begin(), phrase.accents.end(),
                         [&](const Accent& a) { return a.syllable == nucleus; });
  if (it == phrase.accents.end()) {
    it = phrase.accents.insert(std::upper_bound(phrase.accents.begin(), phrase.accents.end(), nucleus,
                                                [](int s, const Accent& a) { return s < a.syllable; }),
                               Accent{nucleus, false});
  }
  it->nucleus = true;
  phrase.nucleus = syl[nucleus].start;
}

}  // namespace coverbal::speech
