#include "production/validation.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "murml/resolver.h"
#include "production/gesture_planner.h"
#include "production/orientation_check.h"
#include "speech/ssml.h"
#include "speech/text.h"

namespace coverbal::production {

namespace {

// Errors past this many are summed up in one note (hostile input stays linear and bounded).
constexpr int kMaxWordErrors = 100;

spec::SourceLocation at_character(spec::SourceLocation where, std::size_t character) {
  if (where.line > 0 && where.column > 0) where.column += static_cast<int>(character);
  return where;
}

std::string seconds(double s) { return std::to_string(static_cast<long long>(std::ceil(s))) + " s"; }

// Words the voices cannot speak and time tags the synthesizer cannot mark, at their line and column.
void check_tokens(const spec::Utterance& u, std::vector<spec::Diagnostic>& out) {
  int errors = 0;
  for (const spec::Token& t : u.tokens) {
    std::optional<spec::Diagnostic> d;
    if (t.kind == spec::Token::Kind::kWord) {
      if (const auto problem = speech::unspeakable_word(t.text)) {
        d = spec::Diagnostic{
            spec::Severity::kError, at_character(t.where, problem->character),
            (problem->utf8 ? "the word '" + t.text + "' " : std::string("a word ")) + problem->reason};
      }
    } else if (!speech::valid_mark_id(t.text)) {
      d = spec::Diagnostic{spec::Severity::kError, t.where,
                           "time tag id '" + t.text + "' is not an id of letters, digits and _ . : -"};
    }
    if (!d) continue;
    if (++errors > kMaxWordErrors) continue;
    out.push_back(std::move(*d));
  }
  if (errors > kMaxWordErrors) {
    out.push_back(
        {spec::Severity::kNote,
         {u.file, 0, 0},
         std::to_string(errors - kMaxWordErrors) + " more words or time tags cannot be spoken or marked"});
  }
}

// The utterance's speech estimated at the rate, pauses included, and its gestures timed in seconds: past the
// limit, an error at the first word that no longer fits (or the gesture's timing), before anything is
// synthesized.
void check_duration(const ValidUtterance& u, const Model::Parts& model, const ValidationOptions& options,
                    std::vector<spec::Diagnostic>& out) {
  for (const spec::Gesture& g : u.spec.gestures) {
    if (g.timing && g.timing->end > options.max_duration) {
      out.push_back({spec::Severity::kError, g.timing->where,
                     "the gesture '" + g.id + "' is timed to end at " + seconds(g.timing->end) +
                         ", past the limit of " + seconds(options.max_duration) + " per utterance"});
      return;
    }
  }
  const double per_word = 60.0 / std::max(options.rate, 1);
  double t = model.production.lead_in;
  for (std::size_t c = 0; c < u.segmentation.chunks.size(); ++c) {
    if (c > 0) t += model.production.pause;
    for (const spec::Token& token : u.segmentation.chunks[c].tokens) {
      if (token.kind != spec::Token::Kind::kWord) continue;
      t += per_word;
      if (t > options.max_duration) {
        int words = 0;
        for (const auto& chunk : u.segmentation.chunks) words += chunk.word_count();
        const double total = model.production.lead_in + words * per_word +
                             model.production.pause * static_cast<double>(u.segmentation.chunks.size() - 1);
        out.push_back({spec::Severity::kError, token.where,
                       "the utterance of " + std::to_string(words) + " words takes about " + seconds(total) +
                           " to speak at " + std::to_string(options.rate) +
                           " words per minute, more than the limit of " + seconds(options.max_duration) +
                           " per utterance; this word is past it (split the text into several utterances)"});
        return;
      }
    }
  }
}

}  // namespace

Validation validate(spec::Utterance utterance, const Model::Parts& model, const ValidationOptions& options) {
  Validation out;
  auto u = std::make_shared<ValidUtterance>();
  u->spec = std::move(utterance);
  u->speech_starts = options.speech_starts;
  u->speech_rates = options.speech_rates;
  u->lasts = options.lasts;
  check_tokens(u->spec, out.diagnostics);
  u->segmentation = segment(u->spec);
  // A chunk followed by a scheduled phrase ends its own (a BML speech): it falls at its end, not continuing.
  std::vector<ChunkSpec>& chunks = u->segmentation.chunks;
  for (std::size_t c = 0; c + 1 < chunks.size() && c + 1 < u->speech_starts.size(); ++c)
    chunks[c].continues = false;
  out.diagnostics.insert(out.diagnostics.end(), u->segmentation.diagnostics.begin(),
                         u->segmentation.diagnostics.end());
  murml::ResolveResult resolved = murml::resolve(u->spec, model.body_vocabulary);
  out.diagnostics.insert(out.diagnostics.end(), resolved.diagnostics.begin(), resolved.diagnostics.end());
  u->resolved = std::move(resolved.gestures);
  if (spec::has_errors(out.diagnostics)) return out;
  check_duration(*u, model, options, out.diagnostics);
  if (spec::has_errors(out.diagnostics)) return out;
  // Each spec gesture's resolved form: without errors the resolver gives one per gesture, in order.
  u->by_gesture.assign(u->spec.gestures.size(), nullptr);
  if (u->resolved.size() == u->spec.gestures.size()) {
    for (std::size_t k = 0; k < u->resolved.size(); ++k) u->by_gesture[k] = &u->resolved[k];
  }
  // What the arm cannot do is said before it is performed: orientations out of the joints' reach.
  for (std::size_t k = 0; k < u->resolved.size(); ++k) {
    const GesturePlan plan =
        plan_gesture(u->resolved[k], static_cast<int>(k), model.production, model.body_vocabulary);
    const std::size_t before = out.diagnostics.size();
    check_orientations(u->resolved[k], plan, model, out.diagnostics);
    for (std::size_t d = before; d < out.diagnostics.size(); ++d)
      u->limited.push_back({plan.id, out.diagnostics[d].message});
  }
  out.utterance = std::move(u);
  return out;
}

}  // namespace coverbal::production
