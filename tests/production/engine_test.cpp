// The engine through its public API: submitting, queueing behind a running utterance, both clocks, events.
#include <coverbal/engine.h>
#include <coverbal/error.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include "../support/alloc_counter.h"
#include "production/engine_access.h"

namespace coverbal {
namespace {

std::string example(const std::string& name) {
  std::ifstream in(std::string(COVERBAL_SOURCE_DIR) + "/examples/" + name + ".xml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs a simulated engine to idle, collecting its events.
std::vector<Event> run_to_idle(Engine& e, double limit = 60.0) {
  std::vector<Event> all;
  while (!e.idle() && e.time() < limit) {
    e.advance(1.0 / 60.0);
    for (auto& ev : e.poll_events()) all.push_back(ev);
  }
  return all;
}

TEST(Engine, BadInputIsRefusedWithDiagnosticsAndQueuesNothing) {
  Engine e;
  const SubmitResult r = e.submit_murml(
      "<definition><utterance><specification>Hi <time id=\"a\"/></specification>"
      "<behaviorspec id=\"g\"><gesture><affiliate onset=\"a\" end=\"zz\"/>"
      "<constraints><static slot=\"HandShape\" value=\"BSfist\"/></constraints>"
      "</gesture></behaviorspec></utterance></definition>",
      "bad.xml");
  EXPECT_FALSE(r.ok());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].where.file, "bad.xml");
  EXPECT_TRUE(e.idle());
  EXPECT_FALSE(e.submit_murml("", "empty.xml").ok());
}

TEST(Engine, AChunkThatCannotBePlannedDropsTheRestOfItsUtteranceOnly) {
  // The second chunk's planning fails (as when the synthesizer fails: validation cannot foresee it) while
  // the first chunk is being uttered. The first plays to its end; the next utterance waits for it, then
  // plays.
  Engine e;
  EngineAccess::set_plan_function(e, [](const production::PlanJob& job, const Model::Parts& model) {
    if (job.utterance->spec.file == "failing.xml" && job.chunk == 1) throw Error("the synthesizer failed");
    return production::plan_job(job, model);
  });
  ASSERT_TRUE(e.submit_murml("<definition><utterance><specification>Hello there, my friend. "
                             "<time id=\"b\" chunkborder=\"true\"/> and this here.</specification>"
                             "</utterance></definition>",
                             "failing.xml")
                  .ok());
  ASSERT_TRUE(e.submit_murml("<definition><utterance><specification>Next one.</specification>"
                             "</utterance></definition>",
                             "next.xml")
                  .ok());
  const auto events = run_to_idle(e);
  ASSERT_TRUE(e.idle());
  int errors = 0, done = 0;
  double first_speech_start = -1.0, second_speech_start = -1.0, first_words_end = -1.0;
  std::vector<std::string> words;
  for (const Event& ev : events) {
    if (ev.kind == Event::Kind::kError) {
      ++errors;
      EXPECT_EQ(ev.utterance, 0);
      EXPECT_EQ(ev.chunk, 1);
      EXPECT_EQ(ev.text, "the synthesizer failed");
    }
    if (ev.kind == Event::Kind::kUtteranceDone) ++done;
    if (ev.kind == Event::Kind::kWord) words.push_back(ev.text);
    if (ev.kind == Event::Kind::kSpeechStart && ev.utterance == 0) first_speech_start = ev.time;
    if (ev.kind == Event::Kind::kSpeechStart && ev.utterance == 1) second_speech_start = ev.time;
    if (ev.kind == Event::Kind::kWord && ev.utterance == 0) first_words_end = ev.time;
  }
  EXPECT_EQ(errors, 1);
  EXPECT_EQ(done, 2);
  EXPECT_EQ(words, (std::vector<std::string>{"Hello", "there,", "my", "friend.", "Next", "one."}));
  ASSERT_GE(first_speech_start, 0.0);
  ASSERT_GE(second_speech_start, 0.0);
  // "friend." began before the second utterance's speech, which waits until the first phrase has ended.
  EXPECT_GT(second_speech_start, first_words_end + 0.2);
}

TEST(Engine, AnUtteranceThatFailsBeforeItBeginsDoesNotLetTheNextOneOverlapTheOneBefore) {
  Engine e;
  EngineAccess::set_plan_function(e, [](const production::PlanJob& job, const Model::Parts& model) {
    if (job.utterance->spec.file == "fails.xml") throw Error("the synthesizer failed");
    return production::plan_job(job, model);
  });
  for (const char* name : {"first.xml", "fails.xml", "third.xml"}) {
    ASSERT_TRUE(e.submit_murml("<definition><utterance><specification>Hello there, my good friend, how are "
                               "you today?</specification></utterance></definition>",
                               name)
                    .ok());
  }
  const auto events = run_to_idle(e);
  double first_speech_end = -1.0, third_speech_start = -1.0;
  int errors = 0;
  for (const Event& ev : events) {
    if (ev.kind == Event::Kind::kError) ++errors;
    if (ev.kind == Event::Kind::kSpeechStart && ev.utterance == 0) first_speech_end = ev.speech->end();
    if (ev.kind == Event::Kind::kSpeechStart && ev.utterance == 2) third_speech_start = ev.time;
  }
  EXPECT_EQ(errors, 1);
  ASSERT_GT(first_speech_end, 0.0);
  EXPECT_GE(third_speech_start, first_speech_end);
}

TEST(Engine, WhatNoVoiceCanSpeakIsRefusedAtSubmitWithItsLocation) {
  Engine e;
  const SubmitResult r = e.submit_murml(
      "<definition><utterance><specification>\nHello and \u2603 "
      "here.</specification></utterance></definition>",
      "snowman.xml");
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].where.file, "snowman.xml");
  EXPECT_EQ(r.diagnostics[0].where.line, 2);
  EXPECT_EQ(r.diagnostics[0].where.column, 11);
  EXPECT_NE(r.diagnostics[0].message.find("U+2603"), std::string::npos) << r.diagnostics[0].message;
  EXPECT_TRUE(e.idle());
  // Built in code, with bytes that are not UTF-8: refused, and the message does not repeat them.
  spec::Utterance u;
  u.file = "code";
  u.tokens.push_back({spec::Token::Kind::kWord, "caf\xe9", false, {"code", 1, 1}});
  const SubmitResult bad = e.submit(u);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.diagnostics[0].message.find('\xe9'), std::string::npos);
  EXPECT_NE(bad.diagnostics[0].message.find("UTF-8"), std::string::npos);
}

