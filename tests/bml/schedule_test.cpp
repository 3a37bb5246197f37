// The BML block scheduler: sync references, constraints, stretching, warnings and the shift (bml/schedule.h).
#include "bml/schedule.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace coverbal::bml {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

SyncRef ref(std::string behavior, std::string sync, double offset = 0.0, std::string block = "") {
  return SyncRef{std::move(block), std::move(behavior), std::move(sync), offset, {}};
}
SyncRef at(double seconds) { return SyncRef{"", "", "", seconds, {}}; }

Behavior speech(std::string id, std::vector<std::string> marks, std::vector<SyncAttribute> timing = {}) {
  Behavior b;
  b.kind = BehaviorKind::kSpeech;
  b.id = std::move(id);
  b.timing = std::move(timing);
  for (auto& m : marks) b.text.push_back({TextItem::Kind::kSync, std::move(m), {}});
  return b;
}

Behavior motion(BehaviorKind kind, std::string id, std::vector<SyncAttribute> timing = {}) {
  Behavior b;
  b.kind = kind;
  b.id = std::move(id);
  b.timing = std::move(timing);
  return b;
}

// A speech whose marks lie at the given times and which lasts `duration`: rigid.
Layout speech_layout(std::vector<double> marks, double duration) {
  Layout l;
  double t = 0.0;
  for (double m : marks) {
    l.segments.push_back({m - t, m - t, m - t});
    t = m;
  }
  l.segments.push_back({duration - t, duration - t, duration - t});
  return l;
}

// A gesture: preparation 0.4 s (0.2..1), holds before and after the stroke 0 (as long as asked), stroke 0.3 s
// around its peak, retraction 0.5 s (0.3..1).
Layout gesture_layout() {
  return Layout{{{0.4, 0.2, 1.0},
                 {0.0, 0.0, kInf},
                 {0.15, 0.15, 0.15},
                 {0.15, 0.15, 0.15},
                 {0.0, 0.0, kInf},
                 {0.5, 0.3, 1.0}}};
}

Block named(std::string id) {
  Block b;
  b.id = std::move(id);
  return b;
}

double t(const Schedule& s, const Block& b, std::string_view behavior, std::string_view sync) {
  const auto v = s.time(b, behavior, sync);
  EXPECT_TRUE(v.has_value()) << behavior << ":" << sync;
  return v.value_or(std::nan(""));
}

TEST(Schedule, AnUnconstrainedSpeechStartsAtZeroWithItsMarksWhereTheSynthesizerPutThem) {
  Block block = named("bml1");
  block.behaviors.push_back(speech("s1", {"a", "b"}));
  const std::vector<Layout> layouts = {speech_layout({0.5, 1.25}, 2.0)};
  const Schedule s = schedule(block, layouts);
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_DOUBLE_EQ(t(s, block, "s1", "start"), 0.0);
  EXPECT_DOUBLE_EQ(t(s, block, "s1", "a"), 0.5);
  EXPECT_DOUBLE_EQ(t(s, block, "s1", "b"), 1.25);
  EXPECT_DOUBLE_EQ(t(s, block, "s1", "end"), 2.0);
  EXPECT_DOUBLE_EQ(s.shift, 0.0);
}

TEST(Schedule, AStrokeOnASpeechMarkWithTheSpeechAtANumber) {
  // asap/chunking's first block: speech1 start="5", g1 stroke="speech1:chunk".
  Block block = named("bml1");
  block.behaviors.push_back(speech("speech1", {"chunk"}, {{"start", at(5.0)}}));
  block.behaviors.push_back(motion(BehaviorKind::kGesture, "g1", {{"stroke", ref("speech1", "chunk")}}));
  const std::vector<Layout> layouts = {speech_layout({1.4}, 1.6), gesture_layout()};
  const Schedule s = schedule(block, layouts);
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_DOUBLE_EQ(t(s, block, "speech1", "start"), 5.0);
  EXPECT_DOUBLE_EQ(t(s, block, "speech1", "chunk"), 6.4);
  EXPECT_DOUBLE_EQ(t(s, block, "g1", "stroke"), 6.4);
  EXPECT_NEAR(t(s, block, "g1", "start"), 6.4 - 0.15 - 0.4, 1e-12);  // preferred spacing around the pin
  EXPECT_NEAR(t(s, block, "g1", "end"), 6.4 + 0.15 + 0.5, 1e-12);
}

