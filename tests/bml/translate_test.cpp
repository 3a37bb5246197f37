// A scheduled block as the utterance the production model performs (bml/translate.h), and the feedback of
// its performance from the engine's events (bml/block_feedback.h).
#include "bml/translate.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../support/builtin.h"
#include "bml/block_feedback.h"
#include "bml/layout.h"
#include "bml/reader.h"
#include "bml/schedule.h"

namespace coverbal::bml {
namespace {

constexpr const char* kBlock = R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1"
    xmlns:murml="http://www.techfak.uni-bielefeld.de/ags/soa/murml">
  <speech id="speech1"><text>Look over there <sync id="s1"/> my friend please.</text></speech>
  <murmlgesture id="g1" stroke="speech1:s1">
    <murml-description><dynamic><keyframing><phase><frame ftime="0.1"><posture>(r_shoulder 3 30 0 0)</posture></frame></phase></keyframing></dynamic></murml-description>
  </murmlgesture>
  <murmlgesture id="g2" start="3">
    <murml-description><dynamic><keyframing><phase><frame ftime="0.1"><posture>(r_shoulder 3 30 0 0)</posture></frame></phase></keyframing></dynamic></murml-description>
  </murmlgesture>
  <head id="h1" lexeme="NOD" start="20"/>
  <wait id="w1" start="0.5" end="1.5"/>
</bml>)";

struct Scheduled {
  Block block;
  Schedule schedule;
  Translation translation;
};

Scheduled scheduled(const char* text) {
  ReadResult r = read(text, "t.xml", builtin::vocabulary());
  EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : spec::to_string(r.diagnostics.front()));
  Scheduled s;
  s.block = r.block;
  std::vector<Layout> layouts;
  for (const Behavior& b : s.block.behaviors) layouts.push_back(estimated_layout(b, LayoutParams{}));
  s.schedule = schedule(s.block, layouts);
  s.translation = translate(s.block, s.schedule, LayoutParams{});
  return s;
}

TEST(Translate, SpeechMarksBecomeTimeTagsAndAStrokeOnAMarkAnAffiliate) {
  const Scheduled s = scheduled(kBlock);
  const spec::Utterance& u = s.translation.utterance;
  EXPECT_EQ(u.kind, spec::DocumentKind::kUtterance);
  std::vector<std::string> tokens;
  for (const spec::Token& t : u.tokens)
    tokens.push_back((t.kind == spec::Token::Kind::kTimeTag ? "#" : "") + t.text);
  // The affiliate ends after the word that follows the mark.
  // Its marks are named by the speech (another speech may have an s1 too).
  EXPECT_EQ(tokens, (std::vector<std::string>{"Look", "over", "there", "#speech1:s1", "my",
                                              "#speech1:s1.affiliate", "friend", "please.", "#speech1:-end"}));
  // Its marks and its end held to the schedule (from the speech's start); the affiliate's tag is the
  // voice's.
  EXPECT_NEAR(*u.tokens[3].at, *s.schedule.time(s.block, "speech1", "s1"), 1e-9);
  EXPECT_FALSE(u.tokens[5].at);
  EXPECT_NEAR(*u.tokens.back().at, *s.schedule.time(s.block, "speech1", "end"), 1e-9);
  ASSERT_EQ(u.gestures.size(), 2u);
  EXPECT_EQ(u.gestures[0].id, "g1");
  ASSERT_TRUE(u.gestures[0].affiliate);
  EXPECT_EQ(u.gestures[0].affiliate->onset, "speech1:s1");
  EXPECT_EQ(u.gestures[0].affiliate->end, "speech1:s1.affiliate");
  EXPECT_FALSE(u.gestures[0].timing);
  // g2 is timed by the schedule: its stroke after a preparation from 3 s.
  ASSERT_TRUE(u.gestures[1].timing);
  EXPECT_NEAR(u.gestures[1].timing->onset, *s.schedule.time(s.block, "g2", "strokeStart"), 1e-9);
  EXPECT_GT(u.gestures[1].timing->onset, 3.0);
  EXPECT_GT(u.gestures[1].timing->end, u.gestures[1].timing->onset);
  EXPECT_EQ(s.translation.speech_starts, std::vector<double>{0.0});
}

TEST(Translate, WhatIsNotPerformedIsAWarningAndFollowsTheClock) {
  const Scheduled s = scheduled(kBlock);
  ASSERT_EQ(s.translation.tracking.size(), 5u);
  EXPECT_EQ(s.translation.tracking[0], Tracking::kSpeech);
  EXPECT_EQ(s.translation.tracking[1], Tracking::kMovement);
  EXPECT_EQ(s.translation.tracking[2], Tracking::kMovement);
  EXPECT_EQ(s.translation.tracking[3], Tracking::kClock);  // no gestuary given
  EXPECT_EQ(s.translation.tracking[4], Tracking::kClock);  // wait: nothing moves
  ASSERT_EQ(s.translation.warnings.size(), 1u);
  EXPECT_EQ(s.translation.warnings[0].id, "bml1:h1");
  EXPECT_EQ(s.translation.warnings[0].type, WarningType::kCannotCreateBehavior);
  EXPECT_GT(s.translation.warnings[0].where.line, 0);
}

