// Random arm configurations within every joint limit, and the goals they reach: test and benchmark data
// whose every goal is reachable by construction.
#pragma once

#include <random>

#include "ik/arm_ik.h"

namespace coverbal::ik {

struct ArmSample {
  ArmGoal goal;  // the wrist position and hand orientation (body frame) of the configuration
  Quat clavicle, shoulder, elbow, wrist;  // the configuration's local rotations
  bool consistent = false;  // the clavicle rule's fixed point was found: solve_arm can reproduce it
};

// Shoulder and wrist uniformly over their cones' directions and twist ranges, the elbow flexed at least
// `min_flexion` (radians; keeps targets off the edge of reach); the clavicle as clavicle_rotation() puts it
// for the resulting wrist, iterated to its fixed point. The rest of the body is in its rest pose.
ArmSample sample_arm(const ArmModel& arm, const ArmParameters& params, const body::Transform& torso,
                     std::mt19937& rng, float min_flexion = 0.15f);

}  // namespace coverbal::ik
