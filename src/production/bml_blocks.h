// The BML blocks an engine performs (Engine::submit_bml, docs/bml.md): each block read, timed by the BML
// scheduler with layouts estimated from the model, translated into an utterance of the paper's production
// model (bml/translate.h), and followed while it is performed, its feedback sent as kBmlFeedback events
// (bml/block_feedback.h). Blocks are performed one after another in the order they were submitted, like
// the engine's utterances (a block is over when its speech and movements are and its last scheduled sync
// point has passed: ValidationOptions::lasts): APPEND as BML says; a MERGE block submitted while another
// still runs waits for it (with a warning); REPLACE and the BMLA scheduling extensions are warnings, not
// performed yet.
#pragma once

#include <coverbal/engine.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bml/block_feedback.h"
#include "bml/feedback.h"
#include "motor/agent.h"
#include "production/gesture_planner.h"
#include "production/model_parts.h"
#include "production/motor_dispatch.h"
#include "production/performance_log.h"
#include "production/validation.h"

namespace coverbal::production {

// A block read and translated, not yet queued.
struct PreparedBlock {
  std::vector<spec::Diagnostic> diagnostics;  // the reader's, the scheduler's warnings, what is left out
  std::vector<bml::Feedback> warnings;        // the same warnings as BML feedback
  std::optional<spec::Utterance> utterance;   // none: the block cannot be performed (errors)
  bool readable = false;  // the reader found no error (else one PARSING_FAILURE warning is prepared)
  std::vector<double> speech_starts;  // per chunk: its speech's scheduled start, s after the block's start
  double lasts = 0.0;                 // the block's last scheduled sync point, s after its start
  bml::Block block;
  bml::Schedule schedule;
  std::vector<bml::Tracking> tracking;
  std::vector<std::optional<GesturePlan>> plans;  // per behaviour: its movement as planned, if it is one
  std::vector<GazeProgram> gazes;                 // times from the block's start
  std::vector<StanceProgram> stances;             // times from the block's start

  // How its utterance is validated (the engine queues it so; `coverbal check` checks it so).
  ValidationOptions validation(int rate) const { return {.rate = rate, .speech_starts = speech_starts, .lasts = lasts}; }
};

class BmlBlocks {
 public:
  explicit BmlBlocks(const Model::Parts& model) : model_(model), targets_(model.targets) {}

  // The scene's targets that gaze and pointing name: the model's, as the engine's caller changed them.
  bml::Targets& targets() { return targets_; }

  // Reads and translates a block. Its speech is synthesized once here (`voice`, `rate` in words per minute)
  // for the timing of its marks; `busy`: something is still performed, which a MERGE block waits for.
  // The movements' phases are estimated from where `agent`'s hands are now and the model's motor laws.
  PreparedBlock prepare(std::string_view text, std::string_view file_name, const std::string& voice, int rate,
                        bool busy, const motor::Agent& agent) const;
  // Follows the queued block (its utterance `utterance`, validated as `valid`); its warnings are sent now.
  void add(int utterance, PreparedBlock block, const ValidUtterance& valid, double t, PerformanceLog& log);
  // A block that is not queued: its warnings are sent, and for a block that was read but cannot be performed
  // (`diagnostics` has the errors) one CANNOT_CREATE_BEHAVIOR naming the first error.
  void refuse(PreparedBlock block, const std::vector<spec::Diagnostic>& diagnostics, double t,
              PerformanceLog& log) const;
  // The frame at time t: the events pushed since the last frame are read and the feedback they make is
  // pushed; a block that began hands its gazes and stances to `dispatch`. Allocates nothing when no block is
  // followed.
  void frame(double t, PerformanceLog& log, MotorDispatch& dispatch);
  bool empty() const { return active_.empty(); }

 private:
  struct Active {
    int utterance = -1;
    bml::BlockFeedback feedback;
    std::vector<GazeProgram> gazes;      // handed to the head as the block begins
    std::vector<StanceProgram> stances;  // handed to the keyframed-posture MCP as it begins
  };
  const Model::Parts& model_;
  bml::Targets targets_;
  std::vector<Active> active_;
  std::vector<Event> events_;
  std::vector<bml::Feedback> out_;
};

}  // namespace coverbal::production
