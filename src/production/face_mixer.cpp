#include "production/face_mixer.h"

#include <algorithm>
#include <cmath>

namespace coverbal::production {

namespace {

// Blinks are planned an hour at a time, each hour from its own seed, so equal runs blink alike.
constexpr double kBlinkHour = 3600.0;
constexpr std::uint64_t kBlinkSeed = 0x5eedu;

}  // namespace

FaceMixer::FaceMixer(const Model::Parts& model)
    : model_(model),
      jaw_(model.skeleton.require("temporomandibular")),
      jaw_hinge_(model.skeleton.require_hinge("temporomandibular")),
      weights_(model.face.channel_count(), 0.0f),
      scratch_(model.face.channel_count(), 0.0f) {
  renew_blinks(0.0);
}

void FaceMixer::renew_blinks(double t) {
  blink_epoch_ = std::floor(t / kBlinkHour) * kBlinkHour;
  face::FacePlanOptions o;
  o.blink_seed = kBlinkSeed + static_cast<std::uint64_t>(blink_epoch_ / kBlinkHour);
  o.duration = kBlinkHour + 1.0;
  blinks_ = face::FacePlan::build(model_.face, model_.skeleton, {}, {}, o);
}

void FaceMixer::mix(double t, const face::FacePlan* speaking, double start, body::Pose& pose) {
  float jaw_angle = 0.0f;
  if (speaking != nullptr) {
    speaking->sample(t - start, weights_, &jaw_angle);
  } else {
    std::fill(weights_.begin(), weights_.end(), 0.0f);
    weights_[model_.face.viseme_channel(face::Viseme::kSil)] = 1.0f;
  }
  // Blinks come from the engine's own plan, so they go on between phrases too.
  if (t > blink_epoch_ + blinks_.duration() - 1.0) renew_blinks(t);
  blinks_.sample(t - blink_epoch_, scratch_);
  const int blink = model_.face.blink_channel();
  weights_[blink] = scratch_[blink];
  pose.local[jaw_] = face::jaw_rotation(jaw_hinge_, jaw_angle);
}

}  // namespace coverbal::production