TEST(Translate, EachSpeechIsAPhraseInTheOrderTheyAreSpoken) {
  // b2 is written first but spoken second.
  const Scheduled s = scheduled(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b"
    xmlns:murml="http://www.techfak.uni-bielefeld.de/ags/soa/murml">
    <speech id="b2" start="a:end+1"><text>Two <sync id="s1"/> more.</text></speech>
    <speech id="a"><text>One <sync id="s1"/> it.</text></speech>
    <murmlgesture id="g" stroke="b2:s1"><murml-description><dynamic><keyframing><phase><frame ftime="0.1">
    <posture>(r_shoulder 3 30 0 0)</posture></frame></phase></keyframing></dynamic></murml-description>
    </murmlgesture></bml>)");
  EXPECT_EQ(speech_order(s.block, s.schedule), (std::vector<std::size_t>{1, 0}));
  std::vector<std::string> tokens;
  for (const spec::Token& t : s.translation.utterance.tokens) {
    tokens.push_back((t.kind == spec::Token::Kind::kTimeTag ? (t.chunkborder ? "|" : "#") : "") + t.text);
  }
  // The affiliate ends at the speech's end tag, after "more.".
  EXPECT_EQ(tokens, (std::vector<std::string>{"One", "#a:s1", "it.", "|a:-end", "Two", "#b2:s1", "more.",
                                              "#b2:-end"}));
  ASSERT_EQ(s.translation.speech_starts.size(), 2u);
  EXPECT_NEAR(s.translation.speech_starts[1], *s.schedule.time(s.block, "a", "end") + 1.0, 1e-9);
  EXPECT_EQ(s.translation.tracking[0], Tracking::kSpeech);
  EXPECT_EQ(s.translation.tracking[1], Tracking::kSpeech);
  EXPECT_EQ(s.translation.tracking[2], Tracking::kMovement);
  ASSERT_EQ(s.translation.utterance.gestures.size(), 1u);
  EXPECT_EQ(s.translation.utterance.gestures[0].affiliate->onset, "b2:s1");  // bound to b2's words
  EXPECT_EQ(s.translation.utterance.gestures[0].affiliate->end, "b2:-end");
  EXPECT_TRUE(s.translation.warnings.empty());
  EXPECT_EQ(speech_mark_of("b2:s1")->speech, "b2");
  EXPECT_EQ(speech_mark_of("b2:s1")->sync, "s1");
  EXPECT_FALSE(speech_mark_of("s1"));
}

TEST(Translate, ASpeechThatWouldOverlapTheOneBeforeWaitsForItWithAWarning) {
  const Scheduled s = scheduled(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
    <speech id="a"><text>One two three four five.</text></speech>
    <speech id="b2" start="0.5"><text>Two.</text></speech></bml>)");
  ASSERT_EQ(s.translation.warnings.size(), 1u);
  EXPECT_EQ(s.translation.warnings[0].id, "b:b2");
  EXPECT_EQ(s.translation.warnings[0].type, WarningType::kImpossibleToSchedule);
  EXPECT_EQ(s.translation.tracking[1], Tracking::kSpeech);
}

TEST(Translate, LexemesComeFromTheLexiconWhenOneIsGiven) {
  ReadResult r = read(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
    <gesture id="g" lexeme="BEAT"/><gesture id="x" lexeme="NOPE"/></bml>)",
                      "t.xml", builtin::vocabulary());
  ASSERT_TRUE(r.ok());
  std::vector<Layout> layouts;
  for (const Behavior& b : r.block.behaviors) layouts.push_back(estimated_layout(b, LayoutParams{}));
  const Schedule sc = schedule(r.block, layouts);
  const Lexicon lexicon = [](const Behavior& b,
                             std::vector<spec::Diagnostic>& d) -> std::optional<spec::Gesture> {
    if (b.attribute("lexeme")->value == "BEAT") return spec::Gesture{};
    d.push_back({spec::Severity::kWarning, b.where, "unknown lexeme"});
    return std::nullopt;
  };
  const Translation t = translate(r.block, sc, LayoutParams{}, lexicon);
  ASSERT_EQ(t.utterance.gestures.size(), 1u);
  EXPECT_EQ(t.utterance.gestures[0].id, "g");
  EXPECT_EQ(t.gesture[0], 0);
  EXPECT_EQ(t.gesture[1], -1);
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_EQ(t.warnings[0].text, "unknown lexeme");
}

