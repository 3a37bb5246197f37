#include "face/face_plan.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace coverbal::face {
namespace {

// A phoneme's dominance is ignored beyond this distance; a smooth taper brings it to zero there, so the
// weights stay continuous.
constexpr double kSupport = 0.35;
// The mouth at rest: a small constant dominance of sil, so that far from speech the lips close.
constexpr float kRestDominance = 0.02f;

float smoothstep(double x) {
  const double c = std::clamp(x, 0.0, 1.0);
  return static_cast<float>(c * c * (3.0 - 2.0 * c));
}

// Rise over [a, b], hold to c, fall over [c, d].
float envelope(double t, double a, double b, double c, double d) {
  if (t <= a || t >= d) return 0.0f;
  if (t < b) return smoothstep((t - a) / (b - a));
  if (t <= c) return 1.0f;
  return 1.0f - smoothstep((t - c) / (d - c));
}

// splitmix64: a seeded generator whose numbers are the same on every platform.
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
};

bool finite(double v) { return std::isfinite(v); }

}  // namespace

FacePlan FacePlan::build(const FaceModel& model, const body::Skeleton& skeleton,
                         std::span<const PlacedPhrase> phrases, std::span<const Expression> expressions,
                         const FacePlanOptions& options) {
  FacePlan plan;
  plan.model_ = &model;
  const auto& hinge = skeleton.require_hinge("temporomandibular");
  plan.jaw_min_ = hinge.range.min;
  plan.jaw_max_ = hinge.range.max;

  double speech_end = 0.0;
  for (std::size_t k = 0; k < phrases.size(); ++k) {
    const PlacedPhrase& placed = phrases[k];
    const std::string which = "phrase " + std::to_string(k);
    if (placed.phrase == nullptr) throw Error(which + " is null");
    if (!finite(placed.start) || placed.start < 0.0)
      throw Error(which + " starts at a negative or non-finite time");
    const speech::Phrase& p = *placed.phrase;
    if (p.sample_rate <= 0) throw Error(which + " has no sample rate");
    for (const speech::Phoneme& ph : p.phonemes) {
      const auto target = model.target(p.voice, ph.symbol);
      if (!target) {
        throw Error(which + ": phoneme '" + ph.symbol + "' of voice '" + p.voice +
                    "' has no viseme in face/visemes.json");
      }
      const VisemeParams& vp = model.viseme(target->viseme);
      const double start = placed.start + p.seconds(ph.closure), end = placed.start + p.seconds(ph.end);
      if (end <= start) continue;
      plan.segments_.push_back(Segment{start, end, target->alpha, vp.theta_before, vp.theta_after,
                                       static_cast<std::uint8_t>(target->viseme)});
    }
    speech_end = std::max(speech_end, placed.start + p.duration());
    // Brow raises on the accents.
    const BrowParams& bp = model.brow();
    for (const speech::Accent& a : p.accents) {
      const speech::Syllable& s = p.syllables[a.syllable];
      const double on = placed.start + p.seconds(s.start), off = placed.start + p.seconds(s.end);
      plan.brows_.push_back(
          BrowRaise{on - bp.attack, on, off, off + bp.decay, a.nucleus ? bp.nucleus : bp.accent, a.nucleus});
    }
  }
  std::stable_sort(plan.segments_.begin(), plan.segments_.end(),
                   [](const Segment& a, const Segment& b) { return a.start < b.start; });
  double reach = -1e300;
  for (const Segment& s : plan.segments_) plan.reach_.push_back(reach = std::max(reach, s.end));
  for (const Segment& s : plan.segments_) {
    const auto v = static_cast<Viseme>(s.viseme);
    if (!plan.spans_.empty() && plan.spans_.back().viseme == v && plan.spans_.back().end >= s.start) {
      plan.spans_.back().end = std::max(plan.spans_.back().end, s.end);
    } else {
      plan.spans_.push_back(VisemeSpan{v, s.start, s.end});
    }
  }
  std::sort(plan.brows_.begin(), plan.brows_.end(),
            [](const BrowRaise& a, const BrowRaise& b) { return a.start < b.start; });
  reach = -1e300;
  for (const BrowRaise& r : plan.brows_) plan.brow_reach_.push_back(reach = std::max(reach, r.end));

  for (std::size_t k = 0; k < expressions.size(); ++k) {
    const Expression& e = expressions[k];
    const auto* drives = model.expression(e.name);
    std::string names;
    for (const auto& n : model.expression_names()) names += (names.empty() ? "" : ", ") + n;
    if (drives == nullptr) throw Error("unknown expression '" + e.name + "' (the face knows " + names + ")");
    if (!(e.intensity >= 0.0f && e.intensity <= 1.0f)) {
      throw Error("expression '" + e.name + "': intensity must lie in [0, 1]");
    }
    if (!finite(e.onset) || !finite(e.offset) || e.offset < e.onset) {
      throw Error("expression '" + e.name + "': its offset must not come before its onset");
    }
    if (!(e.attack >= 0.0) || !(e.release >= 0.0) || !finite(e.attack) || !finite(e.release)) {
      throw Error("expression '" + e.name + "': attack and release must be non-negative");
    }
    const double full = std::min(e.onset + e.attack, e.offset);
    plan.expressions_.push_back(
        ExpressionTrack{e.onset, full, e.offset, e.offset + e.release, e.intensity, drives});
  }

  plan.duration_ = options.duration >= 0.0 ? options.duration : speech_end + 1.0;
  if (!finite(plan.duration_)) throw Error("face plan duration is not finite");
  // Blinks: intervals min + exponential(mean - min), capped at max.
  const BlinkParams& b = model.blink();
  SplitMix rng{options.blink_seed};
  for (double t = b.min_interval * rng.uniform();;) {
    const double gap = b.min_interval - (b.mean_interval - b.min_interval) * std::log(1.0 - rng.uniform());
    t += std::min<double>(gap, b.max_interval);
    if (t >= plan.duration_) break;
    plan.blinks_.push_back(Blink{t});
  }
  return plan;
}

