// The engine: utterances in, chunks on blackboards through their states, the scheduler, the motor
// programs, the face, and the record of it all (include/coverbal/engine.h).
#include <coverbal/engine.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "body/pose.h"
#include "common/error.h"
#include "face/face_plan.h"
#include "motor/agent.h"
#include "murml/reader.h"
#include "murml/resolver.h"
#include "production/chunk_plan.h"
#include "production/model_parts.h"
#include "production/params.h"
#include "production/segmentation.h"

namespace coverbal {

using production::ChunkPlan;
using production::Vec3d;

namespace {

const char* arm_name(spec::Arm a) { return a == spec::Arm::kRight ? "right_arm" : "left_arm"; }
spec::Arm side_of(spec::Arm a) { return a == spec::Arm::kRight ? spec::Arm::kRight : spec::Arm::kLeft; }

}  // namespace

struct Engine::Impl {
  struct Utterance {
    int id = 0;
    spec::Utterance spec;
    production::Segmentation segmentation;
    murml::ResolveResult resolved;
    std::vector<const murml::ResolvedGesture*> by_gesture;  // per utterance gesture (null: not resolved)
    std::vector<production::GesturePlan> timed_plans;       // its gestures timed in seconds
    int first_chunk = 0;                                    // global index
    int chunk_count = 0;
    bool started = false;
    bool done = false;
    double start = 0.0;
    std::vector<int> gestures;  // global gesture indices
  };

  struct Chunk {
    int global = 0;
    int utterance = 0;  // index into utterances
    int local = 0;
    ChunkState state = ChunkState::kInPrep;
    bool planning = false;  // handed to the planner (main thread)
    bool dropped = false;   // its utterance failed: never performed (main thread)
    // Written by the planner thread under the mutex; read by the main thread once `planned` was seen.
    bool planned = false;  // the planner finished (plan or error)
    std::unique_ptr<ChunkPlan> plan;
    std::string error;
    double speech_start = 0.0, speech_end = 0.0;
    std::vector<int> gestures;  // global gesture indices
    TimelineChunk record;
    int speech_clip = -1;
    bool speech_announced = false;
  };

  struct Gesture {
    TimelineGesture record;
    int chunk = -1;  // global chunk, -1: timed
    int utterance = 0;
    const production::GesturePlan* plan = nullptr;
    int arms_active = 0;  // arms still moving for it
    bool arm_done[2] = {false, false};
    motor::Retraction retraction[2] = {motor::Retraction::kRest, motor::Retraction::kRest};
    std::vector<TimelinePhase> arm_phases[2];  // each arm's phases; the record joins them per type
    double stroke_onset = 0.0, hold_start = 0.0, hold_end = 0.0, period = 0.0;
    int repetitions = 1;
    bool finished = false;
  };

  Impl(std::shared_ptr<const Model> m, const EngineOptions& o)
      : model_ptr(std::move(m)),
        model(model_ptr->parts()),
        options(o),
        skeleton(model.skeleton),
        params(model.production),
        face_model(model.face),
        agent(skeleton, model.motor, model.trajectory, model.arm),
        rotations(skeleton.size()),
        face_weights(face_model.channel_count(), 0.0f),
        scratch(face_model.channel_count(), 0.0f) {
    for (int j = 0; j < skeleton.size(); ++j) joint_names.push_back(skeleton.name(j));
    face_names = face_model.channels();
    jaw = skeleton.require("temporomandibular");
    face::FacePlanOptions idle;
    idle.blink_seed = 0x5eedu;
    idle.duration = 3600.0 + 1.0;
    blinks = face::FacePlan::build(face_model, skeleton, {}, {}, idle);
    agent.update(0.0);
    drain_motor_events();
    write_outputs();
    wall_start = std::chrono::steady_clock::now();
    worker = std::thread([this] { plan_loop(); });
  }

  ~Impl() {
    {
      std::lock_guard<std::mutex> lock(m);
      stop = true;
    }
    cv.notify_all();
    if (worker.joinable()) worker.join();
  }

  // ---------------------------------------------------------------- planning (its own thread)

  void plan_loop() {
    for (;;) {
      Chunk* c = nullptr;
      const Utterance* u = nullptr;
      {
        std::unique_lock<std::mutex> lock(m);
        cv.wait(lock, [&] { return stop || !jobs.empty(); });
        if (stop) return;
        c = jobs.front();
        jobs.pop_front();
        u = utterances[c->utterance].get();
      }
      std::unique_ptr<ChunkPlan> plan;
      std::string error;
      try {
        production::VoiceOptions voice{options.voice, options.rate};
        plan = std::make_unique<ChunkPlan>(production::plan_chunk(
            u->segmentation.chunks[c->local], u->segmentation, u->by_gesture, voice, model));
      } catch (const std::exception& e) {
        error = e.what();
      }
      {
        std::lock_guard<std::mutex> lock(m);
        c->plan = std::move(plan);
        c->error = std::move(error);
        c->planned = true;
      }
      done_cv.notify_all();
    }
  }

