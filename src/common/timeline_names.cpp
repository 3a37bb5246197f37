// Names of the timeline's enumerations, as timeline.json spells them.
#include <coverbal/timeline.h>

namespace coverbal {

const char* to_string(ChunkState state) {
  switch (state) {
    case ChunkState::kInPrep:
      return "InPrep";
    case ChunkState::kPending:
      return "Pending";
    case ChunkState::kLurking:
      return "Lurking";
    case ChunkState::kInExec:
      return "InExec";
    case ChunkState::kSubsiding:
      return "Subsiding";
    case ChunkState::kDone:
      return "Done";
  }
  return "?";
}

const char* to_string(GesturePhase phase) {
  switch (phase) {
    case GesturePhase::kPreparation:
      return "preparation";
    case GesturePhase::kStroke:
      return "stroke";
    case GesturePhase::kHold:
      return "hold";
    case GesturePhase::kRetraction:
      return "retraction";
  }
  return "?";
}

const char* to_string(Transition transition) {
  switch (transition) {
    case Transition::kRest:
      return "rest";
    case Transition::kInterimRest:
      return "interim_rest";
    case Transition::kDirect:
      return "direct";
  }
  return "?";
}

}  // namespace coverbal
