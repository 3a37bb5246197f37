// The SSML builder: what espeak-ng is given, and where it says each word starts.
#include "speech/ssml.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"

namespace coverbal::speech {
namespace {

using ::testing::HasSubstr;

PhraseRequest request(std::initializer_list<const char*> tokens) {
  PhraseRequest r;
  for (const char* t : tokens) r.tokens.push_back(t[0] == '@' ? Token::mark(t + 1) : Token::word(t));
  return r;
}

TEST(Ssml, Figure2ChunkTwo) {
  auto r = request({"and", "make", "it", "@t2", "this", "big.", "@t3"});
  r.focus = 3;
  const SsmlPhrase s = build_ssml(r, 100);
  // The mark before the focus goes inside its <emphasis>; the one after a final "." after it.
  EXPECT_EQ(
      s.text,
      "<speak>and make it <emphasis><mark name=\"t2\"/>this</emphasis> big. <mark name=\"t3\"/></speak>");
  EXPECT_THAT(s.mark_ids, ::testing::ElementsAre("t2", "t3"));
}

TEST(Ssml, MarkGoesBetweenWordAndPunctuationWhenTextFollows) {
  const SsmlPhrase s = build_ssml(request({"big.", "@t3", "Really", "now,", "@t4", "yes"}), 100);
  EXPECT_EQ(s.text, "<speak>big<mark name=\"t3\"/>. Really now<mark name=\"t4\"/>, yes</speak>");
}

TEST(Ssml, ContinuingPhraseEndsWithACommaNotAFall) {
  auto r = request({"And", "now", "take", "the", "bar.", "@t1"});
  r.continues = true;
  EXPECT_EQ(build_ssml(r, 100).text, "<speak>And now take the bar<mark name=\"t1\"/>,</speak>");
  r.tokens.pop_back();
  r.tokens.back().text = "bar?";
  EXPECT_EQ(build_ssml(r, 100).text, "<speak>And now take the bar,</speak>");
}

TEST(Ssml, MarkNamesAreDoubleQuoted) {
  const SsmlPhrase s = build_ssml(request({"@a", "x"}), 100);
  EXPECT_THAT(s.text, HasSubstr("<mark name=\"a\"/>"));
  EXPECT_THAT(s.text, ::testing::Not(HasSubstr("'")));
}

TEST(Ssml, WordPositionsCountCodePointsTagsAndEntities) {
  auto r = request({"Größe", "@m", "A&B", "Straße"});
  const SsmlPhrase s = build_ssml(r, 100);
  EXPECT_EQ(s.text, "<speak>Größe<mark name=\"m\"/> A&amp;B Straße</speak>");
  // <speak> is 7 characters; "Größe" 5 code points (7 bytes); the mark 16; "A&amp;B" 7.
  EXPECT_THAT(s.word_begin, ::testing::ElementsAre(7, 7 + 5 + 16 + 1, 7 + 5 + 16 + 1 + 7 + 1));
  EXPECT_EQ(s.word_end[0], 12);
}

TEST(Ssml, Escapes) {
  EXPECT_EQ(build_ssml(request({"<b>", "\"q\""}), 100).text, "<speak>&lt;b&gt; &quot;q&quot;</speak>");
}

TEST(Ssml, Validation) {
  EXPECT_THAT([] { validate(request({}), 10); }, ::testing::ThrowsMessage<Error>(HasSubstr("empty phrase")));
  EXPECT_THAT(
      [] {
        validate(request({"a", "b", "c"}), 2);
      },
      ::testing::ThrowsMessage<Error>(HasSubstr("3 words")));
  EXPECT_THAT(
      [] {
        validate(request({"a", "@x y"}), 10);
      },
      ::testing::ThrowsMessage<Error>(HasSubstr("time tag")));
  EXPECT_THAT(
      [] {
        validate(request({"a", "@"}), 10);
      },
      ::testing::ThrowsMessage<Error>(HasSubstr("time tag")));
  auto r = request({"a"});
  r.focus = -1;
  EXPECT_THAT([&] { validate(r, 10); }, ::testing::ThrowsMessage<Error>(HasSubstr("focus -1")));
  EXPECT_TRUE(valid_mark_id("t1"));
  EXPECT_FALSE(valid_mark_id("t'1"));
  EXPECT_FALSE(valid_mark_id("t\"1"));
  EXPECT_FALSE(valid_mark_id(std::string(65, 'a')));
}

}  // namespace
}  // namespace coverbal::speech