  // InPrep: the speech, gesture and face planners contribute to the chunk's blackboard.
  void start_planning(Chunk& c) {
    if (c.planning) return;
    c.planning = true;
    c.record.states.push_back({ChunkState::kInPrep, now});
    push_state_event(c, ChunkState::kInPrep, now);
    {
      std::lock_guard<std::mutex> lock(m);
      jobs.push_back(&c);
    }
    cv.notify_all();
    if (options.clock == Clock::kSimulated) awaited.push_back(&c);
  }

  bool is_planned(Chunk& c) {
    std::lock_guard<std::mutex> lock(m);
    return c.planned;
  }

  void wait_planned(Chunk& c) {
    std::unique_lock<std::mutex> lock(m);
    done_cv.wait(lock, [&] { return c.planned; });
  }

  // ---------------------------------------------------------------- submitting

  SubmitResult submit(spec::Utterance spec) {
    SubmitResult r;
    auto u = std::make_unique<Utterance>();
    u->id = static_cast<int>(utterances.size());
    u->spec = std::move(spec);
    u->segmentation = production::segment(u->spec);
    r.diagnostics = u->segmentation.diagnostics;
    u->resolved = murml::resolve(u->spec, model.body_vocabulary);
    r.diagnostics.insert(r.diagnostics.end(), u->resolved.diagnostics.begin(), u->resolved.diagnostics.end());
    if (spec::has_errors(r.diagnostics)) return r;
    u->by_gesture.assign(u->spec.gestures.size(), nullptr);
    for (const auto& g : u->resolved.gestures) {
      for (std::size_t k = 0; k < u->spec.gestures.size(); ++k) {
        if (u->spec.gestures[k].id == g.id && !u->by_gesture[k]) {
          u->by_gesture[k] = &g;
          break;
        }
      }
    }
    for (int g : u->segmentation.timed_gestures) {
      if (!u->by_gesture[g]) continue;
      u->timed_plans.push_back(production::plan_gesture(*u->by_gesture[g], g, params, model.body_vocabulary));
    }
    u->first_chunk = static_cast<int>(chunks.size());
    u->chunk_count = static_cast<int>(u->segmentation.chunks.size());
    {
      std::lock_guard<std::mutex> lock(m);
      for (int k = 0; k < u->chunk_count; ++k) {
        auto c = std::make_unique<Chunk>();
        c->global = u->first_chunk + k;
        c->utterance = u->id;
        c->local = k;
        c->record.index = c->global;
        c->record.utterance = u->id;
        chunks.push_back(std::move(c));
      }
      utterances.push_back(std::move(u));
    }
    r.utterance = utterances.back()->id;
    maybe_start_planning();
    return r;
  }

  // Planning runs one chunk ahead: a chunk is planned once its predecessor executes (or is done).
  void maybe_start_planning() {
    for (auto& c : chunks) {
      if (c->planning) continue;
      const int k = c->global;
      const bool first = k == 0 || chunks[k - 1]->state >= ChunkState::kInExec || chunks[k - 1]->dropped;
      if (first) start_planning(*c);
      break;
    }
  }

  // ---------------------------------------------------------------- events and states

  void push_state_event(const Chunk& c, ChunkState s, double t) {
    Event e;
    e.kind = Event::Kind::kChunkState;
    e.time = t;
    e.utterance = c.utterance;
    e.chunk = c.global;
    e.state = s;
    events.push_back(e);
  }

  void set_state(Chunk& c, ChunkState s, double t) {
    if (c.state == s) return;
    c.state = s;
    c.record.states.push_back({s, t});
    push_state_event(c, s, t);
  }

  // ---------------------------------------------------------------- the frame

  void step(double t) {
    now = t;
    // Simulated clock: a chunk handed to the planner during the last frame is ready by this one, so runs
    // are deterministic whatever the machine's speed.
    for (Chunk* c : awaited) wait_planned(*c);
    awaited.clear();
    for (auto& c : chunks) {
      if (c->state == ChunkState::kInPrep && c->planning && is_planned(*c)) {
        if (c->plan) {
          set_state(*c, ChunkState::kPending, t);
        } else {
          fail_utterance(*c, t);
        }
      }
    }
    schedule(t);
    // The face first (it moves the jaw), then the motor layer's frame: every MCP in the paper's order and
    // the forward kinematics of the body.
    update_face(t);
    agent.update(t);
    drain_motor_events();
    progress(t);
    maybe_start_planning();
    write_outputs();
  }

