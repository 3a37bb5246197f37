// BML blocks performed by the engine (Engine::submit_bml): the feedback comes as kBmlFeedback events from
// the performance itself, each element ready to send, on the engine's clock.
#include <coverbal/engine.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "../support/alloc_counter.h"
#include "../support/builtin.h"
#include "bml_engine_util.h"
#include "body/pose.h"
#include "speech/recent.h"

namespace coverbal {
namespace {

using test::feedback;
using test::find;
using test::run_to_idle;
using test::run_until;

int joint_index(const Engine& e, std::string_view name) {
  const auto names = e.joint_names();
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] == name) return static_cast<int>(k);
  }
  return -1;
}

// The yaw (degrees, positive to the agent's left) of a joint's local rotation.
double yaw(const Engine& e, std::string_view joint) {
  const JointRotation q = e.joint_rotations()[static_cast<std::size_t>(joint_index(e, joint))];
  // The rotated z axis: (2(xz + wy), ., 1 - 2(x^2 + y^2)).
  const double x = 2.0 * (q.x * q.z + q.w * q.y), z = 1.0 - 2.0 * (q.x * q.x + q.y * q.y);
  return std::atan2(x, z) * 180.0 / 3.14159265358979;
}

constexpr const char* kSpeech = R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1">
  <speech id="speech1"><text>Welcome <sync id="s1"/> ladies and gentlemen!</text></speech>
</bml>)";

TEST(EngineBml, ASpeechBlockReportsItsStartItsMarksAndItsEndAsTheyAreSpoken) {
  Engine e;
  const SubmitResult r = e.submit_bml(kSpeech, "speech.xml");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.diagnostics.empty());
  const std::vector<Event> events = run_to_idle(e);
  const auto f = feedback(events);
  std::vector<std::string> ids;
  for (const Event* x : f) ids.push_back(x->bml_id);
  EXPECT_EQ(ids, (std::vector<std::string>{"bml1", "bml1:start", "bml1:speech1:start", "bml1:speech1:s1",
                                           "bml1:speech1:end", "bml1:end"}));
  // The prediction as the block begins: every sync point as scheduled.
  EXPECT_EQ(f[0]->text.rfind("<predictionFeedback", 0), 0u) << f[0]->text;
  EXPECT_NE(f[0]->text.find("<speech id=\"speech1\" start=\"0.0000\""), std::string::npos) << f[0]->text;
  // On the clock of the speech itself: its start, its mark's event, its last sample.
  double speech_start = -1, mark = -1, speech_end = -1;
  for (const Event& x : events) {
    if (x.kind == Event::Kind::kSpeechStart) {
      speech_start = x.time;
      speech_end = x.speech->end();
    }
    if (x.kind == Event::Kind::kMark && x.text == "speech1:s1") mark = x.time;  // named by its speech
  }
  EXPECT_DOUBLE_EQ(find(f, "bml1:speech1:start")->time, speech_start);
  EXPECT_DOUBLE_EQ(find(f, "bml1:speech1:s1")->time, mark);
  EXPECT_DOUBLE_EQ(find(f, "bml1:speech1:end")->time, speech_end);
  EXPECT_NEAR(speech_start - find(f, "bml1:start")->time, 0.0, 1e-9);  // speech1 starts with the block
  EXPECT_GT(mark, speech_start + 0.2);                                 // after "Welcome"
  // The elements, ready to send.
  EXPECT_NE(find(f, "bml1:speech1:s1")->text.find("<syncPointProgress id=\"bml1:speech1:s1\""),
            std::string::npos);
  EXPECT_NE(find(f, "bml1:end")->text.find("<blockProgress id=\"bml1:end\""), std::string::npos);
  // Feedback arrives in time order with the rest.
  EXPECT_TRUE(std::is_sorted(events.begin(), events.end(),
                             [](const Event& a, const Event& b) { return a.time < b.time; }));
}

// Its timing is synthesized when the block is submitted, and its chunk planned with the same request: one
// synthesis serves both (speech/recent.h).
TEST(EngineBml, ASpeechIsSynthesizedOnceForItsTimingAndItsPerformance) {
  speech::recent_phrases().clear();
  Engine e;
  ASSERT_TRUE(e.submit_bml(kSpeech, "speech.xml").ok());
  run_to_idle(e);
  const auto counts = speech::recent_phrases().counts();
  EXPECT_EQ(counts.misses, 1u);
  EXPECT_EQ(counts.hits, 1u);
}

// On the wall clock a block with speech begins once its chunk is planned on the engine's thread; on_planned
// says when, so that the frame which begins it can run at once.
TEST(EngineBml, OnPlannedSaysWhenAChunkCanBegin) {
  std::mutex m;
  std::condition_variable cv;
  int planned = 0;
  EngineOptions o;
  o.clock = Clock::kWall;
  o.on_planned = [&] {
    std::lock_guard lock(m);
    ++planned;
    cv.notify_all();
  };
  Engine e(o);
  ASSERT_TRUE(e.submit_bml(kSpeech, "speech.xml").ok());
  std::vector<std::string> ids;
  for (const Event& x : e.poll_events()) ids.push_back(x.bml_id);
  EXPECT_EQ(std::count(ids.begin(), ids.end(), "bml1:start"), 0) << "not before it is planned";
  {
    std::unique_lock lock(m);
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(60), [&] { return planned > 0; }));
  }
  // The first frame after it begins the block.
  ASSERT_TRUE(e.update());
  ids.clear();
  for (const Event& x : e.poll_events()) ids.push_back(x.bml_id);
  EXPECT_EQ(std::count(ids.begin(), ids.end(), "bml1:start"), 1);
  e.interrupt_all("the test");
}