Event event(Event::Kind kind, double t) {
  Event e;
  e.kind = kind;
  e.time = t;
  e.utterance = 7;
  return e;
}

Event phase(Event::Kind kind, GesturePhase p, double t, const char* gesture) {
  Event e = event(kind, t);
  e.phase = p;
  e.gesture = gesture;
  return e;
}

std::vector<std::string> ids(const std::vector<Feedback>& f) {
  std::vector<std::string> out;
  for (const Feedback& x : f) out.push_back(x.id);
  return out;
}

TEST(BlockFeedback, TheEnginesEventsBecomeProgressInOrderOnTheBlocksClock) {
  Scheduled s = scheduled(kBlock);
  BlockFeedback fb(s.block, s.schedule, s.translation.tracking, 0.3);
  std::vector<Feedback> out;
  fb.on_event(event(Event::Kind::kUtteranceStart, 10.0), out);
  // The plan, then the start.
  ASSERT_EQ(ids(out), (std::vector<std::string>{"bml1", "bml1:start"}));
  EXPECT_EQ(out[0].kind, Feedback::Kind::kPrediction);
  EXPECT_NE(out[0].text.find("globalStart=\"10.0000\""), std::string::npos) << out[0].text;
  EXPECT_EQ(out[1].global_time, 10.0);
  out.clear();
  Event speech = event(Event::Kind::kSpeechStart, 10.0);
  auto clip = std::make_shared<SpeechClip>();
  clip->start = 10.0;
  clip->sample_rate = 100;
  clip->samples.assign(250, 0);  // 2.5 s
  speech.speech = clip;
  fb.on_event(speech, out);
  fb.on_event(phase(Event::Kind::kPhaseStart, GesturePhase::kPreparation, 10.1, "g1"), out);
  fb.on_time(10.5, out);  // the wait's start (0.5)
  Event mark = event(Event::Kind::kMark, 10.6);
  mark.text = "speech1:s1";
  fb.on_event(mark, out);
  fb.on_event(phase(Event::Kind::kPhaseEnd, GesturePhase::kPreparation, 10.4, "g1"), out);
  fb.on_event(phase(Event::Kind::kPhaseStart, GesturePhase::kStroke, 10.4, "g1"), out);
  fb.on_time(10.8, out);  // the stroke, 0.3 s after its start
  // No retraction: the movement went on into the next; its rest follows at the end.
  fb.on_time(11.6, out);  // the wait's end (1.5)
  fb.on_time(12.6, out);  // the speech's last sample at 12.5
  EXPECT_EQ(ids(out), (std::vector<std::string>{"bml1:speech1:start", "bml1:g1:start", "bml1:w1:start",
                                                "bml1:speech1:s1", "bml1:g1:ready", "bml1:g1:strokeStart",
                                                "bml1:g1:stroke", "bml1:w1:end", "bml1:speech1:end"}));
  EXPECT_NEAR(out[6].time, 0.7, 1e-9);  // stroke: 10.4 + 0.3, on the block's clock
  EXPECT_NEAR(out[6].global_time, 10.7, 1e-9);
  EXPECT_NEAR(out[8].global_time, 12.5, 1e-9);
  out.clear();
  fb.on_event(event(Event::Kind::kUtteranceDone, 13.0), out);
  // g1's rest where it last said something, g2 (never moved) at the end; the nod, followed by the clock, is
  // not due before 30 s, and the block ends only after it.
  std::vector<std::string> rest = ids(out);
  EXPECT_FALSE(fb.ended());
  EXPECT_EQ(std::count(rest.begin(), rest.end(), "bml1:g1:end"), 1);
  EXPECT_EQ(std::count(rest.begin(), rest.end(), "bml1:g1:strokeStart"), 0);
  EXPECT_EQ(std::count(rest.begin(), rest.end(), "bml1:g2:relax"), 1);
  EXPECT_EQ(std::count(rest.begin(), rest.end(), "bml1:h1:start"), 0);
  out.clear();
  fb.on_time(29.0, out);
  EXPECT_TRUE(out.empty());
  fb.on_time(40.0, out);
  rest = ids(out);
  ASSERT_EQ(rest.size(), 8u);
  EXPECT_EQ(rest.front(), "bml1:h1:start");
  EXPECT_NEAR(out.front().time, 20.0, 1e-9);
  EXPECT_EQ(rest.back(), "bml1:end");
  EXPECT_TRUE(fb.ended());
  out.clear();
  fb.on_event(event(Event::Kind::kUtteranceDone, 14.0), out);
  EXPECT_TRUE(out.empty());  // ended once
}

