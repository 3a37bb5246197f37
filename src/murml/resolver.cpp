#include "murml/resolver.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include "murml/text.h"

namespace coverbal::murml {
namespace {

using body::Quat;
using body::Vec3;
using spec::SourceLocation;

// The location `offset` bytes into `text`, which starts at `base` (unknown stays unknown).
SourceLocation shifted(const SourceLocation& base, std::string_view text, std::size_t offset) {
  return base.line <= 0 ? base : advance(base, text, offset);
}

// A slot as messages name it; a keyframed dynamic has none.
std::string slot_name(spec::Slot s) {
  return s == spec::Slot::kNone ? std::string("keyframing") : std::string(spec::to_string(s));
}

bool is_arm_slot(spec::Slot s) {
  return s == spec::Slot::kHandShape || s == spec::Slot::kHandLocation || s == spec::Slot::kPalmOrientation ||
         s == spec::Slot::kExtFingerOrientation;
}

spec::Arm other(spec::Arm a) { return a == spec::Arm::kRight ? spec::Arm::kLeft : spec::Arm::kRight; }

// The arm whose side places a constraint's symbols: its own, or the right arm's for the head, neck, face
// and body (a gaze target such as LocCenterRight is read from the right arm's side).
spec::Arm placing_arm(Part p) { return arm_of(p).value_or(spec::Arm::kRight); }

std::string value_type_name(spec::ValueType t) { return std::string(spec::to_string(t)); }

bool is_zero_vector(std::string_view text) {
  const auto words = split_words(text);
  if (words.size() != 3) return false;
  for (const auto& w : words) {
    double v = 1.0;
    if (!parse_number(w.text, v) || v != 0.0) return false;
  }
  return true;
}

std::size_t combine(std::size_t seed, std::size_t h) {
  return seed ^ (h + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2));
}

// A key of a constraint subtree as written, to find sequences that repeat; each node is hashed once
// (memoized), so the keys of nested sequences cost linear time.
std::size_t signature(const spec::Constraint& c,
                      std::unordered_map<const spec::Constraint*, std::size_t>& memo) {
  if (const auto it = memo.find(&c); it != memo.end()) return it->second;
  const std::hash<std::string_view> text;
  std::size_t h = combine(static_cast<std::size_t>(c.kind) * 131 + static_cast<std::size_t>(c.slot),
                          static_cast<std::size_t>(c.scope) * 7 + static_cast<std::size_t>(c.mode));
  h = combine(h, text(c.value));
  for (const auto& e : c.elements) {
    h = combine(h, static_cast<std::size_t>(e.type) + 1000);
    for (const auto& v : e.values) h = combine(combine(h, static_cast<std::size_t>(v.type)), text(v.name));
  }
  if (c.keyframing) h = combine(combine(h, text(c.keyframing->name)), c.keyframing->phases.size());
  for (const auto& k : c.children) h = combine(h, signature(k, memo));
  memo.emplace(&c, h);
  return h;
}

// The shortest period p (n = p * k, k >= 2) of a list of keys; 0 when it does not repeat.
template <class Key>
int period_of(const std::vector<Key>& keys) {
  const std::size_t n = keys.size();
  for (std::size_t p = 1; p <= n / 2; ++p) {
    if (n % p != 0) continue;
    bool repeats = true;
    for (std::size_t i = 0; i + p < n && repeats; ++i) repeats = keys[i] == keys[i + p];
    if (repeats) return static_cast<int>(p);
  }
  return 0;
}

// How a symmetry maps the dominant arm's constraints onto the other arm.
struct Mirror {
  std::array<bool, 3> flip{};  // x (SymMS), y (SymMT), z (SymMF)
  Vec3 center = Vec3::Zero();
  Vec3 offset = Vec3::Zero();
  spec::Symmetry symmetry = spec::Symmetry::kSym;
  bool any() const { return flip[0] || flip[1] || flip[2]; }
  // The mirror of locations: as ASAP does, every mirror symmetry also mirrors locations left/right, so the
  // other hand stays on its own side of the body (directions are mirrored as written).
  Mirror for_locations() const {
    Mirror m = *this;
    if (any()) m.flip[0] = true;
    return m;
  }
  // How many planes it reflects at (a curve's shape follows the parity: common/curve_shape.h).
  int reflections() const { return (flip[0] ? 1 : 0) + (flip[1] ? 1 : 0) + (flip[2] ? 1 : 0); }
  Vec3 vector(const Vec3& v) const {
    return Vec3(flip[0] ? -v.x() : v.x(), flip[1] ? -v.y() : v.y(), flip[2] ? -v.z() : v.z());
  }
  Vec3 point(const Vec3& p) const { return center + vector(p - center) + offset; }
};

class GestureResolver {
 public:
  GestureResolver(const BodyVocabulary& vocabulary, const ResolveOptions& options, Diagnostics& diagnostics,
                  ResolvedGesture& out)
      : bv_(vocabulary), options_(options), diag_(diagnostics), out_(out) {}

  bool run(const spec::Gesture& g) {
    gesture_scope_ = g.scope;
    if (!g.constraints) return true;
    walk(*g.constraints, -1, Context{g.constraints->scope, false, options_.default_arm});
    return ok_;
  }

 private:
  struct Context {
    spec::Scope scope;
    bool in_symmetry;
    spec::Arm dominant;
  };

  int add_node(TimingNode n) {
    out_.timing_tree.push_back(std::move(n));
    const int index = static_cast<int>(out_.timing_tree.size()) - 1;
    const int parent = out_.timing_tree[index].parent;
    if (parent >= 0) out_.timing_tree[parent].children.push_back(index);
    return index;
  }

  void error(const SourceLocation& where, std::string message) {
    diag_.error(where, std::move(message));
    ok_ = false;
  }