  void fail_utterance(Chunk& c, double t) {
    Event e;
    e.kind = Event::Kind::kError;
    e.time = t;
    e.utterance = c.utterance;
    e.chunk = c.global;
    e.text = c.error;
    events.push_back(e);
    Utterance& u = *utterances[c.utterance];
    // The utterance's chunks not yet uttered are dropped (one still with the planner finishes there, its
    // result unused); those already lurking or executing play to their end.
    for (int k = 0; k < u.chunk_count; ++k) {
      Chunk& other = *chunks[u.first_chunk + k];
      if (other.state < ChunkState::kLurking) {
        other.dropped = true;
        other.planning = true;
        set_state(other, ChunkState::kDone, t);
      }
    }
    // Nothing of it performed yet: it is over. Otherwise it is over when what plays has ended (progress()),
    // and only then may the next utterance begin.
    if (!u.started) u.done = true;
  }

  // The end of the speech last uttered before chunk `c` (skipping dropped chunks), or -1e300.
  double previous_speech_end(const Chunk& c) const {
    for (int k = c.global - 1; k >= 0; --k) {
      const Chunk& p = *chunks[k];
      // (A dropped chunk's plan may still be written by the planner: it is not looked at.)
      if (!p.dropped && p.state >= ChunkState::kLurking && p.plan) return p.speech_end;
    }
    return -1e300;
  }

  // The chunk before `c` in performance order, or null.
  Chunk* predecessor(const Chunk& c) { return c.global > 0 ? chunks[c.global - 1].get() : nullptr; }

  void start_utterance(Utterance& u, double t) {
    if (u.started) return;
    u.started = true;
    u.start = t;
    std::vector<int> timed;
    // Gestures timed in seconds: on the utterance's clock; a stroke longer than its time is played faster to
    // fit (down to half its natural duration; beyond that it overruns its end).
    for (auto& plan : u.timed_plans) {
      const spec::Timing& timing = *u.spec.gestures[plan.gesture].timing;
      if (plan.stroke_duration > timing.end - timing.onset) {
        production::scale_stroke(plan, std::max(0.5, (timing.end - timing.onset) / plan.stroke_duration));
      }
      production::GestureTiming gt;
      gt.affiliate_start = timing.onset;
      gt.affiliate_end = timing.end;
      gt.stroke_onset = timing.onset;
      bool repeatable = true, dynamic = false;
      for (const auto& a : plan.arms) {
        repeatable = repeatable && (!a.dynamic || a.repeatable);
        dynamic = dynamic || a.dynamic;
      }
      const double stroke = std::max(plan.stroke_duration, 1e-3);
      gt.repetitions =
          (dynamic && repeatable && timing.end - timing.onset > stroke)
              ? std::clamp(static_cast<int>((timing.end - timing.onset) / stroke), 1, params.max_repetitions)
              : 1;
      gt.hold_start = timing.onset + stroke * gt.repetitions;
      gt.stroke_end = std::max(gt.hold_start, timing.end);
      timed.push_back(add_gesture(u, -1, plan, gt, t, u.spec.gestures[plan.gesture]));
    }
    std::sort(timed.begin(), timed.end(),
              [&](int a, int b) { return gestures[a].stroke_onset < gestures[b].stroke_onset; });
    queue(timed, more_to_come(u.first_chunk - 1));
  }

  // Registers a gesture with its times (GestureTiming on a clock starting at `origin`); queue() hands it to
  // the motor layer.
  int add_gesture(Utterance& u, int chunk, const production::GesturePlan& plan,
                  const production::GestureTiming& gt, double origin, const spec::Gesture& spec_gesture) {
    Gesture g;
    g.chunk = chunk;
    g.utterance = u.id;
    g.plan = &plan;
    g.record.id = plan.id;
    g.record.chunk = chunk;
    g.record.affiliate_start = origin + gt.affiliate_start;
    g.record.affiliate_end = origin + gt.affiliate_end;
    if (spec_gesture.affiliate) g.record.focus = spec_gesture.affiliate->focus;
    g.record.repetitions = gt.repetitions;
    g.stroke_onset = origin + gt.stroke_onset;
    g.hold_start = origin + gt.hold_start;
    g.hold_end = origin + gt.stroke_end;
    g.period = plan.stroke_duration;
    g.repetitions = gt.repetitions;
    // The wrist's segmentation points: the preparation's end, then the stroke's breakpoints.
    g.record.breakpoints.push_back(g.stroke_onset);
    for (int r = 0; r < gt.repetitions; ++r) {
      for (double b : plan.breakpoints) g.record.breakpoints.push_back(g.stroke_onset + r * g.period + b);
    }
    for (const auto& a : plan.arms) {
      ++g.arms_active;
      g.record.arms.push_back(arm_name(a.arm));
    }
    // A gesture without arms (gaze or face only) has no movement for the arms to finish.
    g.finished = g.arms_active == 0;
    const int index = static_cast<int>(gestures.size());
    u.gestures.push_back(index);
    gestures.push_back(std::move(g));
    return index;
  }

