// The face of a performing agent, every frame: the speech animation of the phrase being spoken (each chunk's
// face plan on its own clock, prepared in InPrep), the engine's own blinks that go on between phrases too,
// and the jaw they drive. Allocates nothing per frame (the blink plan is renewed once an hour).
#pragma once

#include <span>
#include <vector>

#include "body/pose.h"
#include "face/face_plan.h"
#include "production/model_parts.h"

namespace coverbal::production {

class FaceMixer {
 public:
  explicit FaceMixer(const Model::Parts& model);

  // The face at time t: `speaking` the face plan of the phrase that speaks now (null: silence), started at
  // `start`. Writes the weights and the jaw's rotation into `pose`.
  void mix(double t, const face::FacePlan* speaking, double start, body::Pose& pose);

  std::span<const float> weights() const { return weights_; }

  // How long a phrase's face plan goes on after its speech (carry-over of the last viseme, the brows'
  // decay): it is sampled until then.
  static constexpr double kTail = 1.0;

 private:
  void renew_blinks(double t);

  const Model::Parts& model_;
  int jaw_ = -1;
  const body::HingeLimit& jaw_hinge_;
  face::FacePlan blinks_;
  double blink_epoch_ = 0.0;  // the engine time the blink plan starts at
  std::vector<float> weights_, scratch_;
};

}  // namespace coverbal::production
