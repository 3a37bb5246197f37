// How BML blocks compose while the engine performs them (docs/bml.md, "Composition"): MERGE alongside what
// runs, REPLACE, the BMLA interrupt, preplan with activate and onStart, and references into running blocks
// — each measured in what the agent does (its speech, arms and head), not only in the feedback.
#include <coverbal/engine.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bml_engine_util.h"
#include "production/scheduler.h"

namespace coverbal {
namespace {

using test::feedback;
using test::find;
using test::run_to_idle;
using test::run_until;
using test::warnings;

constexpr const char* kLong = R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="a">
  <speech id="speech1"><text>This is a rather long sentence that the agent speaks for several seconds
  <sync id="s1"/> before it comes to an end at last, slowly and with many words.</text></speech>
  <gesture id="g1" lexeme="BEAT" mode="RIGHT_HAND" start="0.5"/>
  <head id="nod1" lexeme="NOD" start="0" end="8"/>
</bml>)";

std::string block(const std::string& attributes, const std::string& body) {
  return R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" xmlns:bmla="http://www.asap-project.org/bmla" )" +
         attributes + ">" + body + "</bml>";
}

double angle_from_rest(const Engine& e, const char* joint) {
  const auto names = e.joint_names();
  const auto k = static_cast<std::size_t>(std::find(names.begin(), names.end(), joint) - names.begin());
  return 2.0 * std::acos(std::min(1.0f, std::abs(e.joint_rotations()[k].w)));
}

// The angle (radians) between a joint's rotations in two engines.
double angle_between(const Engine& a, const Engine& b, const char* joint) {
  const auto names = a.joint_names();
  const auto k = static_cast<std::size_t>(std::find(names.begin(), names.end(), joint) - names.begin());
  const JointRotation p = a.joint_rotations()[k], q = b.joint_rotations()[k];
  const double dot = std::abs(p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z);
  return 2.0 * std::acos(std::min(1.0, dot));
}

TEST(BmlComposition, AMergeBlockBeginsAtOnceAlongsideAndItsSpeechWaitsForTheVoice) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(kLong, "a.xml").ok());
  std::vector<Event> events;
  run_until(e, 1.0, events);
  const SubmitResult r = e.submit_bml(block(R"(id="b")", R"(<head id="shake" lexeme="SHAKE" start="0"/>
        <speech id="speech1"><text>Me too.</text></speech>)"),
                                      "b.xml");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.diagnostics.empty()) << spec::to_string(r.diagnostics.front());
  const auto rest = run_to_idle(e);
  events.insert(events.end(), rest.begin(), rest.end());
  const auto f = feedback(events);
  for (const char* id : {"b:start", "b:shake:start", "b:speech1:start", "a:speech1:end", "a:end", "b:end"})
    ASSERT_NE(find(f, id), nullptr) << id;
  EXPECT_NEAR(find(f, "b:start")->time, 1.0, 1.0 / 30.0);  // at once, while a speaks
  EXPECT_LT(find(f, "b:shake:start")->time, find(f, "a:speech1:end")->time);
  // One voice: b says its words once a has said its own.
  EXPECT_GE(find(f, "b:speech1:start")->time, find(f, "a:speech1:end")->time - 1e-9);
  EXPECT_TRUE(warnings(f).empty());
}

