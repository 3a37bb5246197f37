// The hand as the motor layer drives it: the finger joints of a hand shape (in the order of the MURML
// vocabulary's hand postures). The hand's orientation arrives as a body-frame quaternion; the one that
// PalmOrientation and ExtFingerOrientation describe is murml::BodyVocabulary::hand_orientation.
#pragma once

#include <array>
#include <string_view>

#include "body/math.h"

namespace coverbal::motor {

inline constexpr int kHandJoints = 15;
// The finger joints of a hand shape, without the side prefix (l_/r_), in the order of HandShape.
inline constexpr std::array<std::string_view, kHandJoints> kHandJointNames = {
    "thumb1",  "thumb2", "thumb3", "index1", "index2", "index3", "middle1", "middle2",
    "middle3", "ring1",  "ring2",  "ring3",  "pinky1", "pinky2", "pinky3"};

// Local rotations of a hand's finger joints (identity: the rest pose, fingers straight).
using HandShape = std::array<body::Quat, kHandJoints>;

}  // namespace coverbal::motor