TEST(Schedule, ChainsOfOffsetsAndTheShiftThatKeepsEverythingAfterZero) {
  // core/testspeechgestures.xml as its block writes it.
  Block block = named("bml1");
  block.behaviors.push_back(speech("welkom", {"deicticheart1", "beat1b1"}));
  block.behaviors.push_back(
      motion(BehaviorKind::kGesture, "g1",
             {{"start", ref("welkom", "deicticheart1")}, {"end", ref("welkom", "deicticheart1", 2.0)}}));
  block.behaviors.push_back(motion(BehaviorKind::kGesture, "relaxleft",
                                   {{"start", ref("g1", "end", 0.5)}, {"end", ref("g1", "end", 2.8)}}));
  block.behaviors.push_back(motion(BehaviorKind::kGesture, "transleft",
                                   {{"start", ref("g1", "start", -2.0)}, {"end", ref("g1", "start")}}));
  const std::vector<Layout> layouts = {speech_layout({0.0, 9.0}, 14.0), gesture_layout(), gesture_layout(),
                                       gesture_layout()};
  const Schedule s = schedule(block, layouts);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front().text;
  EXPECT_DOUBLE_EQ(s.shift, 2.0);
  EXPECT_DOUBLE_EQ(t(s, block, "transleft", "start"), 0.0);
  EXPECT_DOUBLE_EQ(t(s, block, "transleft", "end"), 2.0);
  EXPECT_DOUBLE_EQ(t(s, block, "g1", "start"), 2.0);
  EXPECT_DOUBLE_EQ(t(s, block, "welkom", "deicticheart1"), 2.0);
  EXPECT_DOUBLE_EQ(t(s, block, "g1", "end"), 4.0);
  EXPECT_DOUBLE_EQ(t(s, block, "relaxleft", "start"), 4.5);
  EXPECT_DOUBLE_EQ(t(s, block, "relaxleft", "end"), 6.8);
  // The holds absorb the stretch: the stroke sits in the middle of g1's long span.
  EXPECT_NEAR(t(s, block, "g1", "strokeStart") - t(s, block, "g1", "ready"),
              t(s, block, "g1", "relax") - t(s, block, "g1", "strokeEnd"), 1e-12);
  EXPECT_NEAR(t(s, block, "g1", "ready") - t(s, block, "g1", "start"), 0.4, 1e-12);
}

TEST(Schedule, TheSpeechAnchorsAConstraintWhicheverWayItIsWritten) {
  // core/testspeech_nodtimedtosyncinverseorder.xml: the nod first, tied to a mark of the speech after it.
  Block block = named("bml1");
  block.behaviors.push_back(motion(BehaviorKind::kHead, "nod1"));
  block.behaviors.push_back(speech("speech1", {"syncstart1"}));
  block.constraints.push_back(Synchronize{{ref("speech1", "syncstart1"), ref("nod1", "start")}, {}});
  const std::vector<Layout> layouts = {gesture_layout(), speech_layout({1.5}, 3.0)};
  const Schedule s = schedule(block, layouts);
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_DOUBLE_EQ(t(s, block, "speech1", "start"), 0.0);
  EXPECT_DOUBLE_EQ(t(s, block, "nod1", "start"), 1.5);
}

TEST(Schedule, ASynchronizeWithOffsetsAndNumbers) {
  Block block = named("bml1");
  block.behaviors.push_back(motion(BehaviorKind::kGesture, "g1"));
  block.behaviors.push_back(motion(BehaviorKind::kHead, "h1"));
  // g1:stroke + 1 = h1:stroke = 3 (seconds).
  block.constraints.push_back(Synchronize{{ref("g1", "stroke", 1.0), ref("h1", "stroke"), at(3.0)}, {}});
  const std::vector<Layout> layouts = {gesture_layout(), gesture_layout()};
  const Schedule s = schedule(block, layouts);
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_DOUBLE_EQ(t(s, block, "g1", "stroke"), 2.0);
  EXPECT_DOUBLE_EQ(t(s, block, "h1", "stroke"), 3.0);
}

