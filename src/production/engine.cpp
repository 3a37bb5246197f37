// The engine (include/coverbal/engine.h): a thin coordinator of the production layer's parts — the
// blackboards (production/blackboard.h), the planner thread (planner.h), the scheduler (scheduler.h), the
// motor dispatch (motor_dispatch.h), the face mixer (face_mixer.h) and the performance log
// (performance_log.h) — over one agent's motor layer, running them in the paper's order every frame.
#include <coverbal/engine.h>

#include <chrono>
#include <cmath>
#include <utility>

#include "common/error.h"
#include "motor/agent.h"
#include "murml/reader.h"
#include "production/blackboard.h"
#include "production/bml_blocks.h"
#include "production/composition.h"
#include "production/engine_access.h"
#include "production/face_mixer.h"
#include "production/model_parts.h"
#include "production/motor_dispatch.h"
#include "production/performance_log.h"
#include "production/planner.h"
#include "production/scheduler.h"
#include "production/validation.h"
#include "speech/inventory.h"
#include "speech/phrase.h"

namespace coverbal {

using namespace production;

namespace {

std::shared_ptr<const Model> checked(std::shared_ptr<const Model> model) {
  if (!model) throw Error("Engine: no model (pass Model::builtin() or a model of your own)");
  return model;
}

const EngineOptions& checked(const EngineOptions& o) {
  if (speech::find_language(o.voice) == nullptr) {
    throw Error("Engine: unknown voice '" + o.voice + "': coverbal speaks " + speech::language_codes());
  }
  if (o.rate < speech::kMinRate || o.rate > speech::kMaxRate) {
    throw Error("Engine: a speech rate of " + std::to_string(o.rate) + " words per minute is outside " +
                std::to_string(speech::kMinRate) + ".." + std::to_string(speech::kMaxRate));
  }
  return o;
}

}  // namespace

struct Engine::Impl {
  Impl(std::shared_ptr<const Model> m, const EngineOptions& o)
      : model_ptr(checked(std::move(m))),
        model(model_ptr->parts()),
        options(checked(o)),
        agent(model.skeleton, model.motor, model.trajectory, model.arm, &model.torso_hull),
        log(options.max_events, options.record_timeline),
        planner(model, options.on_planned),
        face(model),
        dispatch(model, agent, face),
        scheduler(model, agent, dispatch),
        rotations(model.skeleton.size()) {
    agent.update(0.0);
    dispatch.drain(board, log);
    write_outputs();
    wall_start = std::chrono::steady_clock::now();
  }

  // Validates and queues; `queued` (if given) receives the utterance as queued.
  SubmitResult submit(spec::Utterance spec, const ValidationOptions& extra = {},
                      std::shared_ptr<const ValidUtterance>* queued = nullptr) {
    SubmitResult r;
    ValidationOptions vo = extra;
    vo.rate = options.rate;
    Validation v = validate(std::move(spec), model, vo);
    r.diagnostics = std::move(v.diagnostics);
    if (!v.ok()) return r;
    if (queued != nullptr) *queued = v.utterance;
    std::vector<GesturePlan> timed;
    for (const int g : v.utterance->segmentation.timed_gestures) {
      if (v.utterance->by_gesture[g]) {
        timed.push_back(
            plan_gesture(*v.utterance->by_gesture[g], g, model.production, model.body_vocabulary));
      }
    }
    r.utterance = board.add(std::move(v.utterance), std::move(timed)).id;
    start_planning();
    return r;
  }

  SubmitResult submit_bml(std::string_view text, std::string_view file_name) {
    PreparedBlock block = bml.prepare(text, file_name, options.voice, options.rate, agent, now);
    SubmitResult r;
    std::shared_ptr<const ValidUtterance> queued;
    if (block.utterance) {
      r = submit(std::move(*block.utterance), block.validation(options.rate), &queued);
      block.diagnostics.insert(block.diagnostics.end(), r.diagnostics.begin(), r.diagnostics.end());
    }
    r.diagnostics = std::move(block.diagnostics);
    if (r.ok()) {
      const bml::Block& b = block.block;
      // REPLACE: everything stops (what has not begun is dropped) before it begins.
      if (b.composition == bml::Composition::kReplace)
        replace_all(b.id, r.utterance, now, bml, board, dispatch, log);
      UtteranceEntry& u = *board.utterance(r.utterance);
      // chunkAfter: the paper's next chunk, begun as the one before subsides.
      u.co_articulated = !b.chunk_after.empty();
      u.merged = begins_now(b);
      u.held = b.preplan;
      block.diagnostics.clear();  // (moved into r above) what the changes say is added to it
      // A gesture performed with the nearest orientation its arm can take: told as feedback too.
      for (const ValidUtterance::LimitedGesture& g : queued->limited)
        block.tell(b.id + ":" + g.id, bml::WarningType::kCannotCreateBehavior, g.message);
      for (const bml::ParameterChange& c : block.volumes)
        change_volume(c, block, r.utterance, now, bml, board);
      r.diagnostics.insert(r.diagnostics.end(), block.diagnostics.begin(), block.diagnostics.end());
      bml.add(r.utterance, std::move(block), *queued, now, log);
    } else {
      bml.refuse(std::move(block), r.diagnostics, now, log);
    }
    return r;
  }

