// The global scheduler (Kopp & Wachsmuth 2004, "The Production Process", Lurking): a Pending chunk may be
// uttered once the chunk before it is Subsiding (or Done), and an utterance begins once the one before it is
// over. Then the chunk lurks: the intra-chunk synchrony planned in InPrep (on the phrase's own clock) is
// placed on the engine's clock and reconciled with the onsets of the intonation and gesture phrases — the
// silent pause after the previous phrase is stretched exactly as much as the gestures' preparations need
// (their durations estimated by the log law from where the hands are now), and the gestures are handed to
// the motor layer. Gestures timed in seconds run on their utterance's clock from its start.
#pragma once

#include <vector>

#include "bml/change.h"
#include "motor/agent.h"
#include "production/blackboard.h"
#include "production/chunk_plan.h"
#include "production/model_parts.h"
#include "production/motor_dispatch.h"
#include "production/performance_log.h"

namespace coverbal::production {

// When a chunk's phrase begins: not before `earliest`, the normal pause after the previous phrase's end (if
// any), and later still when a gesture's preparation, estimated from the hand's current position, needs
// more time before its stroke onset (pause stretching).
struct PhraseOnset {
  double start = 0.0;
  double normal = 0.0;  // the start without stretching
};
PhraseOnset phrase_onset(const ChunkPlan& plan, double t, double earliest, double previous_speech_end,
                         const motor::Agent& agent, const ProductionParams& params);

// The synchrony of a gesture timed in seconds (MURML <timing onset end>): its stroke begins at the onset; a
// stroke longer than its time is played faster to fit (down to half its natural duration; beyond that it
// overruns the end); a repeatable dynamic stroke is repeated to fill the time (repetitions()).
GestureTiming timed_synchrony(GesturePlan& plan, const spec::Timing& timing, const ProductionParams& params);

// A phrase's samples as a volume change (BMLA parametervaluechange, bml/change.h) makes them: each scaled by
// the change's percent at its time (`origin`: when the change's block began, on the engine's clock), the
// ones before the change's start as they were; clipped to 16 bits.
void change_volume(SpeechClip& clip, const bml::ParameterChange& change, double origin);

class Scheduler {
 public:
  Scheduler(const Model::Parts& model, motor::Agent& agent, MotorDispatch& dispatch)
      : model_(model), agent_(agent), dispatch_(dispatch) {}

  // Lurking: places every chunk that may be uttered at time t on the clock.
  void run(double t, Blackboard& board, PerformanceLog& log);
  // Starts an utterance without chunks (gestures timed in seconds only) once the one before it is over.
  void start_chunkless(double t, Blackboard& board, PerformanceLog& log);

 private:
  void start_utterance(UtteranceEntry& u, double t, Blackboard& board, PerformanceLog& log);
  void place(ChunkEntry& c, double t, Blackboard& board, PerformanceLog& log);
  // Puts a gesture on the blackboard with its timing (on a clock starting at `origin`).
  int add_gesture(UtteranceEntry& u, int chunk, const GesturePlan& plan, const GestureTiming& timing,
                  double origin, Blackboard& board);
  bool previous_over(const UtteranceEntry& u, double t, Blackboard& board) const;

  const Model::Parts& model_;
  motor::Agent& agent_;
  MotorDispatch& dispatch_;
};

}  // namespace coverbal::production
