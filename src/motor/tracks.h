// Parametric keyframing (Kopp & Wachsmuth 2004: "parametric keyframing (for hand movement, wrist retraction
// and swivel movement) and quaternion interpolation for wrist preparation and stroke"): tracks of timed keys
// that an LMP starts, when it activates, from the body's current state.
//
// A track's controller is set up at activation (start()): from the current value and rate it runs a cubic
// Hermite segment into the first key (so the motion is C1 at the activation, whatever was moving before),
// then from key to key with a minimum-jerk ease (zero rate at every key, bell-shaped rate in between), and
// holds the last key. Fixed capacities; evaluating allocates nothing.
#pragma once

#include <array>
#include <span>

#include "body/math.h"

namespace coverbal::motor {

inline constexpr int kMaxKeys = 16;
inline constexpr int kMaxChannels =
    28;  // a hand's finger joints have 20; the head's gaze 28 (6 torso joints)

// The shortest first segment: a key due sooner than this after the activation is reached this late.
inline constexpr double kMinBlend = 0.05;

// Minimum-jerk ease 10s^3 - 15s^4 + 6s^5 on [0, 1] and its derivative.
float ease(float s);
float ease_rate(float s);

// Timed values of up to kMaxChannels angles (radians) for up to kMaxKeys keys.
class AngleTrack {
 public:
  // Sets the channel count and clears the keys.
  void reset(int channels);
  // Appends a key; times must increase. False when full, the time does not increase or sizes differ.
  bool add_key(double time, std::span<const float> values);
  int channels() const { return channels_; }
  int key_count() const { return key_count_; }
  double key_time(int k) const { return times_[k]; }
  double end_time() const { return key_count_ ? segment_end(key_count_ - 1) : t0_; }
  // Moves every key later by dt (before the start: a late gesture keeps its internal timing).
  void shift(double dt);

  // The controller, set up at time t from the current values and rates (per second).
  void start(double t, std::span<const float> values, std::span<const float> rates);
  bool started() const { return started_; }
  // Values and rates at time t >= the start (before it: the start values); false (and nothing written)
  // before start() or for a track without keys.
  bool evaluate(double t, std::span<float> values, std::span<float> rates = {}) const;
  // After the last key: the values no longer change.
  bool settled(double t) const { return started_ && t >= end_time(); }

 private:
  double segment_end(int k) const { return k == first_ ? first_end_ : times_[k]; }

  int channels_ = 0;
  int key_count_ = 0;
  std::array<double, kMaxKeys> times_{};
  std::array<std::array<float, kMaxChannels>, kMaxKeys> values_{};
  bool started_ = false;
  double t0_ = 0.0;
  int first_ = 0;           // the first key after the start (the Hermite segment's end)
  double first_end_ = 0.0;  // its time (at least kMinBlend after the start)
  std::array<float, kMaxChannels> v0_{}, rate0_{};
};

// Exponential map of rotations: exp of a rotation vector, log (the rotation vector of q, |v| <= pi), and the
// inverse of the right Jacobian (d/dt exp(v) = exp(v) * (J_r(v) dv/dt)^, so a body rate w needs
// dv/dt = J_r^-1(v) w).
body::Quat exp_map(const body::Vec3& v);
body::Vec3 log_map(const body::Quat& q);
body::Vec3 right_jacobian_inverse(const body::Vec3& v, const body::Vec3& w);

// Timed rotations (unit quaternions; the hand's orientation in the body frame, or a joint's local rotation).
class RotationTrack {
 public:
  void reset() { key_count_ = 0, started_ = false; }
  bool add_key(double time, const body::Quat& q);
  int key_count() const { return key_count_; }
  double key_time(int k) const { return times_[k]; }
  double end_time() const { return key_count_ ? segment_end(key_count_ - 1) : t0_; }
  void shift(double dt);

  // Set up at time t from the current rotation and angular velocity (rad/s, in the frame the rotations are
  // expressed in: q' = 0.5 * w * q).
  void start(double t, const body::Quat& q, const body::Vec3& angular_velocity);
  bool started() const { return started_; }
  // The rotation at t (the start rotation before the start); false before start() or without keys.
  bool evaluate(double t, body::Quat* q) const;
  bool settled(double t) const { return started_ && t >= end_time(); }

 private:
  double segment_end(int k) const { return k == first_ ? first_end_ : times_[k]; }

  int key_count_ = 0;
  std::array<double, kMaxKeys> times_{};
  std::array<body::Quat, kMaxKeys> keys_{};
  bool started_ = false;
  double t0_ = 0.0;
  int first_ = 0;
  double first_end_ = 0.0;
  body::Quat q0_ = body::Quat::Identity();
  body::Vec3 e0_ = body::Vec3::Zero(), e0_rate_ = body::Vec3::Zero();  // exp coordinates about the first key
};

}  // namespace coverbal::motor
