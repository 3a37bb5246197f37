// Hand orientations the arm cannot take: the wrist's, elbow's and shoulder's limits allow every wrist
// position but not every hand orientation there. Each orientation a gesture's stroke asks for is solved at
// its wrist position on the body at rest (the same analytic arm IK the motor layer performs with); where the
// reached palm or fingers are farther from the asked than the tolerance of data/production/production.json,
// the motor layer will take the nearest orientation, and this says so: a warning at the orientation's
// constraint naming the gesture, the asked directions and how far off the reached ones are.
#pragma once

#include <coverbal/spec.h>

#include <vector>

#include "murml/resolved.h"
#include "production/gesture_planner.h"
#include "production/model_parts.h"

namespace coverbal::production {

// The palm and finger directions the arm reaches for one asked hand orientation, and their angles from the
// asked (radians).
struct ReachedOrientation {
  body::Vec3 palm = body::Vec3::Zero(), fingers = body::Vec3::Zero();
  float palm_error = 0.0f, fingers_error = 0.0f;
};

// The hand orientation `hand` (a body-frame rotation from the rest orientation) with the wrist at `wrist`
// (body frame, metres), on the body at rest, the arm kept out of the torso as a performance keeps it (or,
// with `torso` false, as if there were none).
ReachedOrientation reach_orientation(const Model::Parts& model, spec::Arm arm, const body::Vec3& wrist,
                                     const body::Quat& hand, bool torso = true);

// Appends a warning to `out` for every orientation of `plan` (planned from `gesture`) that is reached more
// than the tolerance off. Orientations of strokes placed relative to wherever the hand is are not checked.
void check_orientations(const murml::ResolvedGesture& gesture, const GesturePlan& plan,
                        const Model::Parts& model, std::vector<spec::Diagnostic>& out);

}  // namespace coverbal::production
