// The espeak-ng backend end to end: real synthesis, real events.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include "speech/inventory.h"
#include "speech/split.h"
#include "speech/synthesizer.h"
#include "speech/text.h"

namespace coverbal::speech {
namespace {

using ::testing::HasSubstr;

PhraseRequest request(std::initializer_list<const char*> tokens, std::string voice = "en") {
  PhraseRequest r;
  r.voice = std::move(voice);
  for (const char* t : tokens) {
    r.tokens.push_back(t[0] == '@' ? Token::mark(t + 1) : Token::word(t));
  }
  return r;
}

// Figure 2, chunk 1: "And now take the bar <t1>" (a chunk follows).
PhraseRequest figure2_chunk1() {
  auto r = request({"And", "now", "take", "the", "bar", "@t1"});
  r.continues = true;
  return r;
}

// Figure 2, chunk 2: "and make it <t2> this big. <t3>", narrow focus on "this".
PhraseRequest figure2_chunk2() {
  auto r = request({"and", "make", "it", "@t2", "this", "big.", "@t3"});
  r.focus = 3;
  return r;
}

void expect_well_formed(const Phrase& p) {
  ASSERT_GT(p.sample_rate, 0);
  ASSERT_FALSE(p.phonemes.empty());
  // The audio is exactly as long as espeak-ng's last event says.
  EXPECT_EQ(static_cast<std::int64_t>(p.samples.size()), p.last_event);
  EXPECT_EQ(p.phonemes.back().end, static_cast<std::int64_t>(p.samples.size()));
  EXPECT_EQ(p.phonemes.front().closure, 0);
  for (std::size_t i = 0; i < p.phonemes.size(); ++i) {
    const Phoneme& ph = p.phonemes[i];
    EXPECT_LE(ph.closure, ph.start);
    EXPECT_LE(ph.start, ph.end);
    if (i + 1 < p.phonemes.size()) {
      EXPECT_EQ(ph.end, p.phonemes[i + 1].closure);
    }
  }
  for (std::size_t i = 0; i < p.words.size(); ++i) {
    if (has_letters(p.words[i].text)) {
      EXPECT_LT(p.words[i].start, p.words[i].end) << p.words[i].text;
    }
    if (i + 1 < p.words.size()) {
      EXPECT_LE(p.words[i].end, p.words[i + 1].start) << p.words[i].text;
    }
  }
  for (const Syllable& s : p.syllables) {
    EXPECT_LT(s.start, s.end);
    EXPECT_LE(p.words[s.word].start, s.start);
    EXPECT_LE(s.end, p.words[s.word].end);
  }
  EXPECT_EQ(p.estimated_marks, 0) << "espeak-ng dropped a mark";
}

TEST(Synthesize, Figure2MarksFallOnTheirWordBoundaries) {
  const Phrase c1 = synthesize(figure2_chunk1());
  expect_well_formed(c1);
  ASSERT_EQ(c1.words.size(), 5u);
  const auto t1 = c1.mark("t1");
  ASSERT_TRUE(t1);
  // t1 after "bar", before the audio ends, and within 20 ms of the word's end.
  EXPECT_GE(*t1, c1.words[4].end);
  EXPECT_LE(*t1, c1.words[4].end + c1.sample_rate / 50);
  EXPECT_LE(*t1, static_cast<std::int64_t>(c1.samples.size()));

  const Phrase c2 = synthesize(figure2_chunk2());
  expect_well_formed(c2);
  ASSERT_EQ(c2.words.size(), 5u);
  const auto t2 = c2.mark("t2"), t3 = c2.mark("t3");
  ASSERT_TRUE(t2 && t3);
  EXPECT_GE(*t2, c2.words[2].end);    // after "it"
  EXPECT_LE(*t2, c2.words[3].start);  // before "this"
  EXPECT_GE(*t3, c2.words[4].end);    // after "big."
  EXPECT_LE(*t3, c2.words[4].end + c2.sample_rate / 50);
  EXPECT_EQ(c2.marks[0].id, "t2");
  EXPECT_EQ(c2.marks[1].id, "t3");
}

TEST(Synthesize, NucleusLiesInTheFocusWord) {
  for (const char* voice : {"en", "de"}) {
    auto r = std::string(voice) == "en" ? request({"and", "make", "it", "this", "big."})
                                        : request({"und", "mach", "es", "so", "groß."}, "de");
    for (int focus = 0; focus < 5; ++focus) {
      r.focus = focus;
      const Phrase p = synthesize(r);
      expect_well_formed(p);
      const Word& w = p.words[focus];
      EXPECT_GE(p.nucleus, w.start) << voice << " focus " << w.text;
      EXPECT_LT(p.nucleus, w.end) << voice << " focus " << w.text;
      const Accent* a = p.nucleus_accent();
      ASSERT_NE(a, nullptr);
      EXPECT_EQ(p.syllables[a->syllable].word, focus);
      EXPECT_EQ(p.syllables[a->syllable].start, p.nucleus);
    }
  }
}

TEST(Synthesize, EmphasisGivesTheFocusWordPrimaryStress) {
  // Unfocused, espeak-ng leaves "this" unstressed; under emphasis it carries the primary accent.
  auto r = request({"make", "it", "this", "big."});
  const Phrase broad = synthesize(r);
  r.focus = 2;
  const Phrase narrow = synthesize(r);
  auto stress_of = [](const Phrase& p, int word) {
    Stress s = Stress::kUnstressed;
    for (const Syllable& y : p.syllables) {
      if (y.word == word) s = std::max(s, y.stress);
    }
    return s;
  };
  EXPECT_EQ(stress_of(broad, 2), Stress::kUnstressed);
  EXPECT_EQ(stress_of(narrow, 2), Stress::kPrimary);
  // Broad focus: the nucleus is the last accent ("big").
  EXPECT_EQ(broad.syllables[broad.nucleus_accent()->syllable].word, 3);
}

TEST(Synthesize, WordsAndPhonemesAreStrictlyOrdered) {
  auto r = request({"The", "quick", "brown", "fox", "jumps", "over", "the", "lazy", "dog.", "Pack", "my",
                    "box", "with", "five", "dozen", "liquor", "jugs!"});
  const Phrase p = synthesize(r);
  expect_well_formed(p);
  ASSERT_EQ(p.words.size(), 17u);
  for (std::size_t i = 1; i < p.phonemes.size(); ++i) EXPECT_LE(p.phonemes[i - 1].start, p.phonemes[i].start);
  // Every word has a vowel, so a syllable; the phonemes of a word lie inside it.
  for (std::size_t w = 0; w < p.words.size(); ++w) {
    int syllables = 0;
    for (const Syllable& s : p.syllables) syllables += s.word == static_cast<int>(w);
    EXPECT_GE(syllables, 1) << p.words[w].text;
  }
  for (const Phoneme& ph : p.phonemes) {
    if (ph.word < 0) continue;
    EXPECT_GE(ph.start, p.words[ph.word].start);
    EXPECT_LE(ph.end, p.words[ph.word].end);
  }
}

TEST(Synthesize, WordsEspeakSpeaksAsOneShareTheirPhonemes) {
  // espeak-ng's dictionary speaks "this one" as one word (D'Isw,0n); each keeps its own phonemes.
  const Phrase p = synthesize(request({"and", "this", "one", "small."}));
  expect_well_formed(p);
  std::vector<std::string> one;
  for (const Phoneme& ph : p.phonemes) {
    if (ph.word == 2) one.push_back(ph.symbol);
  }
  EXPECT_THAT(one, ::testing::ElementsAre("w", "0", "n"));
}

TEST(Synthesize, WordStartsAtItsFirstPhonemeNotTheEarlyWordEvent) {
  // "take" opens with a stop: espeak-ng's WORD event comes at the closure, ~50 ms before the release.
  const Phrase p = synthesize(figure2_chunk1());
  const Word& take = p.words[2];
  const auto first =
      std::find_if(p.phonemes.begin(), p.phonemes.end(), [](const Phoneme& ph) { return ph.word == 2; });
  ASSERT_NE(first, p.phonemes.end());
  EXPECT_EQ(first->symbol, "t");
  EXPECT_EQ(take.start, first->start);
  EXPECT_LT(first->closure, first->start);
  EXPECT_EQ(p.words[1].end, first->closure);
  // The closure is silence: no sample louder than 1% of full scale.
  for (std::int64_t s = first->closure + 64; s < first->start - 64; ++s)
    EXPECT_LT(std::abs(p.samples[s]), 328) << s;
}

TEST(Synthesize, StopsInsideWordsHaveTheirClosure) {
  // The medial p of "papa": espeak-ng reports its release; the silent closure before it is found in the
  // audio.
  const Phrase p = synthesize(request({"papa"}));
  expect_well_formed(p);
  ASSERT_GE(p.phonemes.size(), 4u);
  const Phoneme& medial = p.phonemes[2];
  ASSERT_EQ(medial.symbol, "p");
  EXPECT_LT(medial.closure, medial.start - p.sample_rate / 50);  // at least 20 ms of closure
  int peak = 0;
  for (auto s : p.samples) peak = std::max(peak, std::abs(int(s)));
  for (std::int64_t s = medial.closure; s < medial.closure + p.sample_rate / 100; ++s) {
    EXPECT_LT(std::abs(int(p.samples[s])), peak / 4) << s;
  }
}

TEST(Synthesize, MarkAfterSentenceEndFollowedByMoreTextSurvives) {
  // espeak-ng 1.51 drops <mark/> written after "big." when more text follows; the builder avoids it.
  const Phrase p = synthesize(request({"this", "big.", "@t3", "Really", "now."}));
  expect_well_formed(p);
  const auto t3 = p.mark("t3");
  ASSERT_TRUE(t3);
  EXPECT_GE(*t3, p.words[1].end);
  EXPECT_LE(*t3, p.words[2].start);
}

TEST(Synthesize, MarksAtEveryPlaceKeepTheirOrderAndIds) {
  const Phrase p =
      synthesize(request({"@a", "@b", "one,", "@c", "two", "@d", "three!", "@e", "four.", "@f-1.x"}));
  expect_well_formed(p);
  ASSERT_EQ(p.marks.size(), 6u);
  const char* ids[] = {"a", "b", "c", "d", "e", "f-1.x"};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(p.marks[i].id, ids[i]);
  for (int i = 1; i < 6; ++i) EXPECT_LE(p.marks[i - 1].sample, p.marks[i].sample);
  EXPECT_LE(*p.mark("b"), p.words[0].start);
  EXPECT_GE(*p.mark("c"), p.words[0].end);
  EXPECT_LE(*p.mark("c"), p.words[1].start);
  EXPECT_GE(*p.mark("e"), p.words[2].end);
  EXPECT_LE(*p.mark("e"), p.words[3].start);
  EXPECT_GE(*p.mark("f-1.x"), p.words[3].end);
}

TEST(Synthesize, GermanUmlautsAndEszettIntact) {
  auto r = request(
      {"Über", "die", "Straße", "fährt", "ein", "großes", "Fahrzeug,", "@m", "schön", "und", "müde."}, "de");
  const Phrase p = synthesize(r);
  expect_well_formed(p);
  ASSERT_EQ(p.words.size(), 10u);
  EXPECT_EQ(p.words[0].text, "Über");
  EXPECT_EQ(p.words[2].text, "Straße");
  // The phonemes of each word, joined: umlauts as rounded front vowels, ß as s (not spelled out).
  auto phonemes_of = [&](int w) {
    std::vector<std::string> out;
    for (const Phoneme& ph : p.phonemes) {
      if (ph.word == w) out.push_back(ph.symbol);
    }
    return out;
  };
  using ::testing::Contains;
  EXPECT_THAT(phonemes_of(0), Contains("y:"));                                         // Ü
  EXPECT_THAT(phonemes_of(2), ::testing::ElementsAre("S", "t", "r", "A:", "s", "@"));  // Straße
  EXPECT_THAT(phonemes_of(3), Contains("E:"));                                         // ä
  EXPECT_THAT(phonemes_of(5), Contains("s"));                                          // groß
  EXPECT_THAT(phonemes_of(7), Contains("Y:"));                                         // ö
  EXPECT_THAT(phonemes_of(9), Contains("y:"));                                         // ü
  // Positions past multi-byte characters still find their words: "Fahrzeug," is the seventh.
  EXPECT_EQ(phonemes_of(6).front(), "f");
  EXPECT_GE(*p.mark("m"), p.words[6].end);
}

// Fundamental frequency (Hz) of a window by autocorrelation, 70..400 Hz; 0 when unvoiced.
double f0(const Phrase& p, std::int64_t from, std::int64_t to) {
  const int lo = p.sample_rate / 400, hi = p.sample_rate / 70;
  double best = 0, energy = 0;
  int lag = 0;
  for (std::int64_t s = from; s < to; ++s) energy += double(p.samples[s]) * p.samples[s];
  for (int l = lo; l <= hi; ++l) {
    double r = 0;
    for (std::int64_t s = from; s + l < to; ++s) r += double(p.samples[s]) * p.samples[s + l];
    if (r > best) best = r, lag = l;
  }
  return best > 0.3 * energy && lag > 0 ? double(p.sample_rate) / lag : 0.0;
}

TEST(Synthesize, ContinuingPhraseKeepsItsPitchAtTheBorder) {
  // The last vowel of a phrase another chunk follows ends higher than the same phrase's final fall.
  auto r = request({"and", "now", "take", "the", "bar"});
  const Phrase final_fall = synthesize(r);
  r.continues = true;
  const Phrase level = synthesize(r);
  auto end_pitch = [](const Phrase& p) {
    const Syllable& last = p.syllables.back();
    const std::int64_t window = p.sample_rate / 25;  // 40 ms, before the end of the vowel
    const Phoneme& v = p.phonemes[last.nucleus_phoneme];
    return f0(p, v.end - window - p.sample_rate / 100, v.end - p.sample_rate / 100);
  };
  const double fall = end_pitch(final_fall), kept = end_pitch(level);
  ASSERT_GT(fall, 0);
  ASSERT_GT(kept, 0);
  EXPECT_GT(kept, 1.1 * fall) << "final " << fall << " Hz, continuing " << kept << " Hz";
}

TEST(Synthesize, RateChangesTheDuration) {
  auto r = request({"The", "quick", "brown", "fox", "jumps", "over", "the", "lazy", "dog"});
  r.rate = 120;
  const Phrase slow = synthesize(r);
  r.rate = 300;
  const Phrase fast = synthesize(r);
  const double slow_s = slow.seconds(slow.words.back().end - slow.words.front().start);
  const double fast_s = fast.seconds(fast.words.back().end - fast.words.front().start);
  EXPECT_GT(slow_s, 1.8 * fast_s) << slow_s << " s vs " << fast_s << " s";
}

// espeak-ng's pitch flutter runs on across calls (a static phase inside its wave generator), so a repeated
// request differs in a few samples; its phonemes and words are the same, timed within 20 ms.
void expect_same_speech(const Phrase& a, const Phrase& b) {
  ASSERT_EQ(a.phonemes.size(), b.phonemes.size());
  const std::int64_t tolerance = a.sample_rate / 50;
  for (std::size_t i = 0; i < a.phonemes.size(); ++i) {
    EXPECT_EQ(a.phonemes[i].symbol, b.phonemes[i].symbol);
    EXPECT_EQ(a.phonemes[i].word, b.phonemes[i].word);
    EXPECT_EQ(a.phonemes[i].stress, b.phonemes[i].stress);
    EXPECT_NEAR(a.phonemes[i].start, b.phonemes[i].start, tolerance);
  }
  EXPECT_NEAR(a.nucleus, b.nucleus, tolerance);
}

TEST(Synthesize, SameRequestSameSpeech) {
  const Phrase a = synthesize(figure2_chunk2());
  const Phrase b = synthesize(figure2_chunk2());
  expect_same_speech(a, b);
}

TEST(Synthesize, ThreadSafeAcrossThreads) {
  const Phrase en = synthesize(figure2_chunk2());
  const auto de_request = request({"und", "mach", "es", "so", "groß."}, "de");
  const Phrase de = synthesize(de_request);
  std::vector<std::thread> threads;
  std::vector<std::vector<Phrase>> results(4);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < 3; ++k) results[t].push_back(synthesize(t % 2 ? figure2_chunk2() : de_request));
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) {
    ASSERT_EQ(results[t].size(), 3u);
    for (const Phrase& p : results[t]) expect_same_speech(p, t % 2 ? en : de);
  }
}

