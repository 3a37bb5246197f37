#include "bml_judge/judge.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace coverbal::bml_judge {
namespace {

constexpr double kEpsilon = 1e-6;  // rounding of the times as written in feedback

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

bool is_gesture_like(const Behaviour& b) {
  return (b.ns == kBmlNamespace && (b.name == "gesture" || b.name == "pointing")) ||
         (b.ns == kMurmlNamespace && b.name == "murmlgesture");
}

struct BlockState {
  const Block* block = nullptr;
  const Case* owner = nullptr;
  bool may_stop_early = false;  // interrupted or replaced by another block of the scenario
  std::string stopped_by;
  std::optional<FeedbackItem> start, end;
  std::set<std::string> dropped_behaviours;  // named by a permitted warning
  bool dropped_whole = false;
};

std::string chain_label(const Chain& c) {
  return std::string(c.required ? "required" : "expected") + " timing '" + to_string(c) + "' (" + c.source +
         ")";
}

}  // namespace

std::vector<std::string> default_sync_points(const Behaviour& b) {
  static const std::vector<std::string> seven{"start",     "ready", "strokeStart", "stroke",
                                              "strokeEnd", "relax", "end"};
  static const std::vector<std::string> gaze{"start", "ready", "relax", "end"};
  static const std::vector<std::string> face{"start", "attackPeak", "relax", "end"};
  static const std::vector<std::string> two{"start", "end"};
  if (b.ns == kMurmlNamespace) {
    if (b.name == "murmlgesture") return seven;
    if (b.name == "murmlface") return face;
    return two;
  }
  if (b.ns != kBmlNamespace) return two;
  if (b.name == "gesture" || b.name == "pointing" || b.name == "head") return seven;
  if (b.name == "gaze" || b.name == "posture") return gaze;
  if (b.name == "faceLexeme" || b.name == "faceFacs") return face;
  if (b.name == "speech") {
    std::vector<std::string> s{"start"};
    s.insert(s.end(), b.speech_syncs.begin(), b.speech_syncs.end());
    s.push_back("end");
    return s;
  }
  return two;
}

std::string Verdict::to_string() const {
  std::string s = (passed() ? "PASS " : "FAIL ") + scenario + "\n";
  for (const std::string& f : failures) s += "  failure: " + f + "\n";
  for (const std::string& n : notes) s += "  note: " + n + "\n";
  return s;
}