TEST(Engine, Figure2ProducesItsEventsInOrder) {
  Engine e;
  const std::vector<JointRotation> at_rest(e.joint_rotations().begin(), e.joint_rotations().end());
  ASSERT_TRUE(e.submit_murml(example("figure2"), "figure2.xml").ok());
  const auto events = run_to_idle(e);
  ASSERT_TRUE(e.idle());
  std::vector<std::string> words;
  std::vector<ChunkState> states[2];
  int speech = 0, done = 0;
  double last = -1.0;
  std::vector<std::string> phases;
  for (const Event& ev : events) {
    EXPECT_GE(ev.time, last - 1.0 / 60.0);  // in time order within a frame's batch, frames in order
    last = std::max(last, ev.time);
    if (ev.kind == Event::Kind::kWord) words.push_back(ev.text);
    if (ev.kind == Event::Kind::kChunkState) states[ev.chunk].push_back(ev.state);
    if (ev.kind == Event::Kind::kSpeechStart) ++speech;
    if (ev.kind == Event::Kind::kUtteranceDone) ++done;
    if (ev.kind == Event::Kind::kPhaseStart && ev.arm == "right_arm") phases.push_back(to_string(ev.phase));
    EXPECT_NE(ev.kind, Event::Kind::kError) << ev.text;
  }
  EXPECT_EQ(words, (std::vector<std::string>{"And", "now", "take", "the", "bar", "and", "make", "it", "this",
                                             "big."}));
  EXPECT_EQ(speech, 2);
  EXPECT_EQ(done, 1);
  EXPECT_EQ(phases, (std::vector<std::string>{"preparation", "stroke", "hold", "retraction"}));
  EXPECT_EQ(states[0].front(), ChunkState::kInPrep);
  EXPECT_EQ(states[0].back(), ChunkState::kDone);
  EXPECT_EQ(states[1].back(), ChunkState::kDone);
  // Back at rest: the arms where they started (the motor layer's rest posture), the face's jaw closed.
  ASSERT_EQ(e.joint_rotations().size(), at_rest.size());
  for (std::size_t j = 0; j < at_rest.size(); ++j) {
    const JointRotation& a = at_rest[j];
    const JointRotation& b = e.joint_rotations()[j];
    EXPECT_NEAR(std::abs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z), 1.0f, 2e-3f) << e.joint_names()[j];
  }
  EXPECT_EQ(e.joint_names().size(), 57u);
  EXPECT_EQ(e.face_channels().size(), e.face_weights().size());
}

