// Splitting long text into intonation phrases.
#include "speech/split.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"

namespace coverbal::speech {
namespace {

std::vector<std::string> texts(const PhraseRequest& r) {
  std::vector<std::string> out;
  for (const Token& t : r.tokens) out.push_back(t.is_word() ? t.text : "@" + t.text);
  return out;
}

TEST(Split, HundredThousandWordsInOrderWithinTheLimit) {
  PhraseRequest r;
  const char* words[] = {"the", "bar", "is", "big,", "and", "this", "one", "is", "small."};
  for (int i = 0; i < 100000; ++i) r.tokens.push_back(Token::word(words[i % 9]));
  r.focus = 99990;
  const auto phrases = split_phrases(r, 40);
  std::size_t total = 0;
  int focused = 0;
  for (std::size_t k = 0; k < phrases.size(); ++k) {
    const auto& p = phrases[k];
    ASSERT_LE(p.tokens.size(), 40u);
    ASSERT_FALSE(p.tokens.empty());
    for (std::size_t i = 0; i < p.tokens.size(); ++i) ASSERT_EQ(p.tokens[i].text, r.tokens[total + i].text);
    total += p.tokens.size();
    // Cut at a sentence end: every phrase but the last ends with "small.".
    if (k + 1 < phrases.size()) {
      EXPECT_EQ(p.tokens.back().text, "small.");
      EXPECT_TRUE(p.continues);
    }
    if (p.focus) {
      ++focused;
      EXPECT_EQ(p.tokens[*p.focus].text, r.tokens[99990].text);
    }
  }
  EXPECT_EQ(total, 100000u);
  EXPECT_EQ(focused, 1);
  EXPECT_FALSE(phrases.back().continues);
  EXPECT_EQ(phrases.size(), (100000u + 35) / 36);  // four sentences of nine words fit in 40
}

TEST(Split, FallsBackToClauseThenToTheLimit) {
  PhraseRequest r;
  for (const char* w : {"a", "b,", "c", "d", "e", "f", "g"}) r.tokens.push_back(Token::word(w));
  const auto phrases = split_phrases(r, 3);
  ASSERT_EQ(phrases.size(), 3u);
  EXPECT_THAT(texts(phrases[0]), ::testing::ElementsAre("a", "b,"));
  EXPECT_THAT(texts(phrases[1]), ::testing::ElementsAre("c", "d", "e"));
  EXPECT_THAT(texts(phrases[2]), ::testing::ElementsAre("f", "g"));
}

TEST(Split, TimeTagsStayWithTheWordBefore) {
  PhraseRequest r;
  r.continues = true;
  for (const char* w : {"@t0", "one.", "@t1", "two", "three"}) {
    r.tokens.push_back(w[0] == '@' ? Token::mark(w + 1) : Token::word(w));
  }
  const auto phrases = split_phrases(r, 2);
  ASSERT_EQ(phrases.size(), 2u);
  EXPECT_THAT(texts(phrases[0]), ::testing::ElementsAre("@t0", "one.", "@t1"));
  EXPECT_THAT(texts(phrases[1]), ::testing::ElementsAre("two", "three"));
  EXPECT_TRUE(phrases[1].continues);
}

TEST(Split, ShortRequestIsOnePhrase) {
  PhraseRequest r;
  r.tokens = words_of("  hello\tthere\n world ");
  r.voice = "de";
  r.rate = 200;
  const auto phrases = split_phrases(r, 10);
  ASSERT_EQ(phrases.size(), 1u);
  EXPECT_THAT(texts(phrases[0]), ::testing::ElementsAre("hello", "there", "world"));
  EXPECT_EQ(phrases[0].voice, "de");
  EXPECT_EQ(phrases[0].rate, 200);
  EXPECT_THROW(split_phrases(r, 0), Error);
  EXPECT_TRUE(words_of(" \n ").empty());
}

}  // namespace
}  // namespace coverbal::speech