  // Reports the problems of a symbol value; true when there was no error. Positions are found in one forward
  // pass over the value (the problems come in the order of their offsets; one out of order restarts the
  // pass), and nothing is composed once the diagnostics are full.
  bool report(const SymbolProblems& problems, const SourceLocation& base, std::string_view text,
              std::string_view what) {
    bool clean = true;
    SourceLocation where = base;
    std::size_t at = 0;
    for (const auto& p : problems) {
      const bool remark = p.warning || p.note;
      if (!remark) clean = false;
      if (diag_.saturated()) {
        if (!remark) ok_ = false;
        continue;
      }
      if (remark && diag_.remarks_full()) {
        diag_.warning(base, std::string());  // counted (and dropped) without finding its position
        continue;
      }
      const std::size_t offset = std::min(p.offset, text.size());
      if (offset < at) {
        where = base;
        at = 0;
      }
      where = shifted(where, text.substr(at), offset - at);
      at = offset;
      if (p.note) {
        diag_.note(where, p.message);
      } else if (p.warning) {
        diag_.warning(where, p.message);
      } else {
        error(where, std::string(what) + ": " + p.message);
      }
    }
    return clean;
  }

  static constexpr int kMaxDepth = 256;
  int walk(const spec::Constraint& c, int parent, Context ctx);
  int walk_node(const spec::Constraint& c, int parent, Context ctx);
  int walk_symmetrical(const spec::Constraint& c, int parent, Context ctx);
  int leaf(const spec::Constraint& c, int parent, Context ctx);
  int clone_mirrored(int node, int parent, const std::map<int, int>& mirrored);
  std::optional<Part> part_for(const spec::Constraint& c, const Context& ctx);
  bool resolve_static(const spec::Constraint& c, ResolvedConstraint& rc);
  bool resolve_dynamic(const spec::Constraint& c, ResolvedConstraint& rc, int& period, int& repetitions);
  bool resolve_locations(const spec::Constraint& c, ResolvedConstraint& rc);
  std::optional<LocationSegment> location_segment(const spec::DynamicElement& e, spec::Arm arm);
  bool resolve_keyframes(const spec::Keyframing& k, ResolvedConstraint& rc);
  const Vec3* parameter(std::string_view name) const;
  std::optional<Vec3> location_value(const spec::Value& v, spec::Arm arm, bool* clamped);
  std::optional<Vec3> direction_value(std::string_view text, const SourceLocation& where, bool point_to,
                                      spec::Arm arm);
  ResolvedConstraint mirror(const ResolvedConstraint& c, int index, spec::Arm to, const Mirror& m);
  void mirror_keyframes(ResolvedConstraint& r, const Mirror& m);
  void compare_explicit(const ResolvedConstraint& mirrored, const ResolvedConstraint& given);
  void curve_plane(LocationSegment& s) const;