TEST(Engine, AnUtteranceSubmittedWhileOneRunsQueuesBehindIt) {
  Engine e({.record_timeline = true});
  ASSERT_TRUE(e.submit_murml(example("circle"), "circle.xml").ok());
  for (int k = 0; k < 60; ++k) e.advance(1.0 / 60.0);
  const double first_end_estimate = e.timeline().chunks[0].speech_end;
  const SubmitResult second = e.submit_murml(example("figure2"), "figure2.xml");
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second.utterance, 1);
  run_to_idle(e);
  const Timeline tl = e.timeline();
  ASSERT_EQ(tl.chunks.size(), 3u);
  EXPECT_EQ(tl.chunks[1].utterance, 1);
  EXPECT_GE(tl.chunks[1].speech_start, first_end_estimate + 0.25 - 1e-9);
  EXPECT_GE(tl.chunks[2].speech_start, tl.chunks[1].speech_end);
  ASSERT_EQ(tl.gestures.size(), 2u);
  // The second utterance's gesture starts preparing only once the first chunk is over (no overlap on an arm).
  EXPECT_GE(tl.gestures[1].phases.front().start, tl.gestures[0].phases[2].end - 1e-9);
}

TEST(Engine, TheWallClockRunsTheSamePerformance) {
  Engine e({.clock = Clock::kWall, .record_timeline = true});
  ASSERT_TRUE(e.submit_murml(example("symmetric_dynamic"), "symmetric_dynamic.xml").ok());
  const auto start = std::chrono::steady_clock::now();
  bool moved = false;
  while (!e.idle() && std::chrono::steady_clock::now() - start < std::chrono::seconds(20)) {
    e.update();
    for (const JointRotation& q : e.joint_rotations()) moved = moved || std::abs(q.w) < 0.99f;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(e.idle());
  EXPECT_TRUE(moved);
  const Timeline tl = e.timeline();
  ASSERT_EQ(tl.gestures.size(), 1u);
  EXPECT_EQ(tl.gestures[0].phases.size(), 4u);
  EXPECT_GE(e.time(), tl.chunks[0].speech_end);
}

// A short utterance with a gesture, for the tests that perform many.
const char* const kShort =
    "<definition><utterance><specification>Hi <time id=\"a\"/> there. <time id=\"b\"/></specification>"
    "<behaviorspec id=\"g\"><gesture><affiliate onset=\"a\" end=\"b\"/><constraints><parallel>"
    "<static slot=\"HandShape\" value=\"BSflat\"/>"
    "<static slot=\"HandLocation\" value=\"LocChest LocCenterRight LocNorm\"/>"
    "</parallel></constraints></gesture></behaviorspec></utterance></definition>";

TEST(Engine, TheClockRefusesStepsItCannotTake) {
  Engine e;
  ASSERT_TRUE(e.submit_murml(kShort, "short.xml").ok());
  ASSERT_TRUE(e.advance(0.5));
  for (const double dt :
       {-1.0, -1e-9, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
        std::numeric_limits<double>::quiet_NaN(), Engine::kMaxClock, std::numeric_limits<double>::max()}) {
    EXPECT_FALSE(e.advance(dt)) << dt;
    EXPECT_DOUBLE_EQ(e.time(), 0.5);
  }
  EXPECT_FALSE(e.update());  // a simulated-clock engine is not moved by the wall clock
  for (const JointRotation& q : e.joint_rotations()) ASSERT_TRUE(std::isfinite(q.w + q.x + q.y + q.z));
  run_to_idle(e);
  EXPECT_TRUE(e.idle());
  Engine wall({.clock = Clock::kWall});
  EXPECT_FALSE(wall.advance(0.1));
  EXPECT_TRUE(wall.update());
}

TEST(Engine, BadOptionsAndNoModelAreErrors) {
  EXPECT_THROW(Engine(std::shared_ptr<const Model>()), Error);
  EXPECT_THROW(Engine({.voice = "fr"}), Error);
  EXPECT_THROW(Engine({.rate = 10}), Error);
  EXPECT_THROW(Engine({.rate = 1000}), Error);
  EXPECT_NO_THROW(Engine({.voice = "de", .rate = 80}));
}

TEST(Engine, SpeechClipsStayValidForWhoeverHoldsThem) {
  Engine e;
  ASSERT_TRUE(e.submit_murml(example("figure2"), "figure2.xml").ok());
  std::vector<std::shared_ptr<const SpeechClip>> clips;
  for (const Event& ev : run_to_idle(e)) {
    if (ev.kind != Event::Kind::kSpeechStart) continue;
    ASSERT_TRUE(ev.speech);
    EXPECT_DOUBLE_EQ(ev.speech->start, ev.time);
    EXPECT_EQ(ev.speech->chunk, ev.chunk);
    clips.push_back(ev.speech);
  }
  ASSERT_EQ(clips.size(), 2u);
  // Performed, retired (once the face has relaxed), and more performed since: the clips are as they were
  // handed out.
  for (int k = 0; k < 90; ++k) e.advance(1.0 / 60.0);
  EXPECT_EQ(EngineAccess::entries(e).utterances, 0u);
  ASSERT_TRUE(e.submit_murml(example("circle"), "circle.xml").ok());
  run_to_idle(e, 120.0);
  for (const auto& clip : clips) {
    EXPECT_GT(clip->samples.size(), 1000u);
    EXPECT_EQ(clip->sample_rate, 22050);
    EXPECT_GT(clip->end(), clip->start);
  }
  EXPECT_LT(clips[0]->end(), clips[1]->start);
}

TEST(Engine, UnpolledEventsAreBoundedAndTheDropIsSaid) {
  Engine e({.max_events = 16});
  ASSERT_TRUE(e.submit_murml(example("figure2"), "figure2.xml").ok());
  while (!e.idle() && e.time() < 60.0) e.advance(1.0 / 60.0);
  const std::vector<Event> events = e.poll_events();
  ASSERT_EQ(events.size(), 17u);
  EXPECT_EQ(events[0].kind, Event::Kind::kWarning);
  EXPECT_NE(events[0].text.find("events were dropped"), std::string::npos) << events[0].text;
  EXPECT_EQ(events.back().kind, Event::Kind::kUtteranceDone);  // the latest ones are kept
  EXPECT_TRUE(e.poll_events().empty());
}

TEST(Engine, WithoutRecordingTheTimelineHoldsWhatStillRuns) {
  Engine e;
  ASSERT_TRUE(e.submit_murml(example("figure2"), "figure2.xml").ok());
  for (int k = 0; k < 120; ++k) e.advance(1.0 / 60.0);
  const Timeline running = e.timeline();
  EXPECT_EQ(running.chunks.size(), 2u);
  EXPECT_FALSE(running.words.empty());
  run_to_idle(e);
  for (int k = 0; k < 120; ++k) e.advance(1.0 / 60.0);  // the face relaxes, then the utterance is retired
  const Timeline over = e.timeline();
  EXPECT_TRUE(over.chunks.empty());
  EXPECT_TRUE(over.words.empty());
  EXPECT_TRUE(over.gestures.empty());
}

// Performs `text` to idle on the simulated clock (frames of 1/30 s), then `settle` more frames.
void perform(Engine& e, const char* text, int settle) {
  ASSERT_TRUE(e.submit_murml(text, "short.xml").ok());
  int frames = 0;
  while (!e.idle() && frames < 3000) {
    e.advance(1.0 / 30.0);
    e.poll_events();
    ++frames;
  }
  ASSERT_TRUE(e.idle());
  for (int k = 0; k < settle; ++k) {
    e.advance(1.0 / 30.0);
    e.poll_events();
  }
}

TEST(Engine, TwoThousandUtterancesLeaveTheEngineAsLargeAsItWas) {
  Engine e;
  struct Sample {
    std::size_t live_bytes = 0;
    std::size_t allocations = 0;  // while performing one utterance
    std::size_t idle_allocations = 0;
  };
  auto sample = [&] {
    Sample s;
    const coverbal::testing::AllocationCounter during;
    perform(e, kShort, 40);
    s.allocations = during.count();
    const coverbal::testing::AllocationCounter idle;
    for (int k = 0; k < 100; ++k) e.advance(1.0 / 30.0);
    s.idle_allocations = idle.count();
    // (The planner thread may not have let its last job go yet when it is slow to be scheduled.)
    EngineAccess::wait_for_planner(e);
    s.live_bytes = coverbal::testing::live_bytes();
    return s;
  };
  for (int k = 0; k < 99; ++k) perform(e, kShort, 40);
  const Sample at100 = sample();
  for (int k = 100; k < 1999; ++k) perform(e, kShort, 40);
  const Sample at2000 = sample();
  // Everything of the performed utterances was retired: the blackboard is empty.
  const auto entries = EngineAccess::entries(e);
  EXPECT_EQ(entries.utterances, 0u);
  EXPECT_EQ(entries.chunks, 0u);
  EXPECT_EQ(entries.gestures, 0u);
  // Memory flat: the heap holds no more than a few pages more after 1,900 more utterances (it held 330 KB
  // more per utterance when nothing was retired).
  EXPECT_LT(static_cast<double>(at2000.live_bytes), static_cast<double>(at100.live_bytes) + 64 * 1024.0)
      << at100.live_bytes << " -> " << at2000.live_bytes;
  // The cost of a frame and of an utterance flat: an idle frame allocates nothing, then as now, and an
  // utterance does the same work (its allocations within 2 %).
  EXPECT_EQ(at100.idle_allocations, 0u);
  EXPECT_EQ(at2000.idle_allocations, 0u);
  EXPECT_NEAR(static_cast<double>(at2000.allocations), static_cast<double>(at100.allocations),
              0.02 * static_cast<double>(at100.allocations));
  EXPECT_GT(e.time(), 2000.0);
  std::printf("live heap %zu -> %zu bytes; allocations per utterance %zu -> %zu\n", at100.live_bytes,
              at2000.live_bytes, at100.allocations, at2000.allocations);
}

TEST(Engine, EnginesOnTwoThreadsShareAModel) {
  const auto model = Model::builtin();
  std::vector<int> words(2, 0);
  auto agent = [&](int k) {
    Engine e(model);
    if (!e.submit_murml(example(k == 0 ? "figure2" : "circle"), "u.xml").ok()) return;
    while (!e.idle() && e.time() < 60.0) {
      e.advance(1.0 / 60.0);
      for (const Event& ev : e.poll_events()) words[k] += ev.kind == Event::Kind::kWord ? 1 : 0;
    }
  };
  std::thread a(agent, 0), b(agent, 1);
  a.join();
  b.join();
  EXPECT_EQ(words[0], 10);
  EXPECT_GT(words[1], 3);
}

}  // namespace
}  // namespace coverbal
