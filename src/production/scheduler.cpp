#include "production/scheduler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace coverbal::production {

PhraseOnset phrase_onset(const ChunkPlan& plan, double t, double earliest, double previous_speech_end,
                         const motor::Agent& agent, const ProductionParams& params) {
  PhraseOnset o;
  o.normal = std::max(earliest, previous_speech_end + params.pause);
  o.start = o.normal;
  for (const PlannedGesture& pg : plan.gestures) {
    for (const ArmStroke& a : pg.plan.arms) {
      const motor::ArmMcp& mcp = agent.arm(a.arm);
      const Vec3d x_s = a.start_from_current ? mcp.hand_state().position : a.start;
      o.start = std::max(o.start, t + mcp.preparation_estimate(x_s) - pg.timing.stroke_onset);
    }
  }
  return o;
}

void change_volume(SpeechClip& clip, const bml::ParameterChange& change, double origin) {
  if (clip.sample_rate <= 0) return;
  for (std::size_t k = 0; k < clip.samples.size(); ++k) {
    const double at = clip.start + static_cast<double>(k) / clip.sample_rate - origin;
    const std::optional<double> percent = change.value(at);
    if (!percent) continue;
    const double x = clip.samples[k] * std::max(0.0, *percent) / 100.0;
    clip.samples[k] = static_cast<std::int16_t>(std::clamp(std::lround(x), -32768L, 32767L));
  }
}

GestureTiming timed_synchrony(GesturePlan& plan, const spec::Timing& timing, const ProductionParams& params) {
  const double span = timing.end - timing.onset;
  if (plan.stroke_duration > span) scale_stroke(plan, std::max(0.5, span / plan.stroke_duration));
  GestureTiming t;
  t.affiliate_start = timing.onset;
  t.affiliate_end = timing.end;
  t.stroke_onset = timing.onset;
  t.repetitions = repetitions(plan, span, params);
  t.hold_start = timing.onset + std::max(plan.stroke_duration, kMinStroke) * t.repetitions;
  t.stroke_end = std::max(t.hold_start, timing.end);
  return t;
}

namespace {

// Its words are spoken, its strokes done, and what still moves retracts: every chunk executing or over and
// past its last word (the phrase's trailing silence may still play: the next one's speech waits for it,
// place()), every gesture past its hold.
bool subsiding(const UtteranceEntry& u, double t, Blackboard& board) {
  if (!u.started) return false;
  for (int k = 0; k < u.chunk_count; ++k) {
    const ChunkEntry* c = board.chunk(u.first_chunk + k);
    if (c == nullptr || c->dropped) continue;
    if (c->state < ChunkState::kInExec || c->plan == nullptr) return false;
    const auto& words = c->plan->phrase.words;
    if (!words.empty() && t < c->speech_start + c->plan->phrase.seconds(words.back().end)) return false;
  }
  for (const int id : u.gestures) {
    const GestureEntry* g = board.gesture(id);
    if (g != nullptr && !g->finished && t < g->hold_end) return false;
  }
  return true;
}

}  // namespace

bool Scheduler::previous_over(const UtteranceEntry& u, double t, Blackboard& board) const {
  // Every one before it (retired ones are over): an utterance that failed before it began is done at once,
  // while the one before it may still perform. A co-articulated one needs them subsiding only.
  if (u.held) return false;   // it waits for its activation
  if (u.merged) return true;  // it runs alongside them
  for (const UtteranceEntry& earlier : board.utterances()) {
    if (earlier.id >= u.id) break;
    if (earlier.held && !earlier.started) continue;  // none waits for a preplanned one
    if (!earlier.done && !(u.co_articulated && subsiding(earlier, t, board))) return false;
  }
  return true;
}

void Scheduler::run(double t, Blackboard& board, PerformanceLog& log) {
  bool blocked = false;  // a chunk waits: the ones after it wait too, but a merged utterance's first
  for (ChunkEntry& c : board.chunks()) {
    if (c.state != ChunkState::kPending) continue;
    const ChunkEntry* previous = board.chunk(c.id - 1);
    UtteranceEntry& u = *board.utterance(c.utterance);
    if (u.held) continue;  // it waits for its activation; none waits for it
    const bool first = previous == nullptr || previous->utterance != u.id;
    if (blocked && !(first && u.merged)) continue;
    // An utterance's first chunk: the utterances before it decide (previous_over).
    if (previous && !first && previous->state != ChunkState::kSubsiding &&
        previous->state != ChunkState::kDone) {
      blocked = true;
      continue;
    }
    if (!u.started) {
      if (!previous_over(u, t, board)) {
        blocked = true;
        continue;
      }
      start_utterance(u, t, board, log);
    }
    // A merged utterance speaks once the voice is free: its phrase is placed then (an interruption may
    // free it sooner than the phrase speaking now would end).
    if (u.merged && board.voice_free() > t + 1e-9) {
      blocked = true;
      continue;
    }
    place(c, t, board, log);
  }
}

void Scheduler::start_chunkless(double t, Blackboard& board, PerformanceLog& log) {
  for (UtteranceEntry& u : board.utterances()) {
    if (u.started || u.chunk_count > 0) continue;
    if (!previous_over(u, t, board)) continue;
    start_utterance(u, t, board, log);
  }
}