TEST(EngineBml, ASpeechStartedLaterInTheBlockStartsLater) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
    <speech id="s" start="1.5"><text>Hello.</text></speech></bml>)",
                           "late.xml")
                  .ok());
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  ASSERT_NE(find(f, "b:s:start"), nullptr);
  EXPECT_NEAR(find(f, "b:s:start")->time - find(f, "b:start")->time, 1.5, 1e-6);
}

TEST(EngineBml, EachSpeechOfABlockIsSpokenWhereItsScheduleSaysEachWithItsOwnMarks) {
  Engine e;
  // b is written first and spoken second, a second after a ends; both have an s1.
  const SubmitResult r = e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="k">
    <speech id="b" start="a:end+1"><text>And <sync id="s1"/> then it rained.</text></speech>
    <speech id="a"><text>It was <sync id="s1"/> sunny.</text></speech></bml>)",
                                      "two.xml");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.diagnostics.empty()) << spec::to_string(r.diagnostics.front());
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  for (const char* id : {"k:a:start", "k:a:s1", "k:a:end", "k:b:start", "k:b:s1", "k:b:end", "k:end"})
    ASSERT_NE(find(f, id), nullptr) << id;
  for (const Event* x : f) EXPECT_NE(x->text.rfind("<warningFeedback", 0), 0u) << x->text;
  // Two phrases, one after the other; b begins a second after a's last sample (within a frame).
  std::vector<const Event*> phrases;
  for (const Event& x : events) {
    if (x.kind == Event::Kind::kSpeechStart) phrases.push_back(&x);
  }
  ASSERT_EQ(phrases.size(), 2u);
  EXPECT_DOUBLE_EQ(find(f, "k:a:end")->time, phrases[0]->speech->end());
  EXPECT_DOUBLE_EQ(find(f, "k:b:start")->time, phrases[1]->time);
  EXPECT_NEAR(phrases[1]->time - phrases[0]->speech->end(), 1.0, 1.0 / 60.0 + 1e-9);
  // Each s1 is its own speech's: inside its phrase.
  EXPECT_GT(find(f, "k:a:s1")->time, phrases[0]->time);
  EXPECT_LT(find(f, "k:a:s1")->time, phrases[0]->speech->end());
  EXPECT_GT(find(f, "k:b:s1")->time, phrases[1]->time);
  EXPECT_LT(find(f, "k:b:s1")->time, phrases[1]->speech->end());
  // The prediction said so too, from the synthesized timing (within a frame of the performance).
  const double block = find(f, "k:start")->time;
  EXPECT_NEAR(find(f, "k:b:start")->time - block, find(f, "k:a:end")->time - block + 1.0, 0.02);
}

TEST(EngineBml, ASpeechTimedSlowerThanTheVoicePausesToMeetItsSyncPoints) {
  // bmlis/speech_retime: "Hello" takes the voice about 0.35 s, "world" 0.8 s; the block asks for 0.5 s and
  // 1 s. The speech pauses before s1 and at its end, its marks exactly where the block says.
  Engine e;
  const SubmitResult r = e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="r">
    <speech id="speech1" start="0.5" end="2"><text>Hello <sync id="s1"/> world</text></speech>
    <constraint><synchronize><sync ref="speech1:s1"/><sync ref="1"/></synchronize></constraint></bml>)",
                                      "retime.xml");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.diagnostics.empty()) << spec::to_string(r.diagnostics.front());
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  for (const Event* x : f) EXPECT_NE(x->text.rfind("<warningFeedback", 0), 0u) << x->text;
  const double block = find(f, "r:start")->time;
  EXPECT_NEAR(find(f, "r:speech1:start")->time - block, 0.5, 1e-3);
  EXPECT_NEAR(find(f, "r:speech1:s1")->time - block, 1.0, 1e-3);
  EXPECT_NEAR(find(f, "r:speech1:end")->time - block, 2.0, 1e-3);
  // The audio is that long, with silence in it: the phrase, not the clock, says so.
  for (const Event& x : events) {
    if (x.kind == Event::Kind::kSpeechStart) {
      EXPECT_NEAR(x.speech->end() - block, 2.0, 1e-3);
    }
  }
}