TEST(BlockFeedback, ARetractionGivesRelaxAndEnd) {
  Scheduled s = scheduled(kBlock);
  BlockFeedback fb(s.block, s.schedule, s.translation.tracking, 0.3);
  std::vector<Feedback> out;
  fb.on_event(event(Event::Kind::kUtteranceStart, 0.0), out);
  fb.on_event(phase(Event::Kind::kPhaseStart, GesturePhase::kPreparation, 3.0, "g2"), out);
  fb.on_event(phase(Event::Kind::kPhaseEnd, GesturePhase::kPreparation, 3.5, "g2"), out);
  fb.on_event(phase(Event::Kind::kPhaseStart, GesturePhase::kStroke, 3.5, "g2"), out);
  fb.on_event(phase(Event::Kind::kPhaseEnd, GesturePhase::kStroke, 3.6, "g2"), out);  // shorter than 0.3
  fb.on_event(phase(Event::Kind::kPhaseStart, GesturePhase::kHold, 3.6, "g2"), out);
  fb.on_event(phase(Event::Kind::kPhaseStart, GesturePhase::kRetraction, 4.0, "g2"), out);
  fb.on_event(phase(Event::Kind::kPhaseEnd, GesturePhase::kRetraction, 4.5, "g2"), out);
  std::vector<std::string> g2;
  std::vector<double> times;
  for (const Feedback& f : out) {
    if (f.id.rfind("bml1:g2:", 0) == 0) {
      g2.push_back(f.id.substr(8));
      times.push_back(f.time);
    }
  }
  EXPECT_EQ(
      g2, (std::vector<std::string>{"start", "ready", "strokeStart", "stroke", "strokeEnd", "relax", "end"}));
  EXPECT_EQ(times, (std::vector<double>{3.0, 3.5, 3.5, 3.6, 3.6, 4.0, 4.5}));
}

TEST(BlockFeedback, AMovementThatGoesStraightOnIntoTheNextEndsAsTheNextPrepares) {
  Scheduled s = scheduled(kBlock);
  BlockFeedback fb(s.block, s.schedule, s.translation.tracking, 0.3);
  std::vector<Feedback> out;
  fb.on_event(event(Event::Kind::kUtteranceStart, 0.0), out);
  auto on_arm = [](Event e) {
    e.arm = "right_arm";
    return e;
  };
  fb.on_event(on_arm(phase(Event::Kind::kPhaseStart, GesturePhase::kPreparation, 1.0, "g1")), out);
  fb.on_event(on_arm(phase(Event::Kind::kPhaseStart, GesturePhase::kStroke, 1.4, "g1")), out);
  fb.on_event(on_arm(phase(Event::Kind::kPhaseStart, GesturePhase::kHold, 1.8, "g1")), out);
  fb.on_event(on_arm(phase(Event::Kind::kPhaseEnd, GesturePhase::kHold, 2.5, "g1")), out);
  out.clear();
  // No retraction: g2's preparation takes the arm over.
  fb.on_event(on_arm(phase(Event::Kind::kPhaseStart, GesturePhase::kPreparation, 2.5, "g2")), out);
  ASSERT_EQ(ids(out), (std::vector<std::string>{"bml1:g1:end", "bml1:g2:start"}));
  EXPECT_NEAR(out[0].time, 2.5, 1e-9);
}

TEST(BlockFeedback, ATwoHandedMovementEndsWithItsLastArm) {
  Scheduled s = scheduled(kBlock);
  BlockFeedback fb(s.block, s.schedule, s.translation.tracking, 0.3);
  std::vector<Feedback> out;
  fb.on_event(event(Event::Kind::kUtteranceStart, 0.0), out);
  for (const char* arm : {"right_arm", "left_arm"}) {
    Event e = phase(Event::Kind::kPhaseStart, GesturePhase::kPreparation, 1.0, "g2");
    e.arm = arm;
    fb.on_event(e, out);
  }
  for (const char* arm : {"right_arm", "left_arm"}) {
    Event e = phase(Event::Kind::kPhaseStart, GesturePhase::kRetraction, 2.0, "g2");
    e.arm = arm;
    fb.on_event(e, out);
  }
  out.clear();
  Event right = phase(Event::Kind::kPhaseEnd, GesturePhase::kRetraction, 2.4, "g2");
  right.arm = "right_arm";
  fb.on_event(right, out);
  EXPECT_TRUE(out.empty());  // the left arm still retracts
  Event left = phase(Event::Kind::kPhaseEnd, GesturePhase::kRetraction, 2.6, "g2");
  left.arm = "left_arm";
  fb.on_event(left, out);
  ASSERT_EQ(ids(out), (std::vector<std::string>{"bml1:g2:end"}));
  EXPECT_NEAR(out[0].time, 2.6, 1e-9);
}

}  // namespace
}  // namespace coverbal::bml
