// BML feedback elements, feedback.xml and the progress of a scheduled block (bml/feedback.h).
#include "bml/feedback.h"

#include <gtest/gtest.h>

#include <pugixml.hpp>
#include <string>
#include <vector>

namespace coverbal::bml {
namespace {

Feedback make(Feedback::Kind kind, std::string id, double time, double global_time, std::string text = "") {
  Feedback f;
  f.kind = kind;
  f.id = std::move(id);
  f.time = time;
  f.global_time = global_time;
  f.text = std::move(text);
  return f;
}

TEST(Feedback, EachElementAsPeersWriteIt) {
  Feedback start = make(Feedback::Kind::kBlockProgress, "bml1:start", 0.0, 12.3);
  EXPECT_EQ(to_xml(start), R"(<blockProgress id="bml1:start" globalTime="12.3000"/>)");
  start.character = "Max";
  EXPECT_EQ(to_xml(start), R"(<blockProgress id="bml1:start" globalTime="12.3000" characterId="Max"/>)");

  Feedback sync = make(Feedback::Kind::kSyncPointProgress, "bml1:g1:stroke", 1.25, 13.55);
  EXPECT_EQ(to_xml(sync), R"(<syncPointProgress id="bml1:g1:stroke" time="1.2500" globalTime="13.5500"/>)");

  Feedback warning = make(Feedback::Kind::kWarning, "bml1:g1", 0, 0, "no lexeme <FOO> & \"bar\"");
  warning.warning = WarningType::kCannotCreateBehavior;
  EXPECT_EQ(to_xml(warning),
            R"(<warningFeedback id="bml1:g1" type="CANNOT_CREATE_BEHAVIOR">no lexeme &lt;FOO&gt; &amp; "bar")"
            R"(</warningFeedback>)");
}

Block two_behaviours() {
  Block block;
  block.id = "bml1";
  Behavior speech;
  speech.kind = BehaviorKind::kSpeech;
  speech.id = "speech1";
  speech.text.push_back({TextItem::Kind::kSync, "here", {}});
  Behavior nod;
  nod.kind = BehaviorKind::kHead;
  nod.id = "nod1";
  nod.timing.push_back({"stroke", SyncRef{"", "speech1", "here", 0.0, {}}});
  block.behaviors = {speech, nod};
  return block;
}

Schedule scheduled(const Block& block) {
  const std::vector<Layout> layouts = {
      Layout{{{1.0, 1.0, 1.0}, {1.0, 1.0, 1.0}}},
      Layout{{{0.3, 0.3, 0.3}, {0, 0, 0}, {0.1, 0.1, 0.1}, {0.1, 0.1, 0.1}, {0, 0, 0}, {0.4, 0.4, 0.4}}}};
  return schedule(block, layouts);
}

TEST(Feedback, ABlocksProgressIsInTimeOrderFromStartToEnd) {
  const Block block = two_behaviours();
  const Schedule s = scheduled(block);
  ASSERT_TRUE(s.warnings.empty());
  const auto feedback = progress(block, s, 10.0);
  std::vector<std::string> ids;
  for (const auto& f : feedback) ids.push_back(f.id);
  const std::vector<std::string> expected = {"bml1:start",       "bml1:speech1:start",    "bml1:nod1:start",
                                             "bml1:nod1:ready",  "bml1:nod1:strokeStart", "bml1:speech1:here",
                                             "bml1:nod1:stroke", "bml1:nod1:strokeEnd",   "bml1:nod1:relax",
                                             "bml1:nod1:end",    "bml1:speech1:end",      "bml1:end"};
  EXPECT_EQ(ids, expected);
  for (std::size_t i = 1; i < feedback.size(); ++i) {
    EXPECT_LE(feedback[i - 1].global_time, feedback[i].global_time) << feedback[i].id;
  }
  EXPECT_DOUBLE_EQ(feedback.front().global_time, 10.0);
  EXPECT_DOUBLE_EQ(feedback[5].time, 1.0);  // speech1:here
  EXPECT_DOUBLE_EQ(feedback[5].global_time, 11.0);
  EXPECT_DOUBLE_EQ(feedback.back().global_time, 12.0);
}

TEST(Feedback, TheDocumentHoldsEveryElementInOrder) {
  const Block block = two_behaviours();
  auto feedback = progress(block, scheduled(block), 0.0);
  feedback.insert(feedback.begin() + 1, make(Feedback::Kind::kWarning, "bml1:nod1", 0.0, 0.0, "a warning"));
  const std::string xml = feedback_document(feedback);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(xml.c_str()));
  const auto root = doc.child("feedback");
  EXPECT_STREQ(root.attribute("xmlns").value(), "http://www.bml-initiative.org/bml/bml-1.0");
  std::size_t i = 0;
  for (const auto& e : root.children()) {
    ASSERT_LT(i, feedback.size());
    EXPECT_STREQ(e.attribute("id").value(), feedback[i].id.c_str());
    ++i;
  }
  EXPECT_EQ(i, feedback.size());
  EXPECT_STREQ(root.child("warningFeedback").attribute("type").value(), "IMPOSSIBLE_TO_SCHEDULE");
}

TEST(Feedback, APredictionNamesEveryDefaultSyncPointWithItsPlannedTime) {
  const Block block = two_behaviours();
  const Feedback p = prediction(block, scheduled(block), 5.0);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(to_xml(p).c_str()));
  const auto bml = doc.child("predictionFeedback").child("bml");
  EXPECT_STREQ(bml.attribute("id").value(), "bml1");
  EXPECT_STREQ(bml.attribute("globalStart").value(), "5.0000");
  EXPECT_STREQ(bml.attribute("globalEnd").value(), "7.0000");
  const auto nod = bml.find_child_by_attribute("id", "nod1");
  EXPECT_STREQ(nod.name(), "head");
  EXPECT_STREQ(nod.attribute("stroke").value(), "1.0000");
  EXPECT_STREQ(nod.attribute("start").value(), "0.6000");
  const auto speech = bml.find_child_by_attribute("id", "speech1");
  EXPECT_STREQ(speech.attribute("end").value(), "2.0000");
  EXPECT_TRUE(speech.attribute("here").empty());
}

}  // namespace
}  // namespace coverbal::bml
