#include "bml/translate.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace coverbal::bml {

namespace {

// The time tag of the speech mark a movement's stroke is tied to, if its `stroke` attribute names a mark of
// one of the spoken speeches of this block with no offset; "" otherwise.
std::string stroke_mark(const Behavior& b, const Block& block, const std::vector<std::size_t>& spoken) {
  for (const SyncAttribute& a : b.timing) {
    if (a.sync != "stroke") continue;
    const SyncRef& r = a.ref;
    if (!r.block.empty() || r.offset != 0.0) return "";
    for (const std::size_t i : spoken) {
      const Behavior& speech = block.behaviors[i];
      if (speech.id != r.behavior) continue;
      for (const TextItem& t : speech.text) {
        if (t.kind == TextItem::Kind::kSync && t.text == r.sync) return speech_mark(speech.id, r.sync);
      }
    }
    return "";
  }
  return "";
}

// Index of the time tag `id` among the utterance's tokens.
std::size_t tag_index(const std::vector<spec::Token>& tokens, const std::string& id) {
  for (std::size_t k = 0; k < tokens.size(); ++k) {
    if (tokens[k].kind == spec::Token::Kind::kTimeTag && tokens[k].text == id) return k;
  }
  return tokens.size();
}

// A time tag closing the first word after tag `onset`, inserted if none is there; its id, or "" when no word
// follows the mark in its phrase.
std::string tag_after_next_word(std::vector<spec::Token>& tokens, const std::string& onset) {
  std::size_t k = tag_index(tokens, onset) + 1;
  while (k < tokens.size() && tokens[k].kind != spec::Token::Kind::kWord) {
    if (tokens[k].chunkborder) return "";  // the mark ends its speech
    ++k;
  }
  if (k >= tokens.size()) return "";
  ++k;
  if (k < tokens.size() && tokens[k].kind == spec::Token::Kind::kTimeTag && !tokens[k].chunkborder)
    return tokens[k].text;
  spec::Token t;
  t.kind = spec::Token::Kind::kTimeTag;
  t.text = onset + ".affiliate";
  t.where = tokens[k - 1].where;
  tokens.insert(tokens.begin() + static_cast<std::ptrdiff_t>(k), t);
  return t.text;
}

bool has_words(const Behavior& b) {
  return std::any_of(b.text.begin(), b.text.end(),
                     [](const TextItem& t) { return t.kind == TextItem::Kind::kWord; });
}

// A gaze of the block at its scheduled times.
GazeBehavior gaze_of(const Block& block, std::size_t i, const ScheduledBehavior& s) {
  const Behavior& b = block.behaviors[i];
  GazeBehavior g;
  g.behavior = i;
  g.shift = b.kind == BehaviorKind::kGazeShift;
  if (const Attribute* a = b.attribute("target")) g.target = a->value;
  const Attribute* influence = b.attribute("influence");
  g.influence = influence != nullptr ? influence->value : "NECK";
  g.start = s.times.front();
  g.end = s.times.back();
  g.ready = g.shift ? g.end : s.times[1];
  g.relax = g.shift ? g.end : s.times[2];
  return g;
}

// The eyes look at one target at a time: in start order, a gaze that starts together with one kept is left
// out; one that starts while a kept gaze still runs cuts that one off.
void settle_gazes(const Block& block, std::vector<GazeBehavior> all, Translation& out) {
  std::stable_sort(all.begin(), all.end(),
                   [](const GazeBehavior& x, const GazeBehavior& y) { return x.start < y.start; });
  const auto name = [&](const GazeBehavior& x) { return block.id + ":" + block.behaviors[x.behavior].id; };
  const auto where = [&](const GazeBehavior& x) { return block.behaviors[x.behavior].where; };
  for (GazeBehavior& g : all) {
    const GazeBehavior* previous = out.gazes.empty() ? nullptr : &out.gazes.back();
    if (previous != nullptr && std::abs(previous->start - g.start) < 1e-9) {
      out.warnings.push_back(
          {WarningType::kCannotCreateBehavior, name(g),
           "starts with " + name(*previous) + ", and the eyes look at one target at a time: it is left out",
           where(g)});
      continue;
    }
    if (previous != nullptr && !previous->shift && g.start < previous->end) {
      out.warnings.push_back({WarningType::kBehaviorInterrupted, name(*previous),
                              "is cut off " + std::to_string(g.start) + " s into the block by " + name(g) +
                                  " (the eyes look at one target at a time)",
                              where(*previous)});
    }
    out.gazes.push_back(std::move(g));
  }
}

// Every keyframing of a constraint tree.
void keyframings(spec::Constraint& c, std::vector<spec::Keyframing*>& out) {
  if (c.keyframing) out.push_back(&*c.keyframing);
  for (spec::Constraint& child : c.children) keyframings(child, out);
}

// A face lexeme's keyframes moved onto its schedule (seconds after its start): its first frame at 0, its
// first frame at full strength at `peak`, its last one at full strength at `relax`, its last frame at `end`,
// the frames between them in proportion. A shift (no relax: relax = end = peak) keeps the expression: the
// frames after the first at full strength are left out. Each keyframing becomes one phase.
void retime_lexeme(spec::Gesture& g, double peak, double relax, double end, bool shift) {
  if (!g.constraints) return;
  std::vector<spec::Keyframing*> all;
  keyframings(*g.constraints, all);
  for (spec::Keyframing* k : all) {
    std::vector<spec::Frame> frames;
    double offset = 0.0;
    for (spec::Phase& p : k->phases) {
      for (spec::Frame& f : p.frames) {
        f.time += offset;
        frames.push_back(std::move(f));
      }
      if (!p.frames.empty()) offset = frames.back().time;
    }
    if (frames.empty()) continue;
    std::vector<double> strength;
    for (const spec::Frame& f : frames) {
      double m = 0.0;
      for (const spec::PostureEntry& e : f.posture) {
        for (const double v : e.values) m = std::max(m, std::abs(v));
      }
      strength.push_back(m);
    }
    const FullStrength strongest = full_strength(strength, 1e-9);
    const std::size_t first = strongest.first, last = strongest.last;
    const double t0 = frames.front().time, tp = frames[first].time, tr = frames[last].time,
                 te = frames.back().time;
    if (shift) frames.resize(first + 1);
    const auto map = [](double t, double a, double b, double x, double y) {
      return b > a ? x + (t - a) / (b - a) * (y - x) : x;
    };
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const double t = frames[i].time;
      double m = 0.0;
      if (i <= first) {
        m = map(t, t0, tp, 0.0, peak);
      } else if (!shift && i <= last) {
        m = map(t, tp, tr, peak, relax);
      } else {
        m = map(t, tr, te, relax, end);
      }
      // Frames stay in order and apart (one at the same time as another would be dropped).
      if (i > 0) m = std::max(m, frames[i - 1].time + 1e-4);
      frames[i].time = m;
    }
    k->phases.assign(1, spec::Phase{});
    k->phases.front().frames = std::move(frames);
  }
}

}  // namespace