  const BodyVocabulary& bv_;
  const ResolveOptions& options_;
  Diagnostics& diag_;
  ResolvedGesture& out_;
  spec::Scope gesture_scope_ = spec::Scope::kNone;
  bool ok_ = true;
  int depth_ = 0;
  std::unordered_map<const spec::Constraint*, std::size_t> signatures_;
};

int GestureResolver::walk(const spec::Constraint& c, int parent, Context ctx) {
  // Specs built in code are not depth-checked by the reader: keep the recursion bounded here too.
  if (++depth_ > kMaxDepth) {
    --depth_;
    error(c.where, "constraints nested deeper than " + std::to_string(kMaxDepth) + " levels");
    return -1;
  }
  const int index = walk_node(c, parent, ctx);
  --depth_;
  return index;
}

int GestureResolver::walk_node(const spec::Constraint& c, int parent, Context ctx) {
  if (c.scope != spec::Scope::kNone) ctx.scope = c.scope;
  if (c.kind == spec::NodeKind::kSymmetrical) return walk_symmetrical(c, parent, ctx);
  if (c.kind == spec::NodeKind::kStatic || c.kind == spec::NodeKind::kDynamic) return leaf(c, parent, ctx);
  TimingNode n;
  n.kind = c.kind == spec::NodeKind::kParallel ? TimingNode::Kind::kParallel : TimingNode::Kind::kSequence;
  n.parent = parent;
  n.start = c.start;
  n.end = c.end;
  n.where = c.where;
  const int index = add_node(std::move(n));
  for (const auto& k : c.children) walk(k, index, ctx);
  if (c.kind == spec::NodeKind::kSequence) {
    std::vector<std::size_t> keys;
    for (const auto& k : c.children) keys.push_back(signature(k, signatures_));
    if (const int p = period_of(keys); p > 0) {
      out_.timing_tree[index].period = p;
      out_.timing_tree[index].repetitions = static_cast<int>(keys.size()) / p;
    }
  }
  return index;
}

std::optional<Part> GestureResolver::part_for(const spec::Constraint& c, const Context& ctx) {
  const spec::Scope scope = ctx.scope;
  const std::string slot = slot_name(c.slot);
  if (c.slot == spec::Slot::kGazeDirection) {
    if (scope == spec::Scope::kRightArm || scope == spec::Scope::kLeftArm) {
      diag_.warning(c.where, "GazeDirection is the head's: the scope of an arm is ignored");
    }
    return Part::kHead;
  }
  if (c.slot == spec::Slot::kNeck) return Part::kNeck;
  if (is_arm_slot(c.slot)) {
    switch (scope) {
      case spec::Scope::kRightArm:
        return Part::kRightArm;
      case spec::Scope::kLeftArm:
        return Part::kLeftArm;
      case spec::Scope::kHead:
      case spec::Scope::kNeck:
      case spec::Scope::kFace:
      case spec::Scope::kBody:
        error(c.where,
              slot + " is a slot of an arm: expected scope right_arm or left_arm, not that of the " +
                  (scope == spec::Scope::kHead ? "head"
                                               : (scope == spec::Scope::kNeck ? "neck" : "face or body")));
        return std::nullopt;
      default:
        return part_of(ctx.in_symmetry ? ctx.dominant : options_.default_arm);
    }
  }
  // Keyframes without a slot: their scope, else the enclosing one, else the gesture's.
  spec::Scope s = c.keyframing && c.keyframing->scope != spec::Scope::kNone ? c.keyframing->scope : scope;
  if (s == spec::Scope::kNone || s == spec::Scope::kUndef) s = gesture_scope_;
  switch (s) {
    case spec::Scope::kFace:
      return Part::kFace;
    case spec::Scope::kHead:
    case spec::Scope::kNeck:
      return Part::kNeck;
    case spec::Scope::kRightArm:
      return Part::kRightArm;
    case spec::Scope::kLeftArm:
      return Part::kLeftArm;
    default:
      return Part::kBody;
  }
}

int GestureResolver::leaf(const spec::Constraint& c, int parent, Context ctx) {
  const auto part = part_for(c, ctx);
  if (!part) return -1;
  ResolvedConstraint rc;
  rc.part = *part;
  rc.slot = c.slot;
  rc.where = c.where;
  rc.point_to = c.mode == spec::StaticMode::kPointTo;
  rc.value = c.value;
  rc.dynamic = c.kind == spec::NodeKind::kDynamic;
  int period = 0;
  int repetitions = 1;
  const bool good = rc.dynamic ? resolve_dynamic(c, rc, period, repetitions) : resolve_static(c, rc);
  if (!good) return -1;
  out_.constraints.push_back(std::move(rc));
  TimingNode n;
  n.kind = TimingNode::Kind::kConstraint;
  n.parent = parent;
  n.constraint = static_cast<int>(out_.constraints.size()) - 1;
  n.period = period;
  n.repetitions = repetitions;
  n.where = c.where;
  return add_node(std::move(n));
}

const Vec3* GestureResolver::parameter(std::string_view name) const {
  const std::string_view bare = name.substr(std::min(name.find_first_not_of('$'), name.size()));
  if (bare.empty()) return nullptr;
  for (const auto& [n, v] : options_.parameters) {
    const std::string_view key = std::string_view(n).substr(std::min(n.find_first_not_of('$'), n.size()));
    if (key == bare) return &v;
  }
  return nullptr;
}

std::optional<Vec3> GestureResolver::location_value(const spec::Value& v, spec::Arm arm, bool* clamped) {
  SymbolProblems problems;
  const auto p = bv_.location(v.name, arm, problems);
  if (!report(problems, v.name_where, v.name, value_type_name(v.type) + " location") || !p)
    return std::nullopt;
  return options_.clamp_to_reach ? bv_.within_reach(*p, arm, clamped) : *p;
}

// A direction, or with point_to a point (locations and numeric vectors are points then).
std::optional<Vec3> GestureResolver::direction_value(std::string_view text, const SourceLocation& where,
                                                     bool point_to, spec::Arm arm) {
  SymbolProblems problems;
  if (point_to && !bv_.is_direction_symbol(text)) {
    auto p = bv_.location(text, arm, problems);
    if (!report(problems, where, text, "point")) return std::nullopt;
    return p;
  }
  auto d = bv_.direction(text, problems);
  if (!report(problems, where, text, "direction")) return std::nullopt;
  return d;
}

bool GestureResolver::resolve_static(const spec::Constraint& c, ResolvedConstraint& rc) {
  const std::string_view value = trim(c.value);
  const spec::Arm arm = placing_arm(rc.part);
  if (!value.empty() && value.front() == '$') {
    if (value.find_first_not_of('$') == std::string_view::npos) {
      error(c.value_where, "expected a parameter name after '$'");
      return false;
    }
    rc.parameter = std::string(value);
    const Vec3* bound = parameter(value);
    rc.parameter_bound = bound != nullptr;
    if (c.slot == spec::Slot::kHandShape) {
      error(c.value_where, "a hand shape cannot be a parameter (" + std::string(value) + ")");
      return false;
    }
    if (c.slot == spec::Slot::kHandLocation) {
      const Vec3 placeholder = bv_.origin() + Vec3(0.0f, 0.0f, 0.5f * bv_.arm_length(arm));
      LocationSegment s;
      s.end = bound != nullptr ? *bound : placeholder;
      if (options_.clamp_to_reach) s.end = bv_.within_reach(s.end, arm, &s.reach_clamped);
      s.where = c.where;
      rc.locations.push_back(s);
      return true;
    }
    DirectionSegment d;
    d.where = c.where;
    if (rc.point_to) {
      d.end = bound != nullptr ? *bound : bv_.origin() + Vec3(0.0f, 0.0f, 2.0f);
    } else if (bound != nullptr && bound->norm() > 1e-6f) {
      d.end = bound->normalized();
    } else {
      if (bound != nullptr) {
        error(c.value_where, "parameter " + std::string(value) + " is bound to a zero vector");
        return false;
      }
      d.end = Vec3::UnitZ();
    }
    rc.directions.push_back(d);
    return true;
  }
  switch (c.slot) {
    case spec::Slot::kHandLocation: {
      SymbolProblems problems;
      const auto p = bv_.location(value, arm, problems);
      if (!report(problems, c.value_where, value, "HandLocation") || !p) return false;
      LocationSegment s;
      s.end = options_.clamp_to_reach ? bv_.within_reach(*p, arm, &s.reach_clamped) : *p;
      s.where = c.where;
      rc.locations.push_back(s);
      return true;
    }
    case spec::Slot::kHandShape: {
      SymbolProblems problems;
      const auto h = bv_.hand_shape(value, arm, problems);
      if (!report(problems, c.value_where, value, "HandShape") || !h) return false;
      HandShapeSegment s;
      s.end_symbol = std::string(value);
      s.end = *h;
      s.where = c.where;
      rc.hand_shapes.push_back(std::move(s));
      return true;
    }
    default: {
      if (c.slot == spec::Slot::kGazeDirection && !rc.point_to && is_zero_vector(value)) {
        const Alias* a = bv_.vocabulary().alias("form", "GazeDirection 0 0 0");
        diag_.warning(c.value_where, "GazeDirection 0 0 0 is read as straight ahead" +
                                         (a != nullptr ? " (" + a->reason + ")" : std::string()));
        DirectionSegment s;
        s.end = Vec3::UnitZ();
        s.where = c.where;
        rc.directions.push_back(s);
        return true;
      }
      const auto d = direction_value(value, c.value_where, rc.point_to, arm);
      if (!d) return false;
      DirectionSegment s;
      s.end = *d;
      s.where = c.where;
      rc.directions.push_back(s);
      return true;
    }
  }
}

bool GestureResolver::resolve_dynamic(const spec::Constraint& c, ResolvedConstraint& rc, int& period,
                                      int& repetitions) {
  if (c.keyframing) return resolve_keyframes(*c.keyframing, rc);
  std::vector<std::string> keys;
  for (const auto& e : c.elements) {
    std::string key(spec::to_string(e.type));
    for (const auto& v : e.values) key.append("|").append(spec::to_string(v.type)).append("=").append(v.name);
    keys.push_back(key);
  }
  if (const int p = period_of(keys); p > 0) {
    period = p;
    repetitions = static_cast<int>(keys.size()) / p;
  }
  if (c.slot == spec::Slot::kHandLocation) return resolve_locations(c, rc);
  const spec::Arm arm = placing_arm(rc.part);
  bool good = true;
  for (const auto& e : c.elements) {
    const spec::Value* start = nullptr;
    const spec::Value* end = nullptr;
    for (const auto& v : e.values) {
      if (v.type == spec::ValueType::kStart || v.type == spec::ValueType::kEnd) {
        const spec::Value*& slot = v.type == spec::ValueType::kStart ? start : end;
        if (slot != nullptr) {
          error(v.where, "a second " + value_type_name(v.type) + " value in this dynamicElement");
          good = false;
        }
        slot = &v;
      } else {
        diag_.warning(v.where, "value type " + value_type_name(v.type) + " does not apply to " +
                                   slot_name(c.slot) + " and is ignored");
      }
    }
    if (end == nullptr) {
      error(e.where, "a " + slot_name(c.slot) + " dynamicElement needs an end value");
      good = false;
      continue;
    }
    if (c.slot == spec::Slot::kHandShape) {
      HandShapeSegment s;
      s.where = e.where;
      for (const spec::Value* v : {start, end}) {
        if (v == nullptr) continue;
        SymbolProblems problems;
        const auto h = bv_.hand_shape(v->name, arm, problems);
        if (!report(problems, v->name_where, v->name, "HandShape") || !h) {
          good = false;
          continue;
        }
        (v == start ? s.start : s.end) = *h;
        (v == start ? s.start_symbol : s.end_symbol) = v->name;
      }
      s.has_start = start != nullptr;
      rc.hand_shapes.push_back(std::move(s));
      continue;
    }
    DirectionSegment s;
    s.where = e.where;
    s.has_start = start != nullptr;
    if (start != nullptr) {
      const auto d = direction_value(start->name, start->name_where, rc.point_to, arm);
      if (d) s.start = *d;
      good = good && d.has_value();
    }
    const auto d = direction_value(end->name, end->name_where, rc.point_to, arm);
    if (d) s.end = *d;
    good = good && d.has_value();
    rc.directions.push_back(s);
  }
  return good;
}

bool GestureResolver::resolve_locations(const spec::Constraint& c, ResolvedConstraint& rc) {
  const spec::Arm arm = placing_arm(rc.part);
  bool good = true;
  for (const auto& e : c.elements) {
    auto s = location_segment(e, arm);
    if (!s) {
      good = false;
      continue;
    }
    // A segment without a start continues from the previous one's end.
    if (!s->has_start && !s->relative && !rc.locations.empty() && !rc.locations.back().relative) {
      s->start = rc.locations.back().end;
      s->has_start = true;
      if (s->kind == SegmentKind::kCurve) curve_plane(*s);
    }
    rc.locations.push_back(*s);
  }
  return good;
}

std::optional<LocationSegment> GestureResolver::location_segment(const spec::DynamicElement& e,
                                                                 spec::Arm arm) {
  LocationSegment s;
  s.where = e.where;
  std::map<spec::ValueType, const spec::Value*> values;
  bool good = true;
  for (const auto& v : e.values) {
    if (values.count(v.type) != 0) {
      error(v.where, "a second " + value_type_name(v.type) + " value in this dynamicElement");
      good = false;
    }
    values[v.type] = &v;
  }
  if (!good) return std::nullopt;
  const auto get = [&](spec::ValueType t) -> const spec::Value* {
    const auto it = values.find(t);
    return it == values.end() ? nullptr : it->second;
  };
  const bool curve = e.type == spec::ElementType::kCurve;
  for (const auto& [type, v] : values) {
    const bool curve_only = type == spec::ValueType::kNormal || type == spec::ValueType::kShape ||
                            type == spec::ValueType::kExtent || type == spec::ValueType::kRoundness ||
                            type == spec::ValueType::kSkewedness;
    if (curve_only && !curve) {
      diag_.warning(v->where, "value type " + value_type_name(type) +
                                  " applies to curves only; ignored on a " +
                                  std::string(spec::to_string(e.type)) + " element");
    }
  }
  const spec::Value* start = get(spec::ValueType::kStart);
  const spec::Value* end = get(spec::ValueType::kEnd);
  const spec::Value* via = get(spec::ValueType::kVia);
  const spec::Value* direction = get(spec::ValueType::kDirection);
  const spec::Value* distance = get(spec::ValueType::kDistance);

  switch (e.type) {
    case spec::ElementType::kVia:
      s.kind = SegmentKind::kVia;
      break;
    case spec::ElementType::kChop:
      s.kind = SegmentKind::kChop;
      break;
    case spec::ElementType::kCurve:
      s.kind = SegmentKind::kCurve;
      break;
    case spec::ElementType::kLinear:
      s.kind = SegmentKind::kLinear;
      break;
  }
  if (s.kind == SegmentKind::kVia) {
    const spec::Value* point = via != nullptr ? via : (end != nullptr ? end : start);
    if (point == nullptr) {
      error(e.where, "a via element needs a point (a via, end or start value)");
      return std::nullopt;
    }
    const auto p = location_value(*point, arm, &s.reach_clamped);
    if (!p) return std::nullopt;
    s.end = *p;
    return s;
  }
  // A chop may give its start and end as directions: short strokes relative to the wrist's position.
  if (s.kind == SegmentKind::kChop && ((start != nullptr && bv_.is_direction_symbol(start->name)) ||
                                       (end != nullptr && bv_.is_direction_symbol(end->name)))) {
    s.relative = true;
    const float length = bv_.vocabulary().relative_distance() * bv_.arm_length(arm);
    for (const spec::Value* v : {start, end}) {
      if (v == nullptr) continue;
      SymbolProblems problems;
      const auto d = bv_.direction(v->name, problems);
      if (!report(problems, v->name_where, v->name, "chop direction") || !d) return std::nullopt;
      (v == start ? s.start : s.end) = *d * length;
    }
    s.has_start = start != nullptr;
    if (end == nullptr) {
      error(e.where, "a chop element needs an end value");
      return std::nullopt;
    }
    return s;
  }
  if (start != nullptr) {
    const auto p = location_value(*start, arm, &s.reach_clamped);
    if (!p) return std::nullopt;
    s.start = *p;
    s.has_start = true;
  }
  if (end != nullptr && direction != nullptr) {
    error(direction->where, "give either an end or a direction with a distance, not both");
    return std::nullopt;
  }
  if (end != nullptr) {
    bool clamped = false;
    const auto p = location_value(*end, arm, &clamped);
    if (!p) return std::nullopt;
    s.end = *p;
    s.reach_clamped = s.reach_clamped || clamped;
  } else if (direction != nullptr) {
    if (distance == nullptr) {
      error(direction->where, "a direction needs a distance value (centimetres or DistShort, DistNorm, ...)");
      return std::nullopt;
    }
    SymbolProblems problems;
    const auto d = bv_.direction(direction->name, problems);
    if (!report(problems, direction->name_where, direction->name, "direction") || !d) return std::nullopt;
    problems.clear();
    const auto length = bv_.movement_distance(distance->name, arm, problems);
    if (!report(problems, distance->name_where, distance->name, "distance") || !length) return std::nullopt;
    if (s.has_start) {
      s.end = s.start + *d * *length;
      if (options_.clamp_to_reach) {
        bool clamped = false;
        s.end = bv_.within_reach(s.end, arm, &clamped);
        s.reach_clamped = s.reach_clamped || clamped;
      }
    } else {
      s.relative = true;
      s.end = *d * *length;
    }
  } else if (s.has_start && s.kind == SegmentKind::kLinear && values.size() == 1) {
    const Alias* a = bv_.vocabulary().alias("form", "a linear dynamicElement with only a start");
    diag_.warning(e.where, "a linear element with only a start is read as a target at that location" +
                               (a != nullptr ? " (" + a->reason + ")" : std::string()));
    s.kind = SegmentKind::kTarget;
    s.end = s.start;
    s.has_start = false;
    return s;
  } else {
    error(e.where, "a " + std::string(spec::to_string(e.type)) +
                       " element needs an end, or a direction and a distance");
    return std::nullopt;
  }
  if (distance != nullptr && direction == nullptr) {
    diag_.warning(distance->where, "a distance without a direction is ignored");
  }
  if (s.kind != SegmentKind::kCurve) return s;

  // Curves: shape (required), plane normal, extent, roundness, skewedness.
  const spec::Value* shape = get(spec::ValueType::kShape);
  if (shape == nullptr) {
    error(e.where, "a curve element needs a shape value (" + curve_shape_choices() + ")");
    return std::nullopt;
  }
  SymbolProblems problems;
  const CurveShapeSymbol* form = bv_.curve_shape(shape->name, problems);
  if (!report(problems, shape->name_where, shape->name, "curve shape") || form == nullptr)
    return std::nullopt;
  s.curve.shape = form->shape;
  const auto& defaults = bv_.vocabulary().curve_defaults();
  float* params[3] = {&s.curve.extent, &s.curve.roundness, &s.curve.skewedness};
  const spec::ValueType types[3] = {spec::ValueType::kExtent, spec::ValueType::kRoundness,
                                    spec::ValueType::kSkewedness};
  for (int k = 0; k < 3; ++k) {
    *params[k] = defaults[k];
    if (const spec::Value* v = get(types[k])) {
      problems.clear();
      const auto x = bv_.curve_parameter(static_cast<BodyVocabulary::CurveParameter>(k), v->name, problems);
      if (!report(problems, v->name_where, v->name, "curve " + value_type_name(types[k])) || !x)
        return std::nullopt;
      *params[k] = *x;
    }
  }
  if (const spec::Value* n = get(spec::ValueType::kNormal)) {
    problems.clear();
    const auto d = bv_.direction(n->name, problems);
    if (!report(problems, n->name_where, n->name, "curve normal") || !d) return std::nullopt;
    s.curve.normal = *d;
  } else {
    s.curve.normal = Vec3::Zero();  // default: chosen from the chord below
  }
  curve_plane(s);
  if (s.has_start || s.relative) {
    const Vec3 chord = s.end - s.start;
    if (chord.norm() > 1e-6f && s.curve.normal.norm() > 0.5f &&
        std::abs(chord.normalized().dot(s.curve.normal)) > 0.999f) {
      error(get(spec::ValueType::kNormal)->name_where,
            "the curve's normal is parallel to its chord: no plane");
      return std::nullopt;
    }
  }
  return s;
}

// Places a curve in its plane: the normal made perpendicular to the chord, or, when none is given, the
// plane facing forward (the horizontal plane for a chord that runs forward). The motor layer forms the
// curve in that plane from the shape, extent, roundness and skewedness.
void GestureResolver::curve_plane(LocationSegment& s) const {
  if (!s.has_start && !s.relative) return;  // placed once the start is known
  const Vec3 chord = s.end - s.start;
  const float length = chord.norm();
  if (length < 1e-6f) return;
  const Vec3 u = chord / length;
  Vec3 n = s.curve.normal;
  if (n.norm() < 0.5f) {
    n = Vec3::UnitZ() - u * u.z();
    if (n.norm() < 1e-3f) n = Vec3::UnitY() - u * u.y();
  } else {
    n = n - u * n.dot(u);
  }
  if (n.norm() < 1e-6f) return;  // parallel to the chord: reported by the caller
  s.curve.normal = n.normalized();
}

bool GestureResolver::resolve_keyframes(const spec::Keyframing& k, ResolvedConstraint& rc) {
  const body::Skeleton& skeleton = bv_.skeleton();
  Keyframes out;
  out.mode = k.mode;
  out.applymode = k.applymode;
  out.name = k.name;
  out.easescale = k.easescale.value_or(0.0);
  out.easeturningpoint = k.easeturningpoint.value_or(0.5);
  out.priority = k.priority.value_or(0);
  std::set<std::string> ignored;
  int clamped = 0;
  float worst = 0.0f;
  int worst_joint = -1;
  bool good = true;
  for (const auto& phase : k.phases) {
    KeyframePhase p;
    for (const auto& frame : phase.frames) {
      Keyframe f;
      f.time = frame.time;
      f.where = frame.where;
      std::vector<std::pair<int, Quat>> rotations;  // in the order first written
      const auto compose = [&](int j, const Quat& q) {
        for (auto& [joint, r] : rotations) {
          if (joint == j) {
            r = r * q;
            return;
          }
        }
        rotations.emplace_back(j, q);
      };
      for (const auto& e : frame.posture) {
        const int j = bv_.posture_joint(e.name);
        if (j >= 0) {
          compose(j, bv_.posture_rotation(j, e.values));
          continue;
        }
        const FaceControl* fc = bv_.face_control(e.name);
        if (fc == nullptr) {
          // Once the diagnostics are full, no message (and no suggestion) is composed.
          if (diag_.saturated()) {
            ok_ = false;
          } else {
            error(e.where, "unknown joint or face control '" + e.name + "' in the posture" +
                               suggest(e.name, bv_.posture_names()));
          }
          good = false;
          continue;
        }
        if (e.values.size() != 1) {
          error(e.where,
                "face control " + e.name + " takes one value, not " + std::to_string(e.values.size()));
          good = false;
          continue;
        }
        const float v = static_cast<float>(e.values[0]);
        if (fc->ignored()) {
          ignored.insert(fc->name);
        } else if (!fc->joint.empty()) {
          const int hinge = skeleton.find(fc->joint);
          compose(hinge, skeleton.hinge(hinge).rotation(v * fc->degrees * body::kDegToRad));
        } else {
          const float w = v * fc->scale;
          const std::string& channel = w >= 0.0f ? fc->positive : fc->negative;
          if (channel.empty()) continue;
          const float weight = std::min(1.0f, std::abs(w));
          auto it = std::find_if(f.face.begin(), f.face.end(),
                                 [&](const FaceWeight& x) { return x.channel == channel; });
          if (it == f.face.end()) {
            f.face.push_back({channel, weight});
          } else {
            it->weight = std::max(it->weight, weight);
          }
        }
      }
      for (const auto& [j, q] : rotations) {
        const Quat r = q.normalized();
        const Quat c = skeleton.clamp(j, r);
        const float moved = body::rotation_distance(r, c);
        if (moved > 1e-3f) {
          ++clamped;
          if (moved > worst) {
            worst = moved;
            worst_joint = j;
          }
        }
        f.joints.push_back({j, c});
      }
      p.frames.push_back(std::move(f));
    }
    out.phases.push_back(std::move(p));
  }
  if (!ignored.empty()) {
    std::vector<std::string_view> names(ignored.begin(), ignored.end());
    diag_.warning(k.where, "face controls without a coverbal face channel are ignored: " + join(names));
  }
  if (clamped > 0) {
    diag_.note(k.where, std::to_string(clamped) + " keyframe rotation" + (clamped == 1 ? " lies" : "s lie") +
                            " outside coverbal's joint limits and " + (clamped == 1 ? "is" : "are") +
                            " clamped (the most: " + skeleton.name(worst_joint) + " by " +
                            std::to_string(static_cast<int>(std::lround(worst * body::kRadToDeg))) +
                            " degrees)");
  }
  rc.keyframes.push_back(std::move(out));
  return good;
}

int GestureResolver::walk_symmetrical(const spec::Constraint& c, int parent, Context ctx) {
  TimingNode n;
  n.kind = TimingNode::Kind::kParallel;
  n.symmetric = true;
  n.parent = parent;
  n.where = c.where;
  const int node = add_node(std::move(n));
  const spec::Arm dominant = c.dominant;
  const spec::Arm to = other(dominant);
  Context inner{spec::Scope::kNone, true, dominant};
  if (ctx.scope == spec::Scope::kRightArm || ctx.scope == spec::Scope::kLeftArm) inner.scope = ctx.scope;
  const std::size_t first = out_.constraints.size();
  int subtree = -1;
  if (c.children.size() == 1) {
    subtree = walk(c.children.front(), node, inner);
  } else {
    TimingNode p;
    p.kind = TimingNode::Kind::kParallel;
    p.parent = node;
    p.where = c.where;
    subtree = add_node(std::move(p));
    for (const auto& k : c.children) walk(k, subtree, inner);
  }
  const std::size_t last = out_.constraints.size();

  Mirror m;
  m.flip = {spec::mirrors_left_right(c.symmetry), spec::mirrors_up_down(c.symmetry),
            spec::mirrors_front_back(c.symmetry)};
  m.symmetry = c.symmetry;
  m.center = bv_.origin();
  if (c.center.size() >= 3)
    m.center += 0.01f * Vec3(static_cast<float>(c.center[0]), static_cast<float>(c.center[1]),
                             static_cast<float>(c.center[2]));
  if (c.center.size() == 6) {
    m.offset = 0.01f * Vec3(static_cast<float>(c.center[3]), static_cast<float>(c.center[4]),
                            static_cast<float>(c.center[5]));
  }
  // Constraints given for the other arm inside the symmetry win over the mirrored ones of their slot.
  std::set<spec::Slot> explicit_slots;
  for (std::size_t i = first; i < last; ++i) {
    if (out_.constraints[i].part == part_of(to)) explicit_slots.insert(out_.constraints[i].slot);
  }
  // The first static given for the other arm, per slot: what a mirrored static of that slot is compared to.
  std::map<spec::Slot, std::size_t> given_static;
  for (std::size_t i = first; i < last; ++i) {
    const ResolvedConstraint& c = out_.constraints[i];
    if (c.part == part_of(to) && !c.dynamic) given_static.emplace(c.slot, i);
  }
  std::map<int, int> mirrored;
  for (std::size_t i = first; i < last; ++i) {
    const ResolvedConstraint& d = out_.constraints[i];
    if (d.part != part_of(dominant)) continue;
    ResolvedConstraint copy = mirror(d, static_cast<int>(i), to, m);
    if (!d.keyframes.empty() && copy.keyframes.empty()) continue;  // keyframes this symmetry cannot mirror
    if (explicit_slots.count(d.slot) != 0) {
      const auto given = given_static.find(d.slot);
      if (!d.dynamic && given != given_static.end()) compare_explicit(copy, out_.constraints[given->second]);
      continue;
    }
    out_.constraints.push_back(std::move(copy));
    mirrored[static_cast<int>(i)] = static_cast<int>(out_.constraints.size()) - 1;
  }
  if (subtree >= 0 && !mirrored.empty()) clone_mirrored(subtree, node, mirrored);
  return node;
}

// Copies the timing subtree `node` under `parent`, keeping only the leaves that were mirrored.
int GestureResolver::clone_mirrored(int node, int parent, const std::map<int, int>& mirrored) {
  const TimingNode source = out_.timing_tree[node];
  if (source.kind == TimingNode::Kind::kConstraint) {
    const auto it = mirrored.find(source.constraint);
    if (it == mirrored.end()) return -1;
    TimingNode n = source;
    n.parent = parent;
    n.children.clear();
    n.constraint = it->second;
    return add_node(std::move(n));
  }
  TimingNode n = source;
  n.parent = parent;
  n.children.clear();
  const int index = add_node(std::move(n));
  int kept = 0;
  for (int child : source.children) kept += clone_mirrored(child, index, mirrored) >= 0 ? 1 : 0;
  if (kept == 0) {
    // Nothing of this subtree was mirrored: drop the node again (it is the last one added).
    out_.timing_tree[parent].children.pop_back();
    out_.timing_tree.pop_back();
    return -1;
  }
  if (kept != static_cast<int>(source.children.size())) {
    out_.timing_tree[index].period = 0;  // the repetition no longer holds for a partial copy
    out_.timing_tree[index].repetitions = 1;
  }
  return index;
}

ResolvedConstraint GestureResolver::mirror(const ResolvedConstraint& c, int index, spec::Arm to,
                                           const Mirror& direction_mirror) {
  ResolvedConstraint r = c;
  r.part = part_of(to);
  r.mirrored_from = index;
  const Mirror m = direction_mirror.for_locations();
  for (auto& s : r.locations) {
    if (s.relative) {
      s.start = m.vector(s.start);
      s.end = m.vector(s.end);
    } else {
      // A segment without a start has no start point to mirror (or to clamp).
      if (s.has_start) s.start = m.point(s.start);
      s.end = m.point(s.end);
      if (options_.clamp_to_reach) {
        bool a = false, b = false;
        if (s.has_start) s.start = bv_.within_reach(s.start, to, &a);
        s.end = bv_.within_reach(s.end, to, &b);
        s.reach_clamped = s.reach_clamped || a || b;
      }
    }
    if (s.kind == SegmentKind::kCurve) {
      s.curve.shape = reflected(s.curve.shape, m.reflections());
      s.curve.normal = m.vector(s.curve.normal);
    }
  }
  for (auto& d : r.directions) {
    if (c.point_to) {
      d.start = direction_mirror.point(d.start);
      d.end = direction_mirror.point(d.end);
    } else {
      d.start = direction_mirror.vector(d.start);
      d.end = direction_mirror.vector(d.end);
    }
  }
  if (!r.keyframes.empty()) mirror_keyframes(r, direction_mirror);
  for (auto& h : r.hand_shapes) {
    // A hand shape names the hand's own form: the same symbols on the other hand.
    SymbolProblems problems;
    if (h.has_start) h.start = *bv_.hand_shape(h.start_symbol, to, problems);
    h.end = *bv_.hand_shape(h.end_symbol, to, problems);
  }
  return r;
}

// Keyframes of the dominant arm onto the other: each sided joint (r_..., l_...) becomes its counterpart with
// the rotation mirrored at the sagittal plane (the skeleton's two sides are mirror images, so a local
// rotation (w, x, y, z) becomes (w, x, -y, -z)). Joints without a counterpart and face channels stay the
// dominant copy's. Only SymMS is mirrored: the skeleton's rest pose is not symmetric up/down or front/back,
// so other symmetries have no joint-space mirror; their keyframes are left out of the copy with a warning.
void GestureResolver::mirror_keyframes(ResolvedConstraint& r, const Mirror& m) {
  if (m.symmetry != spec::Symmetry::kSymMS) {
    diag_.warning(r.where, "keyframes inside a symmetry other than SymMS are not mirrored: the " +
                               std::string(part_name(r.part)) + " copy leaves them out");
    r.keyframes.clear();
    return;
  }
  const body::Skeleton& skeleton = bv_.skeleton();
  const auto counterpart = [&](int joint) {
    const std::string& name = skeleton.name(joint);
    if (name.size() < 2 || name[1] != '_' || (name[0] != 'r' && name[0] != 'l')) return -1;
    return skeleton.find(std::string(1, name[0] == 'r' ? 'l' : 'r').append(name, 1));
  };
  for (auto& k : r.keyframes) {
    for (auto& phase : k.phases) {
      for (auto& frame : phase.frames) {
        std::vector<JointRotation> joints;
        for (const auto& jr : frame.joints) {
          const int j = counterpart(jr.joint);
          if (j < 0) continue;
          const Quat q(jr.rotation.w(), jr.rotation.x(), -jr.rotation.y(), -jr.rotation.z());
          joints.push_back({j, skeleton.clamp(j, q)});
        }
        frame.joints = std::move(joints);
        frame.face.clear();
      }
    }
  }
}

void GestureResolver::compare_explicit(const ResolvedConstraint& mirrored, const ResolvedConstraint& given) {
  bool differs = false;
  if (!mirrored.locations.empty() && !given.locations.empty()) {
    differs = (mirrored.locations.back().end - given.locations.back().end).norm() > 0.01f;
  } else if (!mirrored.directions.empty() && !given.directions.empty()) {
    const Vec3& a = mirrored.directions.back().end;
    const Vec3& b = given.directions.back().end;
    differs = mirrored.point_to ? (a - b).norm() > 0.01f : body::angle_between(a, b) > 5.0f * body::kDegToRad;
  } else if (!mirrored.hand_shapes.empty() && !given.hand_shapes.empty()) {
    differs = mirrored.hand_shapes.back().end_symbol != given.hand_shapes.back().end_symbol;
  }
  if (differs) {
    diag_.warning(given.where, std::string(part_name(given.part)) + " " + slot_name(given.slot) + " " +
                                   given.value +
                                   " is given inside the symmetry and differs from the mirrored " +
                                   std::string(part_name(part_of(other(placing_arm(given.part))))) +
                                   " value " + mirrored.value + "; the given value is used");
  }
}

}  // namespace

