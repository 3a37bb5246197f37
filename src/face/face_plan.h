// A face plan: the facial animation of one utterance, prepared once its speech is timed ("the face module
// prepares a lip-synchronous speech animation using simple viseme interpolation, augmented with eyebrow
// raises on accented syllables and emotional expression", InPrep). Built from the phrases (each with its
// start on the utterance clock), the expressions the caller sets and a blink seed; sampled at any time t
// into the model's named channels and the jaw angle, without allocating.
//
// Lips: Cohen & Massaro dominance blending of the phonemes' viseme targets (anticipation and carry-over
// instead of switching at phoneme boundaries). Jaw: the blended visemes' openings drive the
// temporomandibular hinge, always within its limits. Brows: an attack-hold-decay raise on every pitch
// accent, highest on the nucleus. Blinks: at seeded random intervals, so equal input gives equal output.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "body/math.h"
#include "body/skeleton.h"
#include "face/face_model.h"
#include "speech/phrase.h"

namespace coverbal::face {

// A phrase and where it starts on the utterance clock (seconds; sample 0 of the phrase plays then).
struct PlacedPhrase {
  const speech::Phrase* phrase = nullptr;
  double start = 0.0;
};

// An emotional expression: one of the model's expression names ("neutral", "happy", "sad", "angry",
// "surprised"), at an intensity in [0, 1], rising over `attack` seconds from `onset`, held, and fading
// over `release` seconds from `offset`.
struct Expression {
  std::string name;
  float intensity = 1.0f;
  double onset = 0.0;
  double offset = 1e9;
  double attack = 0.3;
  double release = 0.5;
};

struct FacePlanOptions {
  std::uint64_t blink_seed = 1;
  // Blinks are planned over [0, duration); a negative value means until 1 s after the last phrase ends.
  double duration = -1.0;
};

// One stretch of a viseme on the utterance clock (a phoneme's segment, neighbours of the same viseme
// merged), for the timeline.
struct VisemeSpan {
  Viseme viseme;
  double start;
  double end;
};

struct BrowRaise {
  double start, peak, hold_end, end;  // rise from start to peak, held to hold_end, back to 0 at end
  float height;
  bool nucleus;
};

struct Blink {
  double start;  // the lid starts closing
};

class FacePlan {
 public:
  // Throws coverbal::Error on bad input: a null phrase, a start that is negative or not finite, a phoneme
  // the viseme tables lack (naming it and the voice), an unknown expression, an intensity outside [0, 1],
  // an offset before the onset, negative attack or release.
  // The skeleton gives the jaw's hinge range.
  static FacePlan build(const FaceModel& model, const body::Skeleton& skeleton,
                        std::span<const PlacedPhrase> phrases, std::span<const Expression> expressions = {},
                        const FacePlanOptions& options = {});

  const FaceModel& model() const { return *model_; }
  int channel_count() const { return model_->channel_count(); }
  double duration() const { return duration_; }

  // Writes every channel's weight in [0, 1] at time t (seconds), and the jaw angle (radians, within the
  // temporomandibular hinge's range) if `jaw` is not null. Returns false, writing nothing, when `channels`
  // does not have channel_count() entries. The viseme channels sum to 1. Allocates nothing.
  bool sample(double t, std::span<float> channels, float* jaw = nullptr) const;
  float jaw_angle(double t) const;

  std::span<const VisemeSpan> visemes() const { return spans_; }
  std::span<const BrowRaise> brow_raises() const { return brows_; }
  std::span<const Blink> blinks() const { return blinks_; }

  // Every channel at frames 0, 1/fps, ... for `frames` frames: frame f, channel c at [f * channel_count() +
  // c].
  std::vector<float> bake(double fps, int frames) const;

 private:
  struct Segment {  // one phoneme's target on the utterance clock
    double start, end;
    float alpha, theta_before, theta_after;
    std::uint8_t viseme;
  };
  struct ExpressionTrack {
    double onset, full, offset, end;
    float intensity;
    const std::vector<std::pair<int, float>>* drives;
  };

  void viseme_weights(double t, float* w) const;  // kVisemeCount weights summing to 1
  float jaw_from(const float* visemes) const;

  const FaceModel* model_ = nullptr;
  double duration_ = 0.0;
  float jaw_min_ = 0.0f, jaw_max_ = 0.0f;  // the hinge's range
  std::vector<Segment> segments_;          // by start
  std::vector<double> reach_;              // reach_[i]: max end of segments_[0..i], to find the window
  std::vector<VisemeSpan> spans_;
  std::vector<BrowRaise> brows_;    // by start
  std::vector<double> brow_reach_;  // brow_reach_[i]: max end of brows_[0..i]
  std::vector<Blink> blinks_;       // by start
  std::vector<ExpressionTrack> expressions_;
};

// The temporomandibular joint's local rotation for a jaw angle (clamped into its hinge range, `jaw`:
// Skeleton::require_hinge("temporomandibular")).
body::Quat jaw_rotation(const body::HingeLimit& jaw, float angle);

}  // namespace coverbal::face