TEST(EngineBml, AGestureOnAMarkStrokesWithTheWordAndReportsEverySyncPointInOrder) {
  Engine e;
  const SubmitResult r = e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1">
  <speech id="speech1"><text>I was <sync id="s1"/> there, then.</text></speech>
  <murmlgesture id="g1" stroke="speech1:s1">
    <murml-description><static slot="HandLocation" value="LocShoulder LocCenterRight LocNorm" scope="right_arm"/>
    </murml-description>
  </murmlgesture></bml>)",
                                      "gesture.xml");
  ASSERT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : spec::to_string(r.diagnostics.front()));
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  std::vector<std::string> g1;
  double last = -1.0;
  for (const Event* x : f) {
    if (x->bml_id.rfind("bml1:g1:", 0) != 0) continue;
    g1.push_back(x->bml_id.substr(8));
    EXPECT_GE(x->time, last);
    last = x->time;
  }
  EXPECT_EQ(
      g1, (std::vector<std::string>{"start", "ready", "strokeStart", "stroke", "strokeEnd", "relax", "end"}));
  // The paper's synchrony: the stroke's onset anticipates the affiliate (the word after the mark) by the
  // stroke offset, so BML's stroke meets the mark.
  EXPECT_NEAR(find(f, "bml1:g1:stroke")->time, find(f, "bml1:speech1:s1")->time, 0.1);
  EXPECT_EQ(f.back()->bml_id, "bml1:end");
}

TEST(EngineBml, WhatCannotBeDoneIsAWarningAndTheBlockStillStartsAndEnds) {
  Engine e;
  const SubmitResult r = e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
    <locomotion id="z" target="listener"/></bml>)",
                                      "walk.xml");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].severity, spec::Severity::kWarning);
  EXPECT_EQ(r.diagnostics[0].where.line, 2);
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  ASSERT_GE(f.size(), 3u);
  EXPECT_EQ(f[0]->bml_id, "b:z");
  EXPECT_NE(f[0]->text.find("type=\"CANNOT_CREATE_BEHAVIOR\""), std::string::npos);
  EXPECT_NE(find(f, "b:start"), nullptr);
  EXPECT_NE(find(f, "b:z:end"), nullptr);
  EXPECT_EQ(f.back()->bml_id, "b:end");
}

TEST(EngineBml, ABlockThatCannotBeReadGivesErrorsAndAParsingFailure) {
  Engine e;
  const SubmitResult r = e.submit_bml(
      R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0"><speech id="s"><text>Hi</text></speech></bml>)",
      "noid.xml");
  EXPECT_FALSE(r.ok());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].where.file, "noid.xml");
  const auto events = e.poll_events();
  const auto f = feedback(events);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NE(f[0]->text.find("PARSING_FAILURE"), std::string::npos);
  EXPECT_EQ(f[0]->bml_id, "noid.xml");  // named by its input
  EXPECT_TRUE(e.idle());
}

TEST(EngineBml, BlocksArePerformedOneAfterAnother) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(kSpeech, "a.xml").ok());
  ASSERT_TRUE(
      e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml2" composition="APPEND">
    <speech id="speech1"><text>Next.</text></speech></bml>)",
                   "b.xml")
          .ok());
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  ASSERT_NE(find(f, "bml1:end"), nullptr);
  ASSERT_NE(find(f, "bml2:start"), nullptr);
  EXPECT_GE(find(f, "bml2:start")->time, find(f, "bml1:end")->time);
  EXPECT_EQ(f.back()->bml_id, "bml2:end");
}

TEST(EngineBml, ABlockEndsWhenTheClockHasPassedItsLastSyncPoint) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
    <wait id="w" start="1" end="2.5"/></bml>)",
                           "wait.xml")
                  .ok());
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  ASSERT_EQ(f.size(), 5u);  // the prediction, the start, the wait's two, the end
  EXPECT_EQ(f[1]->bml_id, "b:start");
  EXPECT_EQ(f[2]->bml_id, "b:w:start");
  EXPECT_NEAR(f[2]->time - f[1]->time, 1.0, 1e-9);
  EXPECT_EQ(f[3]->bml_id, "b:w:end");
  EXPECT_NEAR(f[3]->time - f[1]->time, 2.5, 1e-9);
  EXPECT_EQ(f[4]->bml_id, "b:end");
  EXPECT_NEAR(f[4]->time, f[3]->time, 1e-9);
  EXPECT_GE(e.time(), f[4]->time);  // sent once the clock got there
}

TEST(EngineBml, AFrameWithNothingToReportAllocatesNothing) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
    <wait id="w" start="0" end="30"/></bml>)",
                           "wait.xml")
                  .ok());
  for (int k = 0; k < 30; ++k) {
    e.advance(1.0 / 60.0);
    e.poll_events();
  }
  // Mid-wait: the block runs, its frames report nothing.
  EXPECT_FALSE(e.idle());  // the block lasts until its wait ends
  const testing::AllocationCounter count;
  for (int k = 0; k < 60; ++k) e.advance(1.0 / 60.0);
  EXPECT_EQ(count.count(), 0u);
}

}  // namespace
}  // namespace coverbal

namespace coverbal {
namespace {

// The largest angle (degrees) any of `joints` turns from its rest while the engine runs to idle.
double largest_turn(Engine& e, const std::vector<std::string>& joints, std::vector<Event>* events = nullptr) {
  std::vector<int> index;
  const auto names = e.joint_names();
  for (const std::string& j : joints) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] == j) index.push_back(static_cast<int>(k));
    }
  }
  double largest = 0.0;
  for (int frame = 0; frame < 60 * 30 && (frame < 2 || !e.idle()); ++frame) {
    e.advance(1.0 / 60.0);
    for (auto& ev : e.poll_events()) {
      if (events) events->push_back(ev);
    }
    for (const int k : index) {
      const JointRotation q = e.joint_rotations()[static_cast<std::size_t>(k)];
      largest = std::max(largest, 2.0 * std::acos(std::min(1.0f, std::abs(q.w))) * 180.0 / 3.14159265358979);
    }
  }
  return largest;
}