std::string_view part_name(Part p) {
  switch (p) {
    case Part::kRightArm:
      return spec::to_string(spec::Scope::kRightArm);
    case Part::kLeftArm:
      return spec::to_string(spec::Scope::kLeftArm);
    case Part::kHead:
      return spec::to_string(spec::Scope::kHead);
    case Part::kNeck:
      return spec::to_string(spec::Scope::kNeck);
    case Part::kFace:
      return spec::to_string(spec::Scope::kFace);
    case Part::kBody:
      return spec::to_string(spec::Scope::kBody);
  }
  return "";
}

Part part_of(spec::Arm arm) { return arm == spec::Arm::kRight ? Part::kRightArm : Part::kLeftArm; }

std::optional<spec::Arm> arm_of(Part p) {
  if (p == Part::kRightArm) return spec::Arm::kRight;
  if (p == Part::kLeftArm) return spec::Arm::kLeft;
  return std::nullopt;
}

bool ResolvedGesture::uses(Part p) const {
  return std::any_of(constraints.begin(), constraints.end(),
                     [&](const ResolvedConstraint& c) { return c.part == p; });
}

int ResolvedGesture::count(Part p, spec::Slot slot) const {
  return static_cast<int>(
      std::count_if(constraints.begin(), constraints.end(),
                    [&](const ResolvedConstraint& c) { return c.part == p && c.slot == slot; }));
}

