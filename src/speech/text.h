// Text checks the speech module makes before anything reaches espeak-ng: UTF-8 decoding, which characters
// the voices can speak, and where a word's trailing punctuation begins.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace coverbal::speech {

// The code points of `s`; throws coverbal::Error naming `what` when `s` is not valid UTF-8 (as
// common/utf8.h defines it: overlong forms, surrogates and values above U+10FFFF refused). The message names
// the first bad byte in hex and its column (in characters), and quotes `what` with its bad bytes in hex.
std::vector<char32_t> decode_utf8(std::string_view s, std::string_view what);

// Characters a phrase may hold: printable ASCII, Latin-1 and Latin Extended-A/B letters (ä ö ü ß é ...),
// Latin-1 signs, and general punctuation (dashes, quotes, ellipsis). Everything else (control characters,
// emoji, other scripts, private use) is refused before synthesis: the en and de voices cannot speak it.
bool speakable(char32_t c);

// Punctuation that may end a word ("big." "here,"), which the SSML builder keeps apart from marks.
bool trailing_punctuation(char32_t c);

// Does the word contain something to speak (a letter or digit), or only punctuation and signs?
bool has_letters(std::string_view word);

// Why a word cannot be spoken, and at which of its characters (code points from 0): empty, not valid UTF-8,
// holding whitespace or a character the voices cannot speak (speakable()). The reason never repeats the
// word's bytes, so it is safe to print whatever the word holds. The one rule the synthesizer's request check
// and the production layer's validation of an utterance (before anything is synthesized) share.
struct Unspeakable {
  std::size_t character = 0;
  std::string reason;  // "contains whitespace", "holds U+2603, a character the en and de voices cannot speak"
  bool utf8 = true;    // false: the word is not valid UTF-8 (so it must not be printed)
};
std::optional<Unspeakable> unspeakable_word(std::string_view word);

// "U+1F600": how errors name a character.
std::string code_point_name(char32_t c);

}  // namespace coverbal::speech
