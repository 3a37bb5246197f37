// Reading feedback.xml, and elements one by one as a live client gets them.
#include <gtest/gtest.h>

#include "test_util.h"

namespace coverbal::bml_judge {
namespace {

constexpr const char* kDoc = R"(<feedback xmlns="http://www.bml-initiative.org/bml/bml-1.0">
  <predictionFeedback><bml id="bml1"/></predictionFeedback>
  <blockProgress id="bml1:start" globalTime="12.30" characterId="Max"/>
  <syncPointProgress id="bml1:g1:stroke" time="1.25" globalTime="13.55" characterId="Max"/>
  <warningFeedback id="bml1:g1" type="CANNOT_CREATE_BEHAVIOR">no such lexeme</warningFeedback>
  <blockProgress id="bml1:end" globalTime="14.00"/>
</feedback>)";

TEST(Feedback, ReadsEveryKindInOrder) {
  const Feedback fb = parse_feedback(kDoc);
  ASSERT_EQ(fb.items.size(), 5u);
  EXPECT_EQ(fb.items[0].kind, FeedbackKind::kPrediction);
  EXPECT_EQ(fb.items[1].kind, FeedbackKind::kBlockStart);
  EXPECT_EQ(fb.items[1].block, "bml1");
  EXPECT_DOUBLE_EQ(fb.items[1].global_time, 12.3);
  EXPECT_EQ(fb.items[1].character_id, "Max");
  EXPECT_EQ(fb.items[2].kind, FeedbackKind::kSyncPoint);
  EXPECT_EQ(fb.items[2].behaviour, "g1");
  EXPECT_EQ(fb.items[2].sync, "stroke");
  EXPECT_DOUBLE_EQ(fb.items[2].time, 1.25);
  EXPECT_EQ(fb.items[3].kind, FeedbackKind::kWarning);
  EXPECT_EQ(fb.items[3].type, "CANNOT_CREATE_BEHAVIOR");
  EXPECT_EQ(fb.items[3].behaviour, "g1");
  EXPECT_EQ(fb.items[3].text, "no such lexeme");
  EXPECT_EQ(fb.items[4].kind, FeedbackKind::kBlockEnd);
  EXPECT_EQ(fb.items[4].position, 4);
}

TEST(Feedback, ElementsOneByOne) {
  Feedback fb;
  fb.add(parse_feedback_elements(R"(<blockProgress id="bml1:start" globalTime="0"/>)"));
  fb.add(parse_feedback_elements(R"(<syncPointProgress id="bml1:s:start" time="0" globalTime="0"/>)"
                                 R"(<syncPointProgress id="bml1:s:end" time="1" globalTime="1"/>)"));
  ASSERT_EQ(fb.items.size(), 3u);
  EXPECT_EQ(fb.items[2].position, 2);
  EXPECT_EQ(fb.items[2].sync, "end");
}

TEST(Feedback, MalformedFeedbackIsAnError) {
  for (
      const char* bad : {
          R"(<feedback xmlns="http://www.bml-initiative.org/bml/bml-1.0">)",
          R"(<feedbacks xmlns="http://www.bml-initiative.org/bml/bml-1.0"/>)",
          R"(<feedback/>)",
          R"(<feedback xmlns="http://www.bml-initiative.org/bml/bml-1.0"><blockProgress id="bml1:start"/></feedback>)",
          R"(<feedback xmlns="http://www.bml-initiative.org/bml/bml-1.0"><blockProgress id="bml1:begin" globalTime="0"/></feedback>)",
          R"(<feedback xmlns="http://www.bml-initiative.org/bml/bml-1.0"><syncPointProgress id="bml1:g1" time="0" globalTime="0"/></feedback>)",
          R"(<feedback xmlns="http://www.bml-initiative.org/bml/bml-1.0"><syncPointProgress id="bml1:g1:start" time="x" globalTime="0"/></feedback>)",
          R"(<feedback xmlns="http://www.bml-initiative.org/bml/bml-1.0"><syncPointProgress id="bml1:g1:start" globalTime="0"/></feedback>)",
          R"(<feedback xmlns="http://www.bml-initiative.org/bml/bml-1.0"><progress id="bml1:start"/></feedback>)",
      }) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parse_feedback(bad), FeedbackError);
  }
}

}  // namespace
}  // namespace coverbal::bml_judge