TEST(BmlComposition, AnInterruptStopsTheBlockItsSpeechArmsAndHeadAndTheBlockEnds) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(kLong, "a.xml").ok());
  ASSERT_TRUE(
      e.submit_bml(block(R"(id="b")", R"(<bmla:interrupt id="i1" target="a" start="2"/>)"), "b.xml").ok());
  std::vector<Event> events;
  double nodding = 0.0, after = 0.0;  // the head's largest turn before the cut, and from 0.6 s after it
  while (e.time() < 2.0 - 1e-9) {
    e.advance(1.0 / 60.0);
    nodding = std::max(nodding, angle_from_rest(e, "skullbase"));
    for (auto& x : e.poll_events()) events.push_back(x);
  }
  while (!e.idle() && e.time() < 20.0) {
    e.advance(1.0 / 60.0);
    if (e.time() > 2.6) after = std::max(after, angle_from_rest(e, "skullbase"));
    for (auto& x : e.poll_events()) events.push_back(x);
  }
  const auto f = feedback(events);
  ASSERT_NE(find(f, "a:end"), nullptr);
  const double cut = find(f, "b:i1:start")->time;
  EXPECT_NEAR(cut - find(f, "b:start")->time, 2.0, 1e-6);
  EXPECT_NEAR(find(f, "a:end")->time, cut, 1.0 / 60.0 + 1e-9);  // it ends as it is stopped
  // Each of a's behaviours that was still going is named, interrupted by b's i1; nothing more of it comes.
  std::vector<std::string> interrupted;
  for (const Event* w : warnings(f)) {
    EXPECT_NE(w->text.find("BEHAVIOR_INTERRUPTED"), std::string::npos) << w->text;
    EXPECT_NE(w->text.find("b:i1"), std::string::npos) << w->text;
    interrupted.push_back(w->bml_id);
  }
  std::sort(interrupted.begin(), interrupted.end());
  EXPECT_EQ(interrupted, (std::vector<std::string>{"a:nod1", "a:speech1"}));  // the beat was over by 2 s
  EXPECT_EQ(find(f, "a:speech1:s1"), nullptr);
  EXPECT_EQ(find(f, "a:speech1:end"), nullptr);
  for (const Event* x : f) {
    if (x->bml_id.rfind("a:", 0) == 0) {
      EXPECT_LE(x->time, cut + 1e-9) << x->bml_id;
    }
  }
  // The phrase is cut off there, its words after it never said; the head back at rest soon after.
  double stop = -1.0, speech_end = -1.0, last_word = -1.0;
  for (const Event& x : events) {
    if (x.kind == Event::Kind::kSpeechStop) stop = x.time;
    if (x.kind == Event::Kind::kSpeechStart) speech_end = x.speech->end();
    if (x.kind == Event::Kind::kWord) last_word = x.time;
  }
  EXPECT_NEAR(stop, cut, 1.0 / 60.0 + 1e-9);
  EXPECT_GT(speech_end, cut + 3.0);  // it had much more to say
  EXPECT_LE(last_word, stop);
  EXPECT_GT(nodding, 0.05);
  EXPECT_LT(after, 1e-3);
  EXPECT_LT(e.time(), cut + 2.0);  // idle long before the speech or the nod would have ended
}

TEST(BmlComposition, AnInterruptOfAGestureRetractsTheArmFromWhereItIs) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(block(R"(id="a")", R"(<gesture id="g1" lexeme="BEAT" mode="RIGHT_HAND" start="0"
      stroke="1" end="6"/>)"),
                           "a.xml")
                  .ok());
  ASSERT_TRUE(
      e.submit_bml(block(R"(id="b")", R"(<bmla:interrupt id="i1" target="a" start="1.5"/>)"), "b.xml").ok());
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  // The arm was holding (the stroke at 1 s): its hold ends there, interrupted, and it retracts to rest.
  double retraction = -1.0, back = -1.0;
  for (const Event& x : events) {
    if (x.kind == Event::Kind::kPhaseStart && x.phase == GesturePhase::kRetraction) retraction = x.time;
    if (x.kind == Event::Kind::kPhaseEnd && x.phase == GesturePhase::kRetraction) back = x.time;
  }
  const double cut = find(f, "b:i1:start")->time;
  EXPECT_NEAR(retraction, cut, 1.0 / 60.0 + 1e-9);
  EXPECT_GT(back, retraction + 0.2);
  EXPECT_LT(back, cut + 2.0);  // not at 6 s
  EXPECT_NE(find(f, "a:g1:stroke"), nullptr);
  EXPECT_EQ(find(f, "a:g1:relax"), nullptr);  // stopped after its stroke
  // Back at rest: the elbow as an engine's that never moved.
  Engine still;
  still.advance(1.0 / 60.0);
  EXPECT_NEAR(angle_from_rest(e, "r_elbow"), angle_from_rest(still, "r_elbow"), 0.02);
}

