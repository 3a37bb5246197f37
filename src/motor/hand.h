// The hand as the motor layer drives it: the finger joints of a hand shape, and the hand's orientation from
// the MURML features that give it (Kopp & Wachsmuth 2004: palm and extended-finger orientation).
#pragma once

#include <array>
#include <string_view>

#include "body/math.h"
#include "ik/arm_ik.h"

namespace coverbal::motor {

inline constexpr int kHandJoints = 15;
// The finger joints of a hand shape, without the side prefix (l_/r_), in the order of HandShape.
inline constexpr std::array<std::string_view, kHandJoints> kHandJointNames = {
    "thumb1",  "thumb2", "thumb3", "index1", "index2", "index3", "middle1", "middle2",
    "middle3", "ring1",  "ring2",  "ring3",  "pinky1", "pinky2", "pinky3"};

// Local rotations of a hand's finger joints (identity: the rest pose, fingers straight).
using HandShape = std::array<body::Quat, kHandJoints>;

// The body-frame rotation of a hand from its rest orientation (palm towards the thigh: +x for the right
// hand, -x for the left; fingers down) to the one whose palm faces `palm_normal` and whose extended fingers
// point along `finger_direction` (the part of it perpendicular to the palm normal). Both need not be unit;
// a finger direction parallel to the palm normal keeps the rest finger direction's perpendicular part, or
// when that fails, any.
body::Quat hand_orientation(ik::Side side, const body::Vec3& palm_normal, const body::Vec3& finger_direction);

}  // namespace coverbal::motor
