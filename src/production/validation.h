// One validation pipeline for `coverbal check` and the engine (Engine::submit): what passes here is what an
// engine can perform, and everything else is refused before anything is synthesized, with the line and column
// of its cause. The steps: the segmentation into chunks (affiliates inside one chunk, foci, timings), the
// resolver (every symbol placed on the model's body), every word speakable by the voices (the speech module's
// own rule), every time tag id a mark the synthesizer accepts, and the performance no longer than
// kMaxPerformance at the speech rate. Linear in the input's size.
#pragma once

#include <coverbal/spec.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "murml/resolved.h"
#include "production/model_parts.h"
#include "production/segmentation.h"

namespace coverbal::production {

// The longest performance an engine takes in one utterance (seconds of speech, estimated at the speech
// rate); `coverbal render` records at most this long too.
inline constexpr double kMaxPerformance = 3600.0;

struct ValidationOptions {
  int rate = 160;  // words per minute: the speech rate the duration is estimated at
  double max_duration = kMaxPerformance;
  // Per chunk, s after the utterance's start when its phrase may begin (a BML block's scheduled speeches,
  // each its own phrase); a chunk without one begins the model's lead_in after the start (the first) or a
  // pause after the phrase before it (continuing it).
  std::vector<double> speech_starts = {};
  // Per chunk, the rate its phrase is said at (words per minute; 0 or none: the engine's).
  std::vector<int> speech_rates = {};
  // s after the utterance's start before which it is not over (a BML block's last scheduled sync point);
  // none: it is over when its chunks and movements are.
  std::optional<double> lasts = std::nullopt;
};

// An utterance ready to perform: its spec, its chunks, and its gestures resolved on the model's body. Shared
// (immutably) by the engine's blackboards and its planner thread.
struct ValidUtterance {
  spec::Utterance spec;
  Segmentation segmentation;
  std::vector<murml::ResolvedGesture> resolved;
  std::vector<const murml::ResolvedGesture*> by_gesture;  // per spec gesture (null: it was not resolved)
  std::vector<double> speech_starts;                      // ValidationOptions::speech_starts
  std::vector<int> speech_rates;                          // ValidationOptions::speech_rates
  std::optional<double> lasts;                            // ValidationOptions::lasts
  // The warnings of production/orientation_check.h (also in the validation's diagnostics), by the gesture's
  // id: a BML realizer tells them as warningFeedback too.
  struct LimitedGesture {
    std::string id;
    std::string message;
  };
  std::vector<LimitedGesture> limited;
};

struct Validation {
  std::shared_ptr<const ValidUtterance> utterance;  // null when there are errors
  std::vector<spec::Diagnostic> diagnostics;        // every step's, in order
  bool ok() const { return utterance != nullptr; }
};

Validation validate(spec::Utterance utterance, const Model::Parts& model, const ValidationOptions& options);

}  // namespace coverbal::production
