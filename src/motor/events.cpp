#include "motor/events.h"

namespace coverbal::motor {

std::string_view to_string(Limb limb) {
  const auto arm = arm_of(limb);
  return arm ? spec::to_string(*arm) : spec::to_string(spec::Scope::kHead);
}

Limb limb_of(spec::Arm arm) { return arm == spec::Arm::kRight ? Limb::kRightArm : Limb::kLeftArm; }

std::optional<spec::Arm> arm_of(Limb limb) {
  switch (limb) {
    case Limb::kRightArm:
      return spec::Arm::kRight;
    case Limb::kLeftArm:
      return spec::Arm::kLeft;
    case Limb::kHead:
      break;
  }
  return std::nullopt;
}

}  // namespace coverbal::motor
