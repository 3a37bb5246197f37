#include "production/motor_dispatch.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "common/error.h"

namespace coverbal::production {

namespace {

std::string arm_name(spec::Arm a) { return std::string(spec::to_string(a)); }
// An arm's index in GestureEntry's per-arm arrays.
int side_index(spec::Arm a) { return a == spec::Arm::kRight ? 0 : 1; }

}  // namespace

MotorDispatch::MotorDispatch(const Model::Parts& model, motor::Agent& agent, FaceMixer& face)
    : model_(model), agent_(agent), face_(face) {
  const body::Skeleton& s = model.skeleton;
  eyes_ = 0.5f * (s.rest_positions()[s.require("l_eyeball_joint")] +
                  s.rest_positions()[s.require("r_eyeball_joint")]);
}

void MotorDispatch::queue(const std::vector<int>& batch, bool more_to_come, double now, Blackboard& board,
                          PerformanceLog& log) {
  for (std::size_t k = 0; k < batch.size(); ++k) {
    GestureEntry& g = *board.gesture(batch[k]);
    // A co-articulated utterance's first gestures (BMLA chunkAfter) go straight on from the chunk before.
    const UtteranceEntry* u = board.utterance(g.utterance);
    const bool straight_on = k == 0 && u != nullptr && u->co_articulated;
    for (const ArmStroke& a : g.plan->arms) {
      const GestureEntry* next = nullptr;
      for (std::size_t n = k + 1; n < batch.size() && next == nullptr; ++n) {
        const GestureEntry* candidate = board.gesture(batch[n]);
        if (candidate->plan->uses(a.arm)) next = candidate;
      }
      queue_arm(g, a, next, more_to_come, straight_on, now, log);
    }
    queue_head(g, now, log);
    queue_keyframes(g, now, log);
  }
}

// Keyframed postures from the stroke's onset: the joints to their MCP, the face channels to the face.
void MotorDispatch::queue_keyframes(GestureEntry& g, double now, PerformanceLog& log) {
  for (const KeyframeTrack& track : g.plan->keyframes) {
    face_.play(track, g.stroke_onset, now, g.id);
    if (track.joints.empty()) continue;
    key_times_.clear();
    for (const double t : track.times) key_times_.push_back(g.stroke_onset + t);
    // It blends in before its first frame, as far as the time left allows, and out after its last.
    const double blend_in = std::clamp(key_times_.front() - now, 0.0, kLead);
    try {
      motor::KeyframedPosture posture;
      posture.id = g.id;
      posture.mode = track.mode;
      posture.joints = track.joints;
      posture.times = key_times_;
      posture.rotations = track.rotations;
      posture.blend_in = blend_in;
      posture.blend_out = kReturn;
      agent_.keyframes().add(posture);
    } catch (const Error& e) {
      log.warn(now, g.utterance, g.chunk, g.record.id,
               "gesture '" + g.record.id + "': its keyframed posture is left out: " + e.what());
    }
  }
}

void MotorDispatch::queue_arm(GestureEntry& g, const ArmStroke& a, const GestureEntry* next,
                              bool more_to_come, bool straight_on, double now, PerformanceLog& log) {
  const int side = side_index(a.arm);
  motor::ArmMcp& mcp = agent_.arm(a.arm);
  // Absolute times, repetitions laid out; a movement relative to the hand starts where the hand is now.
  const Vec3d x_s = a.start_from_current ? mcp.hand_state().position : a.start;
  strokes_.clear();
  orientation_.clear();
  shapes_.clear();
  for (int r = 0; r < g.repetitions; ++r) {
    const double base = g.stroke_onset + r * g.period;
    for (const motor::GuidingStroke& st : a.strokes) {
      if (static_cast<int>(strokes_.size()) >= motor::ArmMcp::kMaxStrokes) break;
      motor::GuidingStroke abs = st;
      abs.end_time = base + st.end_time;
      if (a.start_from_current) abs.end_position = x_s + st.end_position;
      strokes_.push_back(abs);
    }
    for (const auto& key : a.orientation) {
      const double t = base + key.time;
      if (orientation_.size() < motor::kMaxKeys &&
          (orientation_.empty() || t > orientation_.back().time + 1e-6)) {
        orientation_.push_back({t, key.hand});
      }
    }
    for (const auto& key : a.hand_shape) {
      const double t = base + key.time;
      if (shapes_.size() < motor::kMaxKeys && (shapes_.empty() || t > shapes_.back().time + 1e-6)) {
        motor::HandShapeKey hk;
        hk.time = t;
        for (int j = 0; j < motor::kHandJoints; ++j) hk.shape[j] = key.posture.joints[j].rotation;
        shapes_.push_back(hk);
      }
    }
  }
  motor::Retraction retraction = more_to_come ? motor::Retraction::kInterimRest : motor::Retraction::kRest;
  if (next != nullptr) {
    const ArmStroke* na = next->plan->arm(a.arm);
    const Vec3d end = strokes_.empty() ? x_s : strokes_.back().end_position;
    const Vec3d next_start = na->start_from_current ? end : na->start;
    const double prepare_from =
        next->stroke_onset - motor::preparation_duration(model_.trajectory, end, next_start);
    retraction = prepare_from - g.hold_end <= model_.production.direct_threshold
                     ? motor::Retraction::kNone
                     : motor::Retraction::kInterimRest;
  }
  g.retraction[side] = retraction;
  motor::ArmGesture ag;
  // The next chunk (chunkAfter) of a gesture the arm holds or retracts from: when this one's preparation
  // would begin within the direct threshold of that one's relax, the hand goes straight on into it as it
  // relaxes (the chunks co-articulated: BML's relax of one is the start of the other), not part of the way
  // back first.
  if (const std::optional<double> relax = mcp.relax_time(); straight_on && relax) {
    const double prepare_from = g.stroke_onset - mcp.preparation_estimate(x_s);
    if (prepare_from - *relax <= model_.production.direct_threshold) ag.activate_at = std::max(now, *relax);
  }
  ag.id = g.id;
  ag.start_position = x_s;
  ag.start_time = g.stroke_onset;
  ag.strokes = strokes_;
  ag.stroke_end = g.hold_start;
  ag.hold_until = g.hold_end;
  ag.retraction = retraction;
  ag.orientation = orientation_;
  ag.hand_shape = shapes_;
  try {
    mcp.add(ag);
  } catch (const Error& e) {
    log.warn(now, g.utterance, g.chunk, g.record.id,
             "gesture '" + g.record.id + "' on the " + arm_name(a.arm) + " is left out: " + e.what());
    arm_finished(g, side, Transition::kRest);
  }
}

// The gaze keys of a gesture as a head gesture: from shortly before the stroke, back to the listener after
// the hold.
void MotorDispatch::queue_head(GestureEntry& g, double now, PerformanceLog& log) {
  const GesturePlan& plan = *g.plan;
  if (plan.gaze.empty()) return;
  head_keys_.clear();
  for (const auto& k : plan.gaze) {
    motor::HeadKey hk;
    hk.time = g.stroke_onset + k.time;
    hk.gaze = plan.gaze_point_to ? body::Vec3(k.direction - eyes_) : k.direction;
    if (head_keys_.empty() || hk.time > head_keys_.back().time + 1e-6) head_keys_.push_back(hk);
  }
  motor::HeadKey back;
  back.time = std::max(g.hold_end, head_keys_.back().time) + kReturn;
  back.gaze = rest_gaze_;
  head_keys_.push_back(back);
  motor::HeadGesture hg;
  hg.id = g.id;
  hg.start_time = std::max(now, head_keys_.front().time - kLead);
  hg.keys = head_keys_;
  hg.influence = rest_influence_;
  try {
    agent_.head().add(hg);
  } catch (const Error& e) {
    log.warn(now, g.utterance, g.chunk, g.record.id,
             "gesture '" + g.record.id + "': its gaze is left out: " + e.what());
    return;
  }
  add_head_program({hg.id, g.utterance, g.record.id, back.time}, now);
}

void MotorDispatch::add_head_program(const HeadProgram& p, double now) {
  std::erase_if(head_programs_, [&](const HeadProgram& x) { return x.end < now; });
  head_programs_.push_back(p);
  head_until_ = std::max(head_until_, p.end);
}

void MotorDispatch::interrupt(int utterance, const std::function<bool(std::string_view)>& selected,
                              double now, Blackboard& board, PerformanceLog& log) {
  // The arms: what has not begun is dropped, what moves retracts from where it is; keyframed postures and
  // face expressions blend out from where they are.
  for (GestureEntry& g : board.gestures()) {
    if (g.utterance != utterance || g.plan == nullptr || !selected(g.record.id)) continue;
    if (!g.plan->keyframes.empty()) {
      agent_.keyframes().stop(g.id, now, kReturn);
      face_.stop(g.id, now, kReturn);
    }
    if (g.finished) continue;
    g.hold_end = std::min(g.hold_end, now);
    g.hold_start = std::min(g.hold_start, now);
    for (const ArmStroke& a : g.plan->arms) {
      if (agent_.arm(a.arm).interrupt(g.id, agent_.events()))
        arm_finished(g, side_index(a.arm), Transition::kRest);
    }
  }
  // The head: a program not begun is dropped; the one running turns back to the rest gaze now.
  motor::HeadMcp& head = agent_.head();
  bool cut = false;
  std::erase_if(head_programs_, [&](const HeadProgram& p) {
    if (p.utterance != utterance || !selected(p.behavior)) return false;
    // Not begun: dropped; running: cut off below; else over (or cut off by a later one) already.
    if (!head.remove(p.id)) cut = cut || head.running() == p.id;
    return true;
  });
  if (cut) {
    head_keys_.clear();
    motor::HeadKey back;
    back.time = now + kReturn;
    back.gaze = rest_gaze_;
    head_keys_.push_back(back);
    motor::HeadGesture hg;
    hg.id = next_gaze_id_--;
    hg.start_time = now;
    hg.keys = head_keys_;
    hg.influence = rest_influence_;
    try {
      head.add(hg);
      add_head_program({hg.id, -1, "", back.time}, now);
    } catch (const Error& e) {
      log.warn(now, utterance, -1, "", std::string("the head cannot turn back at once: ") + e.what());
    }
  }
  head_until_ = 0.0;
  for (const HeadProgram& p : head_programs_) head_until_ = std::max(head_until_, p.end);
}

void MotorDispatch::queue_gaze(const GazeProgram& gaze, double now, PerformanceLog& log) {
  const body::Vec3 at = gaze.target - eyes_;
  head_keys_.clear();
  const auto key = [&](double t, const body::Vec3& direction) {
    if (!head_keys_.empty() && t <= head_keys_.back().time + 1e-6) return;
    motor::HeadKey k;
    k.time = t;
    k.gaze = direction;
    head_keys_.push_back(k);
  };
  const double start = std::max(now, gaze.start);
  // The turn takes at least a frame's worth of time: a key at the activation would be a jump.
  const double ready = std::max(gaze.ready, start + 1e-3);
  key(ready, at);
  if (!gaze.shift) {
    key(std::max(gaze.relax, ready), at);
    key(std::max(gaze.end, ready + 1e-3), rest_gaze_);
  }
  motor::HeadGesture hg;
  hg.id = next_gaze_id_--;
  hg.start_time = start;
  hg.keys = head_keys_;
  hg.influence = gaze.influence;
  try {
    agent_.head().add(hg);
  } catch (const Error& e) {
    log.warn(now, gaze.utterance, -1, gaze.id, "gaze '" + gaze.id + "' is left out: " + e.what());
    return;
  }
  add_head_program({hg.id, gaze.utterance, gaze.id, head_keys_.back().time}, now);
  if (gaze.shift) {
    rest_gaze_ = at;
    rest_influence_ = gaze.influence;
  }
}

void MotorDispatch::queue_stance(const StanceProgram& stance, double now, PerformanceLog& log) {
  key_times_.assign(1, std::max(stance.end, now + 1e-3));
  motor::KeyframedPosture posture;
  posture.id = next_gaze_id_--;
  posture.mode = spec::KeyframeMode::kSpline;
  posture.joints = stance.stance->joints;
  posture.times = key_times_;
  posture.rotations = stance.stance->rotations;
  posture.blend_in = key_times_.front() - std::max(now, stance.start);
  posture.hold = true;
  posture.root = stance.stance->root;
  try {
    agent_.keyframes().add(posture);
  } catch (const Error& e) {
    log.warn(now, stance.utterance, -1, stance.id,
             "posture shift '" + stance.id + "' is left out: " + e.what());
  }
}

void MotorDispatch::queue_transition(const TransitionProgram& transition, double now, PerformanceLog& log) {
  const double start = std::max(now, transition.start);
  key_times_.assign(1, start);
  key_rotations_.assign(transition.joints.size(), body::Quat::Identity());  // the pose at start, taken then
  motor::KeyframedPosture posture;
  posture.id = next_gaze_id_--;
  posture.mode = spec::KeyframeMode::kLinear;
  posture.joints = transition.joints;
  posture.times = key_times_;
  posture.rotations = key_rotations_;
  posture.blend_out = std::max(transition.end - start, 1e-3);
  posture.from_current = true;
  try {
    agent_.keyframes().add(posture);
  } catch (const Error& e) {
    log.warn(now, transition.utterance, -1, transition.id,
             "transition '" + transition.id + "' is left out: " + e.what());
  }
}

void MotorDispatch::drain(Blackboard& board, PerformanceLog& log) {
  motor::MotorEvent e;
  while (agent_.events().pop(&e)) on_event(e, board, log);
}

void MotorDispatch::arm_finished(GestureEntry& g, int side, Transition transition) {
  g.record.transition = transition;
  if (!g.arm_done[side]) {
    g.arm_done[side] = true;
    if (--g.arms_active <= 0) g.finished = true;
  }
}

void MotorDispatch::on_event(const motor::MotorEvent& e, Blackboard& board, PerformanceLog& log) {
  if (!motor::arm_of(e.limb)) return;  // the head: the gaze follows its gesture; the arms report its phases
  GestureEntry* found = board.gesture(e.gesture);
  if (found == nullptr) return;  // retired
  GestureEntry& g = *found;
  const spec::Arm arm = *motor::arm_of(e.limb);
  const int side = side_index(arm);
  const GesturePhase phase = e.phase;
  if (e.failed) {
    if (!e.start) {
      log.warn(e.time, g.utterance, g.chunk, g.record.id,
               "gesture '" + g.record.id + "': the " + arm_name(arm) + " could not prepare it");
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
      log.warn(
          e.time, g.utterance, g.chunk, g.record.id,
          "gesture '" + g.record.id + "': its stroke starts " +
              std::to_string(static_cast<int>(e.delay * 1000)) + " ms after its synchrony point: the " +
              arm_name(arm) +
              " was still busy with an earlier gesture or could not prepare faster, so this gesture waits");
    }
    ev.kind = Event::Kind::kPhaseStart;
    log.push(std::move(ev));
    if (phase == GesturePhase::kPreparation) {
      if (ChunkEntry* c = board.chunk(g.chunk); c && c->state == ChunkState::kLurking) {
        board.set_state(*c, ChunkState::kInExec, e.time, log);
      }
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
  log.push(std::move(ev));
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

}  // namespace coverbal::production