std::vector<std::size_t> speech_order(const Block& block, const Schedule& schedule) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < block.behaviors.size(); ++i) {
    const Behavior& b = block.behaviors[i];
    if (performance(b.kind) == Performance::kSpeech && has_words(b)) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return schedule.behaviors[x].times.front() < schedule.behaviors[y].times.front();
  });
  return order;
}

std::string speech_mark(std::string_view speech, std::string_view sync) {
  std::string tag(speech);
  tag += ':';
  tag += sync;
  return tag;
}

std::optional<SpeechMark> speech_mark_of(std::string_view tag) {
  const std::size_t colon = tag.find(':');
  if (colon == std::string_view::npos) return std::nullopt;
  return SpeechMark{tag.substr(0, colon), tag.substr(colon + 1)};
}

Performance performance(BehaviorKind k) {
  switch (k) {
    case BehaviorKind::kSpeech:
      return Performance::kSpeech;
    case BehaviorKind::kGesture:
    case BehaviorKind::kPointing:
    case BehaviorKind::kHead:
    case BehaviorKind::kFaceLexeme:
    case BehaviorKind::kFaceShift:
    case BehaviorKind::kMurmlGesture:
    case BehaviorKind::kMurmlFace:
      return Performance::kMovement;
    case BehaviorKind::kGaze:
    case BehaviorKind::kGazeShift:
      return Performance::kGaze;
    case BehaviorKind::kPostureShift:
      return Performance::kStance;
    case BehaviorKind::kWait:
      return Performance::kClock;
    case BehaviorKind::kActivate:
    case BehaviorKind::kInterrupt:
      return Performance::kControl;
    case BehaviorKind::kParameterValueChange:
      return Performance::kChange;
    case BehaviorKind::kTransition:
      return Performance::kTransition;
    default:
      return Performance::kNotPerformed;
  }
}

