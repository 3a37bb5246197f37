#include "bml/schedule.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <unordered_map>
#include <utility>

namespace coverbal::bml {
namespace {

constexpr double kEpsilon = 1e-9;

// The sync points of every behaviour, numbered together: node = first[b] + k.
struct Nodes {
  std::vector<std::vector<std::string>> names;  // per behaviour
  std::vector<int> first;                       // per behaviour
  std::vector<int> behavior_of;                 // per node
  int count = 0;

  explicit Nodes(const Block& block) {
    for (std::size_t b = 0; b < block.behaviors.size(); ++b) {
      names.push_back(block.behaviors[b].sync_points());
      first.push_back(count);
      count += static_cast<int>(names.back().size());
      behavior_of.resize(static_cast<std::size_t>(count), static_cast<int>(b));
    }
  }
  std::optional<int> node(int b, std::string_view sync) const {
    const auto& n = names[static_cast<std::size_t>(b)];
    const auto it = std::find(n.begin(), n.end(), sync);
    if (it == n.end()) return std::nullopt;
    return first[static_cast<std::size_t>(b)] + static_cast<int>(it - n.begin());
  }
};

// Sync points tied to one time, with offsets: t(node) = t(root) + offset. A class may be timed (anchored).
class Classes {
 public:
  explicit Classes(int n)
      : parent_(static_cast<std::size_t>(n)),
        offset_(static_cast<std::size_t>(n), 0.0),
        anchor_(static_cast<std::size_t>(n)) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  // The root of n's class and t(n) - t(root).
  std::pair<int, double> find(int n) {
    double d = 0.0;
    int r = n;
    while (parent_[idx(r)] != r) {
      d += offset_[idx(r)];
      r = parent_[idx(r)];
    }
    // Path compression: point every node on the way at the root, with its whole offset.
    double rest = d;
    for (int m = n; parent_[idx(m)] != m;) {
      const int next = parent_[idx(m)];
      const double own = offset_[idx(m)];
      parent_[idx(m)] = r;
      offset_[idx(m)] = rest;
      rest -= own;
      m = next;
    }
    return {r, d};
  }

  // t(a) = t(b) + d. False (nothing changed) when it contradicts what is known.
  bool equal(int a, int b, double d) {
    const auto [ra, da] = find(a);
    const auto [rb, db] = find(b);
    if (ra == rb) return std::abs(da - (db + d)) <= kEpsilon;
    // t(ra) = t(a) - da = t(b) + d - da = t(rb) + db + d - da.
    const double link = db + d - da;
    if (anchor_[idx(ra)] && anchor_[idx(rb)] &&
        std::abs(*anchor_[idx(ra)] - (*anchor_[idx(rb)] + link)) > kEpsilon) {
      return false;
    }
    if (anchor_[idx(ra)] && !anchor_[idx(rb)]) anchor_[idx(rb)] = *anchor_[idx(ra)] - link;
    parent_[idx(ra)] = rb;
    offset_[idx(ra)] = link;
    return true;
  }

  // t(a) = v. False (nothing changed) when it contradicts what is known.
  bool at(int a, double v) {
    const auto [r, d] = find(a);
    auto& anchor = anchor_[idx(r)];
    if (anchor) return std::abs(*anchor + d - v) <= kEpsilon;
    anchor = v - d;
    return true;
  }

  std::optional<double> time(int n) {
    const auto [r, d] = find(n);
    if (!anchor_[idx(r)]) return std::nullopt;
    return *anchor_[idx(r)] + d;
  }

  // Marks the classes timed now as fixed: by the block's numbers (and the context), before any behaviour
  // is placed.
  void fix() {
    fixed_.assign(parent_.size(), false);
    for (std::size_t n = 0; n < parent_.size(); ++n) {
      if (parent_[n] == static_cast<int>(n) && anchor_[n]) fixed_[n] = true;
    }
  }
  bool fixed(int n) {
    const int r = find(n).first;
    return idx(r) < fixed_.size() && fixed_[idx(r)];
  }