TEST(Schedule, AContradictionIsAWarningAndTheFirstTimingStands) {
  Block block = named("bml1");
  block.behaviors.push_back(motion(BehaviorKind::kGesture, "g1", {{"start", at(1.0)}}));
  block.behaviors.push_back(motion(BehaviorKind::kGesture, "g2", {{"start", ref("g1", "start", 0.5)}}));
  block.constraints.push_back(
      Synchronize{{ref("g2", "start"), ref("g1", "start")}, {}});               // 0.5 s apart above
  block.constraints.push_back(Synchronize{{ref("g1", "start"), at(2.0)}, {}});  // 1 s above
  const std::vector<Layout> layouts = {gesture_layout(), gesture_layout()};
  const Schedule s = schedule(block, layouts);
  ASSERT_EQ(s.warnings.size(), 2u);
  for (const auto& w : s.warnings) {
    EXPECT_EQ(w.type, WarningType::kImpossibleToSchedule);
    EXPECT_NE(w.text.find("contradicts"), std::string::npos) << w.text;
  }
  EXPECT_DOUBLE_EQ(t(s, block, "g1", "start"), 1.0);
  EXPECT_DOUBLE_EQ(t(s, block, "g2", "start"), 1.5);
}

TEST(Schedule, AReferenceToNothingIsAWarningAndTheBehaviourIsPlacedUnconstrained) {
  Block block = named("bml1");
  block.behaviors.push_back(motion(BehaviorKind::kGesture, "g1", {{"stroke", ref("nobody", "stroke")}}));
  block.behaviors.push_back(motion(BehaviorKind::kGesture, "g2", {{"stroke", ref("g1", "nosuchsync")}}));
  block.behaviors.push_back(
      motion(BehaviorKind::kGesture, "g3", {{"stroke", ref("g1", "stroke", 0, "bml9")}}));
  const std::vector<Layout> layouts = {gesture_layout(), gesture_layout(), gesture_layout()};
  const Schedule s = schedule(block, layouts);
  ASSERT_EQ(s.warnings.size(), 3u);
  EXPECT_EQ(s.warnings[0].id, "bml1:g1");
  EXPECT_NE(s.warnings[0].text.find("no behaviour 'nobody'"), std::string::npos) << s.warnings[0].text;
  EXPECT_NE(s.warnings[1].text.find("no sync point 'nosuchsync'"), std::string::npos) << s.warnings[1].text;
  EXPECT_NE(s.warnings[2].text.find("bml9:g1:stroke, which is not scheduled"), std::string::npos);
  for (const char* id : {"g1", "g2", "g3"}) EXPECT_DOUBLE_EQ(t(s, block, id, "start"), 0.0) << id;
}

TEST(Schedule, AnotherBlocksSyncPointPlacesThisOne) {
  // asap/chunking: bml2's g1 begins as bml1's g1 relaxes (bml1:g1:relax at 10 s on the realizer's clock).
  Block block = named("bml2");
  block.behaviors.push_back(
      motion(BehaviorKind::kGesture, "g1", {{"start", ref("g1", "relax", 0.0, "bml1")}}));
  const std::vector<Layout> layouts = {gesture_layout()};
  ScheduleContext context;
  context.block_start = 8.0;
  context.external = [](std::string_view block, std::string_view behavior,
                        std::string_view sync) -> std::optional<double> {
    if (block == "bml1" && behavior == "g1" && sync == "relax") return 10.0;
    return std::nullopt;
  };
  const Schedule s = schedule(block, layouts, context);
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_DOUBLE_EQ(t(s, block, "g1", "start"), 2.0);
}

TEST(Schedule, NumbersTooCloseAreMetAndTheBehaviourIsNotPerformed) {
  Block block = named("bml1");
  // The preparation, stroke and retraction need at least 0.2 + 0.3 + 0.3 = 0.8 s; the block's numbers say
  // 0.1 s: they are the author's, so both hold, and the gesture is marked too short to be performed.
  block.behaviors.push_back(motion(BehaviorKind::kGesture, "g1", {{"start", at(1.0)}, {"end", at(1.1)}}));
  const std::vector<Layout> layouts = {gesture_layout()};
  const Schedule s = schedule(block, layouts);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].text.find("too close for it to be performed"), std::string::npos)
      << s.warnings[0].text;
  EXPECT_TRUE(s.behaviors[0].too_short);
  EXPECT_DOUBLE_EQ(t(s, block, "g1", "start"), 1.0);
  EXPECT_NEAR(t(s, block, "g1", "end"), 1.1, 1e-12);
  const auto& times = s.behaviors[0].times;
  EXPECT_TRUE(std::is_sorted(times.begin(), times.end()));
}

