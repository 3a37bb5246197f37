// The face of a performing agent, every frame: the speech animation of the phrase being spoken (each chunk's
// face plan on its own clock, prepared in InPrep), the engine's own blinks that go on between phrases too,
// the jaw they drive, and keyframed expressions (a face lexeme, MURML face keyframes: play()). An expression
// sets the channels it names while it plays (the speech's brows and blinks add to them: the larger weight
// counts); when it ends, its last weights stay (a face lexeme ends at 0, a face shift keeps its expression)
// until another expression names those channels. Allocates nothing per frame (the blink plan is renewed once
// an hour).
#pragma once

#include <array>
#include <span>
#include <vector>

#include "body/pose.h"
#include "face/face_plan.h"
#include "production/gesture_planner.h"
#include "production/model_parts.h"

namespace coverbal::production {

class FaceMixer {
 public:
  explicit FaceMixer(const Model::Parts& model);

  // The face at time t: `speaking` the face plan of the phrase that speaks now (null: silence), started at
  // `start`. Writes the weights and the jaw's rotation into `pose`.
  void mix(double t, const face::FacePlan* speaking, double start, body::Pose& pose);

  std::span<const float> weights() const { return weights_; }

  // Plays the face channels of a keyframed track from `onset` (its times are from there). Channels the face
  // lacks are left out; with kMaxExpressions still playing, the oldest is cut off (its weights at t stay).
  void play(const KeyframeTrack& track, double onset, double t, int id = -1);
  // Stops the expressions played with `id` at t (BML interrupt): from where they are, back to 0 over
  // `relax` s; one not yet begun is dropped.
  void stop(int id, double t, double relax);
  static constexpr int kMaxExpressions = 4;

  // How long a phrase's face plan goes on after its speech (carry-over of the last viseme, the brows'
  // decay): it is sampled until then.
  static constexpr double kTail = 1.0;

 private:
  void renew_blinks(double t);
  struct Expression {
    bool used = false;
    spec::KeyframeMode mode = spec::KeyframeMode::kSpline;
    std::vector<int> channels;
    std::vector<double> times;   // on the engine's clock
    std::vector<float> weights;  // frame-major
    int order = 0;
    int id = -1;  // who played it (a gesture's id)
  };
  // Each channel of `e` at t into `out`.
  void sample(const Expression& e, double t, std::span<float> out) const;

  const Model::Parts& model_;
  int jaw_ = -1;
  const body::HingeLimit& jaw_hinge_;
  face::FacePlan blinks_;
  double blink_epoch_ = 0.0;  // the engine time the blink plan starts at
  std::vector<float> weights_, scratch_;
  std::array<Expression, kMaxExpressions> expressions_;
  std::vector<float> rest_;  // what ended expressions left, per channel
  int order_ = 0;
};

}  // namespace coverbal::production