 private:
  static std::size_t idx(int n) { return static_cast<std::size_t>(n); }
  std::vector<int> parent_;
  std::vector<double> offset_;
  std::vector<std::optional<double>> anchor_;
  std::vector<bool> fixed_;
};

std::string qualified(const Block& block, std::string_view behavior) {
  std::string id = block.id;
  if (!behavior.empty()) {
    id += ':';
    id += behavior;
  }
  return id;
}

std::string describe(const SyncRef& ref) {
  if (ref.is_time()) return std::to_string(ref.offset);
  std::string s = ref.block.empty() ? "" : ref.block + ":";
  return s + ref.behavior + ":" + ref.sync;
}

class Scheduler {
 public:
  Scheduler(const Block& block, std::span<const Layout> layouts, const ScheduleContext& context)
      : block_(block), context_(context), nodes_(block), classes_(nodes_.count) {
    for (std::size_t b = 0; b < block.behaviors.size(); ++b) {
      index_.emplace(block.behaviors[b].id, static_cast<int>(b));
      const std::size_t segments = nodes_.names[b].size() - 1;
      if (b < layouts.size() && layouts[b].segments.size() == segments) {
        layouts_.push_back(layouts[b]);
      } else {
        warn(WarningType::kImpossibleToSchedule, block.behaviors[b].id,
             "no timing is known for this behaviour's sync points; they are taken as one moment",
             block.behaviors[b].where);
        layouts_.push_back(Layout{std::vector<Segment>(segments, Segment{0.0, 0.0, 0.0})});
      }
    }
  }

  Schedule run() {
    constrain();
    place_all();
    shift();
    return std::move(result_);
  }

 private:
  // A reference resolved: a node of this block, or a time from the block's start.
  struct Member {
    std::optional<int> node;
    double time = 0.0;  // when !node
    double offset = 0.0;
  };

  void warn(WarningType type, std::string_view behavior, std::string text,
            const spec::SourceLocation& where) {
    result_.warnings.push_back({type, qualified(block_, behavior), std::move(text), where});
  }

  std::optional<Member> resolve(const SyncRef& ref, std::string_view owner) {
    if (ref.is_time()) return Member{std::nullopt, ref.offset, 0.0};
    if (!ref.block.empty() && ref.block != block_.id) {
      std::optional<double> t;
      if (context_.external) t = context_.external(ref.block, ref.behavior, ref.sync);
      if (!t) {
        warn(WarningType::kImpossibleToSchedule, owner,
             "refers to " + describe(ref) + ", which is not scheduled; the reference is left out", ref.where);
        return std::nullopt;
      }
      return Member{std::nullopt, *t - context_.block_start + ref.offset, 0.0};
    }
    const auto it = index_.find(ref.behavior);
    if (it == index_.end()) {
      warn(WarningType::kImpossibleToSchedule, owner,
           "refers to " + describe(ref) + ": the block has no behaviour '" + ref.behavior +
               "'; the reference is left out",
           ref.where);
      return std::nullopt;
    }
    const auto node = nodes_.node(it->second, ref.sync);
    if (!node) {
      warn(WarningType::kImpossibleToSchedule, owner,
           "refers to " + describe(ref) + ": '" + ref.behavior + "' has no sync point '" + ref.sync +
               "'; the reference is left out",
           ref.where);
      return std::nullopt;
    }
    return Member{node, 0.0, ref.offset};
  }

  // Every member at one time T: t(member) + member.offset = T (a time member: time = T).
  void tie(std::span<const Member> members, std::string_view owner, const std::string& what,
           const spec::SourceLocation& where) {
    const Member* base = nullptr;
    for (const Member& m : members) {
      if (m.node) {
        base = &m;
        break;
      }
    }
    if (base == nullptr) return;  // only numbers: nothing of this block to time
    for (const Member& m : members) {
      if (&m == base) continue;
      const bool ok = m.node ? classes_.equal(*m.node, *base->node, base->offset - m.offset)
                             : classes_.at(*base->node, m.time - base->offset);
      if (!ok) {
        warn(WarningType::kImpossibleToSchedule, owner,
             what + " contradicts the timing given before it and is left out", where);
      }
    }
  }

  void constrain() {
    for (std::size_t b = 0; b < block_.behaviors.size(); ++b) {
      const Behavior& behavior = block_.behaviors[b];
      for (const SyncAttribute& a : behavior.timing) {
        const auto self = nodes_.node(static_cast<int>(b), a.sync);
        if (!self) {
          warn(WarningType::kImpossibleToSchedule, behavior.id,
               "a " + std::string(to_string(behavior.kind)) + " has no sync point '" + a.sync + "'",
               a.ref.where);
          continue;
        }
        const auto ref = resolve(a.ref, behavior.id);
        if (!ref) continue;
        // t(self) = t(ref) + offset = T.
        const Member tied[] = {Member{self, 0.0, 0.0}, *ref};
        tie(tied, behavior.id, a.sync + "=\"" + describe(a.ref) + "\"", a.ref.where);
      }
    }
    for (const Synchronize& s : block_.constraints) {
      std::vector<Member> members;
      for (const SyncRef& ref : s.refs) {
        if (auto m = resolve(ref, "")) members.push_back(*m);
      }
      tie(members, "", "this <synchronize>", s.where);
    }
  }

