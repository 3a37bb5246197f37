#include "production/bml_blocks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <exception>
#include <utility>

#include "bml/layout.h"
#include "bml/pointing.h"
#include "bml/reader.h"
#include "bml/schedule.h"
#include "bml/translate.h"
#include "murml/resolver.h"
#include "production/gesture_planner.h"
#include "speech/synthesizer.h"

namespace coverbal::production {

namespace {

bml::Feedback warning(const std::string& id, bml::WarningType type, const std::string& text,
                      const std::string& character) {
  bml::Feedback f;
  f.kind = bml::Feedback::Kind::kWarning;
  f.id = id;
  f.warning = type;
  f.text = text;
  f.character = character;
  return f;
}

// The speech's layout from its synthesis: its marks where the voice says them, its end at the last sample,
// each no earlier, and later by a pause of at most `max_hold` before it (speech/hold.h). The planner
// synthesizes the same phrase again (its marks and end tag as translate() names them); espeak-ng gives the
// same timing for the same request. Nullopt when it cannot be synthesized: validation says why, or the
// estimate serves.
std::optional<bml::Layout> synthesized_layout(const bml::Behavior& b, const std::string& voice, int rate,
                                              double max_hold) {
  speech::PhraseRequest request;
  for (const bml::TextItem& t : b.text) {
    request.tokens.push_back(t.kind == bml::TextItem::Kind::kWord
                                 ? speech::Token::word(t.text)
                                 : speech::Token::mark(bml::speech_mark(b.id, t.text)));
  }
  request.tokens.push_back(speech::Token::mark(bml::speech_mark(b.id, bml::kSpeechEnd)));
  request.voice = voice;
  request.rate = rate;
  speech::Phrase phrase;
  try {
    phrase = speech::synthesize(request);
  } catch (const std::exception&) {
    // A word no voice speaks, a voice that is missing: validation or the planner says so; the estimate
    // serves until then.
    return std::nullopt;
  }
  bml::Layout l;
  double previous = 0.0;
  for (const bml::TextItem& t : b.text) {
    if (t.kind != bml::TextItem::Kind::kSync) continue;
    const std::optional<std::int64_t> sample = phrase.mark(bml::speech_mark(b.id, t.text));
    if (!sample) return std::nullopt;
    const double at = phrase.seconds(*sample);
    l.segments.push_back({at - previous, at - previous, at - previous + max_hold});
    previous = at;
  }
  const double rest = std::max(0.0, phrase.duration() - previous);
  l.segments.push_back({rest, rest, rest + max_hold});
  return l;
}

int side_of(spec::Arm arm) { return arm == spec::Arm::kRight ? 0 : 1; }

// The ids of an id-list attribute.
std::vector<std::string> ids_of(const bml::Behavior& b, std::string_view name) {
  const bml::Attribute* a = b.attribute(name);
  return a != nullptr ? bml::id_list(a->value) : std::vector<std::string>{};
}

// A movement behaviour's form planned as the engine will plan it; nullopt when it does not resolve
// (validation says why later).
std::optional<GesturePlan> planned(const spec::Gesture& form, const Model::Parts& model) {
  spec::Utterance u;
  u.kind = spec::DocumentKind::kBml;
  u.gestures.push_back(form);
  u.gestures.back().timing = spec::Timing{1.0, 2.0, {}};
  const murml::ResolveResult resolved = murml::resolve(u, model.body_vocabulary);
  if (resolved.gestures.size() != 1 || spec::has_errors(resolved.diagnostics)) return std::nullopt;
  return plan_gesture(resolved.gestures.front(), 0, model.production, model.body_vocabulary);
}

// Where each arm's hand is before a movement (nullopt: where the agent's hand is now) and where its
// retraction goes (to the interim rest when the arm moves again in the block, as the motor dispatch does).
struct ArmContext {
  std::array<std::optional<Vec3d>, 2> from;
  std::array<motor::Retraction, 2> to = {motor::Retraction::kRest, motor::Retraction::kRest};
};

// A movement's phases as the model will perform them: the preparation the log law gives from each hand's
// place to the stroke's start (the slower arm), the planned stroke, the retraction from the stroke's start
// to where it goes; a movement without arms its lead and return (kLead, kReturn: motor_dispatch.h).
bml::LayoutParams movement_params(const GesturePlan& plan, const Model::Parts& model,
                                  const motor::Agent& agent, const ArmContext& context, bml::LayoutParams p) {
  if (plan.stroke_duration > 0.0) p.stroke = plan.stroke_duration;
  if (plan.arms.empty()) {
    p.preparation = kLead;
    p.retraction = kReturn;
    return p;
  }
  double preparation = 0.0, retraction = 0.0;
  for (const ArmStroke& a : plan.arms) {
    const motor::ArmMcp& mcp = agent.arm(a.arm);
    const int side = side_of(a.arm);
    const Vec3d hand = context.from[side].value_or(mcp.hand_state().position);
    const Vec3d start = a.start_from_current ? hand : a.start;
    preparation = std::max(preparation, motor::preparation_duration(model.trajectory, hand, start));
    retraction =
        std::max(retraction, model.motor.retraction_duration(
                                 start, model.motor.retraction_target(a.arm, context.to[side], start)));
  }
  p.preparation = preparation;
  p.retraction = retraction;
  return p;
}

// An expression's attack, sustain and decay from its keyframed face weights (the strongest frame first
// reached, last held, the last frame), as the engine will play them; `p` unchanged without face keyframes.
bml::LayoutParams expression_params(const GesturePlan& plan, bml::LayoutParams p) {
  for (const KeyframeTrack& track : plan.keyframes) {
    const std::size_t n = track.channels.size();
    if (n == 0) continue;
    std::vector<double> strength(track.times.size(), 0.0);
    for (std::size_t f = 0; f < track.times.size(); ++f) {
      for (std::size_t c = 0; c < n; ++c)
        strength[f] = std::max<double>(strength[f], track.weights[f * n + c]);
    }
    const auto [full, first, last] = bml::full_strength(strength, 1e-6);
    if (full <= 0.0) continue;
    p.attack = track.times[first];
    p.sustain = track.times[last] - track.times[first];
    p.decay = track.end() - track.times[last];
    return p;
  }
  return p;
}

// A feedback element as the engine's event.
Event event_of(const bml::Feedback& f, int utterance) {
  Event e;
  e.kind = Event::Kind::kBmlFeedback;
  e.time = f.global_time;
  e.utterance = utterance;
  e.bml_id = f.id;
  e.text = bml::to_xml(f);
  return e;
}

}  // namespace

void PreparedBlock::warn(const std::string& id, bml::WarningType type, const std::string& message,
                         const spec::SourceLocation& where) {
  diagnostics.push_back({spec::Severity::kWarning, where, message});
  tell(id, type, message);
}

void PreparedBlock::tell(const std::string& id, bml::WarningType type, const std::string& message) {
  warnings.push_back(warning(id, type, message, block.character));
}

bool begins_now(const bml::Block& b) {
  if (b.preplan) return false;
  if (b.composition == bml::Composition::kReplace) return true;
  return b.composition == bml::Composition::kMerge && b.chunk_after.empty() && b.append_after.empty();
}

PreparedBlock BmlBlocks::prepare(std::string_view text, std::string_view file_name, const std::string& voice,
                                 int rate, const motor::Agent& agent, double now) const {
  PreparedBlock p;
  bml::ReadResult read = bml::read(text, file_name, model_.vocabulary);
  const bool readable = read.ok();
  p.diagnostics = std::move(read.diagnostics);
  if (!readable) {
    for (const spec::Diagnostic& d : p.diagnostics) {
      if (d.severity != spec::Severity::kError) continue;
      // A block without an id is named by its input.
      const std::string id = read.block.id.empty() ? std::string(file_name) : read.block.id;
      p.warnings.push_back(
          warning(id, bml::WarningType::kParsingFailure, spec::to_string(d), read.block.character));
      break;
    }
    return p;
  }
  p.readable = true;
  p.block = std::move(read.block);
  const bml::Block& b = p.block;
  const auto warn = [&](const std::string& id, bml::WarningType type, const std::string& message,
                        const spec::SourceLocation& where) { p.warn(id, type, message, where); };
  // A block that begins now may be timed to the sync points of those that run.
  bml::ScheduleContext context;
  if (begins_now(b)) {
    context.block_start = now;
    context.external = [this, now](std::string_view block, std::string_view behavior,
                                   std::string_view sync) -> std::optional<double> {
      for (const Active& a : active_) {
        const bml::BlockFeedback& f = a.feedback;
        if (f.block().id != block) continue;
        if (f.started()) return f.time_of(behavior, sync);
        // Submitted just before and beginning now too: its schedule from now.
        if (!a.held && begins_now(f.block())) {
          const std::optional<double> at = f.schedule().time(f.block(), behavior, sync);
          if (at) return now + *at;
        }
        return std::nullopt;
      }
      return std::nullopt;
    };
  }

  bml::LayoutParams lp;
  lp.seconds_per_word = 60.0 / std::max(rate, 1);
  lp.stroke_offset = model_.production.stroke_offset;
  std::vector<bml::Layout> layouts;
  layouts.reserve(b.behaviors.size());
  const bml::Lexicon lexicon =
      [&](const bml::Behavior& behavior,
          std::vector<spec::Diagnostic>& diagnostics) -> std::optional<spec::Gesture> {
    if (behavior.kind == bml::BehaviorKind::kPointing) {
      const bml::Attribute* name = behavior.attribute("target");
      const bml::Target* target = name != nullptr ? targets_.find(name->value) : nullptr;
      if (target == nullptr) return std::nullopt;  // NO_SUCH_TARGET (below)
      return bml::pointing_form(behavior, target->position, model_.gestuary, model_.body_vocabulary,
                                diagnostics);
    }
    bml::Instance instance = model_.gestuary.instantiate(behavior);
    diagnostics = std::move(instance.diagnostics);
    return std::move(instance.gesture);
  };
  // A rate a change of this block gives one of its speeches: it is synthesized (and planned) at it.
  std::vector<int> rate_of(b.behaviors.size(), 0);
  for (std::size_t i = 0; i < b.behaviors.size(); ++i) {
    if (b.behaviors[i].kind != bml::BehaviorKind::kParameterValueChange) continue;
    std::vector<bml::ScheduleWarning> ignored;  // translate() reports them
    const std::optional<bml::ParameterChange> c = bml::parameter_change(b, i, ignored);
    if (!c || c->parameter != bml::ParameterChange::Parameter::kRate || c->block != b.id) continue;
    for (std::size_t k = 0; k < b.behaviors.size(); ++k) {
      if (b.behaviors[k].id == c->speech) {
        rate_of[k] = static_cast<int>(
            std::lround(std::clamp(c->mean(), double{speech::kMinRate}, double{speech::kMaxRate})));
      }
    }
  }
  bool spoken = false;  // the block speaks
  double words_said = 0.0;
  const std::size_t n = b.behaviors.size();
  std::vector<std::optional<GesturePlan>>& plans = p.plans;
  plans.assign(n, std::nullopt);
  std::vector<std::optional<bml::Layout>> fixed(n);  // the speech's, from its synthesis
  for (std::size_t i = 0; i < n; ++i) {
    const bml::Behavior& behavior = b.behaviors[i];
    if (bml::performance(behavior.kind) == bml::Performance::kSpeech) {
      // Not speech longer than an utterance may be (validation refuses it): no hours of synthesis first.
      const auto words =
          std::count_if(behavior.text.begin(), behavior.text.end(),
                        [](const bml::TextItem& x) { return x.kind == bml::TextItem::Kind::kWord; });
      spoken = spoken || words > 0;
      words_said += static_cast<double>(words);
      if (words > 0 && words_said * lp.seconds_per_word <= kMaxPerformance) {
        fixed[i] = synthesized_layout(behavior, voice, rate_of[i] > 0 ? rate_of[i] : rate,
                                      model_.production.max_hold);
      }
    }
    std::vector<spec::Diagnostic> notes;  // translate() reports them
    std::string why;
    if (const auto form = bml::movement_form(behavior, lexicon, notes, why))
      plans[i] = planned(*form, model_);
  }
  // Twice: first every movement from where the hands are now; then, in the order the first schedule
  // performs them, each arm's later movements from the interim rest its previous one retracted to.
  std::vector<ArmContext> contexts(n);
  for (int pass = 0; pass < 2; ++pass) {
    layouts.clear();
    for (std::size_t i = 0; i < n; ++i) {
      bml::LayoutParams own = lp;
      if (plans[i]) {
        own = movement_params(*plans[i], model_, agent, contexts[i], lp);
        own = expression_params(*plans[i], own);
      }
      layouts.push_back(fixed[i] ? *fixed[i] : bml::estimated_layout(b.behaviors[i], own));
    }
    p.schedule = bml::schedule(b, layouts, context);
    if (pass == 1) break;
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < n; ++i) {
      if (plans[i] && !plans[i]->arms.empty()) order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return p.schedule.behaviors[x].times.front() < p.schedule.behaviors[y].times.front();
    });
    std::array<bool, 2> moved = {false, false};
    for (std::size_t k = 0; k < order.size(); ++k) {
      ArmContext& c = contexts[order[k]];
      for (const ArmStroke& a : plans[order[k]]->arms) {
        const int side = side_of(a.arm);
        if (moved[side]) {
          c.from[side] =
              model_.motor.retraction_target(a.arm, motor::Retraction::kInterimRest, Vec3d::Zero());
        }
        moved[side] = true;
        // Gestures timed in seconds retract to the interim rest while the utterance's phrase is to come.
        if (spoken) c.to[side] = motor::Retraction::kInterimRest;
        for (std::size_t later = k + 1; later < order.size(); ++later) {
          if (plans[order[later]]->uses(a.arm)) c.to[side] = motor::Retraction::kInterimRest;
        }
      }
    }
  }
  for (const bml::ScheduleWarning& w : p.schedule.warnings) warn(w.id, w.type, w.text, w.where);
  for (const bml::ScheduledBehavior& sb : p.schedule.behaviors) {
    for (const double time : sb.times) p.lasts = std::max(p.lasts, time);
  }
  if (!(p.lasts <= kMaxPerformance)) {
    // A block the engine would perform for hours (or never end): refused, as an utterance that long is.
    p.diagnostics.push_back({spec::Severity::kError, b.where,
                             "the block's schedule ends " + std::to_string(static_cast<long long>(p.lasts)) +
                                 " s after its start, past the limit of " +
                                 std::to_string(static_cast<long long>(kMaxPerformance)) + " s per block"});
    return p;
  }

  bml::Translation t = bml::translate(b, p.schedule, lp, lexicon, &targets_);
  for (const bml::ScheduleWarning& w : t.warnings) warn(w.id, w.type, w.text, w.where);
  for (const bml::GazeBehavior& g : t.gazes) {
    const bml::Behavior& behavior = b.behaviors[g.behavior];
    const bml::Target* target = targets_.find(g.target);  // translate() left out the unknown ones
    if (target == nullptr) continue;
    GazeProgram program;
    program.id = behavior.id;
    program.target = target->position;
    program.influence = motor::gaze_influence(g.influence).value_or(motor::GazeInfluence::kNeck);
    program.shift = g.shift;
    program.start = g.start;
    program.ready = g.ready;
    program.relax = g.relax;
    program.end = g.end;
    p.gazes.push_back(std::move(program));
  }
  for (const bml::StanceBehavior& st : t.stances) {
    const bml::Behavior& behavior = b.behaviors[st.behavior];
    const bml::Stance* stance = model_.postures.find(st.stance);
    if (stance == nullptr) {
      const bml::Attribute* a = behavior.attribute("stance.type");
      warn(b.id + ":" + behavior.id, bml::WarningType::kCannotCreateBehavior,
           "coverbal has no stance " + st.stance + " (it takes " + model_.postures.names() +
               "): it is not performed, its sync points follow its schedule",
           a != nullptr ? a->where : behavior.where);
      continue;
    }
    p.stances.push_back({-1, behavior.id, stance, st.start, st.end});
  }
  for (const bml::TransitionBehavior& tr : t.transitions) {
    const bml::Behavior& behavior = b.behaviors[tr.behavior];
    TransitionProgram program{-1, behavior.id, {}, tr.start, tr.end};
    for (const std::string& name : tr.joints) {
      const int joint = model_.skeleton.find(name);
      if (joint >= 0) {
        program.joints.push_back(joint);
        continue;
      }
      const bml::Attribute* a = behavior.attribute("parameter.value");
      warn(b.id + ":" + behavior.id, bml::WarningType::kCannotCreateBehavior,
           "the body has no joint '" + name +
               "' (H-Anim names: skullbase, vc4, r_shoulder, ...): it is not moved",
           a != nullptr ? a->where : behavior.where);
    }
    if (!program.joints.empty()) p.transitions.push_back(std::move(program));
  }
  p.diagnostics.insert(p.diagnostics.end(), t.notes.begin(), t.notes.end());
  p.utterance = std::move(t.utterance);
  p.speech_starts = std::move(t.speech_starts);
  for (const std::size_t i : bml::speech_order(b, p.schedule)) p.speech_rates.push_back(rate_of[i]);
  for (bml::ParameterChange& c : t.changes) {
    if (c.parameter == bml::ParameterChange::Parameter::kVolume) {
      p.volumes.push_back(std::move(c));
    } else if (c.block != b.id) {
      const bml::Behavior& behavior = b.behaviors[c.behavior];
      warn(b.id + ":" + behavior.id, bml::WarningType::kCannotCreateBehavior,
           "coverbal changes the rate of a speech of the same block only (its timing is planned with it): " +
               c.block + ":" + c.speech + "'s is not changed",
           behavior.where);
    } else if (std::abs(c.initial - c.target) > 1e-9) {
      const bml::Behavior& behavior = b.behaviors[c.behavior];
      warn(b.id + ":" + behavior.id, bml::WarningType::kCannotCreateBehavior,
           "a phrase is said at one rate: " + c.speech + " is said at the mean of the change, " +
               std::to_string(static_cast<int>(std::lround(c.mean()))) + " words per minute",
           behavior.where);
    }
  }
  p.tracking = std::move(t.tracking);
  return p;
}