int ResolvedGesture::stroke_count(Part arm) const {
  int n = 0;
  for (const auto& c : constraints) {
    if (c.part != arm || c.slot != spec::Slot::kHandLocation || !c.dynamic) continue;
    for (const auto& s : c.locations) n += s.kind == SegmentKind::kVia ? 0 : 1;
  }
  return n;
}

namespace {

std::optional<ResolvedGesture> resolve_one(const spec::Gesture& gesture, const BodyVocabulary& vocabulary,
                                           Diagnostics& diag, const ResolveOptions& options) {
  ResolvedGesture out;
  out.id = gesture.id;
  out.behavior_id = gesture.behavior_id;
  out.form = gesture.form;
  out.affiliate = gesture.affiliate;
  out.timing = gesture.timing;
  out.bml_start = gesture.bml_start;
  out.point_stroke = gesture.point_stroke;
  out.where = gesture.where;
  GestureResolver resolver(vocabulary, options, diag, out);
  if (!resolver.run(gesture)) return std::nullopt;
  return out;
}

}  // namespace

std::optional<ResolvedGesture> resolve_gesture(const spec::Gesture& gesture, const BodyVocabulary& vocabulary,
                                               std::vector<spec::Diagnostic>& diagnostics,
                                               const ResolveOptions& options) {
  Diagnostics diag(diagnostics);
  return resolve_one(gesture, vocabulary, diag, options);
}

ResolveResult resolve(const spec::Utterance& utterance, const BodyVocabulary& vocabulary,
                      const ResolveOptions& options) {
  ResolveResult result;
  // One bounded list of problems for the whole utterance.
  Diagnostics diag(result.diagnostics);
  for (const auto& g : utterance.gestures) {
    if (diag.saturated()) break;
    if (auto r = resolve_one(g, vocabulary, diag, options)) result.gestures.push_back(std::move(*r));
  }
  return result;
}

}  // namespace coverbal::murml
