#include "production/blackboard.h"

#include <algorithm>
#include <utility>

#include "production/planner.h"

namespace coverbal::production {

namespace {

template <class Entries>
auto find(Entries& entries, int id) -> decltype(&entries.front()) {
  if (entries.empty()) return nullptr;
  const long long k = static_cast<long long>(id) - entries.front().id;
  return k >= 0 && k < static_cast<long long>(entries.size()) ? &entries[static_cast<std::size_t>(k)]
                                                              : nullptr;
}

// Events within a nanosecond of the frame count as reached in it (times are sums of doubles).
constexpr double kEpsilon = 1e-9;

// Announces the words (or marks) of a chunk's phrase that its speech has reached by time t, from `next` on.
template <class Item>
void announce_reached(const ChunkEntry& c, Event::Kind kind, const std::vector<Item>& items,
                      std::int64_t Item::*sample, std::string Item::*text, std::size_t& next, double t,
                      PerformanceLog& log) {
  for (; next < items.size(); ++next) {
    const double at = c.speech_start + c.plan->phrase.seconds(items[next].*sample);
    if (at > t + kEpsilon || at > c.speech_end + kEpsilon) return;  // (a phrase cut off says no more)
    Event e;
    e.kind = kind;
    e.time = at;
    e.utterance = c.utterance;
    e.chunk = c.id;
    e.text = items[next].*text;
    log.push(std::move(e));
  }
}

}  // namespace

UtteranceEntry* Blackboard::utterance(int id) { return find(utterances_, id); }
ChunkEntry* Blackboard::chunk(int id) { return find(chunks_, id); }
const ChunkEntry* Blackboard::chunk(int id) const { return find(chunks_, id); }
GestureEntry* Blackboard::gesture(int id) { return find(gestures_, id); }

UtteranceEntry& Blackboard::add(std::shared_ptr<const ValidUtterance> data, std::vector<GesturePlan> timed) {
  UtteranceEntry& u = utterances_.emplace_back();
  u.id = next_utterance_++;
  u.first_chunk = next_chunk_;
  u.chunk_count = static_cast<int>(data->segmentation.chunks.size());
  u.data = std::move(data);
  u.timed_plans = std::move(timed);
  for (int k = 0; k < u.chunk_count; ++k) {
    ChunkEntry& c = chunks_.emplace_back();
    c.id = next_chunk_++;
    c.utterance = u.id;
    c.local = k;
    c.record.index = c.id;
    c.record.utterance = u.id;
  }
  return u;
}

GestureEntry& Blackboard::add_gesture() {
  GestureEntry& g = gestures_.emplace_back();
  g.id = next_gesture_++;
  return g;
}

double Blackboard::previous_speech_end(const ChunkEntry& c) const {
  for (int k = c.id - 1; k >= 0; --k) {
    const ChunkEntry* p = chunk(k);
    if (p == nullptr) break;  // retired: remembered below
    // (A dropped chunk's plan may still be in the planner's hands: it is not looked at.)
    if (!p->dropped && p->state >= ChunkState::kLurking && p->plan) return p->speech_end;
  }
  return retired_speech_end_;
}

double Blackboard::voice_free() const {
  double end = retired_speech_end_;
  for (const ChunkEntry& c : chunks_) {
    if (!c.dropped && c.state >= ChunkState::kLurking && c.plan) end = std::max(end, c.speech_end);
  }
  return end;
}

void Blackboard::set_state(ChunkEntry& c, ChunkState s, double t, PerformanceLog& log) {
  if (c.state == s && !c.record.states.empty()) return;  // (the first state, InPrep, is recorded too)
  c.state = s;
  c.record.states.push_back({s, t});
  Event e;
  e.kind = Event::Kind::kChunkState;
  e.time = t;
  e.utterance = c.utterance;
  e.chunk = c.id;
  e.state = s;
  log.push(std::move(e));
}

void Blackboard::progress(double t, PerformanceLog& log) {
  // The speech of chunks placed on the clock begins; its words and marks are reached.
  for (ChunkEntry& c : chunks_) {
    if (c.dropped || c.plan == nullptr || c.state < ChunkState::kLurking) continue;
    if (!c.speech_announced) {
      if (t + kEpsilon < c.speech_start) continue;
      c.speech_announced = true;
      Event e;
      e.kind = Event::Kind::kSpeechStart;
      e.time = c.speech_start;
      e.utterance = c.utterance;
      e.chunk = c.id;
      e.speech = c.clip;
      log.push(std::move(e));
      if (c.state == ChunkState::kLurking) set_state(c, ChunkState::kInExec, c.speech_start, log);
    }
    announce_reached(c, Event::Kind::kWord, c.plan->phrase.words, &speech::Word::start, &speech::Word::text,
                     c.next_word, t, log);
    announce_reached(c, Event::Kind::kMark, c.plan->phrase.marks, &speech::Mark::sample, &speech::Mark::id,
                     c.next_mark, t, log);
  }
  // InExec -> Subsiding -> Done: once the phrase, the face and the strokes are completed, the chunk is
  // Subsiding while a gesture still retracts, else Done.
  for (ChunkEntry& c : chunks_) {
    if (c.state != ChunkState::kInExec && c.state != ChunkState::kSubsiding) continue;
    bool strokes_done = t + kEpsilon >= c.speech_end;
    bool moving = false;
    double latest_hold_end = -1e300;
    for (const int id : c.gestures) {
      const GestureEntry& g = *gesture(id);
      strokes_done = strokes_done && t + kEpsilon >= g.hold_end;
      moving = moving || !g.finished;
      latest_hold_end = std::max(latest_hold_end, g.hold_end);
    }
    if (!strokes_done) continue;
    if (c.state == ChunkState::kInExec) {
      const double at = std::max(c.speech_end, latest_hold_end);
      set_state(c, moving ? ChunkState::kSubsiding : ChunkState::kDone, std::min(at, t), log);
    } else if (!moving) {
      set_state(c, ChunkState::kDone, t, log);
    }
  }
  // Utterances done.
  for (UtteranceEntry& u : utterances_) {
    if (u.done || !u.started) continue;
    if (u.data->lasts && !u.interrupted && t + kEpsilon < u.start + *u.data->lasts) continue;
    bool all = true;
    for (int k = 0; k < u.chunk_count && all; ++k) all = chunk(u.first_chunk + k)->state == ChunkState::kDone;
    for (const int id : u.gestures) all = all && gesture(id)->finished;
    if (!all) continue;
    u.done = true;
    Event e;
    e.kind = Event::Kind::kUtteranceDone;
    e.time = t;
    e.utterance = u.id;
    log.push(std::move(e));
  }
}

void Blackboard::stop_speech(int utterance, const std::function<bool(int)>& phrase, double t,
                             PerformanceLog& log) {
  for (ChunkEntry& c : chunks_) {
    if (c.utterance != utterance || c.dropped || c.state == ChunkState::kDone || !phrase(c.local)) continue;
    if (c.state < ChunkState::kLurking || !c.speech_announced) {
      // Not begun (its plan, if the planner still has it, is not used).
      c.dropped = true;
      c.planning = true;
      set_state(c, ChunkState::kDone, t, log);
      continue;
    }
    if (t >= c.speech_end) continue;
    c.speech_end = std::max(t, c.speech_start);
    c.record.speech_end = c.speech_end;
    Event e;
    e.kind = Event::Kind::kSpeechStop;
    e.time = c.speech_end;
    e.utterance = c.utterance;
    e.chunk = c.id;
    log.push(std::move(e));
  }
}

void Blackboard::retire(double t, double face_tail, PerformanceLog& log) {
  while (!utterances_.empty() && utterances_.front().done) {
    const UtteranceEntry& u = utterances_.front();
    double speech_end = -1e300;
    bool over = true;
    for (int k = 0; k < u.chunk_count; ++k) {
      const ChunkEntry& c = *chunk(u.first_chunk + k);
      over = over && c.state == ChunkState::kDone;
      if (!c.dropped && c.plan && c.state >= ChunkState::kLurking)
        speech_end = std::max(speech_end, c.speech_end);
    }
    // Its face relaxes after the last phrase (the face plan's carry-over and brow decay).
    if (!over || t < speech_end + face_tail) return;
    retired_speech_end_ = std::max(retired_speech_end_, speech_end);
    while (!chunks_.empty() && chunks_.front().utterance == u.id) {
      if (log.recording()) log.record().chunks.push_back(std::move(chunks_.front().record));
      chunks_.pop_front();
    }
    while (!gestures_.empty() && gestures_.front().utterance == u.id) {
      if (log.recording()) log.record().gestures.push_back(std::move(gestures_.front().record));
      gestures_.pop_front();
    }
    utterances_.pop_front();
  }
}

void add_phrase(const ChunkEntry& c, Timeline& out) {
  const ChunkPlan& plan = *c.plan;
  const speech::Phrase& p = plan.phrase;
  const double start = c.speech_start;
  for (const auto& w : p.words)
    out.words.push_back({w.text, start + p.seconds(w.start), start + p.seconds(w.end), c.id});
  for (const auto& m : p.marks) out.marks.push_back({m.id, start + p.seconds(m.sample)});
  for (const auto& v : plan.face.visemes()) {
    out.visemes.push_back({std::string(face::viseme_name(v.viseme)), start + v.start, start + v.end});
  }
  for (const auto& a : p.accents) {
    const auto& s = p.syllables[a.syllable];
    out.accents.push_back({start + p.seconds(s.start), start + p.seconds(s.end), a.nucleus, c.id});
  }
}

void join_phases(GestureEntry& g) {
  g.record.phases.clear();
  for (const GesturePhase type :
       {GesturePhase::kPreparation, GesturePhase::kStroke, GesturePhase::kHold, GesturePhase::kRetraction}) {
    bool any = false;
    TimelinePhase joined{type, 0.0, 0.0};
    for (const auto& arm : g.arm_phases) {
      for (const TimelinePhase& p : arm) {
        if (p.type != type) continue;
        joined.start = any ? std::min(joined.start, p.start) : p.start;
        joined.end = any ? std::max(joined.end, p.end) : p.end;
        any = true;
      }
    }
    if (!any) continue;
    // One arm may finish a phase before the other: the gesture's next phase begins when both have.
    if (!g.record.phases.empty()) {
      joined.start = std::max(joined.start, g.record.phases.back().end);
      joined.end = std::max(joined.end, joined.start);
    }
    g.record.phases.push_back(joined);
  }
}

}  // namespace coverbal::production
