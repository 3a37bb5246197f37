// The blackboards of the chunks in production (Kopp & Wachsmuth 2004, "The Production Process", Figure 3):
// each chunk is processed on its own blackboard running through InPrep, Pending, Lurking, InExec, Subsiding
// and Done, and the modules — speech synthesis, gesture planning, the face, the scheduler, the motor layer —
// contribute to it. Here: the utterances submitted, their chunks and their gestures, each under an id that
// grows over the engine's life, and the state changes that feedback from execution brings.
//
// Finished utterances are retired: once an utterance is done (every chunk Done, every gesture's movement
// over) and its face has relaxed, its entries leave the blackboard (into the performance log's record when
// the engine records), so an engine that keeps talking stays the same size.
#pragma once

#include <coverbal/engine.h>
#include <coverbal/timeline.h>

#include <array>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bml/change.h"
#include "motor/motor_params.h"
#include "production/chunk_plan.h"
#include "production/gesture_planner.h"
#include "production/performance_log.h"
#include "production/validation.h"

namespace coverbal::production {

struct PlanJob;  // production/planner.h

struct UtteranceEntry {
  int id = 0;
  std::shared_ptr<const ValidUtterance> data;
  std::vector<GesturePlan> timed_plans;  // its gestures timed in seconds (not bound to words)
  int first_chunk = 0;                   // chunk id of its first chunk
  int chunk_count = 0;
  bool started = false;
  bool done = false;
  // It begins as the one before it subsides, not once it is over (the paper's next chunk, co-articulated
  // with it: BMLA chunkAfter).
  bool co_articulated = false;
  // It begins at once, alongside those before it (BML MERGE): its speech waits only for the voice.
  bool merged = false;
  // Preplanned (BMLA preplan): planned, but it begins only once activated; until then none waits for it.
  bool held = false;
  bool interrupted = false;   // stopped as a whole: over when what still moves is, not at `lasts`
  double start = 0.0;         // when it started, on the engine's clock
  std::vector<int> gestures;  // gesture ids
  // Changes of its phrases' volume (BMLA parametervaluechange), applied as each is placed on the clock.
  struct VolumeChange {
    int chunk = 0;  // its chunk's index in the utterance
    bml::ParameterChange change;
    double origin = -1.0;  // when the change's block began, on the engine's clock (< 0: this one's start)
  };
  std::vector<VolumeChange> volumes;
};

struct ChunkEntry {
  int id = 0;
  int utterance = 0;  // utterance id
  int local = 0;      // index among its utterance's chunks
  ChunkState state = ChunkState::kInPrep;
  bool planning = false;  // handed to the planner
  bool dropped = false;   // its utterance failed: never performed
  std::shared_ptr<PlanJob> job;
  const ChunkPlan* plan = nullptr;  // the blackboard's contents once InPrep is over (owned by the job)
  double speech_start = 0.0, speech_end = 0.0;
  std::vector<int> gestures;  // gesture ids, in stroke order
  TimelineChunk record;
  std::shared_ptr<const SpeechClip> clip;
  bool speech_announced = false;
  std::size_t next_word = 0, next_mark = 0;  // the phrase's words and marks announced so far
};

struct GestureEntry {
  int id = 0;
  TimelineGesture record;
  int chunk = -1;  // chunk id; -1: timed in seconds
  int utterance = 0;
  const GesturePlan* plan = nullptr;  // in its chunk's plan or its utterance's timed plans
  int arms_active = 0;                // arms still moving for it
  std::array<bool, 2> arm_done{};
  std::array<motor::Retraction, 2> retraction{motor::Retraction::kRest, motor::Retraction::kRest};
  std::array<std::vector<TimelinePhase>, 2> arm_phases;  // each arm's phases; the record joins them
  double stroke_onset = 0.0, hold_start = 0.0, hold_end = 0.0, period = 0.0;
  int repetitions = 1;
  bool finished = false;
};

class Blackboard {
 public:
  // Entries by id; null once retired (or never made).
  UtteranceEntry* utterance(int id);
  ChunkEntry* chunk(int id);
  GestureEntry* gesture(int id);
  const ChunkEntry* chunk(int id) const;

  // The entries not yet retired, oldest first.
  std::deque<UtteranceEntry>& utterances() { return utterances_; }
  std::deque<ChunkEntry>& chunks() { return chunks_; }
  std::deque<GestureEntry>& gestures() { return gestures_; }
  const std::deque<UtteranceEntry>& utterances() const { return utterances_; }
  const std::deque<ChunkEntry>& chunks() const { return chunks_; }
  const std::deque<GestureEntry>& gestures() const { return gestures_; }

  // Puts an utterance and its chunks (InPrep, not yet planning) on the blackboard.
  UtteranceEntry& add(std::shared_ptr<const ValidUtterance> utterance, std::vector<GesturePlan> timed_plans);
  GestureEntry& add_gesture();

  // Another chunk was submitted after this one (planned or not): retractions lead into the interim rest.
  bool more_to_come(int chunk) const { return chunk + 1 < next_chunk_; }
  // The end of the speech last uttered before chunk `c` (dropped chunks skipped, retired ones remembered), or
  // -1e300 when nothing was uttered before it.
  double previous_speech_end(const ChunkEntry& c) const;
  // When the voice is free: the end of every phrase placed on the clock (-1e300: none yet).
  double voice_free() const;
  // Changes a chunk's state, recording the change and announcing it.
  void set_state(ChunkEntry& c, ChunkState s, double t, PerformanceLog& log);

  // Feedback from execution at time t: the speech of lurking and executing chunks begins, its words and
  // marks are reached; an executing chunk whose phrase and strokes are over is Subsiding while a gesture
  // still retracts, then Done; an utterance whose chunks are Done and whose gestures are over is done.
  void progress(double t, PerformanceLog& log);

  // Stops the speech of utterance `utterance` at t, of its chunks `phrase` says (by their index in it): one
  // not yet begun is dropped, the one speaking is cut off (kSpeechStop; its words and marks after t are not
  // reached).
  void stop_speech(int utterance, const std::function<bool(int)>& phrase, double t, PerformanceLog& log);

  // Retires the oldest utterances that are done and whose last phrase ended `face_tail` seconds before t,
  // with their chunks and gestures; their records go into the log's record when it records.
  void retire(double t, double face_tail, PerformanceLog& log);

 private:
  std::deque<UtteranceEntry> utterances_;
  std::deque<ChunkEntry> chunks_;
  std::deque<GestureEntry> gestures_;
  int next_utterance_ = 0, next_chunk_ = 0, next_gesture_ = 0;
  double retired_speech_end_ = -1e300;
};

// The words and marks of a chunk's phrase as spoken, its visemes and accents, on the engine's clock (the
// chunk is placed: Lurking or later).
void add_phrase(const ChunkEntry& c, Timeline& out);

// A gesture's phases over all its arms: each phase from the first arm's start to the last arm's end, in
// order (a phase no arm had is left out); a phase begins only when the one before it ended on both arms.
void join_phases(GestureEntry& g);

}  // namespace coverbal::production
