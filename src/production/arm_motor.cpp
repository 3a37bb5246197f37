#include "production/arm_motor.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace coverbal::production {

namespace {

using body::Quat;
using body::Vec3;

constexpr const char* kFingerNames[murml::kHandJointCount] = {
    "thumb1", "thumb2", "thumb3", "index1", "index2", "index3", "middle1", "middle2",
    "middle3", "ring1",  "ring2",  "ring3", "pinky1", "pinky2", "pinky3"};

// Minimum-jerk position profile on [0, 1] (zero velocity and acceleration at both ends).
double minimum_jerk(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

Quat slerp(const Quat& a, const Quat& b, double u) { return a.slerp(static_cast<float>(u), b).normalized(); }

}  // namespace

ArmMotor::ArmMotor(const body::Skeleton& skeleton, spec::Arm arm, const ProductionParams& params)
    : skeleton_(skeleton),
      arm_(arm),
      params_(params),
      trajectory_params_(motor::TrajectoryParams::standard()),
      ik_params_(ik::ArmParameters::standard()),
      model_(ik::ArmModel::build(skeleton, arm == spec::Arm::kRight ? ik::Side::kRight : ik::Side::kLeft)),
      trajectory_(motor::Trajectory::kDefaultCapacity) {
  const std::string prefix = arm == spec::Arm::kRight ? "r_" : "l_";
  for (int k = 0; k < murml::kHandJointCount; ++k) hand_joints_[k] = skeleton.require(prefix + kFingerNames[k]);
  rest_wrist_ = skeleton.rest_positions()[model_.wrist].cast<double>();
  const Vec3 off = params.interim_rest_from_shoulder;
  const float inward = arm == spec::Arm::kRight ? 1.0f : -1.0f;
  interim_rest_ = (skeleton.rest_positions()[model_.shoulder] + Vec3(inward * off.x(), off.y(), off.z())).cast<double>();
  wrist_ = rest_wrist_;
  strokes_.reserve(motor::Trajectory::kDefaultCapacity);
  orientation_keys_.reserve(256);
  shape_keys_.reserve(256);
}

bool ArmMotor::enqueue(const ArmGestureRequest& r) {
  if (count_ == kQueueCapacity || !r.stroke) return false;
  ring_[(head_ + count_) % kQueueCapacity] = r;
  ++count_;
  return true;
}

double ArmMotor::preparation_time(const Vec3d& x_s) const {
  return motor::preparation_duration(trajectory_params_, wrist_, x_s);
}

bool ArmMotor::busy() const {
  return count_ > 0 || (has_active_ && stage_ != Stage::kDone) || mode_ == Mode::kJointRetraction ||
         (mode_ == Mode::kCartesian && stage_ == Stage::kDone && !anticipating_);
}

void ArmMotor::emit(std::vector<MotorEvent>& events, GesturePhase phase, bool start, double time) const {
  MotorEvent e;
  e.gesture = active_.gesture;
  e.arm = arm_;
  e.phase = phase;
  e.start = start;
  e.time = time;
  events.push_back(e);
}

void ArmMotor::activate(double t, std::span<const body::Transform> model, const body::Pose& pose,
                        std::vector<MotorEvent>& events) {
  // What was still moving hands over: a retraction is cut off (co-articulation), a parked hand moves on.
  if (has_active_ && (stage_ == Stage::kRetraction || stage_ == Stage::kParked)) {
    MotorEvent e;
    e.gesture = active_.gesture;
    e.arm = arm_;
    e.phase = stage_ == Stage::kRetraction ? GesturePhase::kRetraction : GesturePhase::kHold;
    e.start = false;
    e.time = t;
    e.transition = Transition::kDirect;
    e.has_transition = true;
    if (stage_ == Stage::kRetraction) events.push_back(e);
  }
  active_ = ring_[head_];
  head_ = (head_ + 1) % kQueueCapacity;
  --count_;
  has_active_ = true;
  const ArmStroke& s = *active_.stroke;

  const Vec3d x0 = wrist_, v0 = wrist_velocity_;
  const Vec3d xs = s.start_from_current ? x0 : s.start;
  // A preparation takes at least the log law's time (never an impossible velocity); an activation too late
  // for it (the arm was busy) delays the stroke: the later gesture waits.
  double onset = active_.stroke_onset;
  const bool moves = (xs - x0).norm() > 1e-4 || v0.norm() > 1e-4;
  const double needed = moves ? std::max(trajectory_params_.min_preparation, preparation_time(xs)) : 0.0;
  // The self-activation fires at the first frame past onset - T: the law is an estimate, so the
  // preparation may be up to a frame (or a tenth) shorter rather than the stroke late.
  const double frame = last_t_ >= 0.0 ? std::max(0.0, t - last_t_) : 0.0;
  const double earliest = t + std::max(moves ? trajectory_params_.min_preparation : 0.0,
                                       needed - std::max(frame, 0.1 * needed));
  const double delay = std::max(0.0, earliest - onset);
  onset += delay;
  stroke_start_ = onset;
  stroke_end_ = active_.stroke_end + delay;
  hold_end_ = std::max(active_.hold_end + delay, stroke_end_);
  activation_ = t;

  strokes_.clear();
  if (onset > t + 1e-6) strokes_.push_back(motor::preparatory_stroke(trajectory_params_, xs, onset));
  const double period = s.duration;
  for (int r = 0; r < active_.repetitions && s.dynamic; ++r) {
    for (const motor::GuidingStroke& g : s.strokes) {
      if (static_cast<int>(strokes_.size()) >= trajectory_.capacity() / 2) break;
      motor::GuidingStroke k = g;
      k.end_time = onset + r * period + g.end_time;
      if (s.start_from_current) k.end_position = xs + g.end_position;
      strokes_.push_back(k);
    }
  }
  // The hand at rest at the stroke's start (a static stroke) still needs a curve: a stroke to where it is.
  if (strokes_.empty()) strokes_.push_back(motor::GuidingStroke::linear(xs, std::max(onset, t + 1e-2)));
  const motor::HandState start{t, x0, v0};
  if (motor::form_trajectory(trajectory_params_, start, strokes_, trajectory_) != motor::FormStatus::kOk) {
    // Malformed strokes (should not happen for planned ones): go to the start and hold there.
    strokes_.clear();
    strokes_.push_back(motor::GuidingStroke::linear(xs, std::max(onset, t + trajectory_params_.min_preparation)));
    motor::form_trajectory(trajectory_params_, motor::HandState{t, x0, Vec3d::Zero()}, strokes_, trajectory_);
  }
  mode_ = Mode::kCartesian;

  // Orientation and shape: from the hand's current state to the stroke's, then keyed over the stroke.
  has_orientation_ = !s.orientation.empty();
  orientation_from_ = model.empty() ? Quat::Identity() : model[model_.wrist].rotation;
  orientation_keys_.clear();
  shape_keys_.clear();
  has_shape_ = !s.hand_shape.empty();
  for (int k = 0; k < murml::kHandJointCount; ++k) shape_from_.joints[k].rotation = pose.local[hand_joints_[k]];
  const int reps = std::max(1, active_.repetitions);
  for (int r = 0; r < reps; ++r) {
    for (const OrientationKey& k : s.orientation) {
      if (orientation_keys_.size() < orientation_keys_.capacity()) {
        orientation_keys_.push_back({onset + r * period + k.time, k.hand});
      }
    }
    for (const PostureKey& k : s.hand_shape) {
      if (shape_keys_.size() < shape_keys_.capacity()) shape_keys_.push_back({onset + r * period + k.time, k.posture});
    }
  }
  transition_ = Transition::kRest;
  if (onset > t + 1e-6) {
    stage_ = Stage::kPreparation;
    emit(events, GesturePhase::kPreparation, true, t);
  } else {
    stage_ = Stage::kStroke;
    emit(events, GesturePhase::kStroke, true, onset);
  }
}

void ArmMotor::begin_retraction(double t, const body::Pose& pose, std::vector<MotorEvent>& events) {
  const bool interim = anticipating_ || count_ > 0;
  retraction_start_ = t;
  for (int k = 0; k < 4; ++k) {
    const int j = k == 0 ? model_.clavicle : k == 1 ? model_.shoulder : k == 2 ? model_.elbow : model_.wrist;
    retraction_from_[k] = pose.local[j];
  }
  for (int k = 0; k < murml::kHandJointCount; ++k) retraction_fingers_[k] = pose.local[hand_joints_[k]];
  if (interim) {
    // In working space, to the interim rest position, in the log law's time.
    const double T = std::max(trajectory_params_.min_preparation,
                              motor::preparation_duration(trajectory_params_, wrist_, interim_rest_));
    strokes_.clear();
    strokes_.push_back(motor::GuidingStroke::linear(interim_rest_, t + T));
    if (motor::form_trajectory(trajectory_params_, motor::HandState{t, wrist_, wrist_velocity_}, strokes_,
                               trajectory_) == motor::FormStatus::kOk) {
      retraction_end_ = t + T;
      mode_ = Mode::kCartesian;
      transition_ = Transition::kInterimRest;
    } else {
      retraction_end_ = t;
    }
  } else {
    // In joint space, back to the rest posture.
    const double T = std::max(0.5, motor::preparation_duration(trajectory_params_, wrist_, rest_wrist_));
    retraction_end_ = t + T;
    mode_ = Mode::kJointRetraction;
    transition_ = Transition::kRest;
  }
  stage_ = Stage::kRetraction;
  emit(events, GesturePhase::kRetraction, true, t);
}

Quat ArmMotor::orientation_at(double t) const {
  if (orientation_keys_.empty()) return orientation_from_;
  const OrientationKey& first = orientation_keys_.front();
  if (t <= first.time) {
    const double span = first.time - activation_;
    const double u = span > 1e-6 ? minimum_jerk((t - activation_) / span) : 1.0;
    return slerp(orientation_from_, first.hand, u);
  }
  for (std::size_t k = 1; k < orientation_keys_.size(); ++k) {
    const OrientationKey& b = orientation_keys_[k];
    if (t <= b.time) {
      const OrientationKey& a = orientation_keys_[k - 1];
      const double span = b.time - a.time;
      return slerp(a.hand, b.hand, span > 1e-6 ? minimum_jerk((t - a.time) / span) : 1.0);
    }
  }
  return orientation_keys_.back().hand;
}

void ArmMotor::apply_hand_shape(double t, body::Pose& pose) const {
  if (!has_shape_ || shape_keys_.empty()) return;
  const murml::HandPosture* a = &shape_from_;
  const murml::HandPosture* b = &shape_keys_.front().posture;
  double u = 1.0;
  if (t <= shape_keys_.front().time) {
    const double span = shape_keys_.front().time - activation_;
    u = span > 1e-6 ? minimum_jerk((t - activation_) / span) : 1.0;
  } else {
    b = &shape_keys_.back().posture;
    a = b;
    for (std::size_t k = 1; k < shape_keys_.size(); ++k) {
      if (t <= shape_keys_[k].time) {
        a = &shape_keys_[k - 1].posture;
        b = &shape_keys_[k].posture;
        const double span = shape_keys_[k].time - shape_keys_[k - 1].time;
        u = span > 1e-6 ? minimum_jerk((t - shape_keys_[k - 1].time) / span) : 1.0;
        break;
      }
    }
  }
  for (int k = 0; k < murml::kHandJointCount; ++k) {
    const int j = hand_joints_[k];
    pose.local[j] = skeleton_.interpolate(j, a->joints[k].rotation, b->joints[k].rotation, static_cast<float>(u));
  }
}

void ArmMotor::update(double t, const body::Transform& torso, std::span<const body::Transform> model, body::Pose& pose,
                      std::vector<MotorEvent>& events) {
  // The hand's state: from the trajectory in working space, from the last frame's body otherwise.
  if (mode_ != Mode::kCartesian && !model.empty()) {
    const Vec3d w = model[model_.wrist].translation.cast<double>();
    wrist_velocity_ = (last_t_ >= 0.0 && t > last_t_) ? Vec3d((w - wrist_) / (t - last_t_)) : Vec3d::Zero();
    wrist_ = w;
  }

  // The next gesture activates itself when its preparation, by the log law from here, must begin.
  const bool free = !has_active_ || stage_ == Stage::kRetraction || stage_ == Stage::kParked || stage_ == Stage::kDone;
  if (count_ > 0 && free) {
    const ArmGestureRequest& next = ring_[head_];
    const Vec3d xs = next.stroke->start_from_current ? wrist_ : next.stroke->start;
    if (t + 1e-9 >= next.stroke_onset - preparation_time(xs)) activate(t, model, pose, events);
  }

  // Phases of the active gesture.
  if (has_active_) {
    if (stage_ == Stage::kPreparation && t + 1e-9 >= stroke_start_) {
      emit(events, GesturePhase::kPreparation, false, stroke_start_);
      emit(events, GesturePhase::kStroke, true, stroke_start_);
      stage_ = Stage::kStroke;
    }
    if (stage_ == Stage::kStroke && t + 1e-9 >= stroke_end_) {
      emit(events, GesturePhase::kStroke, false, stroke_end_);
      if (hold_end_ > stroke_end_ + 1e-6) emit(events, GesturePhase::kHold, true, stroke_end_);
      stage_ = Stage::kHold;
    }
    if (stage_ == Stage::kHold && t + 1e-9 >= hold_end_) {
      const bool had_hold = hold_end_ > stroke_end_ + 1e-6;
      // Straight on when the next preparation is due soon (co-articulation); else retract.
      bool direct = false;
      if (count_ > 0) {
        const ArmGestureRequest& next = ring_[head_];
        const Vec3d xs = next.stroke->start_from_current ? wrist_ : next.stroke->start;
        direct = next.stroke_onset - preparation_time(xs) - t <= params_.direct_threshold;
      }
      if (had_hold) {
        MotorEvent e;
        e.gesture = active_.gesture;
        e.arm = arm_;
        e.phase = GesturePhase::kHold;
        e.start = false;
        e.time = hold_end_;
        if (direct) {
          e.transition = Transition::kDirect;
          e.has_transition = true;
        }
        events.push_back(e);
      } else if (direct) {
        MotorEvent e;
        e.gesture = active_.gesture;
        e.arm = arm_;
        e.phase = GesturePhase::kStroke;
        e.start = false;
        e.time = hold_end_;
        e.transition = Transition::kDirect;
        e.has_transition = true;
        events.push_back(e);
      }
      if (direct) {
        // Co-articulation: the next preparation takes over right away, from the still hand.
        stage_ = Stage::kParked;
        transition_ = Transition::kDirect;
        activate(hold_end_, model, pose, events);
      } else {
        // The hand holds still until hold_end_, so the retraction can begin exactly then.
        begin_retraction(hold_end_, pose, events);
      }
    }
    if (stage_ == Stage::kRetraction && t + 1e-9 >= retraction_end_) {
      MotorEvent e;
      e.gesture = active_.gesture;
      e.arm = arm_;
      e.phase = GesturePhase::kRetraction;
      e.start = false;
      e.time = retraction_end_;
      e.transition = transition_;
      e.has_transition = true;
      events.push_back(e);
      stage_ = Stage::kDone;
      if (mode_ == Mode::kJointRetraction) mode_ = Mode::kRest;
    }
  }
  // Waiting at the interim rest with nothing more to come: go to rest (no gesture's phase any more).
  if (stage_ == Stage::kDone && mode_ == Mode::kCartesian && !anticipating_ && count_ == 0 && has_active_) {
    retraction_start_ = t;
    for (int k = 0; k < 4; ++k) {
      const int j = k == 0 ? model_.clavicle : k == 1 ? model_.shoulder : k == 2 ? model_.elbow : model_.wrist;
      retraction_from_[k] = pose.local[j];
    }
    for (int k = 0; k < murml::kHandJointCount; ++k) retraction_fingers_[k] = pose.local[hand_joints_[k]];
    retraction_end_ = t + std::max(0.5, motor::preparation_duration(trajectory_params_, wrist_, rest_wrist_));
    mode_ = Mode::kJointRetraction;
    has_active_ = false;
    stage_ = Stage::kNone;
  }
  if (mode_ == Mode::kJointRetraction && !has_active_ && t + 1e-9 >= retraction_end_) mode_ = Mode::kRest;

  // The pose.
  const int joints[4] = {model_.clavicle, model_.shoulder, model_.elbow, model_.wrist};
  if (mode_ == Mode::kCartesian) {
    Vec3d p, v;
    trajectory_.evaluate(t, &p, &v);
    ik::ArmGoal goal;
    goal.wrist_position = p.cast<float>();
    const bool retracting = stage_ == Stage::kRetraction || stage_ == Stage::kDone;
    goal.has_orientation = has_orientation_ && !retracting;
    if (goal.has_orientation) goal.hand_orientation = orientation_at(t);
    goal.previous_swivel = swivel_;
    const ik::ArmSolution sol = ik::solve_arm(model_, ik_params_, torso, goal, pose.local);
    swivel_ = sol.swivel;
    if (retracting) {
      // The wrist straightens in joint space over the retraction.
      const double span = retraction_end_ - retraction_start_;
      const double u = span > 1e-6 ? minimum_jerk((t - retraction_start_) / span) : 1.0;
      pose.local[model_.wrist] =
          skeleton_.interpolate(model_.wrist, retraction_from_[3], Quat::Identity(), static_cast<float>(u));
    } else if (!has_orientation_ && has_active_) {
      pose.local[model_.wrist] = Quat::Identity();
    }
    wrist_ = p;
    wrist_velocity_ = v;
    if (!retracting) apply_hand_shape(t, pose);
  } else if (mode_ == Mode::kJointRetraction) {
    const double span = retraction_end_ - retraction_start_;
    const double u = span > 1e-6 ? minimum_jerk((t - retraction_start_) / span) : 1.0;
    const float v = static_cast<float>(u);
    for (int k = 0; k < 4; ++k) {
      pose.local[joints[k]] = skeleton_.interpolate(joints[k], retraction_from_[k], Quat::Identity(), v);
    }
    for (int k = 0; k < murml::kHandJointCount; ++k) {
      pose.local[hand_joints_[k]] = skeleton_.interpolate(hand_joints_[k], retraction_fingers_[k], Quat::Identity(), v);
    }
    swivel_ = std::numeric_limits<float>::quiet_NaN();
  } else {
    for (int k = 0; k < 4; ++k) pose.local[joints[k]] = Quat::Identity();
    for (int k = 0; k < murml::kHandJointCount; ++k) pose.local[hand_joints_[k]] = Quat::Identity();
    swivel_ = std::numeric_limits<float>::quiet_NaN();
  }
  last_t_ = t;
}

}  // namespace coverbal::production
