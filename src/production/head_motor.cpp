#include "production/head_motor.h"

#include <algorithm>
#include <cmath>

namespace coverbal::production {

namespace {
constexpr float kResponse = 0.12f;  // s: the filter's time constant
constexpr float kNeckShare = 0.4f;  // of the head's turn taken by the neck (the rest by the head)
}  // namespace

HeadMotor::HeadMotor(const body::Skeleton& s)
    : skeleton_(s),
      neck_(s.require("vc4")),
      head_(s.require("skullbase")),
      left_eye_(s.require("l_eyeball_joint")),
      right_eye_(s.require("r_eyeball_joint")),
      eyes_(0.5f * (s.rest_positions()[s.require("l_eyeball_joint")] + s.rest_positions()[s.require("r_eyeball_joint")])) {
  episodes_.reserve(kCapacity);
  keys_.reserve(kCapacity * 8);
}

void HeadMotor::add(double from, double to, std::span<const GazeKey> keys, double key_offset, bool point_to) {
  if (keys.empty() || static_cast<int>(episodes_.size()) >= kCapacity) return;
  // Drop episodes that are over, so the fixed capacity serves a whole life.
  const double now = last_t_;
  std::erase_if(episodes_, [now](const Episode& e) { return e.to < now; });
  Episode e{from, to, key_offset, point_to, static_cast<int>(keys_.size()), static_cast<int>(keys.size())};
  if (keys_.size() + keys.size() > keys_.capacity()) {
    if (episodes_.empty()) keys_.clear();
    if (keys_.size() + keys.size() > keys_.capacity()) return;
    e.first = static_cast<int>(keys_.size());
  }
  keys_.insert(keys_.end(), keys.begin(), keys.end());
  episodes_.push_back(e);
}

bool HeadMotor::busy() const { return !episodes_.empty() || std::abs(yaw_) + std::abs(pitch_) > 1e-3f; }

body::Vec3 HeadMotor::target(double t) const {
  for (const Episode& e : episodes_) {
    if (t < e.from || t > e.to) continue;
    const GazeKey* k = keys_.data() + e.first;
    body::Vec3 d = k[0].direction;
    for (int i = 1; i < e.count; ++i) {
      if (t - e.offset >= k[i].time) d = k[i].direction;
    }
    if (e.point_to) d = d - eyes_;
    if (d.squaredNorm() > 1e-8f) return d.normalized();
  }
  return body::Vec3::UnitZ();  // the listener, straight ahead
}

void HeadMotor::update(double t, body::Pose& pose) {
  const body::Vec3 d = target(t);
  const float want_yaw = std::atan2(d.x(), d.z());
  const float want_pitch = std::atan2(d.y(), std::sqrt(d.x() * d.x() + d.z() * d.z()));
  const float dt = last_t_ < 0.0 ? 0.0f : static_cast<float>(std::min(0.1, std::max(0.0, t - last_t_)));
  // Critically damped spring towards the target (continuous position and velocity).
  const float w = 1.0f / kResponse;
  auto step = [&](float& x, float& v, float goal) {
    const float a = w * w * (goal - x) - 2.0f * w * v;
    v += a * dt;
    x += v * dt;
  };
  step(yaw_, yaw_rate_, want_yaw);
  step(pitch_, pitch_rate_, want_pitch);
  last_t_ = t;
  // Neck and head share the turn; what their limits leave goes to the eyes. Positive x rotation looks down.
  auto turn = [&](int joint, float yaw, float pitch) {
    const body::EulerLimit& e = skeleton_.euler(joint);
    float a[3] = {0.0f, 0.0f, 0.0f};
    for (int k = 0; k < e.count; ++k) {
      if (e.axis[k] == 1) a[k] = e.range[k].clamp(yaw);
      if (e.axis[k] == 0) a[k] = e.range[k].clamp(-pitch);
    }
    pose.local[joint] = e.rotation(a);
    float got_yaw = 0.0f, got_pitch = 0.0f;
    for (int k = 0; k < e.count; ++k) {
      if (e.axis[k] == 1) got_yaw = a[k];
      if (e.axis[k] == 0) got_pitch = -a[k];
    }
    return std::pair{got_yaw, got_pitch};
  };
  const auto [ny, np] = turn(neck_, kNeckShare * yaw_, kNeckShare * pitch_);
  const auto [hy, hp] = turn(head_, yaw_ - ny, pitch_ - np);
  const float ey = yaw_ - ny - hy, ep = pitch_ - np - hp;
  turn(left_eye_, ey, ep);
  turn(right_eye_, ey, ep);
}

}  // namespace coverbal::production