  // Hands registered gestures (in stroke order) to the MCPs. How each arm's movement ends is decided here:
  // straight on when the arm's next gesture must begin preparing within the direct threshold of this one's
  // hold (co-articulation: the hand holds until that preparation takes over), else a retraction to the
  // interim rest when more is to come, else to the rest position. A next chunk's preparation may still cut
  // a retraction off (it blends into it).
  void queue(const std::vector<int>& batch, bool more_to_come) {
    for (std::size_t k = 0; k < batch.size(); ++k) {
      Gesture& g = gestures[batch[k]];
      for (const auto& a : g.plan->arms) {
        int next = -1;
        for (std::size_t n = k + 1; n < batch.size() && next < 0; ++n) {
          if (gestures[batch[n]].plan->uses(a.arm)) next = batch[n];
        }
        queue_arm(batch[k], a, next, more_to_come);
      }
      queue_head(g);
    }
  }

  void queue_arm(int index, const production::ArmStroke& a, int next, bool more_to_come) {
    Gesture& g = gestures[index];
    const int side = a.arm == spec::Arm::kRight ? 0 : 1;
    motor::ArmMcp& mcp = agent.arm(side_of(a.arm));
    const motor::TrajectoryParams& tp = model.trajectory;
    // Absolute times, repetitions laid out; a movement relative to the hand starts where the hand is now.
    const Vec3d x_s = a.start_from_current ? mcp.hand_state().position : a.start;
    strokes.clear();
    orientation.clear();
    shapes.clear();
    for (int r = 0; r < g.repetitions; ++r) {
      const double base = g.stroke_onset + r * g.period;
      for (const motor::GuidingStroke& st : a.strokes) {
        if (static_cast<int>(strokes.size()) >= motor::ArmMcp::kMaxStrokes) break;
        motor::GuidingStroke abs = st;
        abs.end_time = base + st.end_time;
        if (a.start_from_current) abs.end_position = x_s + st.end_position;
        strokes.push_back(abs);
      }
      for (const auto& key : a.orientation) {
        const double t = base + key.time;
        if (orientation.size() < motor::kMaxKeys &&
            (orientation.empty() || t > orientation.back().time + 1e-6)) {
          orientation.push_back({t, key.hand});
        }
      }
      for (const auto& key : a.hand_shape) {
        const double t = base + key.time;
        if (shapes.size() < motor::kMaxKeys && (shapes.empty() || t > shapes.back().time + 1e-6)) {
          motor::HandShapeKey hk;
          hk.time = t;
          for (int j = 0; j < motor::kHandJoints; ++j) hk.shape[j] = key.posture.joints[j].rotation;
          shapes.push_back(hk);
        }
      }
    }
    motor::Retraction retraction = more_to_come ? motor::Retraction::kInterimRest : motor::Retraction::kRest;
    if (next >= 0) {
      const Gesture& n = gestures[next];
      const production::ArmStroke* na = n.plan->arm(a.arm);
      const Vec3d end = strokes.empty() ? x_s : strokes.back().end_position;
      const Vec3d next_start = na->start_from_current ? end : na->start;
      const double prepare_from = n.stroke_onset - motor::preparation_duration(tp, end, next_start);
      retraction = prepare_from - g.hold_end <= params.direct_threshold ? motor::Retraction::kNone
                                                                        : motor::Retraction::kInterimRest;
    }
    g.retraction[side] = retraction;
    motor::ArmGesture ag;
    ag.id = index;
    ag.start_position = x_s;
    ag.start_time = g.stroke_onset;
    ag.strokes = strokes;
    ag.stroke_end = g.hold_start;
    ag.hold_until = g.hold_end;
    ag.retraction = retraction;
    ag.orientation = orientation;
    ag.hand_shape = shapes;
    try {
      mcp.add(ag);
    } catch (const Error& e) {
      warn(g, std::string("gesture '") + g.record.id + "' on the " + arm_name(a.arm) +
                  " is left out: " + e.what());
      arm_finished(g, side, Transition::kRest);
    }
  }