Verdict judge(const Scenario& scenario, const Feedback& feedback) {
  Verdict v;
  v.scenario = scenario.name;
  auto fail = [&](std::string s) { v.failures.push_back(std::move(s)); };
  auto note = [&](std::string s) { v.notes.push_back(std::move(s)); };

  // The scenario's blocks, and which may stop early.
  std::map<std::string, BlockState> blocks;
  std::vector<std::string> block_order;
  const Case* idless_case = nullptr;
  for (size_t i = 0; i < scenario.cases.size(); ++i) {
    const Case& c = scenario.cases[i];
    for (const Block& b : c.blocks) {
      if (!b.has_id) {
        idless_case = &c;
        continue;
      }
      if (blocks.count(b.id)) {
        fail("two blocks of the scenario have the id '" + b.id + "'; feedback cannot tell them apart");
        continue;
      }
      BlockState& state = blocks[b.id];
      state.block = &b;
      state.owner = &c;
      block_order.push_back(b.id);
    }
  }
  for (const std::string& id : block_order) {
    const Block& b = *blocks[id].block;
    for (const std::string& target : b.interrupts) {
      if (blocks.count(target)) {
        blocks[target].may_stop_early = true;
        blocks[target].stopped_by = "interrupted by " + id;
      }
    }
    if (b.composition == "REPLACE") {
      for (const std::string& earlier : block_order) {
        if (earlier == id) break;
        blocks[earlier].may_stop_early = true;
        blocks[earlier].stopped_by = "replaced by " + id;
      }
    }
  }

  // 2. The stream in globalTime order.
  const FeedbackItem* previous = nullptr;
  for (const FeedbackItem& item : feedback.items) {
    if (std::isnan(item.global_time)) continue;
    if (previous && item.global_time < previous->global_time - kEpsilon) {
      fail(describe(item) + " is sent after " + describe(*previous) +
           ", which is later: feedback must be sent in globalTime order");
    }
    previous = &item;
  }

  // 1. Block progress.
  for (const FeedbackItem& item : feedback.items) {
    if (item.kind != FeedbackKind::kBlockStart && item.kind != FeedbackKind::kBlockEnd) continue;
    auto it = blocks.find(item.block);
    if (it == blocks.end()) {
      fail(describe(item) + " names block '" + item.block + "', which no file of the scenario has");
      continue;
    }
    std::optional<FeedbackItem>& slot =
        item.kind == FeedbackKind::kBlockStart ? it->second.start : it->second.end;
    if (slot) {
      fail(describe(item) + " repeats " + describe(*slot) + ": a block has exactly one start and one end");
    } else {
      slot = item;
    }
  }
  for (const std::string& id : block_order) {
    const BlockState& s = blocks[id];
    if (!s.start) fail("block " + id + " never started: no blockProgress id=\"" + id + ":start\"");
    if (!s.end) {
      fail("block " + id + " never ended: no blockProgress id=\"" + id +
           ":end\" (a dropped, replaced or interrupted block still ends)");
    }
    if (s.start && s.end && s.end->position < s.start->position) {
      fail("block " + id + " ends (" + describe(*s.end) + ") before it starts (" + describe(*s.start) + ")");
    }
  }

  // 5. Warnings (first: a permitted one may excuse a dropped behaviour).
  std::map<const Case*, int> warnings_for;
  for (const FeedbackItem& item : feedback.items) {
    if (item.kind != FeedbackKind::kWarning) continue;
    const Case* owner = nullptr;
    auto it = blocks.find(item.block);
    if (it != blocks.end()) {
      owner = it->second.owner;
    } else if (idless_case) {
      owner = idless_case;
    }
    const bool interrupted =
        item.type == "BEHAVIOR_INTERRUPTED" && it != blocks.end() && it->second.may_stop_early;
    if (!interrupted && (!owner || owner->warnings == WarningExpectation::kNone)) {
      fail("unexpected " + describe(item) + ": " +
           (owner ? owner->path.string() + " expects no warning"
                  : "no block of the scenario is '" + item.block + "'"));
      continue;
    }
    if (owner) ++warnings_for[owner];
    if (it != blocks.end()) {
      if (item.behaviour.empty()) {
        it->second.dropped_whole = true;
      } else {
        it->second.dropped_behaviours.insert(item.behaviour);
      }
    }
  }
  for (const Case& c : scenario.cases) {
    if (c.warnings == WarningExpectation::kExpected && warnings_for[&c] == 0) {
      fail("no warningFeedback for " + c.path.string() + ", which expects one (" + c.warning_reason + ")");
    }
  }

  // 3. Sync points.
  std::map<std::string, std::vector<const FeedbackItem*>> received;  // "block:behaviour" -> in stream order
  for (const FeedbackItem& item : feedback.items) {
    if (item.kind != FeedbackKind::kSyncPoint) continue;
    auto it = blocks.find(item.block);
    if (it == blocks.end()) {
      fail(describe(item) + " names block '" + item.block + "', which no file of the scenario has");
      continue;
    }
    const auto& behaviours = it->second.block->behaviours;
    if (std::none_of(behaviours.begin(), behaviours.end(),
                     [&](const Behaviour& b) { return b.id == item.behaviour; })) {
      fail(describe(item) + " names behaviour '" + item.behaviour + "', which block " + item.block +
           " has not");
      continue;
    }
    received[item.block + ":" + item.behaviour].push_back(&item);
  }
  // Which sync points were excused (so that timing on them is not judged).
  std::set<std::string> excused;
  std::map<std::string, const FeedbackItem*> sync_points;  // "block:behaviour:sync" -> the one received
  for (const std::string& id : block_order) {
    const BlockState& s = blocks[id];
    for (const Behaviour& b : s.block->behaviours) {
      const std::string key = id + ":" + b.id;
      const std::vector<std::string> expected = default_sync_points(b);
      const std::vector<const FeedbackItem*>& got = received[key];
      std::vector<int> order;  // table index of each received, in stream order
      std::set<std::string> seen;
      for (const FeedbackItem* item : got) {
        const auto at = std::find(expected.begin(), expected.end(), item->sync);
        if (at == expected.end()) {
          fail(describe(*item) + ": '" + item->sync + "' is not a sync point of " + b.name + " " + key +
               " (its sync points: " + join(expected) + ")");
          continue;
        }
        if (!seen.insert(item->sync).second) {
          fail(describe(*item) + " arrives a second time: each sync point is reported exactly once");
          continue;
        }
        order.push_back(static_cast<int>(at - expected.begin()));
        sync_points[key + ":" + item->sync] = item;
        if (s.start && item->position < s.start->position) {
          fail(describe(*item) + " is sent before its block starts (" + describe(*s.start) + ")");
        }
        if (s.end && item->position > s.end->position) {
          fail(describe(*item) + " is sent after its block ends (" + describe(*s.end) + ")");
        }
        if (s.start && s.end &&
            (item->global_time < s.start->global_time - kEpsilon ||
             item->global_time > s.end->global_time + kEpsilon)) {
          fail(describe(*item) + " lies outside its block's globalTime " + fmt(s.start->global_time) + ".." +
               fmt(s.end->global_time));
        }
        if (item->time < -kEpsilon) fail(describe(*item) + " has a negative time: nothing starts before 0");
        if (s.start &&
            std::abs(item->time - (item->global_time - s.start->global_time)) > kTolerance + kEpsilon) {
          fail(describe(*item) + ": time should be globalTime - the block's start globalTime (" +
               fmt(item->global_time - s.start->global_time) + ") within " + fmt(kTolerance) + " s");
        }
      }
      for (size_t i = 1; i < order.size(); ++i) {
        if (order[i] < order[i - 1]) {
          fail(key + ":" + expected[order[i]] + " is sent after " + key + ":" + expected[order[i - 1]] +
               "; the order is " + join(expected));
        }
      }
      // Times non-decreasing in table order.
      const FeedbackItem* last = nullptr;
      for (const std::string& sync : expected) {
        auto it = sync_points.find(key + ":" + sync);
        if (it == sync_points.end()) continue;
        if (last && it->second->time < last->time - kEpsilon) {
          fail(describe(*it->second) + " comes before " + describe(*last) + " in time; " + join(expected) +
               " must be non-decreasing");
        }
        last = it->second;
      }
      std::vector<std::string> missing;
      for (const std::string& sync : expected) {
        if (!seen.count(sync)) missing.push_back(sync);
      }
      if (missing.empty()) continue;
      const bool dropped = s.dropped_whole || s.dropped_behaviours.count(b.id);
      bool prefix = true;
      for (size_t i = 0; i < order.size(); ++i) prefix = prefix && order[i] == static_cast<int>(i);
      if (dropped && got.empty()) {
        note(key + " was not performed; a permitted warning names it (dropped)");
      } else if (s.may_stop_early && prefix && order.size() + missing.size() == expected.size()) {
        note(key + " stopped " +
             (order.empty() ? "before it started" : "after " + expected[order.size() - 1]) +
             "; its block was " + s.stopped_by);
      } else {
        fail(key + " (" + b.name + ", " + s.owner->path.string() + ":" + std::to_string(b.line) +
             ") misses sync point(s) " + join(missing) + "; every one of " + join(expected) +
             " must be reported once" + (dropped ? " (a dropped behaviour reports none)" : ""));
        continue;
      }
      for (const std::string& sync : missing) excused.insert(key + ":" + sync);
    }
  }

  // 4. Timing.
  std::vector<std::pair<const Case*, Chain>> chains;
  for (const Case& c : scenario.cases) {
    if (!c.timing_correction.empty()) note(c.path.string() + ": " + c.timing_correction);
    for (const Chain& ch : c.timing) chains.emplace_back(&c, ch);
  }
  for (const Case& c : scenario.cases) {
    for (const Block& b : c.blocks) {
      if (b.chunk_after.empty() || !blocks.count(b.chunk_after)) continue;
      const Block& a = *blocks[b.chunk_after].block;
      const Behaviour* last = nullptr;
      const Behaviour* first = nullptr;
      for (const Behaviour& x : a.behaviours) {
        if (is_gesture_like(x)) last = &x;
      }
      for (const Behaviour& x : b.behaviours) {
        if (is_gesture_like(x) && !first) first = &x;
      }
      if (!last || !first) continue;
      const std::string text = a.id + ":" + last->id + ":relax = " + b.id + ":" + first->id + ":start";
      for (Chain& ch :
           parse_timing_line(text, b.id, true,
                             c.path.string() + " bmla:chunkAfter=\"" + a.id +
                                 "\" (the next chunk's gesture begins as the previous one relaxes)")) {
        chains.emplace_back(&c, std::move(ch));
      }
    }
  }
  for (const auto& [c, chain] : chains) {
    const std::string own = c->own_block();
    bool cross = false;
    std::string not_judged;
    std::vector<double> values;
    for (const Term& t : chain.terms) {
      if (!t.is_number && t.ref.block != own) cross = true;
    }
    for (const Term& t : chain.terms) {
      if (t.is_number) {
        if (!cross) {
          values.push_back(t.number);
        } else if (blocks.count(own) && blocks[own].start) {
          values.push_back(blocks[own].start->global_time + t.number);
        } else {
          not_judged = "block " + own + " has no start to measure " + t.text + " from";
          break;
        }
        continue;
      }
      const std::string key = t.ref.block + ":" + t.ref.behaviour;
      const std::string point = key + ":" + t.ref.sync;
      auto bit = blocks.find(t.ref.block);
      if (bit == blocks.end()) {
        note("case defect, not judged: " + chain_label(chain) + " names block '" + t.ref.block +
             "', which the scenario has not");
        not_judged = "-";
        break;
      }
      const auto& bs = bit->second.block->behaviours;
      const auto beh =
          std::find_if(bs.begin(), bs.end(), [&](const Behaviour& b) { return b.id == t.ref.behaviour; });
      if (beh == bs.end()) {
        note("case defect, not judged: " + chain_label(chain) + " names " + key + ", but block " +
             t.ref.block + " has no behaviour '" + t.ref.behaviour + "'");
        not_judged = "-";
        break;
      }
      const std::vector<std::string> syncs = default_sync_points(*beh);
      if (std::find(syncs.begin(), syncs.end(), t.ref.sync) == syncs.end()) {
        note("case defect, not judged: " + chain_label(chain) + " names " + point + ", not a sync point of " +
             beh->name + " (" + join(syncs) + ")");
        not_judged = "-";
        break;
      }
      auto sp = sync_points.find(point);
      if (sp == sync_points.end()) {
        if (excused.count(point)) {
          note(chain_label(chain) + " not judged: " + point + " was excused above");
          not_judged = "-";
        } else {
          not_judged = point + " never arrived";
        }
        break;
      }
      values.push_back((cross ? sp->second->global_time : sp->second->time) + t.offset);
    }
    if (not_judged == "-") continue;
    if (!not_judged.empty()) {
      fail("cannot check " + chain_label(chain) + ": " + not_judged);
      continue;
    }
    auto measured = [&](size_t i) {
      const Term& t = chain.terms[i];
      return t.is_number ? t.text : t.text + " is " + fmt(values[i]) + (cross ? " (globalTime)" : "");
    };
    // Adjacent relations, and every pair of a run of '='.
    size_t run_begin = 0;
    for (size_t i = 0; i + 1 < chain.terms.size(); ++i) {
      const Relation r = chain.relations[i];
      if (r == Relation::kEqual) {
        for (size_t j = run_begin; j <= i; ++j) {
          const double off = values[i + 1] - values[j];
          if (std::abs(off) > kTolerance + kEpsilon) {
            fail(chain_label(chain) + " fails: " + measured(j) + ", " + measured(i + 1) + ": off by " +
                 fmt(std::abs(off)) + " s (tolerance " + fmt(kTolerance) + " s)");
          }
        }
      } else {
        run_begin = i + 1;
        const bool holds = r == Relation::kLess ? values[i] < values[i + 1] : values[i] > values[i + 1];
        if (!holds) {
          fail(chain_label(chain) + " fails: " + measured(i) + ", " + measured(i + 1) + ": '" +
               (r == Relation::kLess ? "<" : ">") + "' does not hold");
        }
      }
    }
  }
  return v;
}

}  // namespace coverbal::bml_judge
