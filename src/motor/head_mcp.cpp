#include "motor/head_mcp.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"

namespace coverbal::motor {

using body::Quat;
using body::Vec3;

namespace {

constexpr std::array<std::string_view, 4> kHeadJoints = {"vc4", "skullbase", "l_eyeball_joint",
                                                         "r_eyeball_joint"};

JointChannels head_channels(const body::Skeleton& skeleton, const MotorParams& params) {
  std::vector<std::string_view> names;
  for (const std::string& j : params.torso_joints) names.emplace_back(j);
  names.insert(names.end(), kHeadJoints.begin(), kHeadJoints.end());
  JointChannels c(skeleton, names);
  if (c.channels() > kMaxChannels) {
    throw Error("motor: the head's joints (torso joints " + std::to_string(params.torso_joints.size()) +
                ", neck, skull base, eyes) have " + std::to_string(c.channels()) + " angles, more than " +
                std::to_string(kMaxChannels));
  }
  return c;
}

}  // namespace

HeadMcp::HeadMcp(const body::Skeleton& skeleton, const MotorParams& params)
    : skeleton_(skeleton),
      params_(params),
      channels_(head_channels(skeleton, params)),
      torso_(static_cast<int>(params.torso_joints.size())) {
  for (Slot& s : slots_) s.track.reset(channels_.channels());
}

void HeadMcp::key_angles(const HeadKey& key, GazeInfluence influence, std::span<float> out) const {
  const GazeShares& share = params_.shares(influence);
  Vec3 gaze = key.gaze.norm() > 1e-6f ? Vec3(key.gaze.normalized()) : Vec3::UnitZ();
  // The torso: its share of the gaze's yaw, spread evenly over its turning joints, each within its limits;
  // the joints that do not take part stay at rest.
  const int turning = std::min(share.torso_joints, torso_);
  const float yaw = std::atan2(gaze.x(), gaze.z()) * static_cast<float>(share.torso_share);
  Quat torso = Quat::Identity();
  for (int j = 0; j < torso_; ++j) {
    const Quat q = j < turning ? Quat(Eigen::AngleAxisf(yaw / static_cast<float>(turning), Vec3::UnitY()))
                               : Quat::Identity();
    channels_.angles(j, q, out);
    torso = channels_.rotation(j, out) * torso;
  }
  // The rest of the way, seen from the turned torso.
  gaze = (torso.conjugate() * gaze).normalized();
  const Quat follow = Quat::Identity().slerp(static_cast<float>(share.head_share),
                                             body::shortest_rotation(Vec3::UnitZ(), gaze));
  const Quat head = (key.head.normalized() * follow).normalized();
  const Quat neck = Quat::Identity().slerp(static_cast<float>(share.neck_share), head);
  const Quat skull = neck.conjugate() * head;
  // The eyes, children of the skull base, turn from straight ahead to the gaze seen from the head.
  const Quat eyes = body::shortest_rotation(Vec3::UnitZ(), (head.conjugate() * gaze).normalized());
  channels_.angles(torso_, neck, out);
  channels_.angles(torso_ + 1, skull, out);
  channels_.angles(torso_ + 2, eyes, out);
  channels_.angles(torso_ + 3, eyes, out);
}

void HeadMcp::add(const HeadGesture& g) {
  const std::string where = "head gesture " + std::to_string(g.id) + ": ";
  if (g.keys.empty()) throw Error(where + "no keys");
  if (g.keys.size() > static_cast<std::size_t>(kMaxKeys))
    throw Error(where + "more than " + std::to_string(kMaxKeys) + " keys");
  if (!std::isfinite(g.start_time) || g.start_time > g.keys.front().time) {
    throw Error(where + "the start time must be finite and not after the first key");
  }
  // Gestures not yet begun may be added in any order (the earliest due runs first), but none before one
  // that has begun.
  for (const Slot& s : slots_) {
    if (s.used && s.started && s.start > g.start_time) {
      throw Error(where + "starts before the head gesture that runs began");
    }
  }
  auto free = std::find_if(slots_.begin(), slots_.end(), [](const Slot& s) { return !s.used; });
  if (free == slots_.end())
    throw Error(where + "all " + std::to_string(kMaxGestures) + " head gesture slots are in use");
  free->track.reset(channels_.channels());
  std::array<float, kMaxChannels> a{};
  for (const HeadKey& k : g.keys) {
    if (!k.gaze.allFinite() || !k.head.coeffs().allFinite() || k.head.norm() < 1e-6f)
      throw Error(where + "invalid key");
    key_angles(k, g.influence, a);
    if (!free->track.add_key(k.time, std::span<const float>(a.data(), channels_.channels()))) {
      throw Error(where + "key times must increase");
    }
  }
  free->used = true;
  free->started = free->stroke_started = free->ended = false;
  free->id = g.id;
  free->start = g.start_time;
}

bool HeadMcp::remove(int id) {
  for (Slot& s : slots_) {
    if (s.used && !s.started && s.id == id) {
      s.used = false;
      return true;
    }
  }
  return false;
}

void HeadMcp::update(double t, std::span<Quat> local, EventQueue& events) {
  if (static_cast<int>(local.size()) != skeleton_.size()) return;
  const int n = channels_.channels();
  if (!initialized_) {
    channels_.angles(local, angles_);
    time_ = t;
    initialized_ = true;
  }
  if (!(t >= time_)) t = time_;
  // The next gesture due activates itself and cuts off the current one.
  Slot* next = nullptr;
  for (Slot& s : slots_) {
    if (s.used && !s.started && t >= s.start && (!next || s.start < next->start)) next = &s;
  }
  if (next) {
    if (current_ >= 0) {
      Slot& c = slots_[current_];
      if (!c.ended)
        events.push(motor_event(t, c.id, Limb::kHead, c.stroke_started ? Phase::kStroke : Phase::kPreparation,
                                false, true));
      c.used = false;
    }
    next->track.start(t, std::span<const float>(angles_.data(), n), std::span<const float>(rates_.data(), n));
    next->started = true;
    next->activated = t;
    events.push(motor_event(t, next->id, Limb::kHead, Phase::kPreparation, true));
    current_ = static_cast<int>(next - slots_.data());
  }
  if (current_ < 0) {
    time_ = t;
    return;
  }
  Slot& c = slots_[current_];
  const double first = c.track.key_time(0), last = c.track.end_time();
  // Phase boundaries at the keys' times, but never before the activation (a frame after a late start).
  if (!c.stroke_started && t >= first) {
    const double at = std::max(first, c.activated);
    events.push(motor_event(at, c.id, Limb::kHead, Phase::kPreparation, false));
    events.push(motor_event(at, c.id, Limb::kHead, Phase::kStroke, true));
    c.stroke_started = true;
  }
  if (!c.ended && t >= last) {
    events.push(motor_event(std::max(last, c.activated), c.id, Limb::kHead, Phase::kStroke, false));
    c.ended = true;
  }
  std::array<float, kMaxChannels> a, r;
  if (c.track.evaluate(t, std::span(a).first(n), std::span(r).first(n))) {
    channels_.clamp(std::span(a).first(n));
    channels_.write(std::span<const float>(a).first(n), local);
    angles_ = a;
    rates_ = r;
  }
  time_ = t;
}

}  // namespace coverbal::motor
