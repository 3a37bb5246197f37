#include "production/segmentation.h"

#include <gtest/gtest.h>

#include "../support/builtin.h"
#include "murml/reader.h"

namespace coverbal::production {
namespace {

const char* kFigure2 = R"xml(<definition><utterance>
  <specification>
    And now take the bar <time id="t1" chunkborder="true"/>
    and make it <time id="t2"/> this big. <time id="t3"/>
  </specification>
  <behaviorspec id="gesture_1">
    <gesture>
      <affiliate onset="t2" end="t3" focus="this"/>
      <constraints>
        <symmetrical dominant="right_arm" symmetry="SymMS">
          <parallel>
            <static slot="HandShape" value="BSflat(FBround all o)(ThCpart o)"/>
            <static slot="PalmOrientation" value="DirL"/>
            <static slot="ExtFingerOrientation" value="DirA"/>
            <static slot="HandLocation" value="LocChest LocCenterRight LocNorm"/>
          </parallel>
        </symmetrical>
      </constraints>
    </gesture>
  </behaviorspec>
</utterance></definition>)xml";

spec::Utterance read(const std::string& text) {
  auto r = murml::parse(text, "test.xml", builtin::vocabulary());
  EXPECT_TRUE(r.ok());
  for (const auto& d : r.diagnostics) ADD_FAILURE() << spec::to_string(d);
  return r.utterance;
}

// The spec may be built in code, bypassing the reader's checks: the segmentation checks again.
spec::Utterance with_affiliate(const std::string& onset, const std::string& end,
                               const std::string& focus = "") {
  spec::Utterance u = read(kFigure2);
  u.gestures[0].affiliate->onset = onset;
  u.gestures[0].affiliate->end = end;
  u.gestures[0].affiliate->focus = focus;
  return u;
}

TEST(Segmentation, Figure2HasTwoChunksAndTheGestureInTheSecond) {
  const Segmentation s = segment(read(kFigure2));
  ASSERT_TRUE(s.ok());
  ASSERT_EQ(s.chunks.size(), 2u);
  EXPECT_EQ(s.chunks[0].word_count(), 5);  // And now take the bar
  EXPECT_EQ(s.chunks[1].word_count(), 5);  // and make it this big.
  EXPECT_TRUE(s.chunks[0].continues);
  EXPECT_FALSE(s.chunks[1].continues);
  EXPECT_TRUE(s.chunks[0].gestures.empty());
  ASSERT_EQ(s.chunks[1].gestures.size(), 1u);
  const AffiliateSpan& a = s.affiliates[0];
  EXPECT_EQ(a.chunk, 1);
  EXPECT_EQ(a.first_word, 3);  // "this"
  EXPECT_EQ(a.end_word, 5);
  EXPECT_EQ(a.focus_word, 3);
  EXPECT_EQ(s.chunks[1].focus_word, 3);
  // The border tag closes the first chunk; t2 and t3 are in the second.
  EXPECT_EQ(s.chunks[0].tokens.back().text, "t1");
  EXPECT_EQ(s.chunks[1].tokens.back().text, "t3");
}

TEST(Segmentation, AnUnknownTimeTagIsAnErrorAtTheAffiliate) {
  const Segmentation s = segment(with_affiliate("t2", "t9"));
  ASSERT_FALSE(s.ok());
  ASSERT_EQ(s.diagnostics.size(), 1u);
  EXPECT_EQ(s.diagnostics[0].where.line, 8);
  EXPECT_EQ(s.diagnostics[0].where.column, 7);
  EXPECT_NE(s.diagnostics[0].message.find("'t9'"), std::string::npos);
  EXPECT_NE(s.diagnostics[0].message.find("t1, t2, t3"), std::string::npos);
}

TEST(Segmentation, AReversedAffiliateIsAnError) {
  const Segmentation s = segment(with_affiliate("t3", "t2"));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.diagnostics[0].message.find("before it starts"), std::string::npos);
  EXPECT_EQ(s.diagnostics[0].where.line, 8);
}

TEST(Segmentation, AnAffiliateAcrossAChunkBorderIsAnError) {
  const Segmentation s = segment(with_affiliate("t1", "t3"));
  // t1 closes chunk 0 (it is its last token), t3 lies in chunk 1.
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.diagnostics[0].message.find("crosses a chunk border"), std::string::npos);
}

TEST(Segmentation, TwoFociInOnePhraseAreAnError) {
  spec::Utterance u = read(kFigure2);
  spec::Gesture second = u.gestures[0];
  second.id = "gesture_2";
  second.affiliate->focus = "big";
  u.gestures.push_back(second);
  const Segmentation s = segment(u);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.diagnostics[0].message.find("second narrow focus"), std::string::npos);
}

TEST(Segmentation, AFocusOutsideTheAffiliateIsAnError) {
  const Segmentation s = segment(with_affiliate("t2", "t3", "make"));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.diagnostics[0].message.find("focus word 'make'"), std::string::npos);
}

TEST(Segmentation, EmptyAffiliateAndBadTimingAreErrors) {
  EXPECT_FALSE(segment(with_affiliate("t2", "t2")).ok());
  spec::Utterance timed = read(kFigure2);
  timed.gestures[0].affiliate.reset();
  timed.gestures[0].timing = spec::Timing{2.0, 1.0, {}};
  const Segmentation s = segment(timed);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.diagnostics[0].message.find("must come after its onset"), std::string::npos);
}

TEST(Segmentation, TimedGesturesKeepTheirClock) {
  spec::Utterance timed = read(kFigure2);
  timed.gestures[0].affiliate.reset();
  timed.gestures[0].timing = spec::Timing{1.0, 3.0, {}};
  const Segmentation s = segment(timed);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.timed_gestures, std::vector<int>{0});
  EXPECT_TRUE(s.chunks[1].gestures.empty());
}

TEST(Segmentation, SameWordIgnoresCaseAndPunctuation) {
  EXPECT_TRUE(same_word("big.", "big"));
  EXPECT_TRUE(same_word("This,", "this"));
  EXPECT_TRUE(same_word("\"Größe\"", "Größe"));
  EXPECT_FALSE(same_word("bigger", "big"));
  EXPECT_FALSE(same_word("...", "..."));
}

}  // namespace
}  // namespace coverbal::production