  // The gaze keys of a gesture as a head gesture: from shortly before the stroke, back to the listener
  // after the hold.
  void queue_head(const Gesture& g) {
    const auto& plan = *g.plan;
    if (plan.gaze.empty()) return;
    head_keys.clear();
    const body::Vec3 eyes = 0.5f * (skeleton.rest_positions()[skeleton.require("l_eyeball_joint")] +
                                    skeleton.rest_positions()[skeleton.require("r_eyeball_joint")]);
    for (const auto& k : plan.gaze) {
      motor::HeadKey hk;
      hk.time = g.stroke_onset + k.time;
      hk.gaze = plan.gaze_point_to ? body::Vec3(k.direction - eyes) : k.direction;
      if (head_keys.empty() || hk.time > head_keys.back().time + 1e-6) head_keys.push_back(hk);
    }
    motor::HeadKey back;
    back.time = std::max(g.hold_end, head_keys.back().time) + 0.5;
    head_keys.push_back(back);
    motor::HeadGesture hg;
    hg.id = static_cast<int>(&g - gestures.data());
    hg.start_time = std::max(now, head_keys.front().time - 0.4);
    hg.keys = head_keys;
    try {
      agent.head().add(hg);
    } catch (const Error& e) {
      warn(g, std::string("gesture '") + g.record.id + "': its gaze is left out: " + e.what());
    }
  }

  void warn(const Gesture& g, std::string text) {
    Event w;
    w.kind = Event::Kind::kWarning;
    w.time = now;
    w.utterance = g.utterance;
    w.chunk = g.chunk;
    w.gesture = g.record.id;
    w.text = std::move(text);
    events.push_back(w);
  }

  void arm_finished(Gesture& g, int side, Transition transition) {
    g.record.transition = transition;
    if (!g.arm_done[side]) {
      g.arm_done[side] = true;
      if (--g.arms_active <= 0) g.finished = true;
    }
  }

  // The scheduler: a Pending chunk may be uttered once its predecessor is Subsiding (or done): it lurks,
  // the intra-chunk synchrony is placed on the clock and reconciled with the onsets of its intonation and
  // gesture phrases — the silent pause stretched as much as the gestures' preparations need.
  void schedule(double t) {
    for (auto& cp : chunks) {
      Chunk& c = *cp;
      if (c.state != ChunkState::kPending) continue;
      Chunk* prev = predecessor(c);
      if (prev && prev->state != ChunkState::kSubsiding && prev->state != ChunkState::kDone) break;
      Utterance& u = *utterances[c.utterance];
      if (!u.started) {
        // An utterance starts when the one before it is over.
        if (u.id > 0 && !utterances[u.id - 1]->done) break;
        start_utterance(u, t);
      }
      set_state(c, ChunkState::kLurking, t);
      const ChunkPlan& plan = *c.plan;
      double earliest = t + (c.local == 0 ? params.lead_in : 0.0);
      const double prev_end = previous_speech_end(c);
      const double normal = std::max(earliest, prev_end + params.pause);
      double start = normal;
      for (const auto& pg : plan.gestures) {
        for (const auto& a : pg.plan.arms) {
          const motor::ArmMcp& mcp = agent.arm(side_of(a.arm));
          const Vec3d xs = a.start_from_current ? mcp.hand_state().position : a.start;
          const double prep = mcp.preparation_estimate(xs);
          start = std::max(start, t + prep - pg.timing.stroke_onset);
        }
      }
      c.speech_start = start;
      c.speech_end = start + plan.speech_duration();
      c.record.speech_start = c.speech_start;
      c.record.speech_end = c.speech_end;
      c.record.pause_before = prev_end > -1e299 ? start - prev_end : 0.0;
      c.record.pause_stretch = start - normal;
      if (plan.phrase.nucleus >= 0) c.record.nucleus = start + plan.phrase.seconds(plan.phrase.nucleus);
      // The speech, its words and marks, visemes and accents, on the engine's clock.
      SpeechClip clip;
      clip.start = start;
      clip.sample_rate = plan.phrase.sample_rate;
      clip.samples = plan.phrase.samples;
      clips.push_back(std::move(clip));
      c.speech_clip = static_cast<int>(clips.size()) - 1;
      for (const auto& w : plan.phrase.words) {
        timeline_words.push_back(
            {w.text, start + plan.phrase.seconds(w.start), start + plan.phrase.seconds(w.end), c.global});
      }
      for (const auto& mk : plan.phrase.marks)
        timeline_marks.push_back({mk.id, start + plan.phrase.seconds(mk.sample)});
      for (const auto& v : plan.face.visemes()) {
        timeline_visemes.push_back(
            {std::string(face::viseme_name(v.viseme)), start + v.start, start + v.end});
      }
      for (const auto& a : plan.phrase.accents) {
        const auto& s = plan.phrase.syllables[a.syllable];
        timeline_accents.push_back(
            {start + plan.phrase.seconds(s.start), start + plan.phrase.seconds(s.end), a.nucleus, c.global});
      }
      pending_words.push_back(c.global);
      for (const auto& pg : plan.gestures) {
        c.gestures.push_back(
            add_gesture(u, c.global, pg.plan, pg.timing, start, u.spec.gestures[pg.plan.gesture]));
      }
      std::sort(c.gestures.begin(), c.gestures.end(),
                [&](int a, int b) { return gestures[a].stroke_onset < gestures[b].stroke_onset; });
      queue(c.gestures, more_to_come(c.global));
    }
  }

