#include "production/segmentation.h"

#include <algorithm>
#include <cctype>
#include <unordered_map>

namespace coverbal::production {

namespace {

spec::Diagnostic error(const spec::SourceLocation& where, std::string message) {
  return {spec::Severity::kError, where, std::move(message)};
}

// Lower-cases ASCII letters and strips punctuation from both ends; leaves UTF-8 letters (umlauts) as they
// are.
std::string normalized(const std::string& w) {
  std::size_t b = 0, e = w.size();
  auto punct = [](unsigned char c) { return c < 0x80 && (std::ispunct(c) || std::isspace(c)); };
  while (b < e && punct(static_cast<unsigned char>(w[b]))) ++b;
  while (e > b && punct(static_cast<unsigned char>(w[e - 1]))) --e;
  std::string out = w.substr(b, e - b);
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x80)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

}  // namespace

int ChunkSpec::word_count() const {
  return static_cast<int>(std::count_if(
      tokens.begin(), tokens.end(), [](const spec::Token& t) { return t.kind == spec::Token::Kind::kWord; }));
}

bool same_word(const std::string& word, const std::string& focus) {
  const std::string a = normalized(word), b = normalized(focus);
  return !a.empty() && a == b;
}

Segmentation segment(const spec::Utterance& u) {
  Segmentation s;
  // Split at chunk borders; remember where every time tag is: chunk and the number of words before it.
  struct TagPlace {
    int chunk;
    int words_before;
    int token;  // index in the utterance's tokens
  };
  std::unordered_map<std::string, TagPlace> tags;
  ChunkSpec current;
  int words = 0;
  for (std::size_t i = 0; i < u.tokens.size(); ++i) {
    const spec::Token& t = u.tokens[i];
    current.tokens.push_back(t);
    if (t.kind == spec::Token::Kind::kWord) {
      ++words;
      continue;
    }
    if (tags.count(t.text)) {
      s.diagnostics.push_back(error(t.where, "time tag '" + t.text + "' is defined twice"));
    } else {
      tags[t.text] = {static_cast<int>(s.chunks.size()), words, static_cast<int>(i)};
    }
    if (t.chunkborder && words == 0) {
      // A border with no words before it (at the start, or right after another border) would end an
      // empty chunk, which nobody can utter: the tag stays and opens the next chunk's words instead.
      s.diagnostics.push_back({spec::Severity::kWarning, t.where,
                               "chunk border at time tag '" + t.text + "' ends no words: ignored"});
      continue;
    }
    if (t.chunkborder) {
      current.index = static_cast<int>(s.chunks.size());
      s.chunks.push_back(std::move(current));
      current = ChunkSpec();
      words = 0;
    }
  }
  // The words after the last border (tags without words after a border open no chunk).
  if (std::any_of(current.tokens.begin(), current.tokens.end(),
                  [](const spec::Token& t) { return t.kind == spec::Token::Kind::kWord; })) {
    current.index = static_cast<int>(s.chunks.size());
    s.chunks.push_back(std::move(current));
  } else if (!current.tokens.empty() && !s.chunks.empty()) {
    // Trailing tags belong to the last chunk (they mark its end).
    for (auto& t : current.tokens) {
      tags[t.text].chunk = static_cast<int>(s.chunks.size()) - 1;
      tags[t.text].words_before = s.chunks.back().word_count();
      s.chunks.back().tokens.push_back(t);
    }
  }
  // A chunk that ends on a border is continued by the next one.
  for (std::size_t c = 0; c + 1 < s.chunks.size(); ++c) s.chunks[c].continues = true;

  s.affiliates.assign(u.gestures.size(), AffiliateSpan{});
  for (std::size_t g = 0; g < u.gestures.size(); ++g) {
    const spec::Gesture& gesture = u.gestures[g];
    if (gesture.timing) {
      const spec::Timing& t = *gesture.timing;
      if (!(t.end > t.onset)) {
        s.diagnostics.push_back(error(t.where, "gesture '" + gesture.id + "': timing end (" +
                                                   std::to_string(t.end) + " s) must come after its onset (" +
                                                   std::to_string(t.onset) + " s)"));
      } else if (t.onset < 0.0) {
        s.diagnostics.push_back(
            error(t.where, "gesture '" + gesture.id + "': timing onset must not be negative"));
      } else {
        s.timed_gestures.push_back(static_cast<int>(g));
      }
      continue;
    }
    if (!gesture.affiliate) continue;  // a gesture without words or clock (a lexicon entry): not performed
    const spec::Affiliate& a = *gesture.affiliate;
    const auto onset = tags.find(a.onset), end = tags.find(a.end);
    bool ok = true;
    for (const auto& [id, it] : {std::pair{a.onset, onset}, std::pair{a.end, end}}) {
      if (it == tags.end()) {
        std::string known;
        for (const auto& t : u.tokens) {
          if (t.kind == spec::Token::Kind::kTimeTag) known += (known.empty() ? "" : ", ") + t.text;
        }
        s.diagnostics.push_back(error(a.where, "gesture '" + gesture.id + "': affiliate names time tag '" +
                                                   id + "', which the specification does not define" +
                                                   (known.empty() ? "" : " (defined: " + known + ")")));
        ok = false;
      }
    }
    if (!ok) continue;
    const TagPlace& from = onset->second;
    const TagPlace& to = end->second;
    if (to.token < from.token) {
      s.diagnostics.push_back(error(a.where, "gesture '" + gesture.id + "': affiliate ends at '" + a.end +
                                                 "', before it starts at '" + a.onset + "'"));
      continue;
    }
    if (to.chunk != from.chunk) {
      s.diagnostics.push_back(error(a.where, "gesture '" + gesture.id + "': affiliate from '" + a.onset +
                                                 "' to '" + a.end +
                                                 "' crosses a chunk border; a gesture belongs to one chunk"));
      continue;
    }
    if (to.words_before == from.words_before) {
      s.diagnostics.push_back(error(a.where, "gesture '" + gesture.id + "': affiliate from '" + a.onset +
                                                 "' to '" + a.end + "' holds no word"));
      continue;
    }
    AffiliateSpan span;
    span.chunk = from.chunk;
    span.first_word = from.words_before;
    span.end_word = to.words_before;
    ChunkSpec& chunk = s.chunks[from.chunk];
    if (!a.focus.empty()) {
      int w = 0;
      for (const spec::Token& t : chunk.tokens) {
        if (t.kind != spec::Token::Kind::kWord) continue;
        if (w >= span.first_word && w < span.end_word && same_word(t.text, a.focus)) {
          span.focus_word = w;
          break;
        }
        ++w;
      }
      if (!span.focus_word) {
        s.diagnostics.push_back(error(a.where, "gesture '" + gesture.id + "': focus word '" + a.focus +
                                                   "' is not among the affiliated words"));
        continue;
      }
      if (chunk.focus_word && *chunk.focus_word != *span.focus_word) {
        s.diagnostics.push_back(error(a.where, "gesture '" + gesture.id +
                                                   "': a second narrow focus in one intonation "
                                                   "phrase (it has one nucleus: '" +
                                                   u.gestures[chunk.focus_gesture].id + "' set it already)"));
        continue;
      }
      chunk.focus_word = span.focus_word;
      chunk.focus_gesture = static_cast<int>(g);
    }
    s.affiliates[g] = span;
    chunk.gestures.push_back(static_cast<int>(g));
  }
  return s;
}

}  // namespace coverbal::production
