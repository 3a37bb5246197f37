#include "speech/ssml.h"

#include <set>

#include "common/error.h"
#include "common/utf8.h"
#include "speech/inventory.h"
#include "speech/text.h"

namespace coverbal::speech {
namespace {

// Appends UTF-8 and counts code points as it goes (espeak-ng's unit for text_position).
struct Writer {
  std::string text;
  int chars = 0;

  void raw(std::string_view s) {
    text += s;
    chars += static_cast<int>(utf8::count_characters(s));
  }
  void escaped(std::string_view s) {
    for (char c : s) {
      switch (c) {
        case '&':
          raw("&amp;");
          break;
        case '<':
          raw("&lt;");
          break;
        case '>':
          raw("&gt;");
          break;
        case '"':
          raw("&quot;");
          break;
        default:
          raw(std::string_view(&c, 1));
      }
    }
  }
  void mark(const std::string& id) { raw("<mark name=\"" + id + "\"/>"); }
};

std::string quote(const std::string& s) { return "'" + s + "'"; }

// Byte offset where the word's trailing punctuation begins (the word's length if it has none).
std::size_t core_length(const std::string& word) {
  const auto cps = decode_utf8(word, "word");
  std::size_t n = cps.size();
  while (n > 0 && trailing_punctuation(cps[n - 1])) --n;
  if (n == 0) return word.size();  // all punctuation: keep it whole
  std::size_t bytes = 0;
  for (std::size_t k = 0; k < n; ++k) bytes += utf8::encoded_length(cps[k]);
  return bytes;
}

bool sentence_final(char c) { return c == '.' || c == '!' || c == '?' || c == ';' || c == ':'; }

}  // namespace

bool valid_mark_id(const std::string& id) {
  if (id.empty() || id.size() > 64) return false;
  for (char c : id) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '.' || c == ':' || c == '-';
    if (!ok) return false;
  }
  return true;
}

void validate(const PhraseRequest& request, int max_words) {
  if (find_language(request.voice) == nullptr) {
    throw Error("unknown voice " + quote(request.voice) + ": coverbal speaks " + language_codes());
  }
  if (request.rate < kMinRate || request.rate > kMaxRate) {
    throw Error("speech rate " + std::to_string(request.rate) + " words per minute is outside " +
                std::to_string(kMinRate) + ".." + std::to_string(kMaxRate));
  }
  int words = 0;
  std::set<std::string> ids;
  for (const Token& t : request.tokens) {
    if (t.is_word()) {
      if (const auto problem = unspeakable_word(t.text)) {
        // The word is quoted only when it is valid UTF-8: an error message never echoes invalid bytes.
        throw Error("word " + std::to_string(words) + (problem->utf8 ? " " + quote(t.text) : std::string()) +
                    " " + problem->reason);
      }
      ++words;
    } else {
      if (!valid_mark_id(t.text)) {
        throw Error("time tag id " + quote(t.text) + " is not an id of letters, digits and _ . : -");
      }
      if (!ids.insert(t.text).second) throw Error("time tag id " + quote(t.text) + " appears twice");
    }
  }
  if (words == 0) throw Error("empty phrase: nothing to speak");
  if (words > max_words) {
    throw Error("phrase of " + std::to_string(words) + " words: at most " + std::to_string(max_words) +
                " words make one intonation phrase (split the text with speech::split_phrases)");
  }
  if (request.focus && (*request.focus < 0 || *request.focus >= words)) {
    throw Error("focus " + std::to_string(*request.focus) + " is not a word of the phrase (it has " +
                std::to_string(words) + ")");
  }
}

SsmlPhrase build_ssml(const PhraseRequest& request, int max_words) {
  validate(request, max_words);
  const auto& tokens = request.tokens;
  int last_word = -1;
  for (int i = 0; i < static_cast<int>(tokens.size()); ++i) {
    if (tokens[i].is_word()) last_word = i;
  }

  SsmlPhrase out;
  Writer w;
  w.raw("<speak>");
  int word = 0;
  std::vector<std::string> held;
  for (int i = 0; i < static_cast<int>(tokens.size()); ++i) {
    const Token& t = tokens[i];
    if (!t.is_word()) {  // marks before the first word; the others are written with their word
      out.mark_ids.push_back(t.text);
      w.mark(t.text);
      continue;
    }
    if (word > 0) w.raw(" ");
    const std::size_t core = core_length(t.text);
    std::string punct = t.text.substr(core);
    const bool last = i == last_word;
    if (last && request.continues) {
      // Keep the pitch level at the border: a comma's continuation tune instead of the final fall.
      while (!punct.empty() && sentence_final(punct.back())) punct.pop_back();
      punct += ",";
    }
    const bool focus = request.focus && *request.focus == word;
    if (focus) w.raw("<emphasis>");
    // Marks held back from the word before: inside <emphasis>, where espeak-ng times them at the pause it
    // puts before an emphasised word (outside, they come back inside the previous word's last phoneme).
    for (const auto& m : held) w.mark(m);
    held.clear();
    out.word_begin.push_back(w.chars);
    w.escaped(std::string_view(t.text).substr(0, core));
    out.word_end.push_back(w.chars);
    if (focus) w.raw("</emphasis>");
    // The marks that follow this word, up to the next word.
    int j = i + 1;
    std::vector<std::string> marks;
    for (; j < static_cast<int>(tokens.size()) && !tokens[j].is_word(); ++j) marks.push_back(tokens[j].text);
    const bool final_dot = last && !punct.empty() && punct.back() == '.';
    const bool before_focus = request.focus && *request.focus == word + 1 && punct.empty();
    if (before_focus) {
      held = marks;
    } else if (!final_dot) {
      for (const auto& m : marks) w.mark(m);
    }
    w.escaped(punct);
    if (final_dot) {
      for (const auto& m : marks) {
        w.raw(" ");
        w.mark(m);
      }
    }
    for (auto& m : marks) out.mark_ids.push_back(std::move(m));
    i = j - 1;
    ++word;
  }
  w.raw("</speak>");
  out.text = std::move(w.text);
  return out;
}

}  // namespace coverbal::speech