  // InPrep runs one chunk ahead: a chunk is handed to the planner once its predecessor executes (or is over).
  void start_planning() {
    for (ChunkEntry& c : board.chunks()) {
      if (c.planning) continue;
      const UtteranceEntry& u = *board.utterance(c.utterance);
      // The chunk before it, but not a preplanned utterance's (held: none waits for it).
      const ChunkEntry* previous = board.chunk(c.id - 1);
      while (previous != nullptr && previous->utterance != u.id && board.utterance(previous->utterance)->held)
        previous = board.chunk(previous->id - 1);
      // A merged utterance's first chunk is planned at once: it runs alongside those before it.
      const bool merged = c.local == 0 && (u.merged || u.held);
      if (previous == nullptr || previous->state >= ChunkState::kInExec || previous->dropped || merged) {
        c.planning = true;
        board.set_state(c, ChunkState::kInPrep, now, log);
        auto job = std::make_shared<PlanJob>();
        job->utterance = board.utterance(c.utterance)->data;
        job->chunk = c.local;
        const std::vector<int>& rates = u.data->speech_rates;
        const auto local = static_cast<std::size_t>(c.local);
        job->voice = {options.voice, local < rates.size() && rates[local] > 0 ? rates[local] : options.rate};
        c.job = job;
        planner.submit(job);
        if (options.clock == Clock::kSimulated) awaited.push_back(std::move(job));
      }
    }
  }

  // InPrep -> Pending once the planner is done with a chunk; a chunk it could not plan fails its utterance.
  void collect_plans(double t) {
    // Simulated clock: a chunk handed to the planner in the frame before is ready by this one, so runs are
    // the same whatever the machine's speed.
    for (const auto& job : awaited) planner.wait(*job);
    awaited.clear();
    for (ChunkEntry& c : board.chunks()) {
      if (c.state != ChunkState::kInPrep || !c.planning || c.dropped) continue;
      if (!c.job->finished.load(std::memory_order_acquire)) continue;
      if (c.job->plan) {
        c.plan = c.job->plan.get();
        board.set_state(c, ChunkState::kPending, t, log);
      } else {
        fail_utterance(c, t);
      }
    }
  }

  void fail_utterance(ChunkEntry& c, double t) {
    Event e;
    e.kind = Event::Kind::kError;
    e.time = t;
    e.utterance = c.utterance;
    e.chunk = c.id;
    e.text = c.job->error;
    log.push(std::move(e));
    UtteranceEntry& u = *board.utterance(c.utterance);
    // The utterance's chunks not yet uttered are dropped (one still with the planner finishes there, its
    // result unused); those already lurking or executing play to their end.
    for (int k = 0; k < u.chunk_count; ++k) {
      ChunkEntry& other = *board.chunk(u.first_chunk + k);
      if (other.state < ChunkState::kLurking) {
        other.dropped = true;
        other.planning = true;
        board.set_state(other, ChunkState::kDone, t, log);
      }
    }
    // Nothing of it performed yet: it is over. Otherwise it is over when what plays has ended, and only then
    // may the next utterance begin.
    if (!u.started) u.done = true;
  }

  // The frame at time t, in the paper's order.
  void step(double t) {
    now = t;
    collect_plans(t);
    scheduler.run(t, board, log);
    // The face first (it moves the jaw), then the motor layer's frame: every MCP in the paper's order and
    // the forward kinematics of the body.
    const ChunkEntry* speaking = speaking_chunk(t);
    face.mix(t, speaking ? &speaking->plan->face : nullptr, speaking ? speaking->speech_start : 0.0,
             agent.mutable_pose());
    agent.update(t);
    dispatch.drain(board, log);
    board.progress(t, log);
    scheduler.start_chunkless(t, board, log);
    start_planning();
    board.retire(t, FaceMixer::kTail, log);
    bml.frame(t, log, dispatch);
    // Interrupts of a part of a block that has not begun yet wait for it to begin (deferred), then act.
    std::erase_if(deferred,
                  [&](const BlockAction& a) { return interrupt_block(a, t, bml, board, dispatch, log); });
    actions.assign(bml.actions().begin(), bml.actions().end());
    for (const BlockAction& a : actions) {
      if (a.kind == BlockAction::Kind::kInterrupt && !interrupt_block(a, t, bml, board, dispatch, log))
        deferred.push_back(a);
      if (a.kind == BlockAction::Kind::kActivate) activate_block(a.target, bml, board);
    }
    write_outputs();
  }

