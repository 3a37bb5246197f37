// The motor control program of one arm (Kopp & Wachsmuth 2004, "Gesture Motor Control", Figure 4): local
// motor programs for wrist position (working space, the B-spline trajectories of motor/trajectory.h), wrist
// orientation (quaternion interpolation, preparation and stroke), swivel (keyframed), hand shape (parametric
// keyframing of the finger joints) and wrist retraction (joint space), run concurrently in a controller
// network in which they activate and deactivate each other and themselves:
//
// - a gesture's wrist-position LMP estimates every frame the preparation its stroke needs from the current
//   hand position (T = c ln(|x - x_s| + 1)) and activates itself when now + T reaches the stroke onset; it
//   then forms its trajectory (preparation, then the strokes) from the hand's current position and velocity,
//   deactivates whatever moved the wrist before (cutting off a retraction, ending a hold) and activates its
//   gesture's orientation, swivel and hand-shape LMPs, each set up from the current state of its joints;
// - after the stroke the hand holds; at the hold's end the retraction LMPs activate (a trajectory to the
//   rest or interim rest position, the wrist joint and the fingers back to rest in joint space) — unless the
//   next gesture's preparation has taken over first.
//
// The arm starts in its rest posture (the rest wrist position of data/motor/mcp.json, solved by the IK).
// Each frame, as the paper: the external LMPs (wrist position, orientation, swivel) give the IK goal, the arm
// IK (src/ik) solves clavicle, shoulder, elbow and wrist within their limits (swivel from its LMP or Eq. 1),
// then the joint-angle LMPs override their joints. Gestures may be added while earlier ones run; nothing is
// allocated per frame (fixed gesture slots with reserved storage).
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "body/pose.h"
#include "ik/arm_ik.h"
#include "motor/events.h"
#include "motor/guiding_stroke.h"
#include "motor/hand.h"
#include "motor/joint_channels.h"
#include "motor/motor_params.h"
#include "motor/tracks.h"
#include "motor/trajectory.h"

namespace coverbal::motor {

// The hand's orientation in the body frame (rotation from its rest orientation, as ik::ArmGoal) at a time.
struct OrientationKey {
  double time = 0.0;
  body::Quat orientation = body::Quat::Identity();
};
// The swivel angle (radians, ik::ArmGoal's convention: positive turns the elbow outwards) at a time.
struct SwivelKey {
  double time = 0.0;
  float swivel = 0.0f;
};
// The finger joints' local rotations at a time.
struct HandShapeKey {
  double time = 0.0;
  HandShape shape{};
};

// One arm's part of a gesture, as the production layer resolves it from MURML: the expressive phase as
// guiding strokes from x_s starting at t_s (empty: a static gesture, held at x_s), the post-stroke hold's
// end, where the retraction goes, and keys for the hand's orientation, the swivel and the hand shape
// (empty: that LMP is not used; the wrist keeps its joint angles, the swivel follows Eq. 1, the fingers
// stay).
struct ArmGesture {
  int id = 0;
  Vec3d start_position = Vec3d::Zero();  // x_s, metres, body frame
  double start_time = 0.0;               // t_s: stroke onset, seconds
  std::span<const GuidingStroke> strokes;
  // A static gesture's stroke (the hand formed and held at x_s) lasts until then before its post-stroke
  // hold; NaN: it is a moment. Dynamic gestures' strokes end with their last guiding stroke.
  double stroke_end = std::numeric_limits<double>::quiet_NaN();
  double hold_until = std::numeric_limits<double>::infinity();  // the retraction's start
  Retraction retraction = Retraction::kRest;
  // It activates itself by then at the latest (its preparation the longer, the hand going straight on
  // into it); by default as late as its preparation allows.
  double activate_at = std::numeric_limits<double>::infinity();
  std::span<const OrientationKey> orientation;
  std::span<const SwivelKey> swivel;
  std::span<const HandShapeKey> hand_shape;
};

// Which LMPs of a gesture are running, for feedback and tests.
enum class GestureState : std::uint8_t { kPending, kPreparation, kStroke, kHold, kRetraction, kDone };

class ArmMcp {
 public:
  static constexpr int kMaxGestures = 4;  // pending and running at once
  static constexpr int kMaxStrokes = 32;  // per gesture, before preparation and circumvention
  // Guiding strokes step 2 may insert into one movement to circumvent the torso.
  static constexpr int kCircumventionStrokes = 24;

  ArmMcp(const body::Skeleton& skeleton, spec::Arm side, const MotorParams& params,
         const TrajectoryParams& trajectory, const ik::ArmParameters& ik);
  // Not copyable: copies would lose the reserved storage of the trajectories (allocations per frame).
  ArmMcp(const ArmMcp&) = delete;
  ArmMcp& operator=(const ArmMcp&) = delete;

  // Adds a gesture's LMPs (set-up path: throws coverbal::Error naming the problem when the gesture is
  // invalid, starts before a gesture added earlier, or no slot is free). They activate themselves.
  void add(const ArmGesture& gesture);
  // Drops every gesture not yet active.
  void clear_pending();
  // Stops gesture `id` (BML interrupt): one not yet active is dropped (true: nothing of it was performed);
  // one that moves retracts to rest from where the wrist is now, the phase it is in ending there.
  bool interrupt(int id, EventQueue& events);

