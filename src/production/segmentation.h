// The segmentation hypothesis (Kopp & Wachsmuth 2004): an utterance is produced in chunks, each an intonation
// phrase paired with the gesture phrase co-expressive with it. The utterance's words are split at time tags
// marked chunkborder="true"; a gesture bound to words by an affiliate belongs to the chunk holding its
// affiliate; gestures timed in absolute seconds keep their own clock.
#pragma once

#include <coverbal/spec.h>

#include <optional>
#include <string>
#include <vector>

namespace coverbal::production {

// One chunk's share of the utterance spec.
struct ChunkSpec {
  int index = 0;
  // Its words and time tags, in order; a chunkborder tag closes the chunk it follows.
  std::vector<spec::Token> tokens;
  bool continues = false;     // another chunk follows (the phrase keeps its pitch at the border)
  std::vector<int> gestures;  // indices into Utterance::gestures bound by affiliate to words of this chunk
  // Narrow focus: the index of the focused word among the chunk's words, and the gesture that asked for it.
  std::optional<int> focus_word;
  int focus_gesture = -1;

  int word_count() const;
};

// Where a gesture's affiliate lies in its chunk: the words from its onset tag to its end tag.
struct AffiliateSpan {
  int chunk = -1;
  int first_word = 0;  // index among the chunk's words of the first affiliated word
  int end_word = 0;    // one past the last affiliated word
  std::optional<int> focus_word;
};

struct Segmentation {
  std::vector<ChunkSpec> chunks;
  std::vector<AffiliateSpan> affiliates;  // per gesture of the utterance (chunk -1: not affiliate-bound)
  std::vector<int> timed_gestures;        // gestures timed in seconds (timing onset/end)
  std::vector<spec::Diagnostic> diagnostics;
  bool ok() const { return !spec::has_errors(diagnostics); }
};

// Splits the utterance and checks what binds gestures to words: every affiliate's tags exist, the onset
// precedes the end, both lie in one chunk, the focus word is one of the affiliated words; a timing's onset
// precedes its end; at most one narrow focus per chunk (the phrase has one nucleus). Problems are
// diagnostics at the affiliate's or timing's line and column.
Segmentation segment(const spec::Utterance& utterance);

// A word compared with a focus attribute: case and surrounding punctuation do not count ("This," == "this").
bool same_word(const std::string& word, const std::string& focus);

}  // namespace coverbal::production