TEST(EngineBml, LexemesFromTheGestuaryArePerformed) {
  Engine beat;
  ASSERT_TRUE(beat.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
    <gesture id="g1" lexeme="BEAT" mode="LEFT_HAND"/></bml>)",
                              "beat.xml")
                  .ok());
  std::vector<Event> events;
  EXPECT_GT(largest_turn(beat, {"l_shoulder", "l_elbow"}, &events), 5.0);
  const auto f = feedback(events);
  ASSERT_NE(find(f, "b:g1:end"), nullptr);
  EXPECT_EQ(f.back()->bml_id, "b:end");

  Engine nod;
  const SubmitResult r = nod.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
    <head id="h1" lexeme="NOD" start="0.5"/></bml>)",
                                        "nod.xml");
  ASSERT_TRUE(r.ok());
  for (const auto& d : r.diagnostics) ADD_FAILURE() << spec::to_string(d);
  EXPECT_GT(largest_turn(nod, {"skullbase", "vc4", "vc2"}), 3.0);
}

}  // namespace
}  // namespace coverbal

namespace coverbal {
namespace {

// The weight of a face channel now.
using test::channel;

TEST(EngineBml, AFaceLexemeRisesToItsAmountByItsAttackPeakHoldsAndIsGoneByItsEnd) {
  Engine e;
  const SubmitResult r = e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
    <faceLexeme id="f1" lexeme="SMILE" amount="0.6" start="0.5" attackPeak="1" relax="2" end="2.5"/></bml>)",
                                      "face.xml");
  ASSERT_TRUE(r.ok());
  for (const auto& d : r.diagnostics) ADD_FAILURE() << spec::to_string(d);
  std::vector<Event> events;
  run_until(e, 0.4, events);
  EXPECT_NEAR(channel(e, "happy"), 0.0f, 1e-3f);
  const double start = feedback(events).empty() ? 0.0 : find(feedback(events), "b:start")->time;
  run_until(e, start + 0.75, events);
  const float rising = channel(e, "happy");
  EXPECT_GT(rising, 0.05f);
  EXPECT_LT(rising, 0.55f);
  run_until(e, start + 1.5, events);
  EXPECT_NEAR(channel(e, "happy"), 0.6f, 0.02f);  // SMILE's grin at amount 0.6
  run_until(e, start + 2.7, events);
  EXPECT_NEAR(channel(e, "happy"), 0.0f, 1e-3f);
  const auto f = feedback(events);
  for (const Event* x : f) EXPECT_EQ(x->text.find("warningFeedback"), std::string::npos) << x->text;
  ASSERT_NE(find(f, "b:f1:attackPeak"), nullptr);
  EXPECT_NEAR(find(f, "b:f1:attackPeak")->time - find(f, "b:start")->time, 1.0, 1e-9);
}

TEST(EngineBml, AnUntimedFaceLexemeTakesItsTemplatesTimingAndAFaceShiftKeepsItsExpression) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
    <faceLexeme id="f1" lexeme="RAISE_LEFT_BROW"/>
    <faceShift id="f2" lexeme="SMILE" start="1"/></bml>)",
                           "face.xml")
                  .ok());
  std::vector<Event> events;
  run_until(e, 3.0, events);
  const auto f = feedback(events);
  const double start = find(f, "b:start")->time;
  // The template: rise 0.3 s, hold 0.5 s, fall 0.3 s.
  EXPECT_NEAR(find(f, "b:f1:attackPeak")->time - start, 0.3, 1e-6);
  EXPECT_NEAR(find(f, "b:f1:relax")->time - start, 0.8, 1e-6);
  EXPECT_NEAR(find(f, "b:f1:end")->time - start, 1.1, 1e-6);
  EXPECT_NEAR(channel(e, "happy"), 1.0f, 1e-3f);      // still smiling, long after the shift's end
  EXPECT_GT(find(f, "b:f2:end")->time - start, 1.1);  // 1 + SMILE's attack
  EXPECT_LT(find(f, "b:f2:end")->time - start, 2.0);
}