  bool rigid(int b) const {
    const auto& segments = layouts_[static_cast<std::size_t>(b)].segments;
    return std::all_of(segments.begin(), segments.end(),
                       [](const Segment& s) { return s.max - s.min <= kEpsilon; });
  }

  // Placing order: rigid behaviours (speech) first, then the others, each in the block's order.
  int priority(int b) const { return rigid(b) ? b : b + static_cast<int>(block_.behaviors.size()); }

  void place_all() {
    classes_.fix();
    const int n = static_cast<int>(block_.behaviors.size());
    result_.behaviors.resize(static_cast<std::size_t>(n));
    std::vector<bool> placed(static_cast<std::size_t>(n), false);
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return priority(a) < priority(b); });

    // Behaviours some timed sync point pins, by priority.
    std::set<std::pair<int, int>> pinned;
    const auto enqueue_timed = [&](int b) {
      for (std::size_t k = 0; k < nodes_.names[static_cast<std::size_t>(b)].size(); ++k) {
        if (classes_.time(nodes_.first[static_cast<std::size_t>(b)] + static_cast<int>(k))) {
          pinned.insert({priority(b), b});
          return;
        }
      }
    };
    for (int b = 0; b < n; ++b) enqueue_timed(b);
    // Which behaviours share a class with a node, to wake them when it gets timed.
    std::unordered_map<int, std::vector<int>> members;
    for (int node = 0; node < nodes_.count; ++node) {
      members[classes_.find(node).first].push_back(nodes_.behavior_of[static_cast<std::size_t>(node)]);
    }

    std::size_t next_unpinned = 0;
    for (int done = 0; done < n; ++done) {
      int b = -1;
      while (!pinned.empty() && b < 0) {
        const int candidate = pinned.begin()->second;
        pinned.erase(pinned.begin());
        if (!placed[static_cast<std::size_t>(candidate)]) b = candidate;
      }
      while (b < 0) {
        const int candidate = order[next_unpinned++];
        if (!placed[static_cast<std::size_t>(candidate)]) b = candidate;
      }
      place(b);
      placed[static_cast<std::size_t>(b)] = true;
      const auto& times = result_.behaviors[static_cast<std::size_t>(b)].times;
      for (std::size_t k = 0; k < times.size(); ++k) {
        const int node = nodes_.first[static_cast<std::size_t>(b)] + static_cast<int>(k);
        if (classes_.time(node)) continue;
        classes_.at(node, times[k]);
        for (int other : members[classes_.find(node).first]) {
          if (!placed[static_cast<std::size_t>(other)]) pinned.insert({priority(other), other});
        }
      }
    }
  }

  // Durations of `segments` summing to `span` as nearly as they can; false when they cannot.
  static bool fit(std::span<const Segment> segments, double span, std::span<double> out) {
    double preferred = 0.0, low = 0.0, high = 0.0;
    int unbounded = 0;
    for (const Segment& s : segments) {
      preferred += s.preferred;
      low += s.min;
      high += s.max;
      if (std::isinf(s.max)) ++unbounded;
    }
    for (std::size_t i = 0; i < segments.size(); ++i) out[i] = segments[i].preferred;
    if (span >= preferred) {
      const double extra = span - preferred;
      if (unbounded > 0) {
        for (std::size_t i = 0; i < segments.size(); ++i) {
          if (std::isinf(segments[i].max)) out[i] += extra / unbounded;
        }
        return true;
      }
      const double room = high - preferred;
      const double share = room > 0.0 ? std::min(1.0, extra / room) : 0.0;
      for (std::size_t i = 0; i < segments.size(); ++i) {
        out[i] += share * (segments[i].max - segments[i].preferred);
      }
      return span <= high + kEpsilon;
    }
    const double cut = preferred - span;
    const double room = preferred - low;
    const double share = room > 0.0 ? std::min(1.0, cut / room) : 0.0;
    for (std::size_t i = 0; i < segments.size(); ++i) {
      out[i] -= share * (segments[i].preferred - segments[i].min);
    }
    return span >= low - kEpsilon;
  }