TEST(SynthesizeBadInput, EmptyAndMarkOnly) {
  EXPECT_THAT([] { synthesize(PhraseRequest{}); },
              ::testing::ThrowsMessage<Error>(HasSubstr("empty phrase")));
  EXPECT_THAT(
      [] {
        synthesize(request({"@t1", "@t2"}));
      },
      ::testing::ThrowsMessage<Error>(HasSubstr("empty phrase")));
  EXPECT_THAT([] { synthesize(request({""})); }, ::testing::ThrowsMessage<Error>(HasSubstr("empty")));
}

TEST(SynthesizeBadInput, CharactersTheVoicesCannotSpeak) {
  EXPECT_THAT(
      [] {
        synthesize(request({"smile", "\xF0\x9F\x98\x80"}));
      },
      ::testing::ThrowsMessage<Error>(HasSubstr("U+1F600")));
  EXPECT_THAT([] { synthesize(request({"\xE4\xB8\xAD\xE6\x96\x87"})); },
              ::testing::ThrowsMessage<Error>(HasSubstr("U+4E2D")));
  EXPECT_THAT([] { synthesize(request({"bell\x07"})); },
              ::testing::ThrowsMessage<Error>(HasSubstr("U+0007")));
  EXPECT_THAT([] { synthesize(request({"bad\xC3"})); }, ::testing::ThrowsMessage<Error>(HasSubstr("UTF-8")));
  // The message does not repeat bytes that are not UTF-8.
  EXPECT_THAT([] { synthesize(request({"bad\xC3"})); },
              ::testing::ThrowsMessage<Error>(::testing::Not(HasSubstr("bad"))));
  EXPECT_THAT([] { synthesize(request({"over\xC0\xAFlong"})); },
              ::testing::ThrowsMessage<Error>(HasSubstr("UTF-8")));
  EXPECT_THAT([] { synthesize(request({"two words"})); },
              ::testing::ThrowsMessage<Error>(HasSubstr("whitespace")));
}

