#include "motor/keyframe_mcp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "common/error.h"

namespace coverbal::motor {

using body::Quat;

KeyframeSample sample_keyframes(std::span<const double> times, double t) {
  KeyframeSample s;
  const int n = static_cast<int>(times.size());
  if (n == 0 || t <= times.front()) return s;
  if (t >= times.back()) {
    s.before = s.a = s.b = s.after = n - 1;
    return s;
  }
  const int b = static_cast<int>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  s.a = b - 1;
  s.b = b;
  s.before = std::max(0, s.a - 1);
  s.after = std::min(n - 1, b + 1);
  s.h = static_cast<float>(times[b] - times[s.a]);
  s.h_before = static_cast<float>(times[s.a] - times[s.before]);
  s.h_after = static_cast<float>(times[s.after] - times[b]);
  s.u = static_cast<float>((t - times[s.a]) / (times[b] - times[s.a]));
  return s;
}

namespace {

// The tangent at a frame between slopes d0 (into it) and d1 (out of it): their harmonic mean when they
// agree in sign, else 0 (a turning point); at an end (no slope on one side) the other slope.
float tangent(float d0, bool has0, float d1, bool has1) {
  if (!has0) return has1 ? d1 : 0.0f;
  if (!has1) return d0;
  if (d0 * d1 <= 0.0f) return 0.0f;
  return 2.0f * d0 * d1 / (d0 + d1);
}

}  // namespace

float keyframe_value(spec::KeyframeMode mode, const KeyframeSample& s, float before, float a, float b,
                     float after) {
  const float u = s.u;
  if (mode == spec::KeyframeMode::kLinear || s.a == s.b || s.h <= 0.0f) return a + (b - a) * u;
  const float d = (b - a) / s.h;
  const bool has_before = s.h_before > 0.0f, has_after = s.h_after > 0.0f;
  const float d0 = has_before ? (a - before) / s.h_before : 0.0f,
              d2 = has_after ? (after - b) / s.h_after : 0.0f;
  const float ma = tangent(d0, has_before, d, true), mb = tangent(d, true, d2, has_after);
  const float u2 = u * u, u3 = u2 * u;
  return (2.0f * u3 - 3.0f * u2 + 1.0f) * a + (u3 - 2.0f * u2 + u) * s.h * ma + (-2.0f * u3 + 3.0f * u2) * b +
         (u3 - u2) * s.h * mb;
}

Quat keyframe_rotation(spec::KeyframeMode mode, const KeyframeSample& s, const Quat& before, const Quat& a,
                       const Quat& b, const Quat& after) {
  if (mode == spec::KeyframeMode::kLinear || s.a == s.b) return a.slerp(s.u, b);
  // The four on a's hemisphere, each component on the curve, normalized.
  const auto near = [&](const Quat& q) { return q.dot(a) < 0.0f ? Quat(-q.w(), -q.x(), -q.y(), -q.z()) : q; };
  const Quat p = near(before), q = near(b), r = near(after);
  Quat out(keyframe_value(mode, s, p.w(), a.w(), q.w(), r.w()),
           keyframe_value(mode, s, p.x(), a.x(), q.x(), r.x()),
           keyframe_value(mode, s, p.y(), a.y(), q.y(), r.y()),
           keyframe_value(mode, s, p.z(), a.z(), q.z(), r.z()));
  return out.norm() > 1e-6f ? out.normalized() : a.slerp(s.u, b);
}

void KeyframeMcp::add(const KeyframedPosture& p) {
  const std::string where = "keyframed posture " + std::to_string(p.id) + ": ";
  if (p.times.empty() || p.joints.empty()) throw Error(where + "no frames or no joints");
  if (p.rotations.size() != p.times.size() * p.joints.size()) throw Error(where + "sizes do not match");
  for (const int j : p.joints) {
    if (j < 0 || j >= skeleton_.size()) throw Error(where + "unknown joint " + std::to_string(j));
  }
  for (std::size_t k = 0; k < p.times.size(); ++k) {
    if (!std::isfinite(p.times[k]) || (k > 0 && !(p.times[k] > p.times[k - 1])))
      throw Error(where + "frame times must be finite and increase");
  }
  for (const Quat& q : p.rotations) {
    if (!q.coeffs().allFinite() || q.norm() < 1e-6f) throw Error(where + "invalid rotation");
  }
  if (!std::isfinite(p.blend_in) || !std::isfinite(p.blend_out)) throw Error(where + "invalid blend time");
  if (p.root && !p.root->allFinite()) throw Error(where + "invalid root translation");
  auto free = std::find_if(slots_.begin(), slots_.end(), [](const Slot& s) { return !s.used; });
  if (free == slots_.end()) throw Error(where + "all " + std::to_string(kMaxPostures) + " slots are in use");
  free->used = true;
  free->id = p.id;
  free->mode = p.mode;
  free->joints.assign(p.joints.begin(), p.joints.end());
  free->times.assign(p.times.begin(), p.times.end());
  free->rotations.assign(p.rotations.begin(), p.rotations.end());
  free->blend_in = std::max(0.0, p.blend_in);
  free->blend_out = std::max(0.0, p.blend_out);
  free->hold = p.hold;
  free->root = p.root;
  free->from_current = p.from_current;
  free->stop_at = std::numeric_limits<double>::infinity();
  free->began = false;
  free->from.assign(p.joints.size(), Quat::Identity());
  free->wrote.assign(p.joints.size(), Quat::Identity());
  added_[static_cast<std::size_t>(free - slots_.begin())] = order_++;
}

int KeyframeMcp::update(double t, std::span<Quat> local, body::Vec3& root_translation) {
  int lowest = skeleton_.size();
  if (static_cast<int>(local.size()) != skeleton_.size()) return lowest;
  // In the order added: a later posture writes over an earlier one.
  std::array<int, kMaxPostures> order{};
  int n = 0;
  for (int i = 0; i < kMaxPostures; ++i) {
    if (slots_[i].used && t >= slots_[i].times.front() - slots_[i].blend_in) order[n++] = i;
  }
  for (int i = 1; i < n; ++i) {  // insertion sort of at most kMaxPostures
    for (int j = i; j > 0 && added_[order[j]] < added_[order[j - 1]]; --j) std::swap(order[j], order[j - 1]);
  }
  const auto smooth = [](double x) {
    x = std::clamp(x, 0.0, 1.0);
    return static_cast<float>(x * x * (3.0 - 2.0 * x));
  };
  for (int k = 0; k < n; ++k) {
    Slot& s = slots_[order[k]];
    const double first = s.times.front(), last = s.times.back();
    // How much of the posture shows: blending in before its first frame, out after its last.
    float weight = 1.0f;
    if (t < first) weight = s.blend_in > 0.0 ? smooth((t - (first - s.blend_in)) / s.blend_in) : 1.0f;
    if (t > last && !s.hold) weight = s.blend_out > 0.0 ? 1.0f - smooth((t - last) / s.blend_out) : 0.0f;
    // Stopped: out from where it is.
    if (t >= s.stop_at) weight *= s.stop_blend > 0.0 ? 1.0f - smooth((t - s.stop_at) / s.stop_blend) : 0.0f;
    const KeyframeSample at = sample_keyframes(s.times, t);
    const std::size_t nj = s.joints.size();
    for (std::size_t j = 0; j < nj; ++j) {
      const auto frame = [&](int f) -> const Quat& {
        return s.rotations[static_cast<std::size_t>(f) * nj + j];
      };
      const int joint = s.joints[j];
      // The blend's base: what another program wrote this frame (an arm's IK), else the joint as the
      // posture began (what this posture wrote last frame is not a base: the blend would run ahead).
      if (!s.began || !(local[joint].coeffs() == s.wrote[j].coeffs())) s.from[j] = local[joint];
      if (!s.began && s.from_current) {
        for (std::size_t f = 0; f < s.times.size(); ++f) s.rotations[f * nj + j] = local[joint];
      }
      Quat q = keyframe_rotation(s.mode, at, frame(at.before), frame(at.a), frame(at.b), frame(at.after));
      if (weight < 1.0f) q = s.from[j].slerp(weight, q);
      local[joint] = skeleton_.clamp(joint, q);
      s.wrote[j] = local[joint];
      lowest = std::min(lowest, joint);
    }
    if (s.root) {
      // From where the root was as the posture began (nothing else moves the root).
      if (!s.began) s.root_from = root_translation;
      root_translation = s.root_from + (*s.root - s.root_from) * weight;
      lowest = 0;
    }
    s.began = true;
    if ((!s.hold && t >= last + s.blend_out) || t >= s.stop_at + s.stop_blend) s.used = false;
    if (s.hold && t >= first) {
      // In full: the holding postures added before it are over.
      for (int i = 0; i < kMaxPostures; ++i) {
        if (slots_[i].used && slots_[i].hold && added_[i] < added_[order[k]]) slots_[i].used = false;
      }
    }
  }
  return lowest;
}

void KeyframeMcp::stop(int id, double t, double blend) {
  for (Slot& s : slots_) {
    if (!s.used || s.id != id) continue;
    if (!s.began && t < s.times.front() - s.blend_in) {
      s.used = false;
      continue;
    }
    s.stop_at = std::min(s.stop_at, t);
    s.stop_blend = blend;
  }
}

bool KeyframeMcp::active() const {
  return std::any_of(slots_.begin(), slots_.end(), [](const Slot& s) { return s.used; });
}

}  // namespace coverbal::motor