TEST(BmlComposition, AnInterruptBlendsKeyframedPosturesAndExpressionsOut) {
  const auto run = [](bool interrupt) {
    Engine e;
    EXPECT_TRUE(e.submit_bml(test::keyframed_block("a", {0, 2, 4}, {0, 40, 40}, {0, 1, 1}), "a.xml").ok());
    if (interrupt) {
      EXPECT_TRUE(
          e.submit_bml(block(R"(id="b")", R"(<bmla:interrupt id="i1" target="a" start="1.5"/>)"), "b.xml")
              .ok());
    }
    std::vector<Event> events;
    std::vector<double>
        out;       // the shoulder's angle (degrees) from an idle engine's, and the brow, at 1.4 s and 2.3 s
    Engine still;  // the shoulder where the arm's own program holds it
    std::vector<Event> ignored;
    for (const double at : {1.4, 2.3}) {
      run_until(e, at, events);
      run_until(still, at, ignored);
      out.push_back(angle_between(e, still, "l_shoulder") * 180.0 / 3.14159265358979);
      out.push_back(test::channel(e, "brow_up"));
    }
    return out;
  };
  const auto plain = run(false), stopped = run(true);
  EXPECT_GT(stopped[0], 10.0);  // moving up before the cut, as without it
  EXPECT_NEAR(stopped[0], plain[0], 1e-6);
  EXPECT_GT(stopped[1], 0.4);
  EXPECT_GT(plain[2], 20.0);  // without the cut: up
  EXPECT_GT(plain[3], 0.9);
  EXPECT_LT(stopped[2], 1.0);   // with it: back where the arm's own program holds it
  EXPECT_LT(stopped[3], 0.02);  // and the brow down
}

TEST(BmlComposition, AnInterruptWithExcludeStopsTheOthersAndTheBlockGoesOn) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(block(R"(id="a")", R"(<speech id="speech1"><text>Hello <sync id="s1"/> there, my
      friend.</text></speech><head id="nod1" lexeme="NOD" start="speech1:s1" end="speech1:s1+1"/>)"),
                           "a.xml")
                  .ok());
  ASSERT_TRUE(
      e.submit_bml(block(R"(id="b")", R"(<bmla:interrupt id="i1" target="a" exclude="speech1"/>)"), "b.xml")
          .ok());
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  // The nod had not begun: it is dropped; the speech is said to its end, and the block ends after it.
  EXPECT_EQ(find(f, "a:nod1:start"), nullptr);
  ASSERT_EQ(warnings(f).size(), 1u);
  EXPECT_EQ(warnings(f)[0]->bml_id, "a:nod1");
  ASSERT_NE(find(f, "a:speech1:end"), nullptr);
  ASSERT_NE(find(f, "a:speech1:s1"), nullptr);
  EXPECT_GE(find(f, "a:end")->time, find(f, "a:speech1:end")->time);
  for (const Event& x : events) EXPECT_NE(x.kind, Event::Kind::kSpeechStop);
}

// Runs `e` to 1 s, when block c REPLACEs what runs and says "Stop.", then to idle: every event.
std::vector<Event> replaced_at_one_second(Engine& e) {
  std::vector<Event> events;
  run_until(e, 1.0, events);
  const SubmitResult r = e.submit_bml(
      block(R"(id="c" composition="REPLACE")", R"(<speech id="speech1"><text>Stop.</text></speech>)"),
      "c.xml");
  EXPECT_TRUE(r.ok());
  const auto rest = run_to_idle(e);
  events.insert(events.end(), rest.begin(), rest.end());
  return events;
}

TEST(BmlComposition, ReplaceStopsWhatRunsAndDropsWhatWaitsEachBlockStillEnding) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(kLong, "a.xml").ok());
  ASSERT_TRUE(
      e.submit_bml(block(R"(id="b" composition="APPEND")", R"(<speech id="speech1"><text>And more.</text>
      </speech>)"),
                   "b.xml")
          .ok());
  const std::vector<Event> events = replaced_at_one_second(e);
  const auto f = feedback(events);
  for (const char* id : {"a:end", "b:start", "b:end", "c:start", "c:speech1:end", "c:end"})
    ASSERT_NE(find(f, id), nullptr) << id;
  // a stops and b, which had not begun, begins and ends at once; c speaks at once.
  EXPECT_NEAR(find(f, "a:end")->time, 1.0, 1.0 / 30.0);
  EXPECT_NEAR(find(f, "b:start")->time, find(f, "b:end")->time, 1e-9);
  EXPECT_EQ(find(f, "b:speech1:start"), nullptr);
  EXPECT_LT(find(f, "c:speech1:start")->time, 1.2);
  for (const Event* w : warnings(f)) EXPECT_NE(w->text.find("BEHAVIOR_INTERRUPTED"), std::string::npos);
}

