// BML feedback (../shared/BML.md): what a realizer tells the dialogue system while it performs — a block's
// start and end (blockProgress), every sync point passed (syncPointProgress), what it could not do as asked
// (warningFeedback), and the timing it plans (predictionFeedback). Each element is written as the XML a peer
// expects, one per message; feedback.xml holds them all in the order sent.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bml/block.h"
#include "bml/schedule.h"

namespace coverbal::bml {

struct Feedback {
  enum class Kind : std::uint8_t { kBlockProgress, kSyncPointProgress, kWarning, kPrediction };
  Kind kind = Kind::kBlockProgress;
  // kBlockProgress "bml1:start" / "bml1:end"; kSyncPointProgress "bml1:g1:stroke"; kWarning the block or
  // "block:behaviour"; kPrediction the block.
  std::string id;
  double time = 0.0;         // kSyncPointProgress: seconds from the block's start
  double global_time = 0.0;  // the realizer's clock
  std::string character;     // characterId, may be empty
  WarningType warning = WarningType::kImpossibleToSchedule;  // kWarning
  std::string text;  // kWarning: what happened; kPrediction: the <bml> element with the planned timings
};

// One element, ready to send: <blockProgress id="bml1:start" globalTime="0.0000" characterId="..."/>.
std::string to_xml(const Feedback& feedback);
// feedback.xml: <feedback xmlns="http://www.bml-initiative.org/bml/bml-1.0"> holding every element in order.
std::string feedback_document(std::span<const Feedback> feedback);
// The same of elements already written (to_xml, an engine's kBmlFeedback events).
std::string feedback_document(std::span<const std::string> elements);

// The progress feedback a scheduled block gives when it starts at `block_start` on the realizer's clock, in
// the order it is sent: its start, every sync point of every behaviour by time (at equal times in the
// block's order, each behaviour's in its own order), its end (at its last sync point).
std::vector<Feedback> progress(const Block& block, const Schedule& schedule, double block_start);

// The block with every behaviour's sync points as planned, in seconds from its start (start="1.2000"
// stroke="1.8500" ...), for <predictionFeedback>.
Feedback prediction(const Block& block, const Schedule& schedule, double block_start);

}  // namespace coverbal::bml
