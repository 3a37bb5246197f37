// A phrase held to timed marks: a BML speech whose sync points are timed further apart than the voice says
// them (bmlis/speech_retime: `<speech start="0.5" end="2">` with `s1` at 1 s) keeps its voice and rate and
// pauses instead — silence before a mark, after the word before it, so that the mark falls exactly at its
// time; a mark after the last word is held at the phrase's end, which is then as late as it asks. The
// silence is a pause phoneme (the face closes the mouth for it); every time after it moves by its length,
// sample-exact. A mark the voice already says at or after its time stays where it is.
#pragma once

#include <span>
#include <string>

#include "speech/phrase.h"

namespace coverbal::speech {

struct MarkTime {
  std::string id;   // a mark of the phrase
  double at = 0.0;  // s after the phrase's start
};

// `tokens`: the request the phrase was synthesized from (where each mark stands among the words); `marks` in
// the phrase's order; an id the phrase lacks is ignored.
void hold_marks(Phrase& phrase, std::span<const Token> tokens, std::span<const MarkTime> marks);

// Inserts `n` samples of silence at sample `at` (a phoneme boundary: a word's end, 0, or the phrase's end):
// a pause phoneme there grows, or one is added; everything from `at` on moves n samples later (a mark at
// `at` too; a word or phoneme ending at `at` does not).
void insert_silence(Phrase& phrase, std::int64_t at, std::int64_t n);

}  // namespace coverbal::speech