TEST(SynthesizeBadInput, PunctuationOnlyWordsAreZeroLength) {
  const Phrase p = synthesize(request({"yes", "\xE2\x80\x94", "no"}));  // "yes — no"
  expect_well_formed(p);
  ASSERT_EQ(p.words.size(), 3u);
  EXPECT_EQ(p.words[1].start, p.words[1].end);
  EXPECT_EQ(p.words[1].start, p.words[0].end);
}

TEST(SynthesizeBadInput, MarkupInWordsIsSpokenNotObeyed) {
  // Characters SSML gives meaning to are escaped: the word is spoken, no mark appears, nothing is lost.
  const Phrase p = synthesize(request({"a<mark", "name=\"x\"/>b", "&", "c"}));
  EXPECT_TRUE(p.marks.empty());
  ASSERT_EQ(p.words.size(), 4u);
  for (const Word& w : p.words) EXPECT_LT(w.start, w.end) << w.text;
}

TEST(SynthesizeBadInput, BadRequestFields) {
  auto r = figure2_chunk2();
  r.voice = "fr";
  EXPECT_THAT([&] { synthesize(r); }, ::testing::ThrowsMessage<Error>(HasSubstr("unknown voice 'fr'")));
  r = figure2_chunk2();
  r.rate = 20;
  EXPECT_THAT([&] { synthesize(r); }, ::testing::ThrowsMessage<Error>(HasSubstr("speech rate 20")));
  r = figure2_chunk2();
  r.focus = 5;
  EXPECT_THAT([&] { synthesize(r); }, ::testing::ThrowsMessage<Error>(HasSubstr("focus 5")));
  r = figure2_chunk2();
  r.tokens.push_back(Token::mark("t2"));
  EXPECT_THAT([&] { synthesize(r); }, ::testing::ThrowsMessage<Error>(HasSubstr("appears twice")));
  r = figure2_chunk2();
  r.tokens.push_back(Token::mark("it's"));
  EXPECT_THAT([&] { synthesize(r); }, ::testing::ThrowsMessage<Error>(HasSubstr("time tag id")));
}

