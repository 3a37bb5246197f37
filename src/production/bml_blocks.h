// The BML blocks an engine performs (Engine::submit_bml, docs/bml.md): each block read, timed by the BML
// scheduler with layouts estimated from the model (references to blocks that run: their sync points as
// reached or planned), translated into an utterance of the paper's production model (bml/translate.h), and
// followed while it is performed, its feedback sent as kBmlFeedback events (bml/block_feedback.h). A block
// is over when its speech and movements are and its last scheduled sync point has passed
// (ValidationOptions::lasts). Composition (the engine acts on it): MERGE begins at once, alongside what
// runs (one voice: its speech waits for the one speaking); APPEND, appendAfter and chunkAfter wait; REPLACE
// stops everything first; a preplanned block is planned and held until an activate (or a block's onStart)
// starts it. The BMLA controls — a block's interrupt and onStart as it begins, <bmla:interrupt> and
// <bmla:activate> at their start — are handed to the engine as BlockActions.
#pragma once

#include <coverbal/engine.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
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
  std::vector<int> speech_rates;      // per chunk: the rate a change of the block gives it (0: the engine's)
  std::vector<bml::ParameterChange> volumes;  // the block's volume changes (of its speeches or others')
  double lasts = 0.0;                         // the block's last scheduled sync point, s after its start
  bml::Block block;
  bml::Schedule schedule;
  std::vector<bml::Tracking> tracking;
  std::vector<std::optional<GesturePlan>> plans;  // per behaviour: its movement as planned, if it is one
  std::vector<GazeProgram> gazes;                 // times from the block's start
  std::vector<StanceProgram> stances;             // times from the block's start
  std::vector<TransitionProgram> transitions;     // times from the block's start

  // A warning about it: a diagnostic at `where` and the warningFeedback `id` of `type`.
  void warn(const std::string& id, bml::WarningType type, const std::string& message,
            const spec::SourceLocation& where);
  // The warningFeedback alone, for a warning its diagnostics already hold.
  void tell(const std::string& id, bml::WarningType type, const std::string& message);
  // How its utterance is validated (the engine queues it so; `coverbal check` checks it so).
  ValidationOptions validation(int rate) const {
    return {.rate = rate, .speech_starts = speech_starts, .speech_rates = speech_rates, .lasts = lasts};
  }
};

// A block that begins at once when it is submitted, alongside what runs (MERGE without appendAfter or
// chunkAfter, not preplanned) or after stopping it (REPLACE).
bool begins_now(const bml::Block& block);

// What a block asks of the engine as it runs.
struct BlockAction {
  enum class Kind : std::uint8_t { kInterrupt, kActivate };
  Kind kind = Kind::kInterrupt;
  std::string target;                         // a block's id
  std::string by;                             // "bml2", or "bml2:i1" for a behaviour
  std::vector<std::string> include, exclude;  // interrupt: only these behaviours / all but these
};

class BmlBlocks {
 public:
  explicit BmlBlocks(const Model::Parts& model) : model_(model), targets_(model.targets) {}

  // The scene's targets that gaze and pointing name: the model's, as the engine's caller changed them.
  bml::Targets& targets() { return targets_; }

  // Reads and translates a block submitted at `now`. Its speech is synthesized once here (`voice`, `rate` in
  // words per minute) for the timing of its marks. The movements' phases are estimated from where
  // `agent`'s hands are now and the model's motor laws. A block that begins now (MERGE, REPLACE) may refer
  // to the sync points of the blocks that run.
  PreparedBlock prepare(std::string_view text, std::string_view file_name, const std::string& voice, int rate,
                        const motor::Agent& agent, double now = 0.0) const;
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
  // What the blocks asked of the engine in the last frame (cleared by the next).
  std::span<const BlockAction> actions() const { return actions_; }
  // No block is performed or waits to begin (a preplanned one waiting for its activation does not count).
  bool empty() const;

  // The utterance performing block `id` (-1: none is followed).
  int utterance_of(std::string_view id) const;
  // The preplanned block of `utterance` is activated: it begins as the engine starts it.
  void activate(int utterance);
  // The speech behaviour spoken as chunk `local` of `utterance` (nullptr: none), and the chunk a speech is
  // spoken as (-1: none).
  const std::string* speech_of(int utterance, int local) const;
  int chunk_of(int utterance, std::string_view speech) const;
  // Block `utterance`'s behaviours that `selected` says are stopped at t by `by`; `whole`: the block ends.
  void interrupt(int utterance, const std::function<bool(std::string_view)>& selected, bool whole,
                 const std::string& by, double t, PerformanceLog& log);
  // The ids of the blocks followed, oldest first.
  std::vector<std::string> blocks() const;

 private:
  struct Active {
    int utterance = -1;
    bml::BlockFeedback feedback;
    std::vector<GazeProgram> gazes;              // handed to the head as the block begins
    std::vector<StanceProgram> stances;          // handed to the keyframed-posture MCP as it begins
    std::vector<TransitionProgram> transitions;  // the same
    bool held = false;                           // preplanned, not yet activated
    std::vector<std::size_t> controls;           // its <bmla:interrupt> and <bmla:activate>, not yet done
  };
  void control(const Active& a, std::size_t behavior);
  void emit(Active& a, PerformanceLog& log, std::size_t from);
  const Model::Parts& model_;
  bml::Targets targets_;
  std::vector<Active> active_;
  std::vector<Event> events_;
  std::vector<bml::Feedback> out_;
  std::vector<BlockAction> actions_;
};

}  // namespace coverbal::production
