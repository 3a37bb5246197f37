// How a behaviour's planner can space its sync points, estimated before anything is planned (the Layouts
// bml::schedule() times a block with). Speech is rigid: its words at the rate, its marks where they fall.
// A movement (gesture, pointing, head, murmlgesture) has the paper's phases as coverbal's motor layer makes
// them: preparation (right before the stroke: no pre-stroke hold), the stroke (its peak `stroke_offset` after
// its onset, as the paper's stroke anticipates the affiliate; faster to half its duration, never slower), a
// post-stroke hold as long as asked, the retraction. A gaze, face lexeme or posture has an
// attack, a sustain as long as asked and a decay; a gaze shift or face shift an attack, or as long as asked.
// Anything else: start and end, as far apart as asked.
#pragma once

#include <cstddef>
#include <span>

#include "bml/block.h"
#include "bml/schedule.h"

namespace coverbal::bml {

struct LayoutParams {
  double seconds_per_word = 0.375;  // 60 / rate
  double preparation = 0.5;         // s, squeezable to half, stretchable to twice
  double stroke = 0.4;              // s from strokeStart to strokeEnd, squeezable to half
  double stroke_offset = 0.3;       // s from strokeStart to stroke (at most the stroke)
  double retraction = 0.5;          // s, squeezable to half
  double attack = 0.3;              // s (gaze, face, posture), squeezable to a third, stretchable to twice
  double sustain = 0.0;             // s a face expression holds when nothing times it
  double decay = 0.3;               // s (gaze, face), as the attack
};

Layout estimated_layout(const Behavior& behavior, const LayoutParams& params);

// An expression's frames by strength: the largest, and the first and the last frame within `tolerance` of
// it (its attack peak and its relax). Empty strengths give zeros.
struct FullStrength {
  double full = 0.0;
  std::size_t first = 0, last = 0;
};
FullStrength full_strength(std::span<const double> strength, double tolerance);

}  // namespace coverbal::bml