TEST(SynthesizeBadInput, HundredThousandWordsAreRefusedThenSplit) {
  PhraseRequest r;
  const char* words[] = {"the", "bar", "is", "big,", "and", "this", "one", "small."};
  for (int i = 0; i < 100000; ++i) r.tokens.push_back(Token::word(words[i % 8]));
  EXPECT_THAT([&] { synthesize(r); }, ::testing::ThrowsMessage<Error>(HasSubstr("split_phrases")));
  const auto phrases = split_phrases(r, max_phrase_words());
  ASSERT_GE(phrases.size(), 100000u / max_phrase_words());
  // The first and the last of them synthesize.
  for (const PhraseRequest* q : {&phrases.front(), &phrases.back()}) {
    const Phrase p = synthesize(*q);
    expect_well_formed(p);
    EXPECT_EQ(p.words.size(),
              std::count_if(q->tokens.begin(), q->tokens.end(), [](const Token& t) { return t.is_word(); }));
  }
}

// A missing voice: run in a fresh process (a death test re-executes the binary) with espeak-ng pointed at
// an empty data folder; synthesize must throw VoiceUnavailable naming the voice and the package.
TEST(SynthesizeDeathTest, MissingVoiceNamesVoiceAndPackage) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const auto empty = std::filesystem::temp_directory_path() / "coverbal-empty-espeak-data";
  std::filesystem::create_directories(empty);
  EXPECT_EXIT(
      {
        setenv("ESPEAK_DATA_PATH", empty.c_str(), 1);
        try {
          synthesize(request({"hallo"}, "de"));
        } catch (const VoiceUnavailable& e) {
          std::cerr << e.what() << "\n";
          std::exit(e.voice() == "de" ? 3 : 4);
        } catch (...) {
          std::exit(5);
        }
        std::exit(0);
      },
      ::testing::ExitedWithCode(3), "voice 'de'.*espeak-ng-data");
}

}  // namespace
}  // namespace coverbal::speech
