#include "production/face_mixer.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "motor/keyframe_mcp.h"

namespace coverbal::production {

namespace {

// Blinks are planned an hour at a time, each hour from its own seed, so equal runs blink alike.
constexpr double kBlinkHour = 3600.0;
constexpr std::uint64_t kBlinkSeed = 0x5eedu;

}  // namespace

FaceMixer::FaceMixer(const Model::Parts& model)
    : model_(model),
      jaw_(model.skeleton.require("temporomandibular")),
      jaw_hinge_(model.skeleton.require_hinge("temporomandibular")),
      weights_(model.face.channel_count(), 0.0f),
      scratch_(model.face.channel_count(), 0.0f),
      rest_(model.face.channel_count(), 0.0f) {
  renew_blinks(0.0);
}

void FaceMixer::renew_blinks(double t) {
  blink_epoch_ = std::floor(t / kBlinkHour) * kBlinkHour;
  face::FacePlanOptions o;
  o.blink_seed = kBlinkSeed + static_cast<std::uint64_t>(blink_epoch_ / kBlinkHour);
  o.duration = kBlinkHour + 1.0;
  blinks_ = face::FacePlan::build(model_.face, model_.skeleton, {}, {}, o);
}

void FaceMixer::mix(double t, const face::FacePlan* speaking, double start, body::Pose& pose) {
  float jaw_angle = 0.0f;
  if (speaking != nullptr) {
    speaking->sample(t - start, weights_, &jaw_angle);
  } else {
    std::fill(weights_.begin(), weights_.end(), 0.0f);
    weights_[model_.face.viseme_channel(face::Viseme::kSil)] = 1.0f;
  }
  // Blinks come from the engine's own plan, so they go on between phrases too.
  if (t > blink_epoch_ + blinks_.duration() - 1.0) renew_blinks(t);
  blinks_.sample(t - blink_epoch_, scratch_);
  const int blink = model_.face.blink_channel();
  weights_[blink] = scratch_[blink];
  // Expressions: what ended ones left, then those playing, in the order played; the speech's weight where
  // it is larger.
  std::copy(rest_.begin(), rest_.end(), scratch_.begin());
  std::array<const Expression*, kMaxExpressions> playing{};
  int n = 0;
  for (const Expression& e : expressions_) {
    if (e.used && t >= e.times.front()) playing[n++] = &e;
  }
  for (int i = 1; i < n; ++i) {  // oldest first (at most kMaxExpressions)
    for (int j = i; j > 0 && playing[j]->order < playing[j - 1]->order; --j)
      std::swap(playing[j], playing[j - 1]);
  }
  for (int i = 0; i < n; ++i) sample(*playing[i], t, scratch_);
  for (Expression& e : expressions_) {
    if (e.used && t >= e.times.back()) {
      sample(e, e.times.back(), rest_);
      e.used = false;
    }
  }
  for (int c = 0; c < static_cast<int>(weights_.size()); ++c)
    weights_[c] = std::max(weights_[c], scratch_[c]);
  pose.local[jaw_] = face::jaw_rotation(jaw_hinge_, jaw_angle);
}

void FaceMixer::sample(const Expression& e, double t, std::span<float> out) const {
  const motor::KeyframeSample at = motor::sample_keyframes(e.times, t);
  const std::size_t n = e.channels.size();
  for (std::size_t c = 0; c < n; ++c) {
    const auto w = [&](int f) { return e.weights[static_cast<std::size_t>(f) * n + c]; };
    out[e.channels[c]] = std::clamp(
        motor::keyframe_value(e.mode, at, w(at.before), w(at.a), w(at.b), w(at.after)), 0.0f, 1.0f);
  }
}

void FaceMixer::play(const KeyframeTrack& track, double onset, double t, int id) {
  if (track.channels.empty() || track.times.empty()) return;
  Expression* slot = nullptr;
  for (Expression& e : expressions_) {
    if (!e.used) {
      slot = &e;
      break;
    }
  }
  if (slot == nullptr) {
    // The oldest is cut off where it is now.
    slot = &*std::min_element(expressions_.begin(), expressions_.end(),
                              [](const Expression& a, const Expression& b) { return a.order < b.order; });
    if (t >= slot->times.front()) sample(*slot, t, rest_);
  }
  slot->used = true;
  slot->id = id;
  slot->mode = track.mode;
  slot->order = order_++;
  slot->channels.clear();
  slot->weights.clear();
  std::vector<std::size_t> kept;
  for (std::size_t c = 0; c < track.channels.size(); ++c) {
    const int channel = model_.face.find_channel(track.channels[c]);
    if (channel < 0) continue;
    slot->channels.push_back(channel);
    kept.push_back(c);
  }
  slot->times.clear();
  for (const double x : track.times) slot->times.push_back(onset + x);
  for (std::size_t f = 0; f < track.times.size(); ++f) {
    for (const std::size_t c : kept) slot->weights.push_back(track.weights[f * track.channels.size() + c]);
  }
  if (slot->channels.empty()) slot->used = false;
}

void FaceMixer::stop(int id, double t, double relax) {
  for (Expression& e : expressions_) {
    if (!e.used || e.id != id) continue;
    if (t < e.times.front()) {
      e.used = false;
      continue;
    }
    if (t >= e.times.back()) continue;  // over: what it ended on stays, as for any expression
    // Its frames up to t, then where it is at t, then nothing by t + relax.
    const std::size_t n = e.channels.size();
    scratch_.assign(weights_.size(), 0.0f);
    sample(e, t, scratch_);
    std::size_t keep = 0;
    while (keep < e.times.size() && e.times[keep] < t) ++keep;
    e.times.resize(keep);
    e.weights.resize(keep * n);
    e.times.push_back(t);
    for (const int c : e.channels) e.weights.push_back(scratch_[static_cast<std::size_t>(c)]);
    e.times.push_back(t + std::max(relax, 1e-3));
    e.weights.insert(e.weights.end(), n, 0.0f);
  }
}

}  // namespace coverbal::production