TEST(Schedule, NumbersTooFarApartForABehaviourAreAWarningAndItIsPerformedAsNearAsItAllows) {
  Block block = named("bml1");
  // A speech of 1.1 s (held by at most 0.5 s) between 1 and 3: it keeps its start and lasts 1.6 s.
  block.behaviors.push_back(speech("s", {}, {{"start", at(1.0)}, {"end", at(3.0)}}));
  Layout layout = speech_layout({}, 1.1);
  layout.segments[0].max += 0.5;
  const std::vector<Layout> layouts = {layout};
  const Schedule s = schedule(block, layouts);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].text.find("cannot be"), std::string::npos) << s.warnings[0].text;
  EXPECT_FALSE(s.behaviors[0].too_short);
  EXPECT_DOUBLE_EQ(t(s, block, "s", "start"), 1.0);
  EXPECT_NEAR(t(s, block, "s", "end"), 2.6, 1e-12);
}

TEST(Schedule, PinsTooCloseThroughReferencesGiveAWarningAndTheNearestTiming) {
  Block block = named("bml1");
  // The end is tied to the end of a speech, which its synthesis times, not a number: the nearest timing
  // the gesture allows, the earlier pin met.
  block.behaviors.push_back(speech("s", {}, {{"start", at(0.0)}}));
  block.behaviors.push_back(
      motion(BehaviorKind::kGesture, "g1", {{"start", at(1.0)}, {"end", ref("s", "end")}}));
  const std::vector<Layout> layouts = {speech_layout({}, 1.1), gesture_layout()};
  const Schedule s = schedule(block, layouts);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].text.find("cannot be"), std::string::npos);
  EXPECT_FALSE(s.behaviors[1].too_short);
  EXPECT_DOUBLE_EQ(t(s, block, "g1", "start"), 1.0);
  EXPECT_NEAR(t(s, block, "g1", "end"), 1.8, 1e-12);
}

TEST(Schedule, FiniteSegmentsShareASqueezeByTheirRoom) {
  Block block = named("bml1");
  // start..ready prefers 0.4 (min 0.2): asked for 0.3, it gives exactly that.
  block.behaviors.push_back(motion(BehaviorKind::kGesture, "g1", {{"start", at(1.0)}, {"ready", at(1.3)}}));
  const std::vector<Layout> layouts = {gesture_layout()};
  const Schedule s = schedule(block, layouts);
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_DOUBLE_EQ(t(s, block, "g1", "ready"), 1.3);
  EXPECT_NEAR(t(s, block, "g1", "stroke"), 1.3 + 0.15, 1e-12);
}

TEST(Schedule, PinsOutOfOrderGiveAWarning) {
  Block block = named("bml1");
  block.behaviors.push_back(motion(BehaviorKind::kGesture, "g1", {{"start", at(5.0)}, {"end", at(2.0)}}));
  const std::vector<Layout> layouts = {gesture_layout()};
  const Schedule s = schedule(block, layouts);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].text.find("would come before"), std::string::npos);
  EXPECT_DOUBLE_EQ(t(s, block, "g1", "start"), 5.0);
  EXPECT_GT(t(s, block, "g1", "end"), 5.0);
}

TEST(Schedule, AMissingLayoutIsAWarningNotACrash) {
  Block block = named("bml1");
  block.behaviors.push_back(motion(BehaviorKind::kGesture, "g1", {{"start", at(1.0)}}));
  block.behaviors.push_back(speech("s1", {"m"}));
  const std::vector<Layout> layouts = {Layout{{{1.0, 1.0, 1.0}}}};  // wrong size for g1, none for s1
  const Schedule s = schedule(block, layouts);
  EXPECT_EQ(s.warnings.size(), 2u);
  EXPECT_DOUBLE_EQ(t(s, block, "g1", "end"), 1.0);
  EXPECT_DOUBLE_EQ(t(s, block, "s1", "end"), 0.0);
}

TEST(Schedule, ALongChainIsTimedInOrder) {
  // Each gesture starts as the one before ends: a long block is scheduled without trouble.
  Block block = named("bml1");
  constexpr int kCount = 2000;
  for (int i = 0; i < kCount; ++i) {
    std::vector<SyncAttribute> timing;
    if (i > 0) timing.push_back({"start", ref("g" + std::to_string(i - 1), "end")});
    block.behaviors.push_back(motion(BehaviorKind::kGesture, "g" + std::to_string(i), std::move(timing)));
  }
  const std::vector<Layout> layouts(kCount, gesture_layout());
  const Schedule s = schedule(block, layouts);
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_NEAR(t(s, block, "g1999", "end"), kCount * 1.2, 1e-6);
}

}  // namespace
}  // namespace coverbal::bml