TEST(BmlComposition, APreplannedBlockWaitsForItsActivationAndNothingWaitsForIt) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(block(R"(id="p" bmla:preplan="true")",
                                 R"(<speech id="speech1"><text>Now I speak.</text></speech>)"),
                           "p.xml")
                  .ok());
  // Held: the engine is idle, and a later block does not wait for it.
  e.advance(1.0 / 60.0);
  EXPECT_TRUE(e.idle());
  ASSERT_TRUE(
      e.submit_bml(
           block(R"(id="b" composition="APPEND")",
                 R"(<head id="nod1" lexeme="NOD"/><bmla:activate id="a1" target="p" start="nod1:end"/>)"),
           "b.xml")
          .ok());
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  for (const char* id : {"b:nod1:end", "p:start", "p:speech1:start", "p:end"})
    ASSERT_NE(find(f, id), nullptr) << id;
  EXPECT_NEAR(find(f, "p:start")->time, find(f, "b:a1:start")->time, 1.0 / 30.0);
  EXPECT_NEAR(find(f, "p:speech1:start")->time, find(f, "p:start")->time, 1.0 / 30.0);
  EXPECT_TRUE(warnings(f).empty());
}

TEST(BmlComposition, ASpeakingBlockAfterAPreplannedOneDoesNotWaitForIt) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(block(R"(id="p" bmla:preplan="true")",
                                 R"(<speech id="speech1"><text>Later.</text></speech>
                                    <speech id="speech2" start="speech1:end+1"><text>Much later.</text></speech>)"),
                           "p.xml")
                  .ok());
  ASSERT_TRUE(e.submit_bml(block(R"(id="b" composition="APPEND")", R"(<speech id="speech1"><text>Now.</text>
      </speech>)"),
                           "b.xml")
                  .ok());
  const auto events = run_to_idle(e);
  const auto f = feedback(events);
  ASSERT_NE(find(f, "b:speech1:end"), nullptr);
  EXPECT_LT(find(f, "b:start")->time, 0.1);
  EXPECT_EQ(find(f, "p:start"), nullptr);  // never activated
}

TEST(BmlComposition, ReplaceStopsAMurmlUtteranceToo) {
  Engine e;
  ASSERT_TRUE(e.submit_murml(R"(<definition><utterance><specification>This is a MURML utterance that goes on
      for a good while, with many words in it, until it ends.</specification></utterance></definition>)",
                             "m.xml")
                  .ok());
  const std::vector<Event> events = replaced_at_one_second(e);
  double stop = -1.0;
  for (const Event& x : events) {
    if (x.kind == Event::Kind::kSpeechStop && x.utterance == 0) stop = x.time;
  }
  EXPECT_NEAR(stop, 1.0, 1.0 / 30.0);
  const auto f = feedback(events);
  ASSERT_NE(find(f, "c:speech1:start"), nullptr);
  EXPECT_LT(find(f, "c:speech1:start")->time, 1.2);
}

TEST(BmlComposition, OnStartActivatesAndTheBlockInterruptsAsItBegins) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(kLong, "a.xml").ok());
  ASSERT_TRUE(e.submit_bml(block(R"(id="p" bmla:preplan="true")",
                                 R"(<speech id="speech1"><text>Oh no, I was interrupted.</text></speech>)"),
                           "p.xml")
                  .ok());
  std::vector<Event> events;
  run_until(e, 1.5, events);
  ASSERT_TRUE(
      e.submit_bml(block(R"(id="c" bmla:interrupt="a" bmla:onStart="p")", R"(<head id="s" lexeme="SHAKE"/>)"),
                   "c.xml")
          .ok());
  const auto rest = run_to_idle(e);
  events.insert(events.end(), rest.begin(), rest.end());
  const auto f = feedback(events);
  for (const char* id : {"a:end", "c:start", "p:start", "p:speech1:start", "c:s:start"})
    ASSERT_NE(find(f, id), nullptr) << id;
  const double begun = find(f, "c:start")->time;
  EXPECT_NEAR(find(f, "a:end")->time, begun, 1.0 / 30.0);
  EXPECT_NEAR(find(f, "p:start")->time, begun, 1.0 / 30.0);
  // p speaks (a's voice stopped) while c shakes the head: the two run together.
  EXPECT_NEAR(find(f, "p:speech1:start")->time, begun, 0.1);
  EXPECT_LT(find(f, "c:s:start")->time, find(f, "p:speech1:end")->time);
}