  // The latest phrase that has begun speaks (its face plan runs on its own clock, to its tail).
  const ChunkEntry* speaking_chunk(double t) const {
    const ChunkEntry* speaking = nullptr;
    for (const ChunkEntry& c : board.chunks()) {
      if (c.dropped || c.state < ChunkState::kLurking || c.plan == nullptr) continue;
      if (c.speech_start <= t && t <= c.speech_end + FaceMixer::kTail) speaking = &c;
    }
    return speaking;
  }

  bool idle() const {
    for (const UtteranceEntry& u : board.utterances()) {
      if (!u.done && !u.held) return false;  // (a preplanned block waits for an activation that may not come)
    }
    // A BML block ends when the clock has passed its last sync point (a wait, a behaviour followed by it).
    // A head movement (a gaze, a nod) is over when it is back at the listener.
    return bml.empty() && now >= dispatch.head_until() && agent.arm(spec::Arm::kRight).pending_count() == 0 &&
           agent.arm(spec::Arm::kLeft).pending_count() == 0;
  }

  void write_outputs() {
    for (int j = 0; j < model.skeleton.size(); ++j) {
      const body::Quat& q = agent.pose().local[j];
      rotations[j] = {q.w(), q.x(), q.y(), q.z()};
    }
  }

  Timeline timeline() const {
    Timeline tl = log.record();
    tl.duration = now;
    for (const ChunkEntry& c : board.chunks()) tl.chunks.push_back(c.record);
    for (const GestureEntry& g : board.gestures()) tl.gestures.push_back(g.record);
    if (!log.recording()) {
      // Only what is still on the blackboard: the phrases placed on the clock.
      for (const ChunkEntry& c : board.chunks()) {
        if (!c.dropped && c.plan != nullptr && c.state >= ChunkState::kLurking) add_phrase(c, tl);
      }
    }
    return tl;
  }

  std::shared_ptr<const Model> model_ptr;
  const Model::Parts& model;
  EngineOptions options;
  motor::Agent agent;
  Blackboard board;
  PerformanceLog log;
  Planner planner;
  FaceMixer face;
  MotorDispatch dispatch;
  Scheduler scheduler;
  BmlBlocks bml{model};
  std::vector<JointRotation> rotations;
  std::vector<std::shared_ptr<PlanJob>> awaited;
  std::vector<BlockAction> actions;   // the blocks' of this frame
  std::vector<BlockAction> deferred;  // interrupts waiting for their block to begin
  double now = 0.0;
  std::chrono::steady_clock::time_point wall_start;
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

SubmitResult Engine::submit_bml(std::string_view text, std::string_view file_name) {
  return impl_->submit_bml(text, file_name);
}

bool Engine::advance(double dt) {
  if (impl_->options.clock != Clock::kSimulated || !std::isfinite(dt) || dt < 0.0) return false;
  const double t = impl_->now + dt;
  if (!(t <= kMaxClock)) return false;
  impl_->step(t);
  return true;
}

bool Engine::update() {
  if (impl_->options.clock != Clock::kWall) return false;
  const double t =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - impl_->wall_start).count();
  impl_->step(std::max(impl_->now, t));
  return true;
}

bool Engine::set_target(std::string_view name, const std::array<float, 3>& position) {
  return impl_->bml.targets().set(name, body::Vec3(position[0], position[1], position[2]));
}

void Engine::interrupt_all(std::string_view by) {
  Impl& i = *impl_;
  replace_all(std::string(by), -1, i.now, i.bml, i.board, i.dispatch, i.log);
}

double Engine::time() const { return impl_->now; }
bool Engine::idle() const { return impl_->idle(); }
std::span<const JointRotation> Engine::joint_rotations() const { return impl_->rotations; }
std::span<const std::string> Engine::joint_names() const { return impl_->model_ptr->joint_names(); }
std::array<float, 3> Engine::root_translation() const {
  const body::Vec3& r = impl_->agent.pose().root_translation;
  return {r.x(), r.y(), r.z()};
}
std::span<const float> Engine::face_weights() const { return impl_->face.weights(); }
std::span<const std::string> Engine::face_channels() const { return impl_->model_ptr->face_channels(); }
std::vector<Event> Engine::poll_events() { return impl_->log.poll(); }
Timeline Engine::timeline() const { return impl_->timeline(); }
const std::shared_ptr<const Model>& Engine::model() const { return impl_->model_ptr; }

bool SubmitResult::ok() const { return utterance >= 0; }

void EngineAccess::set_plan_function(Engine& engine, production::PlanFunction plan) {
  engine.impl_->planner.set_plan_function(std::move(plan));
}

void EngineAccess::wait_for_planner(Engine& engine) { engine.impl_->planner.wait_idle(); }

EngineAccess::Entries EngineAccess::entries(const Engine& engine) {
  const Blackboard& b = engine.impl_->board;
  return {b.utterances().size(), b.chunks().size(), b.gestures().size()};
}

}  // namespace coverbal