  // Another chunk follows `chunk` (planned or not): retractions then lead into the interim rest position.
  bool more_to_come(int chunk) const { return chunk + 1 < static_cast<int>(chunks.size()); }

  // A gesture's phases over all its arms: each phase from the first arm's start to the last arm's end,
  // in order (a phase no arm had is left out).
  static void join_phases(Gesture& g) {
    g.record.phases.clear();
    for (const GesturePhase type : {GesturePhase::kPreparation, GesturePhase::kStroke, GesturePhase::kHold,
                                    GesturePhase::kRetraction}) {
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

  void drain_motor_events() {
    motor::MotorEvent e;
    while (agent.events().pop(&e)) on_motor_event(e);
  }

  void on_motor_event(const motor::MotorEvent& e) {
    if (e.limb == motor::Limb::kHead) return;  // the gaze follows its gesture; the arms report its phases
    if (e.gesture < 0 || e.gesture >= static_cast<int>(gestures.size())) return;
    Gesture& g = gestures[e.gesture];
    const int side = e.limb == motor::Limb::kRightArm ? 0 : 1;
    const spec::Arm arm = side == 0 ? spec::Arm::kRight : spec::Arm::kLeft;
    const GesturePhase phase = e.phase;
    if (e.failed) {
      if (!e.start) {
        warn(g, std::string("gesture '") + g.record.id + "': the " + arm_name(arm) + " could not prepare it");
        arm_finished(g, side, Transition::kRest);
      }
      return;
    }
    auto& phases = g.arm_phases[side];
    Event ev;
    ev.time = e.time;
    ev.utterance = g.utterance;
    ev.chunk = g.chunk;
    ev.phase = phase;
    ev.gesture = g.record.id;
    ev.arm = arm_name(arm);
    if (e.start) {
      phases.push_back({phase, e.time, e.time});
      join_phases(g);
      if (phase == GesturePhase::kPreparation && e.delay > 1e-6 && e.delay > g.record.stroke_delay + 1e-6) {
        g.record.stroke_delay = e.delay;
        warn(
            g,
            "gesture '" + g.record.id + "': its stroke starts " +
                std::to_string(static_cast<int>(e.delay * 1000)) + " ms after its synchrony point: the " +
                arm_name(arm) +
                " was still busy with an earlier gesture or could not prepare faster, so this gesture waits");
      }
      ev.kind = Event::Kind::kPhaseStart;
      events.push_back(ev);
      if (g.chunk >= 0 && phase == GesturePhase::kPreparation) {
        Chunk& c = *chunks[g.chunk];
        if (c.state == ChunkState::kLurking) set_state(c, ChunkState::kInExec, e.time);
      }
      return;
    }
    for (auto it = phases.rbegin(); it != phases.rend(); ++it) {
      if (it->type == phase) {
        it->end = std::max(it->end, e.time);
        break;
      }
    }
    join_phases(g);
    ev.kind = Event::Kind::kPhaseEnd;
    events.push_back(ev);
    // How the arm's movement ended.
    if (phase == GesturePhase::kHold && (e.interrupted || g.retraction[side] == motor::Retraction::kNone)) {
      arm_finished(g, side, Transition::kDirect);
    } else if (phase == GesturePhase::kRetraction) {
      arm_finished(g, side,
                   e.interrupted
                       ? Transition::kDirect
                       : (g.retraction[side] == motor::Retraction::kInterimRest ? Transition::kInterimRest
                                                                                : Transition::kRest));
    }
  }

  void update_face(double t) {
    // The latest phrase that has begun speaks (its face plan runs on its own clock).
    const ChunkPlan* speaking = nullptr;
    double offset = 0.0;
    for (auto& c : chunks) {
      if (c->dropped || c->state < ChunkState::kLurking || !c->plan) continue;
      if (c->speech_start <= t && t <= c->speech_end + 1.0) {
        speaking = c->plan.get();
        offset = c->speech_start;
      }
    }
    float jaw_angle = 0.0f;
    if (speaking) {
      speaking->face.sample(t - offset, face_weights, &jaw_angle);
    } else {
      std::fill(face_weights.begin(), face_weights.end(), 0.0f);
      face_weights[face_model.viseme_channel(face::Viseme::kSil)] = 1.0f;
    }
    // Blinks come from the engine's own plan, so they go on between phrases too (renewed every hour).
    if (t > blink_epoch + blinks.duration() - 1.0) {
      blink_epoch = std::floor(t / 3600.0) * 3600.0;
      face::FacePlanOptions o;
      o.blink_seed = 0x5eedu + static_cast<std::uint64_t>(blink_epoch / 3600.0);
      o.duration = 3600.0 + 1.0;
      blinks = face::FacePlan::build(face_model, skeleton, {}, {}, o);
    }
    blinks.sample(t - blink_epoch, scratch);
    face_weights[face_model.blink_channel()] = scratch[face_model.blink_channel()];
    agent.mutable_pose().local[jaw] = face::jaw_rotation(skeleton, jaw_angle);
  }

  void progress(double t) {
    // Words and marks reached; speech starts.
    for (std::size_t k = 0; k < pending_words.size();) {
      Chunk& c = *chunks[pending_words[k]];
      if (t + 1e-9 >= c.speech_start && !c.speech_announced) {
        c.speech_announced = true;
        Event e;
        e.kind = Event::Kind::kSpeechStart;
        e.time = c.speech_start;
        e.utterance = c.utterance;
        e.chunk = c.global;
        e.clip = c.speech_clip;
        events.push_back(e);
        if (c.state == ChunkState::kLurking) set_state(c, ChunkState::kInExec, c.speech_start);
      }
      ++k;
    }
    while (next_word < timeline_words.size() && timeline_words[next_word].start <= t + 1e-9) {
      Event e;
      e.kind = Event::Kind::kWord;
      e.time = timeline_words[next_word].start;
      e.chunk = timeline_words[next_word].chunk;
      e.utterance = chunks[e.chunk]->utterance;
      e.text = timeline_words[next_word].text;
      events.push_back(e);
      ++next_word;
    }
    while (next_mark < timeline_marks.size() && timeline_marks[next_mark].time <= t + 1e-9) {
      Event e;
      e.kind = Event::Kind::kMark;
      e.time = timeline_marks[next_mark].time;
      e.text = timeline_marks[next_mark].id;
      events.push_back(e);
      ++next_mark;
    }
    // InExec -> Subsiding -> Done: once the phrase, the face and the strokes are completed, the chunk is
    // Subsiding while a gesture still retracts, else Done.
    for (auto& cp : chunks) {
      Chunk& c = *cp;
      if (c.state != ChunkState::kInExec && c.state != ChunkState::kSubsiding) continue;
      bool strokes_done = t + 1e-9 >= c.speech_end;
      bool moving = false;
      for (int g : c.gestures) {
        strokes_done = strokes_done && t + 1e-9 >= gestures[g].hold_end;
        moving = moving || !gestures[g].finished;
      }
      if (!strokes_done) continue;
      if (c.state == ChunkState::kInExec) {
        const double at = std::max(c.speech_end, latest_hold_end(c));
        set_state(c, moving ? ChunkState::kSubsiding : ChunkState::kDone, std::min(at, t));
      } else if (!moving) {
        set_state(c, ChunkState::kDone, t);
      }
    }
    // Utterances done.
    for (auto& u : utterances) {
      if (u->done || !u->started) continue;
      bool all = true;
      for (int k = 0; k < u->chunk_count; ++k)
        all = all && chunks[u->first_chunk + k]->state == ChunkState::kDone;
      for (int g : u->gestures) all = all && gestures[g].finished;
      if (all) {
        u->done = true;
        Event e;
        e.kind = Event::Kind::kUtteranceDone;
        e.time = t;
        e.utterance = u->id;
        events.push_back(e);
      }
    }
    // An utterance without chunks (gestures timed in seconds only) starts when its predecessor is done.
    for (auto& u : utterances) {
      if (u->started || u->chunk_count > 0) continue;
      if (u->id > 0 && !utterances[u->id - 1]->done) break;
      start_utterance(*u, t);
    }
  }

  double latest_hold_end(const Chunk& c) const {
    double h = -1e300;
    for (int g : c.gestures) h = std::max(h, gestures[g].hold_end);
    return h;
  }

  bool idle() {
    std::lock_guard<std::mutex> lock(m);
    for (auto& u : utterances) {
      if (!u->done) return false;
    }
    return agent.arm(spec::Arm::kRight).pending_count() == 0 &&
           agent.arm(spec::Arm::kLeft).pending_count() == 0;
  }

  void write_outputs() {
    for (int j = 0; j < skeleton.size(); ++j) {
      const body::Quat& q = agent.pose().local[j];
      rotations[j] = {q.w(), q.x(), q.y(), q.z()};
    }
  }

  Timeline timeline() const {
    Timeline tl;
    tl.duration = now;
    tl.words = timeline_words;
    tl.marks = timeline_marks;
    for (const auto& c : chunks) tl.chunks.push_back(c->record);
    for (const auto& g : gestures) tl.gestures.push_back(g.record);
    tl.visemes = timeline_visemes;
    tl.accents = timeline_accents;
    return tl;
  }

  std::shared_ptr<const Model> model_ptr;
  const Model::Parts& model;
  EngineOptions options;
  const body::Skeleton& skeleton;
  const production::ProductionParams& params;
  const face::FaceModel& face_model;
  motor::Agent agent;
  std::vector<JointRotation> rotations;
  std::vector<std::string> joint_names, face_names;
  int jaw = -1;
  face::FacePlan blinks;
  double blink_epoch = 0.0;  // the engine time the blink plan starts at
  std::vector<float> face_weights, scratch;
  // Scratch for handing gestures to the MCPs (set-up path, reused).
  std::vector<motor::GuidingStroke> strokes;
  std::vector<motor::OrientationKey> orientation;
  std::vector<motor::HandShapeKey> shapes;
  std::vector<motor::HeadKey> head_keys;

  double now = 0.0;
  std::chrono::steady_clock::time_point wall_start;
  std::vector<std::unique_ptr<Utterance>> utterances;
  std::vector<std::unique_ptr<Chunk>> chunks;
  std::vector<Gesture> gestures;
  std::vector<Event> events;
  std::vector<SpeechClip> clips;
  std::vector<TimelineWord> timeline_words;
  std::vector<TimelineMark> timeline_marks;
  std::vector<TimelineViseme> timeline_visemes;
  std::vector<TimelineAccent> timeline_accents;
  std::vector<int> pending_words;
  std::size_t next_word = 0, next_mark = 0;

  std::thread worker;
  std::mutex m;
  std::condition_variable cv, done_cv;
  std::deque<Chunk*> jobs;
  std::vector<Chunk*> awaited;
  bool stop = false;
};

Engine::Engine(std::shared_ptr<const Model> model, const EngineOptions& options)
    : impl_(std::make_unique<Impl>(std::move(model), options)) {}
Engine::Engine(const EngineOptions& options) : Engine(Model::builtin(), options) {}
Engine::~Engine() = default;

SubmitResult Engine::submit_murml(std::string_view text, std::string_view file_name) {
  murml::ReadResult r = murml::parse(text, file_name, impl_->model.vocabulary);
  if (!r.ok()) {
    SubmitResult out;
    out.diagnostics = std::move(r.diagnostics);
    return out;
  }
  SubmitResult out = impl_->submit(std::move(r.utterance));
  out.diagnostics.insert(out.diagnostics.begin(), r.diagnostics.begin(), r.diagnostics.end());
  return out;
}

SubmitResult Engine::submit(const spec::Utterance& utterance) { return impl_->submit(utterance); }

void Engine::advance(double dt) { impl_->step(impl_->now + std::max(0.0, dt)); }

void Engine::update() {
  const double t =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - impl_->wall_start).count();
  impl_->step(std::max(impl_->now, t));
}

double Engine::time() const { return impl_->now; }
const Model& Engine::model() const { return *impl_->model_ptr; }
bool Engine::idle() const { return impl_->idle(); }
std::span<const JointRotation> Engine::joint_rotations() const { return impl_->rotations; }
std::span<const std::string> Engine::joint_names() const { return impl_->joint_names; }
std::array<float, 3> Engine::root_translation() const {
  const body::Vec3& r = impl_->agent.pose().root_translation;
  return {r.x(), r.y(), r.z()};
}
std::span<const float> Engine::face_weights() const { return impl_->face_weights; }
std::span<const std::string> Engine::face_channels() const { return impl_->face_names; }

std::vector<Event> Engine::poll_events() {
  std::vector<Event> out;
  out.swap(impl_->events);
  std::stable_sort(out.begin(), out.end(), [](const Event& a, const Event& b) { return a.time < b.time; });
  return out;
}

const SpeechClip& Engine::speech(int clip) const { return impl_->clips.at(static_cast<std::size_t>(clip)); }
int Engine::speech_count() const { return static_cast<int>(impl_->clips.size()); }
Timeline Engine::timeline() const { return impl_->timeline(); }

}  // namespace coverbal