TEST(BmlComposition, ABlockBegunNowMayBeTimedToTheSyncPointsOfOneThatRuns) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(kLong, "a.xml").ok());
  std::vector<Event> events;
  run_until(e, 0.5, events);
  const SubmitResult r = e.submit_bml(
      block(R"(id="b")", R"(<wait id="w" start="a:speech1:s1" end="a:speech1:s1+0.5"/>)"), "b.xml");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.diagnostics.empty()) << spec::to_string(r.diagnostics.front());
  const auto rest = run_to_idle(e);
  events.insert(events.end(), rest.begin(), rest.end());
  const auto f = feedback(events);
  ASSERT_NE(find(f, "b:w:start"), nullptr);
  ASSERT_NE(find(f, "a:speech1:s1"), nullptr);
  // The mark as planned when b was submitted, and as spoken: within a frame.
  EXPECT_NEAR(find(f, "b:w:start")->time, find(f, "a:speech1:s1")->time, 1.0 / 30.0);
  EXPECT_NEAR(find(f, "b:w:end")->time - find(f, "b:w:start")->time, 0.5, 1.0 / 30.0);
}

}  // namespace
}  // namespace coverbal

namespace coverbal {
namespace {

using test::feedback;
using test::find;
using test::run_to_idle;
using test::warnings;

// The audio of the first phrase an engine says.
std::shared_ptr<const SpeechClip> first_clip(const std::vector<Event>& events) {
  for (const Event& x : events) {
    if (x.kind == Event::Kind::kSpeechStart) return x.speech;
  }
  return nullptr;
}

std::vector<Event> said(const std::string& bml) {
  Engine e;
  const SubmitResult r = e.submit_bml(bml, "pvc.xml");
  EXPECT_TRUE(r.ok());
  return run_to_idle(e);
}

constexpr const char* kSpeech =
    R"(<speech id="speech1"><text>Good morning to you all, ladies and gentlemen.</text>
  </speech>)";

// The root mean square of a clip's samples from fraction `from` to `to` of its length.
double rms(const SpeechClip& c, double from, double to) {
  const auto n = static_cast<double>(c.samples.size());
  double sum = 0.0;
  std::size_t count = 0;
  for (auto k = static_cast<std::size_t>(from * n); k < static_cast<std::size_t>(to * n); ++k, ++count)
    sum += static_cast<double>(c.samples[k]) * c.samples[k];
  return count > 0 ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
}

TEST(BmlParameterChange, AVolumeChangeScalesEachSampleByItsTrajectorysValueThen) {
  SpeechClip clip;
  clip.start = 10.0;
  clip.sample_rate = 100;
  clip.samples.assign(300, 1000);  // 10 s .. 13 s
  bml::ParameterChange c;
  c.initial = 0.0;
  c.target = 200.0;
  c.start = 1.0;  // 11 s .. 12 s, from a block begun at 10 s
  c.end = 2.0;
  production::change_volume(clip, c, 10.0);
  EXPECT_EQ(clip.samples[50], 1000);   // before the change: as it was
  EXPECT_EQ(clip.samples[100], 0);     // its start: 0 %
  EXPECT_EQ(clip.samples[150], 1000);  // half way: 100 %
  EXPECT_EQ(clip.samples[250], 2000);  // after its end: the target value stays
  clip.samples.assign(300, 30000);
  production::change_volume(clip, c, 10.0);
  EXPECT_EQ(clip.samples[250], 32767);  // clipped
}

TEST(BmlParameterChange, AVolumeChangeFadesTheSpeechInAlongItsTrajectory) {
  const auto plain = said(block(R"(id="a")", kSpeech));
  const auto faded = said(block(R"(id="a")", std::string(kSpeech) + R"(<bmla:parametervaluechange id="pvc1"
      target="speech1" paramId="volume" start="speech1:start" end="speech1:end">
      <bmla:trajectory type="linear" initialValue="0" targetValue="100"/></bmla:parametervaluechange>)"));
  for (const Event* w : warnings(feedback(faded))) ADD_FAILURE() << w->text;
  const auto a = first_clip(plain), b = first_clip(faded);
  ASSERT_TRUE(a && b);
  // Over its first fifth the gain rises from 0 to 0.2 (about a tenth on average), over its last from 0.8.
  EXPECT_LT(rms(*b, 0.0, 0.2), 0.2 * rms(*a, 0.0, 0.2));
  EXPECT_NEAR(rms(*b, 0.8, 1.0) / rms(*a, 0.8, 1.0), 0.9, 0.1);
}

TEST(BmlParameterChange, ARateChangeOfASpeechOfTheBlockSaysItAtThatRate) {
  const auto plain = said(block(R"(id="a")", kSpeech));
  const auto fast = said(block(R"(id="a")", std::string(kSpeech) + R"(<bmla:parametervaluechange id="pvc1"
      target="a:speech1" paramId="rate" start="speech1:start" end="speech1:end">
      <bmla:trajectory type="instant" targetValue="260"/></bmla:parametervaluechange>)"));
  const auto f = feedback(fast);
  for (const Event* w : warnings(f)) ADD_FAILURE() << w->text;
  const double natural = first_clip(plain)->end() - first_clip(plain)->start;
  const double quick = first_clip(fast)->end() - first_clip(fast)->start;
  EXPECT_LT(quick, natural * 0.8);
  // Planned at that rate too: the block's prediction and its performance agree.
  EXPECT_NEAR(find(f, "a:speech1:end")->time - find(f, "a:speech1:start")->time, quick, 1e-6);
  EXPECT_NEAR(find(f, "a:pvc1:end")->time, find(f, "a:speech1:end")->time, 1.0 / 30.0);
}

TEST(BmlParameterChange, AMergeBlockChangesTheVolumeOfARunningBlocksSpeech) {
  Engine plain_engine;
  ASSERT_TRUE(plain_engine.submit_bml(block(R"(id="a")", kSpeech), "a.xml").ok());
  const auto plain = run_to_idle(plain_engine);
  Engine e;
  ASSERT_TRUE(e.submit_bml(block(R"(id="a")", kSpeech), "a.xml").ok());
  ASSERT_TRUE(e.submit_bml(block(R"(id="b")", R"(<bmla:parametervaluechange id="pvc1" target="a:speech1"
      paramId="volume" start="a:speech1:start" end="a:speech1:end">
      <bmla:trajectory type="instant" targetValue="50"/></bmla:parametervaluechange>)"),
                           "b.xml")
                  .ok());
  const auto events = run_to_idle(e);
  for (const Event* w : warnings(feedback(events))) ADD_FAILURE() << w->text;
  const auto a = first_clip(plain), b = first_clip(events);
  EXPECT_NEAR(rms(*b, 0.0, 1.0) / rms(*a, 0.0, 1.0), 0.5, 0.03);  // half as loud throughout
}

TEST(BmlParameterChange, WhatCannotBeChangedIsAWarning) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(block(R"(id="a")", std::string(kSpeech) + R"(
      <bmla:parametervaluechange id="p1" target="speech1" paramId="pitch" start="0" end="1">
      <bmla:trajectory type="linear" initialValue="0" targetValue="1"/></bmla:parametervaluechange>
      <bmla:parametervaluechange id="p2" target="speech1" paramId="volume" start="0" end="1">
      <bmla:trajectory type="wobbly" initialValue="100" targetValue="90"/></bmla:parametervaluechange>)"),
                           "a.xml")
                  .ok());
  std::vector<Event> events;
  test::run_until(e, 1.0, events);
  // Once the speech is on the clock, another block cannot change it.
  ASSERT_TRUE(e.submit_bml(block(R"(id="b")", R"(<bmla:parametervaluechange id="p3" target="a:speech1"
      paramId="volume" start="0" end="1"><bmla:trajectory targetValue="50"/></bmla:parametervaluechange>)"),
                           "b.xml")
                  .ok());
  const auto rest = run_to_idle(e);
  events.insert(events.end(), rest.begin(), rest.end());
  std::vector<std::string> ids;
  for (const Event* w : warnings(feedback(events))) ids.push_back(w->bml_id);
  EXPECT_EQ(ids, (std::vector<std::string>{"a:p1", "a:p2", "b:p3"}));
}

}  // namespace
}  // namespace coverbal

