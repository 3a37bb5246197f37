#include "speech/split.h"

#include "common/error.h"

namespace coverbal::speech {
namespace {

char last_char(const std::string& s) { return s.empty() ? '\0' : s.back(); }
bool sentence_end(char c) { return c == '.' || c == '!' || c == '?'; }
bool clause_end(char c) { return c == ',' || c == ';' || c == ':'; }

}  // namespace

std::vector<PhraseRequest> split_phrases(const PhraseRequest& request, int max_words) {
  if (max_words < 1) throw Error("split_phrases: max_words must be at least 1");
  const auto& tokens = request.tokens;
  const int n = static_cast<int>(tokens.size());
  std::vector<PhraseRequest> out;

  // A candidate cut: the token index a new phrase would start at, and the words before it.
  struct Cut {
    int token = -1;
    int words = 0;
  };
  int begin = 0, begin_words = 0, words = 0;  // words: counted over all tokens so far
  Cut sentence, clause;
  auto emit = [&](int end, int end_words) {
    PhraseRequest p;
    p.tokens.assign(tokens.begin() + begin, tokens.begin() + end);
    p.voice = request.voice;
    p.rate = request.rate;
    p.continues = true;
    if (request.focus && *request.focus >= begin_words && *request.focus < end_words) {
      p.focus = *request.focus - begin_words;
    }
    out.push_back(std::move(p));
    begin = end;
    begin_words = end_words;
  };
  for (int i = 0; i < n; ++i) {
    const Token& t = tokens[i];
    if (!t.is_word()) {
      // A time tag stays with the word before it.
      if (sentence.token == i) ++sentence.token;
      if (clause.token == i) ++clause.token;
      continue;
    }
    if (words - begin_words == max_words) {
      const Cut cut = sentence.token > begin ? sentence : clause.token > begin ? clause : Cut{i, words};
      emit(cut.token, cut.words);
      if (sentence.token <= begin) sentence = {};
      if (clause.token <= begin) clause = {};
    }
    ++words;
    const char c = last_char(t.text);
    if (sentence_end(c)) sentence = {i + 1, words};
    if (clause_end(c) || sentence_end(c)) clause = {i + 1, words};
  }
  if (begin < n || out.empty()) emit(n, words);
  out.back().continues = request.continues;
  return out;
}

std::vector<Token> words_of(std::string_view text) {
  std::vector<Token> out;
  std::size_t i = 0;
  auto space = [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  };
  while (i < text.size()) {
    while (i < text.size() && space(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !space(text[i])) ++i;
    if (i > start) out.push_back(Token::word(std::string(text.substr(start, i - start))));
  }
  return out;
}

}  // namespace coverbal::speech
