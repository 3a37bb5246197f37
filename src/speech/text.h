// Text checks the speech module makes before anything reaches espeak-ng: UTF-8 decoding, which characters
// the voices can speak, and where a word's trailing punctuation begins.
#pragma once

#include <cstdint>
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

// "U+1F600": how errors name a character.
std::string code_point_name(char32_t c);

}  // namespace coverbal::speech
