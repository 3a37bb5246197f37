#include "production/chunk_plan.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "speech/hold.h"
#include "speech/inventory.h"
#include "speech/split.h"
#include "speech/synthesizer.h"

namespace coverbal::production {

speech::PhraseRequest phrase_request(const ChunkSpec& chunk, const VoiceOptions& voice) {
  speech::PhraseRequest r;
  for (const spec::Token& t : chunk.tokens) {
    r.tokens.push_back(t.kind == spec::Token::Kind::kWord ? speech::Token::word(t.text)
                                                          : speech::Token::mark(t.text));
  }
  r.focus = chunk.focus_word;
  r.continues = chunk.continues;
  r.voice = voice.voice;
  r.rate = voice.rate;
  return r;
}

speech::Phrase concatenate(std::vector<speech::Phrase> phrases, int nucleus_phrase) {
  if (phrases.empty()) throw Error("concatenate: no phrases");
  nucleus_phrase = std::clamp(nucleus_phrase, 0, static_cast<int>(phrases.size()) - 1);
  speech::Phrase out = std::move(phrases.front());
  if (nucleus_phrase != 0) {
    out.nucleus = -1;
    for (auto& a : out.accents) a.nucleus = false;
  }
  for (std::size_t i = 1; i < phrases.size(); ++i) {
    speech::Phrase& p = phrases[i];
    if (p.sample_rate != out.sample_rate) throw Error("concatenate: phrases of different sample rates");
    const std::int64_t shift = static_cast<std::int64_t>(out.samples.size());
    const int words = static_cast<int>(out.words.size());
    const int phonemes = static_cast<int>(out.phonemes.size());
    const int syllables = static_cast<int>(out.syllables.size());
    out.samples.insert(out.samples.end(), p.samples.begin(), p.samples.end());
    for (auto w : p.words) {
      w.start += shift;
      w.end += shift;
      out.words.push_back(w);
    }
    for (auto ph : p.phonemes) {
      ph.start += shift;
      ph.end += shift;
      ph.closure += shift;
      if (ph.word >= 0) ph.word += words;
      out.phonemes.push_back(ph);
    }
    for (auto m : p.marks) {
      m.sample += shift;
      out.marks.push_back(m);
    }
    for (auto s : p.syllables) {
      s.start += shift;
      s.end += shift;
      s.word += words;
      s.nucleus_phoneme += phonemes;
      out.syllables.push_back(s);
    }
    // One nucleus per chunk.
    const bool nucleus_here = static_cast<int>(i) == nucleus_phrase;
    for (auto a : p.accents) {
      a.syllable += syllables;
      a.nucleus = a.nucleus && nucleus_here;
      out.accents.push_back(a);
    }
    if (nucleus_here) out.nucleus = p.nucleus >= 0 ? p.nucleus + shift : -1;
    out.last_event = p.last_event + shift;
    out.estimated_marks += p.estimated_marks;
  }
  return out;
}

int repetitions(const GesturePlan& plan, double span, const ProductionParams& params) {
  const double stroke = std::max(plan.stroke_duration, kMinStroke);
  bool repeatable = !plan.arms.empty();
  bool dynamic = false;
  for (const auto& a : plan.arms) {
    repeatable = repeatable && (!a.dynamic || a.repeatable);
    dynamic = dynamic || a.dynamic;
  }
  if (!dynamic || !repeatable || !(span > stroke)) return 1;
  return std::clamp(static_cast<int>(std::floor(span / stroke)), 1, params.max_repetitions);
}

GestureTiming synchronize(const GesturePlan& plan, const AffiliateSpan& span, const speech::Phrase& phrase,
                          const ProductionParams& params) {
  GestureTiming t;
  const auto& words = phrase.words;
  if (span.first_word < 0 || span.end_word > static_cast<int>(words.size()) ||
      span.first_word >= span.end_word) {
    throw Error("synchronize: the affiliate's words are not in the phrase");
  }
  t.affiliate_start = phrase.seconds(words[span.first_word].start);
  t.affiliate_end = phrase.seconds(words[span.end_word - 1].end);
  if (span.focus_word && phrase.nucleus >= 0) {
    t.nucleus = phrase.seconds(phrase.nucleus);
    t.stroke_onset = *t.nucleus;
  } else {
    t.stroke_onset = t.affiliate_start - params.stroke_offset;
  }
  t.repetitions = repetitions(plan, t.affiliate_end - t.stroke_onset, params);
  t.hold_start = t.stroke_onset + std::max(plan.stroke_duration, kMinStroke) * t.repetitions;
  t.stroke_end = std::max(t.hold_start, t.affiliate_end);
  return t;
}

ChunkPlan plan_chunk(const ChunkSpec& chunk, const Segmentation& seg,
                     const std::vector<const murml::ResolvedGesture*>& resolved, const VoiceOptions& voice,
                     const Model::Parts& model) {
  const ProductionParams& params = model.production;
  ChunkPlan out;
  out.spec = chunk;
  const speech::PhraseRequest request = phrase_request(chunk, voice);
  const int limit = speech::max_phrase_words();
  if (chunk.word_count() > limit) {
    std::vector<speech::Phrase> parts;
    const auto requests = speech::split_phrases(request, limit);
    int nucleus_phrase = static_cast<int>(requests.size()) - 1;
    for (std::size_t i = 0; i < requests.size(); ++i) {
      if (requests[i].focus) nucleus_phrase = static_cast<int>(i);
      parts.push_back(speech::synthesize(requests[i]));
    }
    out.phrase = concatenate(std::move(parts), nucleus_phrase);
  } else {
    out.phrase = speech::synthesize(request);
  }
  // A BML speech's marks held to their schedule.
  std::vector<speech::MarkTime> held;
  for (const spec::Token& t : chunk.tokens) {
    if (t.kind == spec::Token::Kind::kTimeTag && t.at) held.push_back({t.text, *t.at});
  }
  if (!held.empty()) speech::hold_marks(out.phrase, request.tokens, held);
  for (const int g : chunk.gestures) {
    if (g < 0 || g >= static_cast<int>(resolved.size()) || !resolved[g]) continue;
    PlannedGesture pg;
    pg.plan = plan_gesture(*resolved[g], g, params, model.body_vocabulary);
    if (pg.plan.arms.empty()) continue;
    pg.timing = synchronize(pg.plan, seg.affiliates[g], out.phrase, params);
    out.gestures.push_back(std::move(pg));
  }
  const face::PlacedPhrase placed{&out.phrase, 0.0};
  face::FacePlanOptions options;
  options.blink_seed = 0x9e3779b97f4a7c15ull ^ static_cast<std::uint64_t>(chunk.index);
  out.face = face::FacePlan::build(model.face, model.skeleton,
                                   std::span<const face::PlacedPhrase>(&placed, 1), {}, options);
  return out;
}

}  // namespace coverbal::production
