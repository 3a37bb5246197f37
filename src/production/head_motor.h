// The neck's motor program: gaze directions from the gestures (MURML GazeDirection / Neck), else straight
// ahead at the listener, turned over neck (vc4) and head (skullbase) and the eyes, each within its limits,
// and followed with a critically damped second-order filter so the head never jumps.
#pragma once

#include <span>
#include <vector>

#include "body/pose.h"
#include "production/gesture_planner.h"

namespace coverbal::production {

class HeadMotor {
 public:
  static constexpr int kCapacity = 64;
  explicit HeadMotor(const body::Skeleton& skeleton);

  // Gaze keys of one gesture on the engine's clock, held from `from` to `to` (then back to the listener).
  void add(double from, double to, std::span<const GazeKey> keys, double key_offset, bool point_to);
  void update(double t, body::Pose& pose);
  bool busy() const;

 private:
  struct Episode {
    double from = 0.0, to = 0.0, offset = 0.0;
    bool point_to = false;
    int first = 0, count = 0;  // into keys_
  };
  body::Vec3 target(double t) const;

  const body::Skeleton& skeleton_;
  int neck_, head_, left_eye_, right_eye_;
  body::Vec3 eyes_;  // the eyes' rest position, for point_to targets
  std::vector<Episode> episodes_;
  std::vector<GazeKey> keys_;
  double last_t_ = -1.0;
  float yaw_ = 0.0f, pitch_ = 0.0f, yaw_rate_ = 0.0f, pitch_rate_ = 0.0f;
};

}  // namespace coverbal::production
