// The engine through its public API: submitting, queueing behind a running utterance, both clocks, events.
#include <coverbal/engine.h>
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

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
  // The second chunk holds a word no voice can speak (U+2603, a snowman): its planning fails while the
  // first chunk is being uttered. The first plays to its end; the next utterance waits for it, then plays.
  Engine e;
  ASSERT_TRUE(e.submit_murml("<definition><utterance><specification>Hello there, my friend. "
                             "<time id=\"b\" chunkborder=\"true\"/> and \u2603 here.</specification>"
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
      EXPECT_NE(ev.text.find("cannot be spoken"), std::string::npos) << ev.text;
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
  EXPECT_EQ(e.speech_count(), 2);
}

TEST(Engine, AnUtteranceSubmittedWhileOneRunsQueuesBehindIt) {
  Engine e;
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
  Engine e({.clock = Clock::kWall});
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

}  // namespace
}  // namespace coverbal