std::string_view describe(Performance p) {
  switch (p) {
    case Performance::kSpeech:
      return "spoken, its `<sync>` marks sample-exact: each speech of a block its own phrase, where the "
             "schedule puts it (one voice: a speech that would overlap the one before waits for it, a "
             "warning)";
    case Performance::kMovement:
      return "performed by the motor layer as a MURML gesture: a lexeme of the gestuary, its own MURML, or "
             "pointing's form (arms, head, keyframed postures, the face's expressions)";
    case Performance::kGaze:
      return "a gaze program of the head at a scene target, turning as much of the body as its influence "
             "says";
    case Performance::kStance:
      return "the body blends from start to end into its `<stance>` (the stances of data/bml/postures.json) "
             "and holds it; `<pose>` is not performed (a warning)";
    case Performance::kClock:
      return "nothing moves: its sync points come on the clock";
    case Performance::kChange:
      return "changes a speech's `volume` (percent of the voice's level, sample by sample from its start; "
             "the target value stays) or `rate` (words per minute: a speech of the same block is said at "
             "the trajectory's mean), of its block or of one that runs; trajectory linear or instant; "
             "another parameter is a warning";
    case Performance::kTransition:
      return "the joints its `<bmlt:parameter name=\"joints\">` names hold the pose they have at its start "
             "and blend (slerp, smoothly) into what coverbal's motor programs make of them by its end: the "
             "next behaviour takes them over without a jump (every class so; without joints, or with a "
             "joint the body lacks, a warning)";
    case Performance::kControl:
      return "at its start the engine stops its target block (interrupt: every behaviour, or those "
             "`include` names, or all but those `exclude` names) or starts its preplanned target (activate); "
             "its sync points come on the clock";
    case Performance::kNotPerformed:
      break;
  }
  return "not performed yet: a warning (CANNOT_CREATE_BEHAVIOR), its sync points follow its schedule";
}

std::optional<spec::Gesture> movement_form(const Behavior& b, const Lexicon& lexicon,
                                           std::vector<spec::Diagnostic>& notes, std::string& why) {
  if (performance(b.kind) != Performance::kMovement) {
    why = "coverbal does not perform <" + std::string(to_string(b.kind)) +
          "> yet; its sync points follow its schedule";
    return std::nullopt;
  }
  std::optional<spec::Gesture> g;
  if (b.murml) {
    g = *b.murml;
  } else if (lexicon) {
    std::vector<spec::Diagnostic> diagnostics;
    g = lexicon(b, diagnostics);
    if (!g) {
      why = diagnostics.empty() ? "no gesture for it" : diagnostics.front().message;
      return std::nullopt;
    }
    notes.insert(notes.end(), diagnostics.begin(), diagnostics.end());
  } else {
    why = "coverbal has no gestuary for <" + std::string(to_string(b.kind)) +
          "> lexemes yet; its sync points follow its schedule";
    return std::nullopt;
  }
  g->id = b.id;
  g->behavior_id = b.id;
  g->affiliate.reset();
  g->timing.reset();
  return g;
}