  void place(int b) {
    const Behavior& behavior = block_.behaviors[static_cast<std::size_t>(b)];
    const auto& names = nodes_.names[static_cast<std::size_t>(b)];
    const auto& segments = layouts_[static_cast<std::size_t>(b)].segments;
    ScheduledBehavior& out = result_.behaviors[static_cast<std::size_t>(b)];
    out.sync_points = names;
    out.times.assign(names.size(), 0.0);

    std::vector<std::pair<std::size_t, double>> pins;
    std::vector<bool> fixed;  // per pin: timed by the block's numbers
    for (std::size_t k = 0; k < names.size(); ++k) {
      const int node = nodes_.first[static_cast<std::size_t>(b)] + static_cast<int>(k);
      const auto t = classes_.time(node);
      if (!t) continue;
      if (!pins.empty() && *t < pins.back().second - kEpsilon) {
        warn(WarningType::kImpossibleToSchedule, behavior.id,
             "its " + names[k] + " would come before its " + names[pins.back().first] + "; the " + names[k] +
                 " is placed after it instead",
             behavior.where);
        continue;
      }
      pins.emplace_back(k, *t);
      fixed.push_back(classes_.fixed(node));
    }
    std::vector<double> durations(segments.size());
    for (std::size_t i = 0; i < segments.size(); ++i) durations[i] = segments[i].preferred;
    std::size_t anchor = 0;
    double anchor_time = 0.0;
    if (!pins.empty()) std::tie(anchor, anchor_time) = pins.front();
    for (std::size_t p = 1; p < pins.size(); ++p) {
      const auto [from, ignored] = pins[p - 1];
      const auto [to, at] = pins[p];
      // Measured from where the previous pin really is (it may not have been met).
      double from_time = anchor_time;
      for (std::size_t i = anchor; i < from; ++i) from_time += durations[i];
      const std::span<const Segment> between(segments.data() + from, to - from);
      const std::span<double> out_between(durations.data() + from, to - from);
      const double span = at - from_time;
      double low = 0.0;
      for (const Segment& sg : between) low += sg.min;
      if (!fit(between, span, out_between) && fixed[p - 1] && fixed[p] && span >= 0.0 && span < low &&
          std::abs(from_time - pins[p - 1].second) <= kEpsilon) {
        // Two numbers of the block too close: both are met, the behaviour squeezed between them is not
        // performed. (Too far apart, it is performed as near to them as it allows: below.)
        for (std::size_t i = 0; i < between.size(); ++i) {
          out_between[i] =
              low > 0.0 ? between[i].min * span / low : span / static_cast<double>(between.size());
        }
        out.too_short = true;
        warn(WarningType::kImpossibleToSchedule, behavior.id,
             "its " + names[from] + " and " + names[to] + " are " + std::to_string(span) +
                 " s apart, too close for it to be performed (at least " + std::to_string(low) +
                 " s): it is left out, and its sync points come at the times given",
             behavior.where);
      } else if (!fit(between, span, out_between)) {
        warn(WarningType::kImpossibleToSchedule, behavior.id,
             "its " + names[from] + " and " + names[to] + " cannot be " + std::to_string(at - from_time) +
                 " s apart; they are placed as near to it as the behaviour allows",
             behavior.where);
      }
      (void)ignored;
    }
    out.times[anchor] = anchor_time;
    for (std::size_t k = anchor; k > 0; --k) out.times[k - 1] = out.times[k] - durations[k - 1];
    for (std::size_t k = anchor; k + 1 < names.size(); ++k) out.times[k + 1] = out.times[k] + durations[k];
  }

  void shift() {
    double earliest = 0.0;
    for (const auto& b : result_.behaviors) {
      for (double t : b.times) earliest = std::min(earliest, t);
    }
    if (earliest >= -kEpsilon) return;
    result_.shift = -earliest;
    for (auto& b : result_.behaviors) {
      for (double& t : b.times) t += result_.shift;
    }
  }

  const Block& block_;
  const ScheduleContext& context_;
  Nodes nodes_;
  Classes classes_;
  std::vector<Layout> layouts_;
  std::unordered_map<std::string, int> index_;
  Schedule result_;
};

}  // namespace

std::optional<double> Schedule::time(const Block& block, std::string_view behavior,
                                     std::string_view sync) const {
  for (std::size_t b = 0; b < block.behaviors.size() && b < behaviors.size(); ++b) {
    if (block.behaviors[b].id != behavior) continue;
    const auto& names = behaviors[b].sync_points;
    const auto it = std::find(names.begin(), names.end(), sync);
    if (it == names.end()) return std::nullopt;
    return behaviors[b].times[static_cast<std::size_t>(it - names.begin())];
  }
  return std::nullopt;
}

Schedule schedule(const Block& block, std::span<const Layout> layouts, const ScheduleContext& context) {
  return Scheduler(block, layouts, context).run();
}

}  // namespace coverbal::bml