TEST(EngineBml, MurmlKeyframesMoveTheBodyAndTheFace) {
  Engine e;
  const SubmitResult r =
      e.submit_bml(test::keyframed_block("b", {0, 1, 2}, {0, 40, 0}, {0, 1, 0}), "keyframes.xml");
  ASSERT_TRUE(r.ok());
  for (const auto& d : r.diagnostics) ADD_FAILURE() << spec::to_string(d);
  std::vector<Event> events;
  double shoulder = 0.0, brow = 0.0;
  const int l_shoulder = joint_index(e, "l_shoulder");
  e.advance(0.0);
  const JointRotation before = e.joint_rotations()[static_cast<std::size_t>(l_shoulder)];
  while (!e.idle() && e.time() < 10.0) {
    e.advance(1.0 / 60.0);
    for (auto& ev : e.poll_events()) events.push_back(ev);
    const JointRotation q = e.joint_rotations()[static_cast<std::size_t>(l_shoulder)];
    shoulder = std::max(shoulder, 2.0 * std::acos(std::min(1.0f, std::abs(q.w))) * 180.0 / 3.14159265358979);
    brow = std::max(brow, static_cast<double>(channel(e, "brow_up")));
  }
  EXPECT_NEAR(shoulder, 40.0, 2.0);
  EXPECT_GT(brow, 0.95);
  // Blended out: back where the arm's own program holds it.
  const JointRotation q = e.joint_rotations()[static_cast<std::size_t>(l_shoulder)];
  EXPECT_NEAR(std::abs(q.w * before.w + q.x * before.x + q.y * before.y + q.z * before.z), 1.0f, 1e-4f);
  for (const Event* x : feedback(events))
    EXPECT_EQ(x->text.find("warningFeedback"), std::string::npos) << x->text;
}

}  // namespace
}  // namespace coverbal

namespace coverbal {
namespace {

TEST(EngineBml, TheNextBlockWaitsUntilTheBlockBeforeHasEnded) {
  // The first block's speech is short; its wait lasts 3 s: the second block begins after that.
  Engine e;
  ASSERT_TRUE(e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="a">
    <speech id="s"><text>Hi.</text></speech><wait id="w" start="0" end="3"/></bml>)",
                           "a.xml")
                  .ok());
  ASSERT_TRUE(
      e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b" composition="APPEND">
    <speech id="s"><text>Then.</text></speech></bml>)",
                   "b.xml")
          .ok());
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  ASSERT_NE(find(f, "a:end"), nullptr);
  ASSERT_NE(find(f, "b:start"), nullptr);
  EXPECT_NEAR(find(f, "a:end")->time - find(f, "a:start")->time, 3.0, 1.0 / 60.0 + 1e-9);
  EXPECT_GE(find(f, "b:start")->time, find(f, "a:end")->time);
}

TEST(EngineBml, AChunkAfterBlockBeginsAsThePreviousGesturesRelaxAndSpeaksOnceThePreviousPhraseEnds) {
  // The paper's next chunk: co-articulated with the one before it, not appended after its retraction.
  Engine e;
  ASSERT_TRUE(e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="a">
    <speech id="s"><text>This is the first chunk<sync id="c"/></text></speech>
    <gesture id="g" lexeme="BEAT" mode="LEFT_HAND" stroke="s:c"/></bml>)",
                           "a.xml")
                  .ok());
  ASSERT_TRUE(e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b"
    xmlns:bmla="http://www.asap-project.org/bmla" bmla:chunkAfter="a">
    <speech id="s"><text><sync id="t"/>and this the second.</text></speech>
    <gesture id="g" lexeme="BEAT" mode="RIGHT_HAND" stroke="s:t"/></bml>)",
                           "b.xml")
                  .ok());
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  for (const char* id : {"a:g:relax", "a:end", "a:s:end", "b:start", "b:g:start", "b:s:start"}) {
    ASSERT_NE(find(f, id), nullptr) << id;
  }
  EXPECT_NEAR(find(f, "b:g:start")->time, find(f, "a:g:relax")->time, 0.1);
  EXPECT_LT(find(f, "b:start")->time, find(f, "a:end")->time);      // before the first block ended
  EXPECT_GE(find(f, "b:s:start")->time, find(f, "a:s:end")->time);  // one voice at a time
  // Without chunkAfter the same block waits for the first one's end.
  Engine appended;
  ASSERT_TRUE(appended
                  .submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="a">
    <speech id="s"><text>This is the first chunk<sync id="c"/></text></speech>
    <gesture id="g" lexeme="BEAT" mode="LEFT_HAND" stroke="s:c"/></bml>)",
                              "a.xml")
                  .ok());
  ASSERT_TRUE(
      appended
          .submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b" composition="APPEND">
    <speech id="s"><text><sync id="t"/>and this the second.</text></speech></bml>)",
                      "b.xml")
          .ok());
  const auto appended_events = run_to_idle(appended);  // kept: the feedback points into them
  const auto later = feedback(appended_events);
  EXPECT_GE(find(later, "b:start")->time, find(later, "a:end")->time);
}

TEST(EngineBml, ABlockScheduledBeyondTheLimitIsRefused) {
  Engine e;
  const SubmitResult r = e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
    <wait id="w" start="0" end="1e300"/></bml>)",
                                      "forever.xml");
  EXPECT_FALSE(r.ok());
  bool said = false;
  for (const auto& d : r.diagnostics) {
    said = said ||
           (d.severity == spec::Severity::kError && d.message.find("past the limit") != std::string::npos);
  }
  EXPECT_TRUE(said);
  EXPECT_TRUE(e.idle());
  const auto events = e.poll_events();
  const auto f = feedback(events);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NE(f[0]->text.find("CANNOT_CREATE_BEHAVIOR"), std::string::npos);
}