  // One frame at time t (non-decreasing). `torso` is the model transform of the arm's torso joint (the
  // clavicle's parent) this frame; `local` all joints' local rotations, of which this arm's are rewritten.
  // Wrist positions are in the body frame, whose origin lies at `body_origin` in model space (the root's
  // translation from its rest: a stance lowers it, and the gestures go with it).
  // `hull`, when given, is the torso in this frame: the IK keeps the arm out of it.
  void update(double t, const body::Transform& torso, std::span<body::Quat> local, EventQueue& events,
              const body::Vec3& body_origin = body::Vec3::Zero(), const body::TorsoHullPose* hull = nullptr);

  spec::Arm side() const { return arm_.side; }
  Limb limb() const { return limb_of(arm_.side); }
  const ik::ArmModel& arm() const { return arm_; }

  // The wrist's current position and velocity (commanded; as the trajectory gives them) and the time.
  HandState hand_state() const { return {time_, position_, velocity_}; }
  // The preparation the log law estimates from the current hand position to x_s (for the scheduler).
  double preparation_estimate(const Vec3d& x_s) const {
    return preparation_duration(trajectory_params_, position_, x_s);
  }
  // The trajectory moving the wrist now (a gesture's or the retraction's), or nullptr (the arm rests as it
  // is).
  const Trajectory* active_trajectory() const;
  // The state of the gesture added with `id` (kDone also for unknown ids).
  GestureState state(int id) const;
  int pending_count() const;
  // When the gesture that moves the arm relaxes: its hold's end (the hold is planned to end then, or it is
  // retracting since the last frame); nullopt while none is past its preparation, or none moves it.
  std::optional<double> relax_time() const;
  // The last frame's IK result.
  const ik::ArmSolution& last_solution() const { return solution_; }

 private:
  struct Slot {
    bool used = false;
    GestureState state = GestureState::kPending;
    int id = 0;
    Vec3d x_s = Vec3d::Zero();
    double t_s = 0.0, stroke_end = 0.0, hold_until = 0.0, delay = 0.0;
    double activate_at = std::numeric_limits<double>::infinity();
    Retraction retraction = Retraction::kRest;
    std::vector<GuidingStroke> strokes;  // reserved: kMaxStrokes + 1
    RotationTrack orientation;
    AngleTrack swivel, hand;
    bool has_orientation = false, has_swivel = false, has_hand = false;
    int trajectory = -1;  // into trajectories_, once active
    bool stroke_started = false, stroke_ended = false;
  };
  enum class Source : std::uint8_t { kNone, kGesture, kRetraction };

  void activate(Slot& slot, double t, EventQueue& events);
  void start_retraction(Slot& slot, double t, EventQueue& events);
  // The retraction from `from` (moving at `from_velocity`) at t0, the phase `ending` ending there.
  void retract(Slot& slot, double t0, const Vec3d& from, const Vec3d& from_velocity, Phase ending,
               EventQueue& events);
  void end_current(double t, bool interrupted, EventQueue& events);
  void phase_events(Slot& slot, double t, EventQueue& events);
  Slot* next_pending();
  // The wrist position and the hand's body-frame orientation of the arm chain in `local`.
  void chain(const body::Transform& torso, std::span<const body::Quat> local, Vec3d* wrist,
             body::Quat* hand) const;

  // The last two frames' torso and arm rotations (clavicle, shoulder, elbow, wrist): the hand's orientation
  // and the rates an activating LMP starts from are derived from them only when one activates.
  struct ArmFrame {
    double time = 0.0;
    body::Transform torso;
    std::array<body::Quat, 4> local{};
  };
  void record_frame(double t, const body::Transform& torso, std::span<const body::Quat> local);
  body::Quat frame_hand(const ArmFrame& f) const;
  // The hand's orientation (body frame) and the wrist joint's local rotation at time t, extrapolated from
  // the last frame by their rates, and those rates (outer-frame angular velocities).
  void hand_state_at(double t, body::Quat* hand, body::Vec3* hand_rate) const;
  void wrist_state_at(double t, body::Quat* wrist, body::Vec3* wrist_rate) const;
  // The fingers' angles at time t, extrapolated from the last frame.
  void finger_state_at(double t, std::span<float> angles) const;

  const body::Skeleton& skeleton_;
  ik::ArmModel arm_;
  MotorParams params_;
  TrajectoryParams trajectory_params_;
  ik::ArmParameters ik_params_;
  JointChannels fingers_;

  std::array<Slot, kMaxGestures> slots_;
  int current_ = -1;  // the slot of the gesture moving the arm (or whose retraction does)
  Source source_ = Source::kNone;
  // The wrist-position LMPs' trajectories: only the gesture moving the arm needs its own, and the next one
  // forms its trajectory into the other when it activates. Their storage grows in add() to what the largest
  // gesture added needs (set-up path), so an arm that never gestured holds little and forming never
  // allocates.
  std::array<Trajectory, 2> trajectories_{Trajectory(1), Trajectory(1)};
  Trajectory retraction_{8};
  RotationTrack wrist_retraction_;
  AngleTrack relax_;
  std::vector<GuidingStroke> scratch_;  // preparation + strokes, reserved
  std::vector<float> zeros_;

  // The live state the LMPs start from.
  bool started_ = false;
  double time_ = 0.0;
  Vec3d position_ = Vec3d::Zero(), velocity_ = Vec3d::Zero();
  std::array<ArmFrame, 2> frames_{};
  int latest_ = 0, frame_count_ = 0;
  body::Quat wrist_hold_ = body::Quat::Identity();
  std::array<float, kMaxChannels> finger_angles_{}, finger_rates_{};
  float swivel_ = 0.0f, swivel_rate_ = 0.0f;
  bool ik_ran_ = false;
  ik::ArmSolution solution_;
};

}  // namespace coverbal::motor
