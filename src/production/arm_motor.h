// One arm's motor control program as the scheduler drives it (Kopp & Wachsmuth 2004, "Gesture Motor
// Control"): the gestures planned for the arm queue up with their stroke times; each frame the arm
//  - lets the next gesture's preparation activate itself when the logarithmic law says it must start to
//    reach the stroke's start in time from where the hand is now (T = c ln(|x - x_s| + 1)),
//  - forms, at that moment and from the hand's current position and velocity, one continuous wrist
//    trajectory through the preparation and the stroke's guiding strokes (so motion is C1 at every
//    activation, also out of the middle of a retraction),
//  - moves hand orientation (quaternion interpolation) and hand shape (finger keyframes) with it,
//  - solves the arm's IK each frame (swivel by Eq. 1, tracked from the previous frame),
//  - after the post-stroke hold retracts: straight on into the next preparation when it is due within the
//    direct threshold (co-articulation), else to the interim rest position when a next chunk is
//    anticipated, else to the rest position in joint space.
// The queue and all buffers are reserved up front: a frame allocates nothing.
#pragma once

#include <array>
#include <span>
#include <vector>

#include <coverbal/timeline.h>

#include "body/pose.h"
#include "ik/arm_ik.h"
#include "motor/trajectory.h"
#include "murml/resolved.h"
#include "production/gesture_planner.h"
#include "production/params.h"

namespace coverbal::production {

// A gesture's part on one arm, with its place on the engine's clock.
struct ArmGestureRequest {
  int gesture = -1;                // the engine's gesture index (timeline)
  const ArmStroke* stroke = nullptr;  // kept alive by the caller until the gesture is done
  double stroke_onset = 0.0;
  int repetitions = 1;
  double stroke_end = 0.0;         // the stroke's movement (with repetitions) ends here ...
  double hold_end = 0.0;           // ... and its post-stroke hold here: then retraction
};

struct MotorEvent {
  int gesture = -1;
  spec::Arm arm = spec::Arm::kRight;
  GesturePhase phase = GesturePhase::kPreparation;
  bool start = true;
  double time = 0.0;
  // The end of a hold or of a retraction says how the gesture's movement ends: straight into the next
  // preparation (no retraction, or one cut off by it), the interim rest, or the rest position.
  Transition transition = Transition::kRest;
  bool has_transition = false;
};

class ArmMotor {
 public:
  static constexpr int kQueueCapacity = 64;

  ArmMotor(const body::Skeleton& skeleton, spec::Arm arm, const ProductionParams& params);

  spec::Arm arm() const { return arm_; }
  // Queues a gesture (in stroke-onset order); false when the queue is full.
  bool enqueue(const ArmGestureRequest& request);
  // Whether more gestures are expected (a next chunk is being planned): retractions then go to the interim
  // rest position instead of the rest position.
  void set_anticipating(bool anticipating) { anticipating_ = anticipating; }

  // The wrist's position now (body frame) and the duration the log law gives a preparation from it to x_s.
  Vec3d wrist() const { return wrist_; }
  double preparation_time(const Vec3d& x_s) const;
  // A gesture is queued or moving, or the arm is not yet back at rest.
  bool busy() const;

  // One frame at time t: writes the arm's and hand's local rotations into `pose`. `torso` is the model
  // transform of the clavicle's parent this frame; `model` the previous frame's FK (for the hand's state).
  void update(double t, const body::Transform& torso, std::span<const body::Transform> model, body::Pose& pose,
              std::vector<MotorEvent>& events);

 private:
  enum class Mode { kRest, kCartesian, kJointRetraction };
  // kParked: the post-stroke hold is over and the hand waits in place for the next preparation (direct).
  enum class Stage { kNone, kPreparation, kStroke, kHold, kParked, kRetraction, kDone };

  void activate(double t, std::span<const body::Transform> model, const body::Pose& pose,
                std::vector<MotorEvent>& events);
  void begin_retraction(double t, const body::Pose& pose, std::vector<MotorEvent>& events);
  void emit(std::vector<MotorEvent>& events, GesturePhase phase, bool start, double time) const;
  body::Quat orientation_at(double t) const;
  void apply_hand_shape(double t, body::Pose& pose) const;

  const body::Skeleton& skeleton_;
  spec::Arm arm_;
  const ProductionParams& params_;
  const motor::TrajectoryParams& trajectory_params_;
  const ik::ArmParameters& ik_params_;
  ik::ArmModel model_;
  std::array<int, murml::kHandJointCount> hand_joints_{};
  Vec3d rest_wrist_, interim_rest_;

  std::array<ArmGestureRequest, kQueueCapacity> ring_{};  // queued gestures, the oldest at head_
  int head_ = 0, count_ = 0;
  bool anticipating_ = false;

  // The active gesture.
  ArmGestureRequest active_;
  bool has_active_ = false;
  Transition transition_ = Transition::kRest;
  Stage stage_ = Stage::kNone;
  Mode mode_ = Mode::kRest;
  motor::Trajectory trajectory_;
  std::vector<motor::GuidingStroke> strokes_;  // scratch for forming trajectories
  double stroke_start_ = 0.0, stroke_end_ = 0.0, hold_end_ = 0.0, activation_ = 0.0;
  bool has_orientation_ = false;
  body::Quat orientation_from_ = body::Quat::Identity();
  std::vector<OrientationKey> orientation_keys_;  // absolute times
  murml::HandPosture shape_from_;
  std::vector<PostureKey> shape_keys_;  // absolute times
  bool has_shape_ = false;

  // Joint-space retraction.
  double retraction_start_ = 0.0, retraction_end_ = 0.0;
  std::array<body::Quat, 4> retraction_from_{};  // clavicle, shoulder, elbow, wrist
  std::array<body::Quat, murml::kHandJointCount> retraction_fingers_{};

  // The hand's state.
  Vec3d wrist_ = Vec3d::Zero(), wrist_velocity_ = Vec3d::Zero();
  double last_t_ = -1.0;
  float swivel_ = std::numeric_limits<float>::quiet_NaN();
};

}  // namespace coverbal::production
