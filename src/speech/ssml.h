// The SSML text espeak-ng speaks for one intonation phrase: the words, a <mark name="..."/> per time tag,
// <emphasis> on the focus word (the narrow-focus nucleus), and at a chunk border that another chunk follows
// a comma instead of the final full stop, so the pitch level is kept (no final fall).
//
// It steers around espeak-ng 1.51's traps: a mark after sentence-final punctuation followed by more text is
// dropped, so marks go between a word and its punctuation ("big<mark/>. And"); a mark between a final "."
// and the end is spoken as "dot" there, so that one goes after it ("big. <mark/>"); mark names are always
// double-quoted (single-quoted ones come back with the quote attached); and since espeak-ng reports
// positions in characters of the input, tags and entities included, the builder records where each word
// starts counted in code points.
#pragma once

#include <string>
#include <vector>

#include "speech/phrase.h"

namespace coverbal::speech {

struct SsmlPhrase {
  std::string text;  // UTF-8: "<speak>...</speak>"
  // Per requested word: its position in `text` in code points from 0 ([begin, end) of the word without
  // its trailing punctuation). espeak-ng's text_position is 1-based in the same unit.
  std::vector<int> word_begin;
  std::vector<int> word_end;
  std::vector<std::string> mark_ids;  // in request order
};

// Checks a request and throws coverbal::Error naming the problem: no words, a word with whitespace,
// invalid UTF-8 or a character the voices cannot speak, a bad or repeated mark id (ids are
// [A-Za-z0-9_.:-]), a focus that is not a word, an unknown voice, a rate outside kMinRate..kMaxRate, or
// more than `max_words` words (split long text with split_phrases first).
void validate(const PhraseRequest& request, int max_words);

// validate(), then the SSML.
SsmlPhrase build_ssml(const PhraseRequest& request, int max_words);

// Does `id` have the form of a mark id?
bool valid_mark_id(const std::string& id);

}  // namespace coverbal::speech