namespace coverbal {
namespace {

TEST(EngineInterruptAll, StopsEveryBlockAndUtteranceAndTheEngineGoesOn) {
  Engine e;
  ASSERT_TRUE(e.submit_bml(kLong, "a.xml").ok());
  ASSERT_TRUE(
      e.submit_bml(block(R"(id="p" bmla:preplan="true")", R"(<gesture id="g1" lexeme="BEAT"/>)"), "p.xml")
          .ok());
  std::vector<Event> events;
  run_until(e, 1.0, events);
  ASSERT_NE(find(feedback(events), "a:speech1:start"), nullptr);
  e.interrupt_all("the user");
  const std::vector<Event> rest = run_to_idle(e, 10.0);
  EXPECT_TRUE(e.idle());
  EXPECT_LT(e.time(), 5.0);  // not the sentence's end: it was cut off
  const auto f = feedback(rest);
  ASSERT_NE(find(f, "a:end"), nullptr);
  ASSERT_NE(find(f, "p:end"), nullptr);  // the preplanned block, never activated, ends too
  EXPECT_EQ(find(f, "a:speech1:end"), nullptr);
  int interrupted = 0;
  for (const Event* w : warnings(f)) {
    if (w->text.find("BEHAVIOR_INTERRUPTED") != std::string::npos &&
        w->text.find("interrupted by the user") != std::string::npos)
      ++interrupted;
  }
  EXPECT_GE(interrupted, 3) << "speech1, g1 and nod1 of a, and p";
  bool stopped = false;
  for (const Event& x : rest) stopped = stopped || (x.kind == Event::Kind::kSpeechStop && x.time < 1.1);
  EXPECT_TRUE(stopped);
  // What comes next performs as usual.
  ASSERT_TRUE(
      e.submit_bml(block(R"(id="b")", R"(<speech id="s"><text>Again.</text></speech>)"), "b.xml").ok());
  const std::vector<Event> again = run_to_idle(e, 20.0);
  const auto after = feedback(again);
  EXPECT_NE(find(after, "b:s:end"), nullptr);
  EXPECT_TRUE(warnings(after).empty());
}

}  // namespace
}  // namespace coverbal

