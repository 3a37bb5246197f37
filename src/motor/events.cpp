#include "motor/events.h"

namespace coverbal::motor {

const char* to_string(Limb limb) {
  switch (limb) {
    case Limb::kRightArm:
      return "right_arm";
    case Limb::kLeftArm:
      return "left_arm";
    case Limb::kHead:
      return "head";
  }
  return "?";
}

const char* to_string(Phase phase) {
  switch (phase) {
    case Phase::kPreparation:
      return "preparation";
    case Phase::kStroke:
      return "stroke";
    case Phase::kHold:
      return "hold";
    case Phase::kRetraction:
      return "retraction";
  }
  return "?";
}

}  // namespace coverbal::motor
