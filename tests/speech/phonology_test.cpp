// Stress alignment, syllables and accents on hand-made phoneme sequences.
#include "speech/phonology.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../support/json_mutations.h"
#include "common/embedded_data.h"
#include "speech/inventory.h"

namespace coverbal::speech {
namespace {

// Phonemes of 100 samples each; `word` per phoneme, vowels marked syllabic.
std::vector<Phoneme> phonemes(std::initializer_list<std::pair<const char*, int>> list) {
  std::vector<Phoneme> out;
  std::int64_t t = 0;
  for (auto [s, w] : list) {
    Phoneme p;
    p.symbol = s;
    p.start = p.closure = t;
    p.end = t += 100;
    p.word = w;
    p.pause = s[0] == '_';
    const std::string v = s;
    p.syllabic = v == "@" || v == "0" || v == "i" || v == "aU" || v == "eI" || v == "A@";
    out.push_back(p);
  }
  return out;
}

// "photography now": f@t'0gr@fi n'aU, 100 samples a phoneme.
std::vector<Phoneme> photography_now() {
  return phonemes({{"f", 0},
                   {"@", 0},
                   {"t", 0},
                   {"0", 0},
                   {"g", 0},
                   {"r", 0},
                   {"@", 0},
                   {"f", 0},
                   {"i", 0},
                   {"_:", -1},
                   {"n", 1},
                   {"aU", 1}});
}

TEST(AlignStress, TakesTheMarkBeforeEachVowel) {
  auto ph = photography_now();
  EXPECT_EQ(align_stress("f@t'0gr@fi_: n'aU ", ph), 0);
  EXPECT_EQ(ph[1].stress, Stress::kUnstressed);
  EXPECT_EQ(ph[3].stress, Stress::kPrimary);
  EXPECT_EQ(ph[6].stress, Stress::kUnstressed);
  EXPECT_EQ(ph[11].stress, Stress::kPrimary);
}

TEST(AlignStress, SecondaryStressAndResync) {
  // A pause the events lack, and one the transcription lacks.
  auto ph = phonemes({{"m", 0}, {"eI", 0}, {"k", 0}, {"_", -1}, {"b", 1}, {"A@", 1}});
  EXPECT_EQ(align_stress("m,eIk _: b'A@", ph), 0);
  EXPECT_EQ(ph[1].stress, Stress::kSecondary);
  EXPECT_EQ(ph[5].stress, Stress::kPrimary);
  // A vowel missing from the transcription is counted.
  auto bad = phonemes({{"b", 0}, {"A@", 0}});
  EXPECT_EQ(align_stress("xyz", bad), 1);
}

TEST(Syllabify, OneSyllablePerVowelSplittingConsonants) {
  // "photography": f @ | t 0 g | r @ | f i
  auto ph = photography_now();
  ph[3].stress = Stress::kPrimary;
  const auto s = syllabify(ph);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s[0].start, 0);
  EXPECT_EQ(s[0].end, 200);
  EXPECT_EQ(s[1].start, 200);
  EXPECT_EQ(s[1].end, 500);
  EXPECT_EQ(s[1].stress, Stress::kPrimary);
  EXPECT_EQ(s[2].start, 500);
  EXPECT_EQ(s[2].end, 700);
  EXPECT_EQ(s[3].end, 900);
  EXPECT_EQ(s[4].word, 1);
  EXPECT_EQ(s[4].start, 1000);
  EXPECT_EQ(s[4].nucleus_phoneme, 11);
}

TEST(FindAccents, BroadFocusTakesTheLastAccentNarrowTheFocusWord) {
  Phrase p;
  p.phonemes = phonemes({{"m", 0}, {"eI", 0}, {"i", 1}, {"b", 2}, {"A@", 2}});
  p.phonemes[1].stress = Stress::kPrimary;
  p.phonemes[4].stress = Stress::kPrimary;
  p.syllables = syllabify(p.phonemes);
  find_accents(p, std::nullopt);
  ASSERT_EQ(p.accents.size(), 2u);
  EXPECT_FALSE(p.accents[0].nucleus);
  EXPECT_TRUE(p.accents[1].nucleus);
  EXPECT_EQ(p.nucleus, 300);
  // Focus on the unstressed word 1: it becomes the nucleus accent, in order.
  find_accents(p, 1);
  ASSERT_EQ(p.accents.size(), 3u);
  EXPECT_EQ(p.accents[1].syllable, 1);
  EXPECT_TRUE(p.accents[1].nucleus);
  EXPECT_EQ(p.nucleus, 200);
  // No syllables at all: no nucleus.
  Phrase none;
  find_accents(none, std::nullopt);
  EXPECT_EQ(none.nucleus, -1);
  EXPECT_TRUE(none.accents.empty());
}

// data/speech/voices.json and phonemes.json load; unknown keys at every level of them are errors (a
// language's phoneme table is a map), wrong types and numbers out of range are refused with their path.
TEST(Inventory, EveryMistakeInTheFilesIsNamed) {
  const std::string voices(data::file("speech/voices.json")), phonemes(data::file("speech/phonemes.json"));
  const Inventory inv = Inventory::from_json(voices, phonemes);
  ASSERT_EQ(inv.languages.size(), 2u);
  EXPECT_EQ(inv.languages[1].code, "de");
  EXPECT_EQ(inv.languages[0].classify("@"), PhonemeClass::kVowel);
  EXPECT_EQ(inv.max_phrase_words, 400);
  coverbal::testing::expect_every_mistake_refused(
      voices, "speech/voices.json", {},
      [&](const std::string& text) { Inventory::from_json(text, phonemes); });
  coverbal::testing::expect_every_mistake_refused(
      phonemes, "speech/phonemes.json", {"languages.*"},
      [&](const std::string& text) { Inventory::from_json(voices, text); });
}

}  // namespace
}  // namespace coverbal::speech