void BmlBlocks::refuse(PreparedBlock block, const std::vector<spec::Diagnostic>& diagnostics, double t,
                       PerformanceLog& log) const {
  if (block.readable) {
    for (const spec::Diagnostic& d : diagnostics) {
      if (d.severity != spec::Severity::kError) continue;
      block.warnings.push_back(warning(block.block.id, bml::WarningType::kCannotCreateBehavior,
                                       spec::to_string(d), block.block.character));
      break;
    }
  }
  for (bml::Feedback& f : block.warnings) {
    f.global_time = t;
    log.push(event_of(f, -1));
  }
}

void BmlBlocks::add(int utterance, PreparedBlock block, const ValidUtterance& valid, double t,
                    PerformanceLog& log) {
  // A movement without arms (a head movement, keyframes of the face or the body) has no motor phases: the
  // clock follows it. One the motor layer has nothing for, or bound to words without arms (the chunk's
  // synchrony places arm movements only), is a warning.
  for (std::size_t i = 0; i < block.tracking.size(); ++i) {
    if (block.tracking[i] != bml::Tracking::kMovement) continue;
    const bml::Behavior& b = block.block.behaviors[i];
    for (std::size_t g = 0; g < valid.spec.gestures.size(); ++g) {
      if (valid.spec.gestures[g].id != b.id) continue;
      // Planned as prepare() planned it (the engine plans the same form the same way).
      const std::optional<GesturePlan>& plan = block.plans[i];
      if (plan && !plan->arms.empty()) continue;
      block.tracking[i] = bml::Tracking::kClock;
      if (!plan || (plan->gaze.empty() && plan->keyframes.empty()) || valid.spec.gestures[g].affiliate) {
        block.warnings.push_back(warning(block.block.id + ":" + b.id, bml::WarningType::kCannotCreateBehavior,
                                         "<" + std::string(bml::to_string(b.kind)) +
                                             "> is not performed: coverbal's motor layer has no program for "
                                             "its form; its sync points follow its schedule",
                                         block.block.character));
      }
    }
  }
  for (bml::Feedback& f : block.warnings) {
    f.global_time = t;
    log.push(event_of(f, utterance));
  }
  for (GazeProgram& g : block.gazes) g.utterance = utterance;
  for (StanceProgram& s : block.stances) s.utterance = utterance;
  for (TransitionProgram& s : block.transitions) s.utterance = utterance;
  const bool held = block.block.preplan;
  std::vector<std::size_t> controls;
  for (std::size_t i = 0; i < block.block.behaviors.size(); ++i) {
    const bml::BehaviorKind k = block.block.behaviors[i].kind;
    if (k == bml::BehaviorKind::kActivate || k == bml::BehaviorKind::kInterrupt) controls.push_back(i);
  }
  active_.push_back({utterance,
                     bml::BlockFeedback(std::move(block.block), std::move(block.schedule),
                                        std::move(block.tracking), model_.production.stroke_offset),
                     std::move(block.gazes), std::move(block.stances), std::move(block.transitions), held,
                     std::move(controls)});
  log.observe(true);
}