TEST(EngineBml, AMarkNamedLikeADefaultSyncPointIsAnError) {
  Engine e;
  const SubmitResult r = e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
    <speech id="s"><text>Hi <sync id="end"/> there.</text></speech></bml>)",
                                      "marks.xml");
  EXPECT_FALSE(r.ok());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].where.line, 2);
  EXPECT_NE(r.diagnostics[0].message.find("'end'"), std::string::npos) << r.diagnostics[0].message;
}

}  // namespace
}  // namespace coverbal

namespace coverbal {
namespace {

// Gaze, gazeShift at the scene's targets.
TEST(EngineBml, AGazeTurnsAsMuchOfTheBodyAsItsInfluenceSaysAndReturnsToTheListener) {
  for (const char* influence : {"EYES", "NECK", "WAIST"}) {
    Engine e;
    const std::string block = std::string(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
      <gaze id="g" target="bluebox" start="0.5" ready="1" relax="2" end="2.5" influence=")") +
                              influence + R"("/></bml>)";
    const SubmitResult r = e.submit_bml(block, "gaze.xml");
    ASSERT_TRUE(r.ok());
    for (const auto& d : r.diagnostics) ADD_FAILURE() << spec::to_string(d);
    std::vector<Event> events;
    run_until(e, 1.5, events);
    // bluebox is at the agent's left: the eyes turn left, and by the influence the neck and the waist.
    EXPECT_GT(yaw(e, "l_eyeball_joint"), 5.0) << influence;
    const bool neck = std::string(influence) != "EYES", waist = std::string(influence) == "WAIST";
    EXPECT_EQ(yaw(e, "vc4") > 2.0, neck) << influence << " " << yaw(e, "vc4");
    EXPECT_EQ(yaw(e, "vl3") > 1.0, waist) << influence << " " << yaw(e, "vl3");
    for (const Event& x : events) {
      if (x.kind == Event::Kind::kBmlFeedback) {
        EXPECT_EQ(x.text.find("warningFeedback"), std::string::npos);
      }
    }
    run_until(e, 3.0, events);
    EXPECT_NEAR(yaw(e, "l_eyeball_joint"), 0.0, 0.5) << influence;
    EXPECT_NEAR(yaw(e, "vc4"), 0.0, 0.5) << influence;
    EXPECT_NEAR(yaw(e, "vl3"), 0.0, 0.5) << influence;
    const auto f = feedback(events);
    ASSERT_NE(find(f, "b:g:end"), nullptr);
    EXPECT_NEAR(find(f, "b:g:ready")->time - find(f, "b:start")->time, 1.0, 1e-9);
  }
}

TEST(EngineBml, AGazeShiftKeepsLookingThereAndTheNextGazeReturnsToIt) {
  Engine e;
  ASSERT_TRUE(e.set_target("window", {-1.0f, 1.8f, 1.0f}));  // high up at the agent's right
  ASSERT_TRUE(e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
      <gazeShift id="s" target="window" influence="NECK" start="0" end="0.5"/>
      <gaze id="g" target="bluebox" start="2" ready="2.3" relax="3" end="3.5"/></bml>)",
                           "shift.xml")
                  .ok());
  std::vector<Event> events;
  run_until(e, 1.8, events);
  const double away = yaw(e, "vc4");
  EXPECT_LT(away, -5.0);  // to the right, and it stays there
  run_until(e, 2.8, events);
  EXPECT_GT(yaw(e, "vc4"), 0.0);  // to bluebox, at the left
  run_until(e, 5.0, events);
  EXPECT_NEAR(yaw(e, "vc4"), away, 0.5);  // back to where the shift looks
  EXPECT_FALSE(e.set_target("", {0, 0, 0}));
  EXPECT_FALSE(e.set_target("x", {0, std::nanf(""), 0}));
}

TEST(EngineBml, AGazeOrPointingAtAnUnknownTargetIsANoSuchTargetWarningAndTheBlockStillRuns) {
  Engine e;
  const SubmitResult r = e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
      <gaze id="g" target="moon" start="0" end="1"/>
      <pointing id="p" target="moon" start="0"/></bml>)",
                                      "moon.xml");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 2u);
  EXPECT_NE(r.diagnostics[0].message.find("unknown target 'moon': the scene has listener, bluebox"),
            std::string::npos)
      << r.diagnostics[0].message;
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  const Event* w = find(f, "b:g");
  ASSERT_NE(w, nullptr);
  EXPECT_NE(w->text.find("type=\"NO_SUCH_TARGET\""), std::string::npos) << w->text;
  ASSERT_NE(find(f, "b:p"), nullptr);
  EXPECT_NE(find(f, "b:p")->text.find("type=\"NO_SUCH_TARGET\""), std::string::npos);
  EXPECT_NE(find(f, "b:p:relax"), nullptr);
  EXPECT_NE(find(f, "b:g:end"), nullptr);
  EXPECT_EQ(f.back()->bml_id, "b:end");
  EXPECT_NEAR(yaw(e, "l_eyeball_joint"), 0.0, 1e-3);
}

