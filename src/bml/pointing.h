// BML <pointing target="..."> as a MURML gesture for the motor layer: the gestuary's POINT with the hand on
// the target's side (or `mode`'s; BOTH_HANDS: the hand on its side, a warning), its wrist kPointReach of the
// arm's length from the shoulder toward the target, the index finger along the line from the wrist to the
// target, the palm turned down (numeric MURML values in the body frame).
#pragma once

#include <coverbal/spec.h>

#include <optional>
#include <vector>

#include "bml/block.h"
#include "bml/gestuary.h"
#include "body/math.h"
#include "murml/body_vocabulary.h"

namespace coverbal::bml {

inline constexpr float kPointReach = 0.75f;

// The pointing gesture at `target` (body frame, metres); nullopt, with the gestuary's warning in `notes`,
// when the gestuary has no POINT.
std::optional<spec::Gesture> pointing_form(const Behavior& behavior, const body::Vec3& target,
                                           const Gestuary& gestuary, const murml::BodyVocabulary& vocabulary,
                                           std::vector<spec::Diagnostic>& notes);

}  // namespace coverbal::bml