void BmlBlocks::frame(double t, PerformanceLog& log, MotorDispatch& dispatch) {
  actions_.clear();
  if (active_.empty()) return;
  log.take_observed(events_);
  out_.clear();
  for (Active& a : active_) {
    const std::size_t before = out_.size();
    for (const Event& e : events_) {
      if (e.utterance != a.utterance) continue;
      if (e.kind == Event::Kind::kError && !a.feedback.started()) {
        // Its planning failed before it began: it ends now (once begun, it ends when what plays has ended).
        Event start = e;
        start.kind = Event::Kind::kUtteranceStart;
        a.feedback.on_event(start, out_);
        Event done = e;
        done.kind = Event::Kind::kUtteranceDone;
        a.feedback.on_event(done, out_);
        continue;
      }
      if (e.kind == Event::Kind::kUtteranceStart) {
        // The block begins: what it interrupts stops, what it starts begins.
        const bml::Block& b = a.feedback.block();
        for (const std::string& target : b.interrupt)
          actions_.push_back({BlockAction::Kind::kInterrupt, target, b.id, {}, {}});
        for (const std::string& target : b.on_start)
          actions_.push_back({BlockAction::Kind::kActivate, target, b.id, {}, {}});
        // Its gazes go to the head, on the engine's clock.
        for (GazeProgram g : a.gazes) {
          g.start += e.time;
          g.ready += e.time;
          g.relax += e.time;
          g.end += e.time;
          dispatch.queue_gaze(g, t, log);
        }
        for (StanceProgram s : a.stances) {
          s.start += e.time;
          s.end += e.time;
          dispatch.queue_stance(s, t, log);
        }
        for (TransitionProgram s : a.transitions) {
          s.start += e.time;
          s.end += e.time;
          dispatch.queue_transition(s, t, log);
        }
      }
      // What fell due before this event goes first: the stream stays in time order.
      a.feedback.on_time(e.time, out_);
      a.feedback.on_event(e, out_);
    }
    a.feedback.on_time(t, out_);
    // Its controls whose start has come.
    if (a.feedback.started()) {
      std::erase_if(a.controls, [&](std::size_t i) {
        if (a.feedback.origin() + a.feedback.schedule().behaviors[i].times.front() > t + 1e-9) return false;
        control(a, i);
        return true;
      });
    }
    emit(a, log, before);
  }
  std::erase_if(active_, [](const Active& a) { return a.feedback.ended(); });
  log.observe(!active_.empty());
}