void Scheduler::start_utterance(UtteranceEntry& u, double t, Blackboard& board, PerformanceLog& log) {
  if (u.started) return;
  u.started = true;
  u.start = t;
  Event e;
  e.kind = Event::Kind::kUtteranceStart;
  e.time = t;
  e.utterance = u.id;
  log.push(std::move(e));
  std::vector<int> timed;
  for (GesturePlan& plan : u.timed_plans) {
    const spec::Gesture& g = u.data->spec.gestures[plan.gesture];
    const GestureTiming timing = timed_synchrony(plan, *g.timing, model_.production);
    timed.push_back(add_gesture(u, -1, plan, timing, t, board));
  }
  std::sort(timed.begin(), timed.end(),
            [&](int a, int b) { return board.gesture(a)->stroke_onset < board.gesture(b)->stroke_onset; });
  dispatch_.queue(timed, board.more_to_come(u.first_chunk - 1), t, board, log);
}

void Scheduler::place(ChunkEntry& c, double t, Blackboard& board, PerformanceLog& log) {
  board.set_state(c, ChunkState::kLurking, t, log);
  UtteranceEntry& u = *board.utterance(c.utterance);
  const ChunkPlan& plan = *c.plan;
  // One voice: not before every phrase placed (a merged utterance's too) has ended.
  const double previous_end = std::max(board.previous_speech_end(c), board.voice_free());
  // A BML block's speeches start where its schedule says, not a pause after the phrase before.
  const std::vector<double>& starts = u.data->speech_starts;
  const auto local = static_cast<std::size_t>(c.local);
  const bool scheduled = local < starts.size();
  const double earliest = scheduled     ? std::max(t, u.start + starts[local])
                          : c.local > 0 ? t
                                        : std::max(t, u.start + model_.production.lead_in);
  // A scheduled one begins where its block says, but not before the phrase before it (its block's, or a
  // co-articulated block's) has ended: one voice, and no pause between one utterance's chunks.
  const bool follows = c.local > 0 || u.co_articulated || u.merged;
  const double after = !scheduled                         ? previous_end
                       : follows && previous_end > -1e299 ? previous_end - model_.production.pause
                                                          : -1e300;
  const PhraseOnset onset = phrase_onset(plan, t, earliest, after, agent_, model_.production);
  const double start = onset.start;
  c.speech_start = start;
  c.speech_end = start + plan.speech_duration();
  c.record.speech_start = c.speech_start;
  c.record.speech_end = c.speech_end;
  c.record.pause_before = previous_end > -1e299 ? start - previous_end : 0.0;
  c.record.pause_stretch = start - onset.normal;
  if (plan.phrase.nucleus >= 0) c.record.nucleus = start + plan.phrase.seconds(plan.phrase.nucleus);
  auto clip = std::make_shared<SpeechClip>();
  clip->start = start;
  clip->sample_rate = plan.phrase.sample_rate;
  clip->samples = plan.phrase.samples;
  clip->utterance = c.utterance;
  clip->chunk = c.id;
  // Its volume as changed.
  for (const UtteranceEntry::VolumeChange& v : u.volumes) {
    if (v.chunk == c.local) change_volume(*clip, v.change, v.origin >= 0.0 ? v.origin : u.start);
  }
  c.clip = std::move(clip);
  if (log.recording()) add_phrase(c, log.record());
  for (const PlannedGesture& pg : plan.gestures) {
    c.gestures.push_back(add_gesture(u, c.id, pg.plan, pg.timing, start, board));
  }
  std::sort(c.gestures.begin(), c.gestures.end(),
            [&](int a, int b) { return board.gesture(a)->stroke_onset < board.gesture(b)->stroke_onset; });
  dispatch_.queue(c.gestures, board.more_to_come(c.id), t, board, log);
}

int Scheduler::add_gesture(UtteranceEntry& u, int chunk, const GesturePlan& plan, const GestureTiming& timing,
                           double origin, Blackboard& board) {
  GestureEntry& g = board.add_gesture();
  const spec::Gesture& spec_gesture = u.data->spec.gestures[plan.gesture];
  g.chunk = chunk;
  g.utterance = u.id;
  g.plan = &plan;
  g.record.id = plan.id;
  g.record.chunk = chunk;
  g.record.affiliate_start = origin + timing.affiliate_start;
  g.record.affiliate_end = origin + timing.affiliate_end;
  if (spec_gesture.affiliate) g.record.focus = spec_gesture.affiliate->focus;
  g.record.repetitions = timing.repetitions;
  g.stroke_onset = origin + timing.stroke_onset;
  g.hold_start = origin + timing.hold_start;
  g.hold_end = origin + timing.stroke_end;
  g.period = plan.stroke_duration;
  g.repetitions = timing.repetitions;
  // The wrist's segmentation points: the preparation's end, then the stroke's breakpoints.
  g.record.breakpoints.push_back(g.stroke_onset);
  for (int r = 0; r < timing.repetitions; ++r) {
    for (const double b : plan.breakpoints) g.record.breakpoints.push_back(g.stroke_onset + r * g.period + b);
  }
  for (const ArmStroke& a : plan.arms) {
    ++g.arms_active;
    g.record.arms.emplace_back(spec::to_string(a.arm));
  }
  // A gesture without arms (gaze or face only) has no movement for the arms to finish.
  g.finished = g.arms_active == 0;
  u.gestures.push_back(g.id);
  return g.id;
}

}  // namespace coverbal::production
