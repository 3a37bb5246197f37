#include "motor/tracks.h"

#include <algorithm>
#include <cmath>

namespace coverbal::motor {
namespace {

using body::Quat;
using body::Vec3;

// Cubic Hermite basis for a segment that starts at value p0 with rate m0 (times the duration) and ends at
// p1 with rate zero: h00 p0 + h10 m0 + h01 p1, and the derivatives of the weights.
struct Hermite {
  float h00, h10, h01, d00, d10, d01;
  explicit Hermite(float s)
      : h00(2 * s * s * s - 3 * s * s + 1),
        h10(s * s * s - 2 * s * s + s),
        h01(-2 * s * s * s + 3 * s * s),
        d00(6 * s * s - 6 * s),
        d10(3 * s * s - 4 * s + 1),
        d01(-6 * s * s + 6 * s) {}
};

// The first key at least kMinBlend after t, or the last key (then reached kMinBlend after t).
void first_key(std::span<const double> times, double t, int* first, double* first_end) {
  const int n = static_cast<int>(times.size());
  *first = n - 1;
  *first_end = t + kMinBlend;
  for (int k = 0; k < n; ++k) {
    if (times[k] >= t + kMinBlend) {
      *first = k;
      *first_end = times[k];
      return;
    }
  }
}

}  // namespace

float ease(float s) {
  s = body::clampf(s, 0.0f, 1.0f);
  return s * s * s * (10.0f + s * (-15.0f + 6.0f * s));
}

float ease_rate(float s) {
  if (s <= 0.0f || s >= 1.0f) return 0.0f;
  return 30.0f * s * s * (1.0f - s) * (1.0f - s);
}

// ---------------------------------------------------------------------------------------------- AngleTrack

void AngleTrack::reset(int channels) {
  channels_ = std::clamp(channels, 0, kMaxChannels);
  key_count_ = 0;
  started_ = false;
}

bool AngleTrack::add_key(double time, std::span<const float> values) {
  if (key_count_ >= kMaxKeys || static_cast<int>(values.size()) != channels_ || !std::isfinite(time))
    return false;
  if (key_count_ > 0 && !(time > times_[key_count_ - 1])) return false;
  for (float v : values) {
    if (!std::isfinite(v)) return false;
  }
  times_[key_count_] = time;
  std::copy(values.begin(), values.end(), values_[key_count_].begin());
  ++key_count_;
  started_ = false;
  return true;
}

void AngleTrack::shift(double dt) {
  for (int k = 0; k < key_count_; ++k) times_[k] += dt;
}

void AngleTrack::start(double t, std::span<const float> values, std::span<const float> rates) {
  t0_ = t;
  for (int c = 0; c < channels_; ++c) {
    v0_[c] = c < static_cast<int>(values.size()) ? values[c] : 0.0f;
    rate0_[c] = c < static_cast<int>(rates.size()) ? rates[c] : 0.0f;
  }
  started_ = key_count_ > 0;
  if (started_) first_key(std::span<const double>(times_.data(), key_count_), t, &first_, &first_end_);
}

bool AngleTrack::evaluate(double t, std::span<float> values, std::span<float> rates) const {
  if (!started_ || static_cast<int>(values.size()) < channels_) return false;
  const bool want_rates = static_cast<int>(rates.size()) >= channels_;
  if (t <= t0_) {
    for (int c = 0; c < channels_; ++c) {
      values[c] = v0_[c];
      if (want_rates) rates[c] = rate0_[c];
    }
    return true;
  }
  if (t < first_end_) {
    const float T = static_cast<float>(first_end_ - t0_);
    const Hermite h(static_cast<float>((t - t0_) / (first_end_ - t0_)));
    const auto& p1 = values_[first_];
    for (int c = 0; c < channels_; ++c) {
      values[c] = h.h00 * v0_[c] + h.h10 * T * rate0_[c] + h.h01 * p1[c];
      if (want_rates) rates[c] = (h.d00 * v0_[c] + h.d10 * T * rate0_[c] + h.d01 * p1[c]) / T;
    }
    return true;
  }
  int k = first_ + 1;
  while (k < key_count_ && t >= times_[k]) ++k;
  if (k >= key_count_) {
    for (int c = 0; c < channels_; ++c) {
      values[c] = values_[key_count_ - 1][c];
      if (want_rates) rates[c] = 0.0f;
    }
    return true;
  }
  const double from = segment_end(k - 1), T = times_[k] - from;
  const float s = static_cast<float>((t - from) / T), e = ease(s), de = ease_rate(s) / static_cast<float>(T);
  for (int c = 0; c < channels_; ++c) {
    const float a = values_[k - 1][c], b = values_[k][c];
    values[c] = a + e * (b - a);
    if (want_rates) rates[c] = de * (b - a);
  }
  return true;
}

// ---------------------------------------------------------------------------------------------- rotations

Quat exp_map(const Vec3& v) {
  const float theta = v.norm();
  if (theta < 1e-8f) return Quat(1.0f, 0.5f * v.x(), 0.5f * v.y(), 0.5f * v.z()).normalized();
  const float s = std::sin(0.5f * theta) / theta;
  return Quat(std::cos(0.5f * theta), s * v.x(), s * v.y(), s * v.z());
}

Vec3 log_map(const Quat& q_in) {
  const Quat q = q_in.w() < 0.0f ? Quat(-q_in.w(), -q_in.x(), -q_in.y(), -q_in.z()) : q_in;
  const float s = q.vec().norm();
  if (s < 1e-8f) return 2.0f * q.vec();
  return (2.0f * std::atan2(s, q.w()) / s) * q.vec();
}

Vec3 right_jacobian_inverse(const Vec3& v, const Vec3& w) {
  const float theta = v.norm();
  // J_r^-1 = I + 1/2 [v]x + (1/theta^2 - (1 + cos theta) / (2 theta sin theta)) [v]x^2.
  const float c = theta < 1e-3f
                      ? 1.0f / 12.0f + theta * theta / 720.0f
                      : 1.0f / (theta * theta) - (1.0f + std::cos(theta)) / (2.0f * theta * std::sin(theta));
  const Vec3 vw = v.cross(w);
  return w + 0.5f * vw + c * v.cross(vw);
}

// ----------------------------------------------------------------------------------------------
// RotationTrack

bool RotationTrack::add_key(double time, const Quat& q) {
  if (key_count_ >= kMaxKeys || !std::isfinite(time) || !q.coeffs().allFinite() || q.norm() < 1e-6f)
    return false;
  if (key_count_ > 0 && !(time > times_[key_count_ - 1])) return false;
  times_[key_count_] = time;
  keys_[key_count_] = q.normalized();
  ++key_count_;
  started_ = false;
  return true;
}

void RotationTrack::shift(double dt) {
  for (int k = 0; k < key_count_; ++k) times_[k] += dt;
}

void RotationTrack::start(double t, const Quat& q_in, const Vec3& angular_velocity) {
  t0_ = t;
  started_ = key_count_ > 0;
  q0_ = q_in.normalized();
  if (!started_) return;
  first_key(std::span<const double>(times_.data(), key_count_), t, &first_, &first_end_);
  // q(t) = key * exp(e(t)): e runs by a Hermite segment from log(key^-1 q0) with the rate that gives the
  // current angular velocity (w expressed in the local frame of q0: q0^-1 w q0) to zero.
  const Quat& key = keys_[first_];
  e0_ = log_map(key.conjugate() * q0_);
  const Vec3 w_local = q0_.conjugate() * angular_velocity;
  e0_rate_ = right_jacobian_inverse(e0_, w_local);
}

bool RotationTrack::evaluate(double t, Quat* q) const {
  if (!started_) return false;
  if (t <= t0_) {
    *q = q0_;
    return true;
  }
  if (t < first_end_) {
    const float T = static_cast<float>(first_end_ - t0_);
    const Hermite h(static_cast<float>((t - t0_) / (first_end_ - t0_)));
    *q = keys_[first_] * exp_map(h.h00 * e0_ + h.h10 * T * e0_rate_);
    return true;
  }
  int k = first_ + 1;
  while (k < key_count_ && t >= times_[k]) ++k;
  if (k >= key_count_) {
    *q = keys_[key_count_ - 1];
    return true;
  }
  const double from = segment_end(k - 1);
  const float s = static_cast<float>((t - from) / (times_[k] - from));
  *q = keys_[k - 1].slerp(ease(s), keys_[k]);
  return true;
}

}  // namespace coverbal::motor