Translation translate(const Block& block, const Schedule& schedule, const LayoutParams& params,
                      const Lexicon& lexicon, const Targets* targets) {
  Translation out;
  out.utterance.file = block.file;
  out.utterance.kind = spec::DocumentKind::kBml;
  const std::size_t n = block.behaviors.size();
  out.tracking.assign(n, Tracking::kClock);
  out.gesture.assign(n, -1);
  auto leave_out = [&](const Behavior& b, std::string why) {
    out.warnings.push_back(
        {WarningType::kCannotCreateBehavior, block.id + ":" + b.id, std::move(why), b.where});
  };

  // Each speech one phrase, in the order they are spoken, its marks and its end (a tag after its last word,
  // the border to the next) held to the schedule's times.
  const std::vector<std::size_t> spoken = speech_order(block, schedule);
  for (std::size_t k = 0; k < spoken.size(); ++k) {
    const std::size_t i = spoken[k];
    const Behavior& b = block.behaviors[i];
    const ScheduledBehavior& s = schedule.behaviors[i];
    if (k > 0) {
      const std::size_t before = spoken[k - 1];
      const Behavior& previous = block.behaviors[before];
      const double previous_end = schedule.behaviors[before].times.back();
      if (s.times.front() < previous_end - 1e-6) {
        out.warnings.push_back(
            {WarningType::kImpossibleToSchedule, block.id + ":" + b.id,
             "starts " + std::to_string(s.times.front()) + " s into the block, while " + previous.id +
                 " speaks (until " + std::to_string(previous_end) +
                 " s): one voice says one phrase at a time, so it begins when that one ends",
             b.where});
      }
    }
    out.tracking[i] = Tracking::kSpeech;
    out.utterance.kind = spec::DocumentKind::kUtterance;
    out.speech_starts.push_back(s.times.front());
    const auto from_start = [&](std::string_view point) -> std::optional<double> {
      const auto it = std::find(s.sync_points.begin(), s.sync_points.end(), point);
      if (it == s.sync_points.end()) return std::nullopt;
      return s.times[static_cast<std::size_t>(it - s.sync_points.begin())] - s.times.front();
    };
    for (const TextItem& t : b.text) {
      spec::Token token;
      const bool word = t.kind == TextItem::Kind::kWord;
      token.kind = word ? spec::Token::Kind::kWord : spec::Token::Kind::kTimeTag;
      token.text = word ? t.text : speech_mark(b.id, t.text);
      token.where = t.where;
      if (!word) token.at = from_start(t.text);
      out.utterance.tokens.push_back(std::move(token));
    }
    spec::Token end;
    end.kind = spec::Token::Kind::kTimeTag;
    end.text = speech_mark(b.id, kSpeechEnd);
    end.chunkborder = k + 1 < spoken.size();
    end.where = b.where;
    end.at = s.times.back() - s.times.front();
    out.utterance.tokens.push_back(std::move(end));
  }

  std::vector<GazeBehavior> gazes;
  for (std::size_t i = 0; i < n; ++i) {
    const Behavior& b = block.behaviors[i];
    const Performance how = performance(b.kind);
    if (how == Performance::kSpeech || how == Performance::kClock || how == Performance::kControl) continue;
    if (how == Performance::kTransition) {
      TransitionBehavior tr{i, {}, schedule.behaviors[i].times.front(), schedule.behaviors[i].times.back()};
      const Attribute* name = b.attribute("parameter.name");
      const Attribute* value = b.attribute("parameter.value");
      if (name != nullptr && name->value == "joints" && value != nullptr) tr.joints = id_list(value->value);
      if (tr.joints.empty()) {
        leave_out(b,
                  "its <bmlt:parameter name=\"joints\"> names no joints: nothing moves (its sync points "
                  "follow its schedule)");
        continue;
      }
      out.transitions.push_back(std::move(tr));
      continue;
    }
    if (how == Performance::kChange) {
      if (auto c = parameter_change(block, i, out.warnings, &schedule)) out.changes.push_back(std::move(*c));
      continue;
    }
    if (schedule.behaviors[i].too_short) continue;  // the schedule's warning says it is not performed
    const bool aims = how == Performance::kGaze || b.kind == BehaviorKind::kPointing;
    if (const Attribute* target = aims && targets ? b.attribute("target") : nullptr;
        target != nullptr && targets->find(target->value) == nullptr) {
      out.warnings.push_back({WarningType::kNoSuchTarget, block.id + ":" + b.id,
                              "unknown target '" + target->value + "': the scene has " + targets->names() +
                                  " (Engine::set_target adds one); the " + std::string(to_string(b.kind)) +
                                  " is left out, its sync points follow its schedule",
                              target->where});
      continue;
    }
    if (how == Performance::kStance) {
      const ScheduledBehavior& sb = schedule.behaviors[i];
      if (b.attribute("pose.part") != nullptr || b.attribute("pose.lexeme") != nullptr) {
        out.warnings.push_back({WarningType::kCannotCreateBehavior, block.id + ":" + b.id,
                                "its <pose> is not performed (coverbal takes stances only)", b.where});
      }
      const Attribute* stance = b.attribute("stance.type");
      if (stance == nullptr) continue;
      out.stances.push_back({i, stance->value, sb.times.front(), sb.times.back()});
      continue;
    }
    if (how == Performance::kGaze) {
      gazes.push_back(gaze_of(block, i, schedule.behaviors[i]));
      continue;
    }
    std::string why;
    std::optional<spec::Gesture> g = movement_form(b, lexicon, out.notes, why);
    if (!g) {
      leave_out(b, why);
      continue;
    }
    const ScheduledBehavior& s = schedule.behaviors[i];
    // Arms only: the paper's synchrony of a chunk places arm movements; head and face follow the schedule.
    const bool arms = b.kind == BehaviorKind::kGesture || b.kind == BehaviorKind::kPointing ||
                      b.kind == BehaviorKind::kMurmlGesture;
    const std::string mark = arms ? stroke_mark(b, block, spoken) : "";
    std::string end;
    if (!mark.empty()) end = tag_after_next_word(out.utterance.tokens, mark);
    if (!end.empty()) {
      g->affiliate = spec::Affiliate{mark, end, "", b.where};
    } else {
      // From strokeStart to relax: the stroke, then its hold.
      const auto at = [&](std::string_view point, double otherwise) {
        const auto it = std::find(s.sync_points.begin(), s.sync_points.end(), point);
        return it == s.sync_points.end() ? otherwise
                                         : s.times[static_cast<std::size_t>(it - s.sync_points.begin())];
      };
      const double onset = at("strokeStart", s.times.front());
      const double relax = at("relax", s.times.back());
      if (b.kind == BehaviorKind::kFaceLexeme || b.kind == BehaviorKind::kFaceShift ||
          b.kind == BehaviorKind::kMurmlFace) {
        // An expression: its keyframes from its start to its end (a lexeme's moved onto the schedule).
        const double start = s.times.front(), end = s.times.back();
        if (!b.murml) {
          const bool shift = b.kind == BehaviorKind::kFaceShift;
          retime_lexeme(*g, (shift ? end : at("attackPeak", end)) - start, (shift ? end : relax) - start,
                        end - start, shift);
        }
        g->timing = spec::Timing{start, std::max(end, start + 1e-3), b.where};
      } else {
        g->timing = spec::Timing{onset, std::max(relax, onset + params.stroke * 0.5), b.where};
      }
    }
    out.tracking[i] = Tracking::kMovement;
    out.gesture[i] = static_cast<int>(out.utterance.gestures.size());
    out.utterance.gestures.push_back(std::move(*g));
  }
  settle_gazes(block, std::move(gazes), out);
  return out;
}

}  // namespace coverbal::bml