void BmlBlocks::emit(Active& a, PerformanceLog& log, std::size_t from) {
  log.observe(false);  // the feedback pushed now is not read again
  for (std::size_t k = from; k < out_.size(); ++k) log.push(event_of(out_[k], a.utterance));
  log.observe(true);
}

void BmlBlocks::control(const Active& a, std::size_t i) {
  const bml::Block& block = a.feedback.block();
  const bml::Behavior& b = block.behaviors[i];
  const bml::Attribute* target = b.attribute("target");
  if (target == nullptr) return;  // the reader requires it
  BlockAction action;
  action.kind =
      b.kind == bml::BehaviorKind::kActivate ? BlockAction::Kind::kActivate : BlockAction::Kind::kInterrupt;
  action.target = target->value;
  action.by = block.id + ":" + b.id;
  action.include = ids_of(b, "include");
  action.exclude = ids_of(b, "exclude");
  actions_.push_back(std::move(action));
}

bool BmlBlocks::empty() const {
  return std::all_of(active_.begin(), active_.end(), [](const Active& a) { return a.held; });
}

int BmlBlocks::utterance_of(std::string_view id) const {
  for (const Active& a : active_) {
    if (a.feedback.block().id == id) return a.utterance;
  }
  return -1;
}

void BmlBlocks::activate(int utterance) {
  for (Active& a : active_) {
    if (a.utterance == utterance) a.held = false;
  }
}