namespace coverbal {
namespace {

TEST(BmlComposition, AnInterruptOfAPartOfABlockNotYetBegunActsOnceItBegins) {
  // P is preplanned (queued, not begun); B interrupts P's nod at once and activates P a second later: the
  // nod is stopped as P begins (live, the same holds for a block whose first phrase is still being planned).
  Engine e;
  ASSERT_TRUE(
      e.submit_bml(block(R"(id="p" bmla:preplan="true")",
                         R"(<speech id="speech1"><text>Hello there <sync id="s1"/> my friend.</text></speech>
                                    <head id="nod1" lexeme="NOD" start="speech1:s1" end="speech1:s1+1"/>)"),
                   "p.xml")
          .ok());
  ASSERT_TRUE(e.submit_bml(block(R"(id="b")", R"(<bmla:interrupt id="i1" target="p" exclude="speech1"/>
                                                 <bmla:activate id="a1" target="p" start="1"/>)"),
                           "b.xml")
                  .ok());
  const std::vector<Event> events = run_to_idle(e, 20.0);
  const auto f = feedback(events);
  ASSERT_NE(find(f, "p:speech1:end"), nullptr);  // the speech is performed
  EXPECT_EQ(find(f, "p:nod1:start"), nullptr);   // the nod is not
  bool interrupted = false;
  for (const Event* w : warnings(f))
    interrupted =
        interrupted || (w->bml_id == "p:nod1" && w->text.find("BEHAVIOR_INTERRUPTED") != std::string::npos);
  EXPECT_TRUE(interrupted);
}

}  // namespace
}  // namespace coverbal
