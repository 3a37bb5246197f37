// The data model's helpers: sync points per kind, names, lookups.
#include "bml/block.h"

#include <gtest/gtest.h>

#include "bml/behaviors.h"

namespace coverbal::bml {
namespace {

std::vector<std::string> syncs(BehaviorKind kind) {
  const auto s = default_sync_points(kind);
  return {s.begin(), s.end()};
}

TEST(BmlBlock, DefaultSyncPointsFollowTheStandard) {
  const std::vector<std::string> stroke = {"start",     "ready", "strokeStart", "stroke",
                                           "strokeEnd", "relax", "end"};
  for (const auto k :
       {BehaviorKind::kGesture, BehaviorKind::kPointing, BehaviorKind::kHead, BehaviorKind::kMurmlGesture}) {
    EXPECT_EQ(syncs(k), stroke) << to_string(k);
  }
  const std::vector<std::string> hold = {"start", "ready", "relax", "end"};
  EXPECT_EQ(syncs(BehaviorKind::kGaze), hold);
  EXPECT_EQ(syncs(BehaviorKind::kPosture), hold);
  const std::vector<std::string> face = {"start", "attackPeak", "relax", "end"};
  for (const auto k : {BehaviorKind::kFaceLexeme, BehaviorKind::kFaceFacs, BehaviorKind::kMurmlFace}) {
    EXPECT_EQ(syncs(k), face) << to_string(k);
  }
  const std::vector<std::string> start_end = {"start", "end"};
  for (const auto k : {BehaviorKind::kSpeech, BehaviorKind::kGazeShift, BehaviorKind::kPostureShift,
                       BehaviorKind::kFaceShift, BehaviorKind::kHeadDirectionShift, BehaviorKind::kLocomotion,
                       BehaviorKind::kWait, BehaviorKind::kActivate, BehaviorKind::kInterrupt,
                       BehaviorKind::kParameterValueChange, BehaviorKind::kExtension}) {
    EXPECT_EQ(syncs(k), start_end) << to_string(k);
  }
}

TEST(BmlBlock, NamesAreTheElements) {
  EXPECT_EQ(to_string(BehaviorKind::kFaceLexeme), "faceLexeme");
  EXPECT_EQ(to_string(BehaviorKind::kParameterValueChange), "parametervaluechange");
  EXPECT_EQ(to_string(BehaviorKind::kMurmlGesture), "murmlgesture");
  EXPECT_EQ(to_string(BehaviorKind::kExtension), "extension");
  for (const BehaviorSpec& s : behavior_specs()) EXPECT_EQ(&behavior_spec(s.kind), &s);
}

TEST(BmlBlock, SpeechSyncPointsHoldItsMarksBetweenStartAndEnd) {
  Behavior speech;
  speech.kind = BehaviorKind::kSpeech;
  speech.text = {{TextItem::Kind::kWord, "Hello", {}},
                 {TextItem::Kind::kSync, "s1", {}},
                 {TextItem::Kind::kWord, "world", {}},
                 {TextItem::Kind::kSync, "s2", {}}};
  EXPECT_EQ(speech.sync_points(), (std::vector<std::string>{"start", "s1", "s2", "end"}));
  Behavior gaze;
  gaze.kind = BehaviorKind::kGaze;
  EXPECT_EQ(gaze.sync_points(), syncs(BehaviorKind::kGaze));
}

TEST(BmlBlock, LooksUpAttributesAndBehaviours) {
  Block b;
  b.behaviors.resize(2);
  b.behaviors[0].id = "g1";
  b.behaviors[1].id = "speech1";
  b.behaviors[1].attributes = {{"lexeme", "BEAT", {}}, {"mode", "LEFT_HAND", {}}};
  EXPECT_EQ(b.behavior("speech1"), &b.behaviors[1]);
  EXPECT_EQ(b.behavior("g2"), nullptr);
  ASSERT_NE(b.behaviors[1].attribute("mode"), nullptr);
  EXPECT_EQ(b.behaviors[1].attribute("mode")->value, "LEFT_HAND");
  EXPECT_EQ(b.behaviors[1].attribute("amount"), nullptr);
  EXPECT_NE(attribute_spec(BehaviorKind::kGaze, "influence"), nullptr);
  EXPECT_EQ(attribute_spec(BehaviorKind::kGaze, "mode"), nullptr);
}

}  // namespace
}  // namespace coverbal::bml
