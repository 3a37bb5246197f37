#include "motor/arm_mcp.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"

namespace coverbal::motor {

using body::Quat;
using body::Vec3;

namespace {

constexpr double kAtTarget = 1e-6;  // metres: the hand is already where the stroke starts

JointChannels finger_channels(const body::Skeleton& skeleton, spec::Arm side) {
  std::array<std::string, kHandJoints> names;
  std::array<std::string_view, kHandJoints> views;
  for (int i = 0; i < kHandJoints; ++i) {
    names[i] = std::string(side == spec::Arm::kRight ? "r_" : "l_") + std::string(kHandJointNames[i]);
    views[i] = names[i];
  }
  return JointChannels(skeleton, views);
}

// Joint states are differenced over frames at least this far apart (seconds): over shorter gaps float
// noise (and any small jump) divided by the gap gives absurd rates.
constexpr double kMinRateInterval = 1e-3;
// The fastest joint rotation a rate estimate may give (rad/s; human joints stay far below).
constexpr float kMaxJointRate = 40.0f;

// The rotation vector taking `from` to `to` per second, in the outer frame (to = exp(w dt) from), at most
// kMaxJointRate.
Vec3 rate(const Quat& from, const Quat& to, double dt) {
  if (!(dt >= kMinRateInterval)) return Vec3::Zero();
  const Vec3 w = log_map(to * from.conjugate()) / static_cast<float>(dt);
  const float n = w.norm();
  return n > kMaxJointRate ? Vec3(w * (kMaxJointRate / n)) : w;
}

bool keys_increase(auto keys) {
  for (std::size_t k = 1; k < keys.size(); ++k) {
    if (!(keys[k].time > keys[k - 1].time)) return false;
  }
  return true;
}

}  // namespace

ArmMcp::ArmMcp(const body::Skeleton& skeleton, spec::Arm side, const MotorParams& params,
               const TrajectoryParams& trajectory, const ik::ArmParameters& ik)
    : skeleton_(skeleton),
      arm_(ik::ArmModel::build(skeleton, side, ik)),
      params_(params),
      trajectory_params_(trajectory),
      ik_params_(ik),
      fingers_(finger_channels(skeleton, side)) {
  for (Slot& s : slots_) {
    s.strokes.reserve(kMaxStrokes);
    s.swivel.reset(1);
    s.hand.reset(fingers_.channels());
  }
  relax_.reset(fingers_.channels());
  scratch_.reserve(kMaxStrokes + 2);
  zeros_.assign(static_cast<std::size_t>(fingers_.channels()), 0.0f);
}

void ArmMcp::add(const ArmGesture& g) {
  const std::string where = "gesture " + std::to_string(g.id) + ": ";
  if (!g.start_position.allFinite() || !std::isfinite(g.start_time)) {
    throw Error(where + "stroke start position and time must be finite");
  }
  if (g.strokes.size() > static_cast<std::size_t>(kMaxStrokes)) {
    throw Error(where + std::to_string(g.strokes.size()) + " guiding strokes, at most " +
                std::to_string(kMaxStrokes));
  }
  const std::string problem = validate_strokes({g.start_time, g.start_position, Vec3d::Zero()}, g.strokes);
  if (!problem.empty()) throw Error(where + problem);
  if (std::isnan(g.hold_until)) throw Error(where + "hold end is NaN");
  for (auto n : {g.orientation.size(), g.swivel.size(), g.hand_shape.size()}) {
    if (n > static_cast<std::size_t>(kMaxKeys))
      throw Error(where + "more than " + std::to_string(kMaxKeys) + " keys");
  }
  if (!keys_increase(g.orientation) || !keys_increase(g.swivel) || !keys_increase(g.hand_shape)) {
    throw Error(where + "key times must increase");
  }
  for (const Slot& s : slots_) {
    if (s.used && s.t_s >= g.start_time) {
      throw Error(where + "starts at " + std::to_string(g.start_time) + " s, not after gesture " +
                  std::to_string(s.id) + " (" + std::to_string(s.t_s) + " s)");
    }
  }
  auto free = std::find_if(slots_.begin(), slots_.end(), [](const Slot& s) { return !s.used; });
  if (free == slots_.end())
    throw Error(where + "all " + std::to_string(kMaxGestures) + " gesture slots are in use");

  Slot& s = *free;
  const int needed = static_cast<int>(g.strokes.size()) + 1 + kCircumventionStrokes;  // the preparation too
  for (Trajectory& t : trajectories_) t.reserve(needed);
  s.trajectory = -1;
  s.orientation.reset();
  s.swivel.reset(1);
  s.hand.reset(fingers_.channels());
  for (const auto& k : g.orientation) {
    if (!s.orientation.add_key(k.time, k.orientation)) throw Error(where + "invalid orientation key");
  }
  for (const auto& k : g.swivel) {
    const float v = k.swivel;
    if (!s.swivel.add_key(k.time, std::span<const float>(&v, 1))) throw Error(where + "invalid swivel key");
  }
  std::array<float, kMaxChannels> angles{};
  for (const auto& k : g.hand_shape) {
    for (int j = 0; j < kHandJoints; ++j) {
      if (!k.shape[j].coeffs().allFinite() || k.shape[j].norm() < 1e-6f)
        throw Error(where + "invalid hand shape key");
      fingers_.angles(j, k.shape[j].normalized(), angles);
    }
    if (!s.hand.add_key(k.time, std::span<const float>(angles.data(), fingers_.channels()))) {
      throw Error(where + "invalid hand shape key");
    }
  }
  s.used = true;
  s.state = GestureState::kPending;
  s.id = g.id;
  s.x_s = g.start_position;
  s.t_s = g.start_time;
  s.strokes.assign(g.strokes.begin(), g.strokes.end());
  s.stroke_end = !g.strokes.empty()            ? g.strokes.back().end_time
                 : std::isfinite(g.stroke_end) ? std::max(g.start_time, g.stroke_end)
                                               : g.start_time;
  s.hold_until = std::max(g.hold_until, s.stroke_end);
  s.retraction = g.retraction;
  s.activate_at = g.activate_at;
  s.delay = 0.0;
  s.has_orientation = !g.orientation.empty();
  s.has_swivel = !g.swivel.empty();
  s.has_hand = !g.hand_shape.empty();
  s.stroke_started = s.stroke_ended = false;
}

void ArmMcp::clear_pending() {
  for (Slot& s : slots_) {
    if (s.used && s.state == GestureState::kPending) s.used = false;
  }
}

const Trajectory* ArmMcp::active_trajectory() const {
  if (source_ == Source::kGesture) return &trajectories_[slots_[current_].trajectory];
  if (source_ == Source::kRetraction) return &retraction_;
  return nullptr;
}

GestureState ArmMcp::state(int id) const {
  for (const Slot& s : slots_) {
    if (s.used && s.id == id) return s.state;
  }
  return GestureState::kDone;
}

std::optional<double> ArmMcp::relax_time() const {
  if (current_ < 0) return std::nullopt;
  const Slot& s = slots_[current_];
  if (s.state == GestureState::kRetraction) return time_;
  if (s.state == GestureState::kStroke || s.state == GestureState::kHold) return s.hold_until;
  return std::nullopt;
}

int ArmMcp::pending_count() const {
  return static_cast<int>(std::count_if(slots_.begin(), slots_.end(), [](const Slot& s) {
    return s.used && s.state == GestureState::kPending;
  }));
}

ArmMcp::Slot* ArmMcp::next_pending() {
  Slot* best = nullptr;
  for (Slot& s : slots_) {
    if (s.used && s.state == GestureState::kPending && (!best || s.t_s < best->t_s)) best = &s;
  }
  return best;
}

void ArmMcp::chain(const body::Transform& torso, std::span<const Quat> local, Vec3d* wrist,
                   Quat* hand) const {
  Quat r = torso.rotation;
  Vec3 p = torso.translation;
  for (int j : {arm_.clavicle, arm_.shoulder, arm_.elbow, arm_.wrist}) {
    p += r * skeleton_.offset(j);
    r = r * local[j];
  }
  *wrist = p.cast<double>();
  *hand = r.normalized();
}

void ArmMcp::record_frame(double t, const body::Transform& torso, std::span<const Quat> local) {
  // A new frame replaces the older of the two; an update less than kMinRateInterval after the latest
  // overwrites the latest (the older frame is kept, so the rates stay differenced over a long enough gap).
  if (frame_count_ == 0 || t - frames_[latest_].time >= kMinRateInterval) {
    if (frame_count_ > 0) latest_ ^= 1;
    ++frame_count_;
  }
  ArmFrame& f = frames_[latest_];
  f.time = t;
  f.torso = torso;
  f.local = {local[arm_.clavicle], local[arm_.shoulder], local[arm_.elbow], local[arm_.wrist]};
}

Quat ArmMcp::frame_hand(const ArmFrame& f) const {
  return (f.torso.rotation * f.local[0] * f.local[1] * f.local[2] * f.local[3]).normalized();
}

void ArmMcp::hand_state_at(double t, Quat* hand, Vec3* hand_rate) const {
  const ArmFrame& now = frames_[latest_];
  const Quat q = frame_hand(now);
  *hand_rate = frame_count_ > 1
                   ? rate(frame_hand(frames_[latest_ ^ 1]), q, now.time - frames_[latest_ ^ 1].time)
                   : Vec3::Zero();
  *hand = (exp_map(*hand_rate * static_cast<float>(t - now.time)) * q).normalized();
}

void ArmMcp::wrist_state_at(double t, Quat* wrist, Vec3* wrist_rate) const {
  const ArmFrame& now = frames_[latest_];
  const Quat q = now.local[3];
  *wrist_rate = frame_count_ > 1
                    ? rate(frames_[latest_ ^ 1].local[3], q, now.time - frames_[latest_ ^ 1].time)
                    : Vec3::Zero();
  *wrist = (exp_map(*wrist_rate * static_cast<float>(t - now.time)) * q).normalized();
}

void ArmMcp::finger_state_at(double t, std::span<float> angles) const {
  const float dt = static_cast<float>(t - frames_[latest_].time);
  for (int c = 0; c < fingers_.channels(); ++c) angles[c] = finger_angles_[c] + finger_rates_[c] * dt;
  fingers_.clamp(angles);
}

void ArmMcp::phase_events(Slot& s, double t, EventQueue& events) {
  const Limb l = limb();
  if (s.state == GestureState::kPreparation && t >= s.t_s) {
    events.push(motor_event(s.t_s, s.id, l, Phase::kPreparation, false));
    events.push(motor_event(s.t_s, s.id, l, Phase::kStroke, true));
    s.state = GestureState::kStroke;
  }
  if (s.state == GestureState::kStroke && t >= s.stroke_end) {
    events.push(motor_event(s.stroke_end, s.id, l, Phase::kStroke, false));
    events.push(motor_event(s.stroke_end, s.id, l, Phase::kHold, true));
    s.state = GestureState::kHold;
  }
}

void ArmMcp::end_current(double t, bool interrupted, EventQueue& events) {
  if (current_ < 0) return;
  Slot& s = slots_[current_];
  if (s.state == GestureState::kHold) {
    events.push(motor_event(t, s.id, limb(), Phase::kHold, false, interrupted && t < s.hold_until));
  } else if (s.state == GestureState::kRetraction) {
    events.push(motor_event(t, s.id, limb(), Phase::kRetraction, false, interrupted));
  }
  s.state = GestureState::kDone;
  s.used = false;
  current_ = -1;
}

void ArmMcp::activate(Slot& s, double t, EventQueue& events) {
  // Late (the slot was added or could start only now, the arm busy before): the gesture runs later as a
  // whole, keeping its internal timing, with the preparation the log law asks for — never a faster, humanly
  // impossible one. The law is an estimate and the self-activation fires at the first frame past its
  // moment, so a preparation may be up to a frame (or a tenth) shorter.
  const double distance = (position_ - s.x_s).norm();
  const double available = s.t_s - t;
  double delay = 0.0;
  if (distance > kAtTarget) {
    const double needed = preparation_duration(trajectory_params_, position_, s.x_s);
    const double allowed = std::max(trajectory_params_.min_preparation,
                                    needed - std::max(std::max(0.0, t - time_), 0.1 * needed));
    if (available < allowed) delay = allowed - available;
  } else if (available < 0.0) {
    delay = -available;
  }
  if (delay > 0.0) {
    s.t_s += delay;
    s.stroke_end += delay;
    s.hold_until += delay;
    for (auto& g : s.strokes) g.end_time += delay;
    s.orientation.shift(delay);
    s.swivel.shift(delay);
    s.hand.shift(delay);
  }
  s.delay = delay;

  // Step 1 of trajectory formation: the preparatory stroke, then the gesture's strokes.
  scratch_.clear();
  const bool prepare = distance > kAtTarget || s.t_s - t >= kMinStrokeDuration;
  if (prepare) scratch_.push_back(preparatory_stroke(trajectory_params_, s.x_s, s.t_s));
  scratch_.insert(scratch_.end(), s.strokes.begin(), s.strokes.end());
  if (scratch_.empty()) scratch_.push_back(GuidingStroke::linear(position_, t + kMinBlend));
  // Into the trajectory the gesture moving the arm now does not use (it is read no more once this one runs).
  const int target = current_ >= 0 && slots_[current_].trajectory == 0 ? 1 : 0;
  const FormStatus status =
      form_trajectory(trajectory_params_, {t, position_, velocity_}, scratch_, trajectories_[target]);
  if (status != FormStatus::kOk) {
    MotorEvent e = motor_event(t, s.id, limb(), Phase::kPreparation, true);
    e.failed = true;
    events.push(e);
    e.start = false;
    events.push(e);
    s.used = false;
    s.state = GestureState::kDone;
    return;
  }

  // The new LMP takes the wrist over: whatever moved it ends.
  end_current(t, true, events);
  s.trajectory = target;
  MotorEvent e = motor_event(t, s.id, limb(), Phase::kPreparation, true);
  e.delay = delay;
  events.push(e);
  s.state = prepare ? GestureState::kPreparation : GestureState::kStroke;
  if (!prepare) {
    events.push(motor_event(t, s.id, limb(), Phase::kPreparation, false));
    events.push(motor_event(t, s.id, limb(), Phase::kStroke, true));
  }
  // The gesture's other LMPs, each from its joints' current state.
  if (s.has_orientation) {
    Quat hand;
    Vec3 hand_rate;
    hand_state_at(t, &hand, &hand_rate);
    s.orientation.start(t, hand, hand_rate);
  }
  if (s.has_swivel)
    s.swivel.start(t, std::span<const float>(&swivel_, 1), std::span<const float>(&swivel_rate_, 1));
  if (s.has_hand) {
    std::array<float, kMaxChannels> fingers;
    finger_state_at(t, fingers);
    s.hand.start(t, std::span<const float>(fingers.data(), fingers_.channels()),
                 std::span<const float>(finger_rates_.data(), fingers_.channels()));
  }
  Vec3 wrist_rate;
  wrist_state_at(t, &wrist_hold_, &wrist_rate);
  current_ = static_cast<int>(&s - slots_.data());
  source_ = Source::kGesture;
}

void ArmMcp::start_retraction(Slot& s, double t, EventQueue& events) {
  // The retraction starts at the hold's exact end (the frame at t comes after it), from the wrist's state
  // there on the gesture's trajectory; not before the last frame, which the hold already drove.
  const double t0 = std::clamp(s.hold_until, std::max(time_, s.stroke_end), t);
  Vec3d from, from_velocity;
  trajectories_[s.trajectory].evaluate(t0, &from, &from_velocity);
  retract(s, t0, from, from_velocity, Phase::kHold, events);
}

bool ArmMcp::interrupt(int id, EventQueue& events) {
  for (Slot& s : slots_) {
    if (!s.used || s.id != id) continue;
    if (s.state == GestureState::kPending) {
      s.used = false;  // nothing of it was performed
      return true;
    }
    if (s.state == GestureState::kRetraction) return false;  // already on its way back
    // From where the wrist is now (the last frame) and as fast as it moves, back to rest: the phase it is
    // in ends here, and its own retraction follows (no other LMP takes over: not `interrupted`).
    const Phase phase = s.state == GestureState::kPreparation ? Phase::kPreparation
                        : s.state == GestureState::kStroke    ? Phase::kStroke
                                                              : Phase::kHold;
    s.retraction = Retraction::kRest;
    s.stroke_end = std::min(s.stroke_end, time_);
    s.hold_until = time_;
    retract(s, time_, position_, velocity_, phase, events);
    return false;
  }
  return false;
}

void ArmMcp::retract(Slot& s, double t0, const Vec3d& from, const Vec3d& from_velocity, Phase ending,
                     EventQueue& events) {
  const Vec3d target = params_.retraction_target(arm_.side, s.retraction, from);
  const double end = t0 + params_.retraction_duration(from, target);
  scratch_.clear();
  scratch_.push_back(GuidingStroke::linear(target, end, trajectory_params_.velocity_gain));
  if (form_trajectory(trajectory_params_, {t0, from, from_velocity}, scratch_, retraction_) !=
      FormStatus::kOk) {
    return;  // stays in its hold (cannot happen for a valid target)
  }
  events.push(motor_event(t0, s.id, limb(), ending, false));
  events.push(motor_event(t0, s.id, limb(), Phase::kRetraction, true));
  s.state = GestureState::kRetraction;
  source_ = Source::kRetraction;
  // Joint space: the wrist and the fingers back to their rest posture over the same time.
  Quat wrist;
  Vec3 wrist_rate;
  wrist_state_at(t0, &wrist, &wrist_rate);
  wrist_retraction_.reset();
  wrist_retraction_.add_key(end, Quat::Identity());
  wrist_retraction_.start(t0, wrist, wrist_rate);
  std::array<float, kMaxChannels> fingers;
  finger_state_at(t0, fingers);
  relax_.reset(fingers_.channels());
  relax_.add_key(end, zeros_);
  relax_.start(t0, std::span<const float>(fingers.data(), fingers_.channels()),
               std::span<const float>(finger_rates_.data(), fingers_.channels()));
}

void ArmMcp::update(double t, const body::Transform& torso, std::span<Quat> local, EventQueue& events,
                    const body::Vec3& body_origin, const body::TorsoHullPose* hull) {
  if (static_cast<int>(local.size()) != skeleton_.size()) return;
  if (!started_) {
    // The arm starts in its rest posture, held by the IK like the end of a retraction, so that every LMP
    // activates from a pose the IK produced (the skeleton's rest pose, the arm hanging straight, is not one:
    // its shoulder twist differs from the IK's for the same wrist position).
    Quat hand;
    chain(torso, local, &position_, &hand);
    velocity_.setZero();
    const Vec3d rest = params_.retraction_target(arm_.side, Retraction::kRest, position_);
    scratch_.assign(1, GuidingStroke::linear(rest, t + kMinBlend));
    if (form_trajectory(trajectory_params_, {t, rest, Vec3d::Zero()}, scratch_, retraction_) ==
        FormStatus::kOk) {
      position_ = rest;
      source_ = Source::kRetraction;
    }
    fingers_.angles(local, finger_angles_);
    record_frame(t, torso, local);
    time_ = t;
    started_ = true;
  }
  if (!(t >= time_)) t = time_;  // time never runs backwards
  const double dt = t - time_;

  // The wrist's commanded state at t from the LMP driving it.
  auto commanded = [&] {
    if (source_ == Source::kGesture)
      trajectories_[slots_[current_].trajectory].evaluate(t, &position_, &velocity_);
    if (source_ == Source::kRetraction) retraction_.evaluate(t, &position_, &velocity_);
  };
  commanded();

  // The controller network: phases pass, holds end in retractions, retractions end, and the next gesture
  // activates itself when the preparation it needs from here would end at its stroke onset.
  if (source_ == Source::kGesture) {
    Slot& s = slots_[current_];
    phase_events(s, t, events);
    if (s.state == GestureState::kHold && t >= s.hold_until && s.retraction != Retraction::kNone) {
      start_retraction(s, t, events);
      commanded();  // this frame already on the retraction
    }
  }
  if (source_ == Source::kRetraction && current_ >= 0 && t >= retraction_.end_time()) {
    Slot& s = slots_[current_];
    events.push(motor_event(retraction_.end_time(), s.id, limb(), Phase::kRetraction, false));
    s.used = false;
    s.state = GestureState::kDone;
    current_ = -1;
  }
  if (Slot* p = next_pending()) {
    const bool busy = source_ == Source::kGesture && (slots_[current_].state == GestureState::kPreparation ||
                                                      slots_[current_].state == GestureState::kStroke);
    if (!busy &&
        (t >= p->activate_at || t + preparation_duration(trajectory_params_, position_, p->x_s) >= p->t_s)) {
      activate(*p, t, events);
      commanded();
      if (source_ == Source::kGesture) phase_events(slots_[current_], t, events);
    }
  }

  // External LMPs, then the arm's IK.
  Slot* g = source_ == Source::kGesture ? &slots_[current_] : nullptr;
  if (source_ != Source::kNone) {
    ik::ArmGoal goal;
    goal.wrist_position = position_.cast<float>() + body_origin;
    if (g && g->has_orientation) goal.has_orientation = g->orientation.evaluate(t, &goal.hand_orientation);
    if (g && g->has_swivel) g->swivel.evaluate(t, std::span<float>(&goal.swivel, 1));
    if (ik_ran_) {
      goal.previous_swivel = swivel_;
      goal.max_swivel_step = static_cast<float>(std::max(1e-4, params_.max_swivel_rate * dt));
    }
    goal.torso_hull = hull;
    solution_ = ik::solve_arm(arm_, ik_params_, torso, goal, local);
    // The swivel's rate from the last IK step, when that spans long enough (else the previous estimate),
    // at most the swivel's limit.
    if (!ik_ran_ || dt >= kMinRateInterval) {
      const float limit = static_cast<float>(params_.max_swivel_rate);
      swivel_rate_ = ik_ran_ && dt > 0.0
                         ? std::clamp(static_cast<float>(body::wrap_angle(solution_.swivel - swivel_) / dt),
                                      -limit, limit)
                         : 0.0f;
    }
    swivel_ = solution_.swivel;
    ik_ran_ = true;
  }

  // Joint-space LMPs override their joints: the wrist while retracting (or held where the gesture has no
  // orientation LMP), the fingers.
  if (source_ == Source::kRetraction) {
    Quat q;
    if (wrist_retraction_.evaluate(t, &q)) {
      const auto& cone = skeleton_.cone(arm_.wrist);
      local[arm_.wrist] = cone.admits(q) ? q : cone.clamp(q);
    }
  } else if (g && !g->has_orientation) {
    local[arm_.wrist] = wrist_hold_;
  }
  std::array<float, kMaxChannels> angles, rates;
  const int n = fingers_.channels();
  bool fingers = false;
  if (g && g->has_hand) fingers = g->hand.evaluate(t, std::span(angles).first(n), std::span(rates).first(n));
  if (source_ == Source::kRetraction)
    fingers = relax_.evaluate(t, std::span(angles).first(n), std::span(rates).first(n));
  if (fingers) {
    fingers_.clamp(std::span(angles).first(n));
    fingers_.write(std::span<const float>(angles).first(n), local);
    finger_angles_ = angles;
    finger_rates_ = rates;
  } else {
    finger_rates_.fill(0.0f);
  }

  // The state the next activation starts from.
  record_frame(t, torso, local);
  time_ = t;
}

}  // namespace coverbal::motor
