// Long text in intonation phrases: synthesize() takes at most max_phrase_words() words at a time, so text
// longer than that (a whole paragraph given to `coverbal say`) is split first.
#pragma once

#include <string_view>
#include <vector>

#include "speech/phrase.h"

namespace coverbal::speech {

// Splits `request` into phrases of at most `max_words` words, in order, each token in exactly one of them.
// A phrase is cut after the last sentence-final word (. ! ?) within the limit, else after the last clause
// punctuation (, ; :), else at the limit itself; a time tag stays with the word before it. The focus goes
// to the phrase holding its word (renumbered there); every phrase but the last continues (keeps the pitch
// level), the last continues as the request did. Linear in the number of tokens. Throws coverbal::Error if
// max_words < 1.
std::vector<PhraseRequest> split_phrases(const PhraseRequest& request, int max_words);

// Splits text at whitespace into word tokens: how `coverbal say` reads its argument.
std::vector<Token> words_of(std::string_view text);

}  // namespace coverbal::speech