void FacePlan::viseme_weights(double t, float* w) const {
  std::fill(w, w + kVisemeCount, 0.0f);
  w[static_cast<int>(Viseme::kSil)] = kRestDominance;
  // The first segment that may reach t - kSupport: every earlier one ends before it.
  const auto first = std::upper_bound(reach_.begin(), reach_.end(), t - kSupport) - reach_.begin();
  for (auto i = static_cast<std::size_t>(first); i < segments_.size() && segments_[i].start < t + kSupport;
       ++i) {
    const Segment& s = segments_[i];
    double d = 0.0;  // distance from t to the segment
    float theta = 0.0f;
    if (t < s.start) {
      d = s.start - t, theta = s.theta_before;
    } else if (t > s.end) {
      d = t - s.end, theta = s.theta_after;
    }
    if (d >= kSupport) continue;
    const double taper = 1.0 - (d / kSupport) * (d / kSupport);
    w[s.viseme] += static_cast<float>(s.alpha * std::exp(-theta * d) * taper * taper);
  }
  float total = 0.0f;
  for (int v = 0; v < kVisemeCount; ++v) total += w[v];
  for (int v = 0; v < kVisemeCount; ++v) w[v] /= total;
}

bool FacePlan::sample(double t, std::span<float> channels, float* jaw) const {
  if (static_cast<int>(channels.size()) != channel_count()) return false;
  std::fill(channels.begin(), channels.end(), 0.0f);
  float vis[kVisemeCount];
  viseme_weights(t, vis);
  for (int v = 0; v < kVisemeCount; ++v) channels[model_->viseme_channel(static_cast<Viseme>(v))] = vis[v];
  if (jaw != nullptr) *jaw = jaw_from(vis);

  // Brows: the highest raise around t.
  float brow = 0.0f;
  const auto last = std::upper_bound(brows_.begin(), brows_.end(), t,
                                     [](double x, const BrowRaise& r) { return x < r.start; });
  const auto from =
      brows_.begin() + (std::upper_bound(brow_reach_.begin(), brow_reach_.end(), t) - brow_reach_.begin());
  for (auto it = from; it < last; ++it) {
    brow = std::max(brow, it->height * envelope(t, it->start, it->peak, it->hold_end, it->end));
  }
  channels[model_->brow_up_channel()] += brow;

  // Blink: the one that started last (blinks never overlap: a blink is shorter than any interval).
  const auto next = std::upper_bound(blinks_.begin(), blinks_.end(), t,
                                     [](double x, const Blink& b) { return x < b.start; });
  if (next != blinks_.begin()) {
    const BlinkParams& p = model_->blink();
    const double s = std::prev(next)->start;
    channels[model_->blink_channel()] +=
        envelope(t, s, s + p.close, s + p.close + p.closed, s + p.close + p.closed + p.open);
  }

  for (const ExpressionTrack& e : expressions_) {
    const float k = e.intensity * envelope(t, e.onset - 1e-9, e.full, e.offset, e.end + 1e-9);
    if (k <= 0.0f) continue;
    for (const auto& [c, weight] : *e.drives) channels[c] += k * weight;
  }
  for (float& c : channels) c = std::clamp(c, 0.0f, 1.0f);
  return true;
}

float FacePlan::jaw_from(const float* vis) const {
  float open = 0.0f;
  for (int v = 0; v < kVisemeCount; ++v) open += vis[v] * model_->viseme(static_cast<Viseme>(v)).jaw;
  return std::clamp(jaw_min_ + open * model_->jaw_speech_max(), jaw_min_, jaw_max_);
}

float FacePlan::jaw_angle(double t) const {
  float vis[kVisemeCount];
  viseme_weights(t, vis);
  return jaw_from(vis);
}

std::vector<float> FacePlan::bake(double fps, int frames) const {
  if (!(fps > 0.0) || frames < 0) throw Error("bake: fps must be positive and frames non-negative");
  std::vector<float> out(static_cast<std::size_t>(frames) * channel_count());
  for (int f = 0; f < frames; ++f) {
    sample(f / fps,
           std::span<float>(out).subspan(static_cast<std::size_t>(f) * channel_count(), channel_count()));
  }
  return out;
}

body::Quat jaw_rotation(const body::HingeLimit& jaw, float angle) {
  return jaw.rotation(jaw.range.clamp(angle));
}

}  // namespace coverbal::face
