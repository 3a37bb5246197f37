#include "production/composition.h"

#include <algorithm>
#include <functional>
#include <string_view>
#include <vector>

#include "bml/translate.h"

namespace coverbal::production {

// A volume change of block `block` (queued as utterance `own`) for a speech of its own or of a block
// that runs; what cannot be changed is a warning of the block.
void change_volume(const bml::ParameterChange& c, PreparedBlock& block, int own, double now,
                   const BmlBlocks& bml, Blackboard& board) {
  const bml::Block& b = block.block;
  const bml::Behavior& behavior = b.behaviors[c.behavior];
  const auto refuse = [&](const std::string& why) {
    block.warn(b.id + ":" + behavior.id, bml::WarningType::kCannotCreateBehavior, why, behavior.where);
  };
  int target = own, chunk = -1;
  double origin = -1.0;  // the change's times from its block's start: this utterance's
  if (c.block == b.id) {
    const std::vector<std::size_t> order = bml::speech_order(b, block.schedule);
    for (std::size_t k = 0; k < order.size(); ++k) {
      if (b.behaviors[order[k]].id == c.speech) chunk = static_cast<int>(k);
    }
  } else {
    target = bml.utterance_of(c.block);
    if (target < 0) return refuse("its target block " + c.block + " is not running: nothing is changed");
    if (!begins_now(b)) {
      return refuse("a change of another block's speech is made by a block that begins at once (MERGE): " +
                    c.block + ":" + c.speech + " is not changed");
    }
    chunk = bml.chunk_of(target, c.speech);
    origin = now;
  }
  UtteranceEntry* u = board.utterance(target);
  if (u == nullptr || chunk < 0) {
    return refuse("its target " + c.block + ":" + c.speech +
                  " is no speech that is spoken: nothing is changed");
  }
  const ChunkEntry* ch = board.chunk(u->first_chunk + chunk);
  if (ch != nullptr && ch->state >= ChunkState::kLurking) {
    return refuse(c.block + ":" + c.speech +
                  " has been placed on the clock already: its volume is not changed");
  }
  u->volumes.push_back({chunk, c, origin});
}

// A BMLA interrupt (or REPLACE) of a block: what it has not begun is dropped, what it performs stops
// (its speech cut off, its arms retracting, its head back at the rest gaze), of the behaviours the action
// names; the block's feedback says so.
bool interrupt_block(const BlockAction& a, double t, BmlBlocks& bml, Blackboard& board,
                     MotorDispatch& dispatch, PerformanceLog& log) {
  const int id = bml.utterance_of(a.target);
  UtteranceEntry* u = id >= 0 ? board.utterance(id) : nullptr;
  if (u == nullptr) return true;  // over already (or never submitted): nothing to stop
  const auto named = [](const std::vector<std::string>& ids, std::string_view x) {
    return std::find(ids.begin(), ids.end(), x) != ids.end();
  };
  const bool whole = a.include.empty() && a.exclude.empty();
  const std::function<bool(std::string_view)> selected = [&](std::string_view behavior) {
    return (a.include.empty() || named(a.include, behavior)) && !named(a.exclude, behavior);
  };
  if (!u->started && !whole) return u->done;  // nothing of it runs yet to stop in part: once it begins
  stop_utterance(
      *u, selected,
      [&](int local) {
        const std::string* speech = bml.speech_of(id, local);
        return speech != nullptr ? selected(*speech) : whole;
      },
      whole, t, board, dispatch, log);
  bml.interrupt(id, selected, whole, a.by, t, log);
  return true;
}

void stop_utterance(UtteranceEntry& u, const std::function<bool(std::string_view)>& behaviors,
                    const std::function<bool(int)>& phrases, bool whole, double t, Blackboard& board,
                    MotorDispatch& dispatch, PerformanceLog& log) {
  if (!u.started) {
    // Nothing of it began: it is dropped.
    board.stop_speech(
        u.id, [](int) { return true; }, t, log);
    u.done = true;
    u.held = false;
    return;
  }
  board.stop_speech(u.id, phrases, t, log);
  dispatch.interrupt(u.id, behaviors, t, board, log);
  if (whole) u.interrupted = true;
}

void replace_all(const std::string& by, int except, double t, BmlBlocks& bml, Blackboard& board,
                 MotorDispatch& dispatch, PerformanceLog& log) {
  for (const std::string& id : bml.blocks())
    interrupt_block({BlockAction::Kind::kInterrupt, id, by, {}, {}}, t, bml, board, dispatch, log);
  // The utterances that are no blocks (MURML) too.
  const auto all = [](auto) { return true; };
  for (UtteranceEntry& u : board.utterances()) {
    if (u.id != except && !u.done && !u.interrupted)
      stop_utterance(u, all, all, true, t, board, dispatch, log);
  }
}

// A BMLA activate (or onStart) of a preplanned block: it begins now, alongside what runs.
void activate_block(const std::string& target, BmlBlocks& bml, Blackboard& board) {
  const int id = bml.utterance_of(target);
  UtteranceEntry* u = id >= 0 ? board.utterance(id) : nullptr;
  if (u == nullptr || !u->held) return;  // not preplanned, or begun already
  u->held = false;
  u->merged = true;
  bml.activate(id);
}

}  // namespace coverbal::production
