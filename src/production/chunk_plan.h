// A chunk's blackboard contents after the InPrep stage: its intonation phrase synthesized (audio, word,
// phoneme, syllable and accent times), its gestures planned, the face's speech animation prepared, and the
// intra-chunk synchrony between them computed on the phrase's own clock (seconds from its first sample).
// The scheduler places that clock on the utterance's when the chunk may be uttered.
#pragma once

#include <coverbal/spec.h>

#include <optional>
#include <string>
#include <vector>

#include "face/face_plan.h"
#include "murml/resolved.h"
#include "production/gesture_planner.h"
#include "production/model_parts.h"
#include "production/params.h"
#include "production/segmentation.h"
#include "speech/phrase.h"

namespace coverbal::production {

// Intra-chunk synchrony of one gesture, in seconds on the phrase's clock.
struct GestureTiming {
  double affiliate_start = 0.0;   // the first affiliated word's audible onset
  double affiliate_end = 0.0;     // the last affiliated word's end
  std::optional<double> nucleus;  // when the affiliate has a narrow focus: the nucleus
  double stroke_onset = 0.0;      // stroke_offset before the affiliate, or at the nucleus
  double stroke_end = 0.0;        // the stroke (with its repetitions) and post-stroke hold span the affiliate
  int repetitions = 1;            // of a repeatable dynamic stroke, filling the affiliate
  double hold_start = 0.0;        // where the post-stroke hold begins (== stroke_end: no hold)
};

struct PlannedGesture {
  GesturePlan plan;
  GestureTiming timing;
};

struct ChunkPlan {
  ChunkSpec spec;
  speech::Phrase phrase;
  std::vector<PlannedGesture> gestures;
  face::FacePlan face;  // the speech animation on the phrase's clock
  double speech_duration() const { return phrase.duration(); }
};

struct VoiceOptions {
  std::string voice = "en";
  int rate = speech::kDefaultRate;
};

// The phrase request of a chunk: its words and marks, its focus, whether it continues.
speech::PhraseRequest phrase_request(const ChunkSpec& chunk, const VoiceOptions& voice);

// Several phrases of one chunk (a chunk longer than the TTS takes at once) as one, back to back; the
// chunk's nucleus is the one of phrase `nucleus_phrase` (the one holding the focus, or the last).
speech::Phrase concatenate(std::vector<speech::Phrase> phrases, int nucleus_phrase);

// A stroke is taken to last at least this long when times are laid out by its duration (a static gesture's
// stroke is a moment).
inline constexpr double kMinStroke = 1e-3;

// How many times a gesture's stroke is performed to span `span` seconds from its onset: a repeatable dynamic
// stroke (each arm's movement ends where it began) as many whole times as fit, at most
// params.max_repetitions; any other stroke once (a post-stroke hold spans the rest). The one rule for
// gestures bound to words and gestures timed in seconds.
int repetitions(const GesturePlan& plan, double span, const ProductionParams& params);

// The intra-chunk synchrony of a gesture planned for a chunk's phrase: the paper's rule (stroke onset
// stroke_offset before the affiliate, or at the nucleus under narrow focus; the stroke spans the affiliate,
// by repetitions of a repeatable dynamic stroke or a post-stroke hold).
GestureTiming synchronize(const GesturePlan& plan, const AffiliateSpan& span, const speech::Phrase& phrase,
                          const ProductionParams& params);

// InPrep for one chunk: synthesize, plan its gestures (given resolved, by utterance index), synchronize, and
// prepare the face. Throws coverbal::Error (speech::VoiceUnavailable for a missing voice).
ChunkPlan plan_chunk(const ChunkSpec& chunk, const Segmentation& segmentation,
                     const std::vector<const murml::ResolvedGesture*>& resolved, const VoiceOptions& voice,
                     const Model::Parts& model);

}  // namespace coverbal::production