TEST(EngineBml, OfTwoGazesStartingTogetherTheLaterIsLeftOutAndOneStartingLaterCutsTheFirstOff) {
  Engine e;
  const SubmitResult r = e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
      <gaze id="g1" target="bluebox" start="0" end="3"/>
      <gaze id="g2" target="listener" start="0" end="3"/>
      <gaze id="g3" target="listener" start="1" end="2"/></bml>)",
                                      "overlap.xml");
  ASSERT_TRUE(r.ok());
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  std::vector<std::string> warned;
  for (const Event* x : f) {
    if (x->text.rfind("<warningFeedback", 0) == 0) warned.push_back(x->bml_id);
  }
  EXPECT_EQ(warned, (std::vector<std::string>{"b:g2", "b:g1"}));
  EXPECT_NE(find(f, "b:g1")->text.find("BEHAVIOR_INTERRUPTED"), std::string::npos);
}

}  // namespace
}  // namespace coverbal

namespace coverbal {
namespace {

// The model-space position of every joint in the engine's pose now (its own forward kinematics).
std::vector<body::Transform> model_pose(const Engine& e) {
  const body::Skeleton& s = builtin::skeleton();
  std::vector<body::Quat> local;
  for (const JointRotation& q : e.joint_rotations()) local.emplace_back(q.w, q.x, q.y, q.z);
  std::vector<body::Transform> model(static_cast<std::size_t>(s.size()));
  const auto r = e.root_translation();
  body::local_to_model(s, local, body::Vec3(r[0], r[1], r[2]), model);
  return model;
}

// How far (degrees) the index finger's line misses `target` at the stroke's end, and the hand that points
// (the one whose finger comes nearest).
struct Aim {
  double miss = 180.0;
  std::string hand;
};

Aim aim_at(const std::string& block, const body::Vec3& target, const std::array<float, 3>* custom = nullptr) {
  Engine e;
  if (custom != nullptr) {
    EXPECT_TRUE(e.set_target("custom", *custom));
  }
  const SubmitResult r = e.submit_bml(block, "point.xml");
  EXPECT_TRUE(r.ok());
  for (const auto& d : r.diagnostics) ADD_FAILURE() << spec::to_string(d);
  std::vector<Event> events;
  double stroke = -1.0;
  while (stroke < 0.0 && e.time() < 10.0) {
    e.advance(1.0 / 60.0);
    for (auto& ev : e.poll_events()) {
      if (ev.kind == Event::Kind::kBmlFeedback && ev.bml_id == "b:p:strokeEnd") stroke = ev.time;
    }
  }
  EXPECT_GT(stroke, 0.0);
  const body::Skeleton& s = builtin::skeleton();
  const auto model = model_pose(e);
  Aim best;
  for (const char* side : {"l", "r"}) {
    const std::string base = std::string(side) + "_index1", tip = std::string(side) + "_index3";
    const body::Vec3 a = model[s.require(base)].translation, b = model[s.require(tip)].translation;
    const double miss = body::angle_between(b - a, target - b) * 180.0 / 3.14159265358979;
    if (miss < best.miss) best = {miss, side};
  }
  return best;
}

TEST(EngineBml, PointingAimsTheIndexFingerAtItsTargetWithTheHandOnItsSide) {
  const std::string at_box = R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
      <pointing id="p" target="bluebox" start="0"/></bml>)";
  const Aim box = aim_at(at_box, body::Vec3(0.8f, 1.0f, 0.9f));
  EXPECT_EQ(box.hand, "l");  // bluebox is at the agent's left
  EXPECT_LT(box.miss, 15.0);
  const std::array<float, 3> right = {-0.9f, 1.5f, 1.2f};
  const Aim custom = aim_at(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
      <pointing id="p" target="custom" start="0"/></bml>)",
                            body::Vec3(right[0], right[1], right[2]), &right);
  EXPECT_EQ(custom.hand, "r");
  EXPECT_LT(custom.miss, 15.0);
  const Aim forced = aim_at(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
      <pointing id="p" target="bluebox" mode="RIGHT_HAND" start="0"/></bml>)",
                            body::Vec3(0.8f, 1.0f, 0.9f));
  EXPECT_EQ(forced.hand, "r");
  EXPECT_LT(forced.miss, 15.0);
}

}  // namespace
}  // namespace coverbal

