// How BML blocks act on one another while the engine performs them (docs/bml.md, "Composition"): a BMLA
// interrupt (or REPLACE) stops a block's utterance — its speech, arms and head — and a preplanned block is
// activated; a volume change is put on the utterance whose phrase it changes. The engine calls these as
// blocks are submitted and as they ask (BlockAction); they act on the blackboard, the motor dispatch and
// the blocks' feedback.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "bml/change.h"
#include "production/blackboard.h"
#include "production/bml_blocks.h"
#include "production/motor_dispatch.h"
#include "production/performance_log.h"

namespace coverbal::production {

// Stops block `action.target` at t, of its behaviours those the action names (all; `include`; all but
// `exclude`): a block not yet begun is dropped as a whole; one that runs has its speech cut off, its arms
// retract to rest and its head back at the rest gaze, and, stopped as a whole, it is over once what still
// moves is. Its feedback says so (BEHAVIOR_INTERRUPTED, its end). A block not followed (over already) is
// left alone. False when it cannot act yet: a part of a block that is queued but has not begun (its first
// phrase still being planned on the wall clock) is stopped once the block begins — call it again then.
bool interrupt_block(const BlockAction& action, double t, BmlBlocks& blocks, Blackboard& board,
                     MotorDispatch& dispatch, PerformanceLog& log);

// Stops utterance `u` at t (what `behaviors` and `phrases` select: gesture and gaze ids, chunk indices):
// one not begun is dropped; one that runs has those phrases cut off, those movements retracting and turned
// back, and, stopped as a whole, is over once what still moves is.
void stop_utterance(UtteranceEntry& u, const std::function<bool(std::string_view)>& behaviors,
                    const std::function<bool(int)>& phrases, bool whole, double t, Blackboard& board,
                    MotorDispatch& dispatch, PerformanceLog& log);

// BML REPLACE by block `by` (utterance `except`) at t: every block followed is interrupted as a whole
// (interrupt_block), and every other utterance but `except` (MURML) is stopped.
void replace_all(const std::string& by, int except, double t, BmlBlocks& blocks, Blackboard& board,
                 MotorDispatch& dispatch, PerformanceLog& log);

// Begins preplanned block `target` (at once, alongside what runs); nothing for one not preplanned or begun.
void activate_block(const std::string& target, BmlBlocks& blocks, Blackboard& board);

// Puts volume change `change` of block `block` (queued as utterance `own`, submitted at `now`) on the
// utterance whose speech it changes: its own, or a running block's (for a block beginning at once). What
// cannot be changed — no such speech spoken, one already placed on the clock — is a warning of the block.
void change_volume(const bml::ParameterChange& change, PreparedBlock& block, int own, double now,
                   const BmlBlocks& blocks, Blackboard& board);

}  // namespace coverbal::production
