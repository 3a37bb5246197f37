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

}  // namespace coverbal::motor
