// The speech module's data: what a chunk asks the text-to-speech system for (one intonation phrase), and
// what comes back (audio with the times of its words, phonemes, syllables, marks and pitch accents). Plain
// data, independent of the MURML reader: the production layer fills a PhraseRequest per chunk.
//
// All times in a Phrase are sample indices into its own samples (exact: taken from the TTS events' sample
// positions, never from their millisecond field). Convert to seconds once, with Phrase::seconds().
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace coverbal::speech {

// Words per minute when the caller does not say (espeak-ng's own default is 175; Max spoke slower).
inline constexpr int kDefaultRate = 160;
// The rates espeak-ng accepts (espeakRATE_MINIMUM, espeakRATE_MAXIMUM).
inline constexpr int kMinRate = 80;
inline constexpr int kMaxRate = 450;

// One token of an intonation phrase, in order: a word (its text, possibly with punctuation attached, as
// "big.") or a time tag (MURML <time id="..."/>), whose time the TTS reports as a mark.
struct Token {
  enum class Kind : std::uint8_t { kWord, kMark };
  Kind kind = Kind::kWord;
  std::string text;  // the word, or the mark's id

  static Token word(std::string w) { return {Kind::kWord, std::move(w)}; }
  static Token mark(std::string id) { return {Kind::kMark, std::move(id)}; }
  bool is_word() const { return kind == Kind::kWord; }
};

struct PhraseRequest {
  std::vector<Token> tokens;
  // Narrow focus: index into the words (tokens of kind kWord, counted from 0) carrying the nucleus. Without
  // it the nucleus is the last pitch accent (broad focus).
  std::optional<int> focus;
  // Another chunk follows: keep the pitch level at the border (no final fall), as the paper's InPrep does.
  bool continues = false;
  std::string voice = "en";  // "en" or "de"
  int rate = kDefaultRate;   // words per minute, kMinRate..kMaxRate
};

enum class Stress : std::uint8_t { kUnstressed = 0, kSecondary = 1, kPrimary = 2 };

struct Word {
  std::string text;    // as requested
  std::int64_t start;  // its first phoneme's start (audible onset, not espeak-ng's early WORD event)
  std::int64_t end;    // its last phoneme's end
};

// A phoneme runs from `start` (its event) to `end` (where the next one begins). espeak-ng reports a stop at
// its release, after its silent closure: when a word opens with a stop, the word's event marks the closure
// (the "~30 ms early" WORD event); inside a word the closure is found in the audio (the quiet stretch before
// the release). That sample is the stop's `closure`, and the phoneme before it ends there. For every other
// phoneme closure == start. So [closure, end) tile the phrase without gaps.
struct Phoneme {
  std::string symbol;  // espeak-ng's phoneme mnemonic ("t", "eI", "_:" for a pause)
  std::int64_t start;
  std::int64_t end;
  std::int64_t closure;
  int word = -1;                        // index into Phrase::words; -1 for pauses
  Stress stress = Stress::kUnstressed;  // of a syllabic phoneme (a vowel); consonants kUnstressed
  bool pause = false;
  bool syllabic = false;
};

struct Mark {
  std::string id;
  std::int64_t sample;
};

struct Syllable {
  std::int64_t start;
  std::int64_t end;
  Stress stress;
  int word;             // index into Phrase::words
  int nucleus_phoneme;  // index into Phrase::phonemes of its vowel
};

// A pitch accent: an accented syllable (primary lexical stress that espeak-ng kept in the phrase).
struct Accent {
  int syllable;          // index into Phrase::syllables
  bool nucleus = false;  // the phrase's primary accent
};

struct Phrase {
  int sample_rate = 0;
  std::vector<std::int16_t> samples;  // mono
  std::string voice;                  // as requested ("en", "de")
  std::vector<Word> words;            // one per requested word, in order
  std::vector<Phoneme> phonemes;      // in order; each ends where the next one's closure begins
  std::vector<Mark> marks;            // one per requested mark, in order
  std::vector<Syllable> syllables;
  std::vector<Accent> accents;
  std::int64_t nucleus = -1;  // start of the nucleus syllable; -1 if the phrase has no accent
  // The sample of espeak-ng's last event (its end of message): the audio is exactly this long.
  std::int64_t last_event = 0;
  // Marks espeak-ng did not report, placed at their word boundary instead (0 unless espeak-ng has a trap
  // the SSML builder does not know yet).
  int estimated_marks = 0;

  double seconds(std::int64_t sample) const { return static_cast<double>(sample) / sample_rate; }
  double duration() const { return seconds(static_cast<std::int64_t>(samples.size())); }
  // The sample of mark `id`; nullopt if the phrase has no such mark.
  std::optional<std::int64_t> mark(const std::string& id) const;
  // The accent marked as nucleus, nullptr if none.
  const Accent* nucleus_accent() const;
};

}  // namespace coverbal::speech
