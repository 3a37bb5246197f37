// The motor control program of the neck and eyes (Kopp & Wachsmuth 2004, Figure 4: planning modules for the
// neck and the eyes): an LMP per head gesture with keys of gaze direction and head movement, in joint space
// (parametric keyframing of the torso's turning joints, vc4, skullbase and the eyeballs). By the gesture's
// influence level (MotorParams::gaze) the torso takes a share of the gaze's yaw, the head follows a share of
// the rest, split between neck and skull base, and the eyes turn the rest of the way; every angle within its
// joint's limits. A gesture activates at its start time from the joints' current angles and rates (C1) and
// cuts off the one before it. It runs before the torso is posed (Agent::update), so the arms move with a
// turned torso.
#pragma once

#include <array>
#include <span>

#include "body/skeleton.h"
#include "motor/events.h"
#include "motor/joint_channels.h"
#include "motor/motor_params.h"
#include "motor/tracks.h"

namespace coverbal::motor {

struct HeadKey {
  double time = 0.0;
  body::Vec3 gaze = body::Vec3::UnitZ();     // where the eyes look, body frame (need not be unit)
  body::Quat head = body::Quat::Identity();  // extra head rotation, body frame: a nod, a tilt
};

struct HeadGesture {
  int id = 0;
  double start_time = 0.0;  // the LMP's activation (at most the first key's time)
  std::span<const HeadKey> keys;
  GazeInfluence influence = GazeInfluence::kNeck;  // how much of the body turns to the gaze
};

class HeadMcp {
 public:
  static constexpr int kMaxGestures = 4;

  HeadMcp(const body::Skeleton& skeleton, const MotorParams& params);

  // Set-up: throws coverbal::Error for invalid keys, a start after the first key, a start before that of
  // the gesture that runs, or when all slots are in use. Gestures not yet begun may be added in any order.
  void add(const HeadGesture& gesture);
  // One frame: writes the torso's turning joints, vc4, skullbase and the eyeball joints of `local` while a
  // gesture is active.
  void update(double t, std::span<body::Quat> local, EventQueue& events);
  // Drops gesture `id` if it has not begun (true); a running one is cut off by the next one added.
  bool remove(int id);
  // The gesture running now (-1: none).
  int running() const { return current_ >= 0 ? slots_[current_].id : -1; }

  // The joint angles a key puts the torso and head in at an influence level (the torso joints', then vc4,
  // skullbase, left eye, right eye channels).
  void key_angles(const HeadKey& key, GazeInfluence influence, std::span<float> out) const;
  const JointChannels& channels() const { return channels_; }
  bool active() const { return current_ >= 0; }

 private:
  struct Slot {
    bool used = false, started = false, stroke_started = false, ended = false;
    int id = 0;
    double start = 0.0;
    double activated = 0.0;  // the frame time it started at (at or after `start`)
    AngleTrack track;
  };

  const body::Skeleton& skeleton_;
  MotorParams params_;
  JointChannels channels_;
  int torso_ = 0;  // the torso's turning joints: the first channels' joints
  std::array<Slot, kMaxGestures> slots_;
  int current_ = -1;
  bool initialized_ = false;
  double time_ = 0.0;
  std::array<float, kMaxChannels> angles_{}, rates_{};
};

}  // namespace coverbal::motor
