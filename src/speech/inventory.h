// What coverbal knows of its voices (data/speech/voices.json) and of their phonemes
// (data/speech/phonemes.json: every phoneme of espeak-ng 1.51's en and de phoneme tables with its class).
// The built-in files are loaded once on first use; constant afterwards.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace coverbal::speech {

// espeak-ng's phoneme classes, voiced and voiceless variants merged.
enum class PhonemeClass : unsigned char { kPause, kVowel, kLiquid, kStop, kFricative, kNasal };

struct Language {
  std::string code;          // "en", "de"
  std::string espeak_voice;  // the espeak-ng voice name
  std::string name;          // "English", "German"
  std::unordered_map<std::string, PhonemeClass> phonemes;

  // The class of an espeak-ng phoneme mnemonic; a symbol the table lacks counts as a pause if it is empty
  // or starts with '_' and as a consonant (kStop) otherwise, so an unexpected phoneme never becomes a
  // syllable.
  PhonemeClass classify(std::string_view symbol) const;
};

// The voices and their phonemes as two files describe them.
struct Inventory {
  std::vector<Language> languages;
  std::string package;       // the Debian package that brings the voices
  int max_phrase_words = 0;  // the most words synthesize() takes in one phrase

  // Reads voices.json and phonemes.json; throws coverbal::Error naming the file and the path of anything
  // malformed. Unknown keys are errors, and so is the phoneme table of a language no voice speaks.
  static Inventory from_json(std::string_view voices_json, std::string_view phonemes_json);
};

// Of the built-in files.
const std::vector<Language>& languages();
const Language* find_language(std::string_view code);
std::string language_codes();        // "en, de"
const std::string& voice_package();  // the Debian package that brings the voices: "espeak-ng-data"
int max_phrase_words();              // the most words synthesize() takes in one phrase

}  // namespace coverbal::speech