namespace coverbal {
namespace {

TEST(EngineBml, APostureShiftSitsTheBodyDownWithItsFeetWhereTheyStoodAndHoldsIt) {
  Engine e;
  const body::Skeleton& s = builtin::skeleton();
  e.advance(0.0);
  const auto standing = model_pose(e);
  const SubmitResult r = e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
    <postureShift id="p" start="0.5" end="2"><stance type="SITTING"/></postureShift></bml>)",
                                      "sit.xml");
  ASSERT_TRUE(r.ok());
  for (const auto& d : r.diagnostics) ADD_FAILURE() << spec::to_string(d);
  std::vector<Event> events;
  run_until(e, 1.2, events);
  const auto halfway = model_pose(e);
  run_until(e, 6.0, events);  // long after its end: still sitting
  const auto sitting = model_pose(e);
  for (const char* side : {"l", "r"}) {
    const int ankle = s.require(std::string(side) + "_ankle"), knee = s.require(std::string(side) + "_knee"),
              hip = s.require(std::string(side) + "_hip");
    EXPECT_NEAR((sitting[ankle].translation - standing[ankle].translation).norm(), 0.0, 0.05) << side;
    EXPECT_NEAR(sitting[knee].translation.y(), sitting[hip].translation.y(), 0.05) << side;  // thighs level
    EXPECT_LT(sitting[hip].translation.y(), standing[hip].translation.y() - 0.35) << side;
    EXPECT_LT(halfway[hip].translation.y(), standing[hip].translation.y() - 0.02) << side;  // on its way
    EXPECT_GT(halfway[hip].translation.y(), sitting[hip].translation.y() + 0.02) << side;
  }
  EXPECT_TRUE(e.idle());
  // The arms' places are the body's: they go down with it, their joints as they were.
  const auto rest = [&](const char* joint) {
    const auto& sh = sitting[s.require(joint)].translation - sitting[s.require("sacroiliac")].translation;
    const auto& st = standing[s.require(joint)].translation - standing[s.require("sacroiliac")].translation;
    return (sh - st).norm();
  };
  EXPECT_LT(rest("r_wrist"), 1e-3);
  EXPECT_LT(rest("l_wrist"), 1e-3);
  // And up again.
  ASSERT_TRUE(e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="c">
    <postureShift id="p" start="0" end="1"><stance type="STANDING"/></postureShift></bml>)",
                           "stand.xml")
                  .ok());
  run_until(e, 8.0, events);
  const auto again = model_pose(e);
  const int pelvis = s.require("sacroiliac");
  EXPECT_NEAR((again[pelvis].translation - standing[pelvis].translation).norm(), 0.0, 1e-3);
  for (const Event& x : events) {
    if (x.kind == Event::Kind::kBmlFeedback) {
      EXPECT_EQ(x.text.find("warningFeedback"), std::string::npos) << x.text;
    }
  }
}

TEST(EngineBml, AStanceCoverbalCannotTakeIsAWarning) {
  Engine e;
  const SubmitResult r = e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
    <postureShift id="p"><stance type="LYING"/></postureShift></bml>)",
                                      "lie.xml");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_NE(
      r.diagnostics[0].message.find("coverbal has no stance LYING (it takes STANDING, SITTING, CROUCHING)"),
      std::string::npos)
      << r.diagnostics[0].message;
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  EXPECT_NE(find(f, "b:p:end"), nullptr);
  EXPECT_EQ(f.back()->bml_id, "b:end");
}

}  // namespace
}  // namespace coverbal

namespace coverbal {
namespace {

using test::run_until;

TEST(EngineBml, ATransitionHoldsItsJointsAndBlendsThemIntoWhatTheNextBehaviourMakesOfThem) {
  // The head turns to the box and back to the listener at 1 s (quickly); a transition of the neck's joints
  // from 0.9 s to 2 s makes the way back take until 2 s.
  const auto run = [](bool transition) {
    Engine e;
    const std::string t = transition ? R"(<bmlt:transition id="t" class="SlerpTransition" start="0.9" end="2">
      <bmlt:parameter name="joints" value="skullbase vc4"/></bmlt:transition>)"
                                     : "";
    const SubmitResult r = e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b"
      xmlns:bmlt="http://hmi.ewi.utwente.nl/bmlt">
      <gazeShift id="g1" target="bluebox" influence="HEAD" start="0" end="0.5"/>
      <gazeShift id="g2" target="listener" influence="HEAD" start="1" end="1.2"/>)" +
                                            t + "</bml>",
                                        "t.xml");
    EXPECT_TRUE(r.ok());
    for (const auto& d : r.diagnostics) ADD_FAILURE() << spec::to_string(d);
    std::vector<Event> events;
    std::vector<double> yaws;  // skullbase's, at 0.85, 1.5 and 2.3 s
    for (const double at : {0.85, 1.5, 2.3}) {
      run_until(e, at, events);
      yaws.push_back(yaw(e, "skullbase"));
    }
    for (const Event* x : feedback(events)) EXPECT_EQ(x->text.find("warningFeedback"), std::string::npos);
    return yaws;
  };
  const std::vector<double> plain = run(false), smooth = run(true);
  ASSERT_GT(std::abs(plain[0]), 3.0);      // turned toward the box
  EXPECT_NEAR(smooth[0], plain[0], 1e-6);  // before the transition: the same
  EXPECT_LT(std::abs(plain[1]), 0.5);      // without it: back already at 1.5 s
  // With it: half way through, still on the way (between the turned pose and the listener), and back by
  // its end.
  EXPECT_GT(std::abs(smooth[1]), 0.25 * std::abs(plain[0]));
  EXPECT_LT(std::abs(smooth[1]), 0.9 * std::abs(plain[0]));
  EXPECT_NEAR(smooth[2], plain[2], 0.05);
}

TEST(EngineBml, ATransitionOfAJointTheBodyLacksIsAWarning) {
  Engine e;
  const SubmitResult r = e.submit_bml(R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b"
    xmlns:bmlt="http://hmi.ewi.utwente.nl/bmlt"><bmlt:transition id="t" start="0" end="1">
    <bmlt:parameter name="joints" value="skullbase tail"/></bmlt:transition></bml>)",
                                      "t.xml");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_NE(spec::to_string(r.diagnostics[0]).find("t.xml:3:"), std::string::npos);
  EXPECT_NE(r.diagnostics[0].message.find("'tail'"), std::string::npos);
}

}  // namespace
}  // namespace coverbal