const std::string* BmlBlocks::speech_of(int utterance, int local) const {
  for (const Active& a : active_) {
    if (a.utterance != utterance) continue;
    const auto speeches = a.feedback.speeches();
    if (local < 0 || static_cast<std::size_t>(local) >= speeches.size()) return nullptr;
    return &a.feedback.block().behaviors[speeches[static_cast<std::size_t>(local)]].id;
  }
  return nullptr;
}

void BmlBlocks::interrupt(int utterance, const std::function<bool(std::string_view)>& selected, bool whole,
                          const std::string& by, double t, PerformanceLog& log) {
  for (Active& a : active_) {
    if (a.utterance != utterance) continue;
    out_.clear();
    a.feedback.interrupt(selected, whole, by, t, out_);
    if (whole) a.controls.clear();
    emit(a, log, 0);
  }
  std::erase_if(active_, [](const Active& a) { return a.feedback.ended(); });
  log.observe(!active_.empty());
}

int BmlBlocks::chunk_of(int utterance, std::string_view speech) const {
  for (const Active& a : active_) {
    if (a.utterance != utterance) continue;
    const auto speeches = a.feedback.speeches();
    for (std::size_t k = 0; k < speeches.size(); ++k) {
      if (a.feedback.block().behaviors[speeches[k]].id == speech) return static_cast<int>(k);
    }
  }
  return -1;
}

std::vector<std::string> BmlBlocks::blocks() const {
  std::vector<std::string> out;
  for (const Active& a : active_) out.push_back(a.feedback.block().id);
  return out;
}

}  // namespace coverbal::production
