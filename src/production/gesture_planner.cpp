#include "production/gesture_planner.h"

#include <algorithm>
#include <cmath>

namespace coverbal::production {

namespace {

using body::Quat;
using body::Vec3;
using murml::Part;
using murml::part_of;
using murml::ResolvedConstraint;
using murml::SegmentKind;
using murml::TimingNode;

Vec3d d(const Vec3& v) { return v.cast<double>(); }

// A constraint's place on the stroke's clock.
struct Placement {
  double begin = 0.0;
  double end = 0.0;
};

class Planner {
 public:
  Planner(const murml::ResolvedGesture& g, const ProductionParams& p, const murml::BodyVocabulary& v)
      : g_(g), p_(p), v_(v), place_(g.constraints.size()) {}

  GesturePlan run(int index) {
    GesturePlan plan;
    plan.id = g_.id.empty() ? g_.behavior_id : g_.id;  // MURML names a gesture by either
    plan.gesture = index;
    if (!g_.timing_tree.empty()) place(0, 0.0, natural(0));
    for (const spec::Arm arm : {spec::Arm::kRight, spec::Arm::kLeft}) {
      if (!g_.uses(part_of(arm))) continue;
      ArmStroke s = plan_arm(arm);
      plan.stroke_duration = std::max(plan.stroke_duration, s.duration);
      for (const auto& stroke : s.strokes) plan.breakpoints.push_back(stroke.end_time);
      plan.arms.push_back(std::move(s));
    }
    plan_gaze(plan);
    plan_keyframes(plan);
    for (auto& a : plan.arms) a.duration = plan.stroke_duration;
    std::sort(plan.breakpoints.begin(), plan.breakpoints.end());
    plan.breakpoints.erase(std::unique(plan.breakpoints.begin(), plan.breakpoints.end(),
                                       [](double a, double b) { return std::abs(a - b) < 1e-6; }),
                           plan.breakpoints.end());
    return plan;
  }

 private:
  // The time a guiding stroke of this length takes (the log law with the stroke constant).
  double segment_time(double length, SegmentKind kind) const {
    double t = std::max(p_.min_segment, p_.stroke_c * std::log(1.0 + length));
    if (kind == SegmentKind::kChop) t = std::max(p_.min_segment * p_.chop_factor, t * p_.chop_factor);
    return t;
  }

  // Natural durations: movements of the wrist take the log law's time; other dynamics adapt to what runs
  // beside them (0 here), static constraints hold throughout (0).
  double leaf_natural(const ResolvedConstraint& c) const {
    if (!c.dynamic) return 0.0;
    if (!c.keyframes.empty()) {
      double t = 0.0;  // keyframes take the time their frames give
      for (const murml::Keyframes& k : c.keyframes) t = std::max(t, keyframes_duration(k));
      return t;
    }
    if (c.slot == spec::Slot::kHandLocation) {
      double t = 0.0;
      for (const auto& s : c.locations) {
        if (s.kind == SegmentKind::kTarget) continue;
        const double length =
            s.has_start || s.relative ? (s.end - (s.relative ? Vec3::Zero() : s.start)).norm() : 0.2;
        t += segment_time(length, s.kind);
      }
      return t;
    }
    return 0.0;
  }

  double flexible_natural(const ResolvedConstraint& c) const {
    const std::size_t n = std::max({c.directions.size(), c.hand_shapes.size(), std::size_t{1}});
    return 0.3 * static_cast<double>(n);
  }

  double natural(int node) const {
    const TimingNode& n = g_.timing_tree[node];
    double t = 0.0;
    if (n.kind == TimingNode::Kind::kConstraint) {
      const ResolvedConstraint& c = g_.constraints[n.constraint];
      t = leaf_natural(c);
      if (t == 0.0 && c.dynamic) t = flexible_natural(c);
    } else if (n.kind == TimingNode::Kind::kSequence) {
      for (int k : n.children) t += step(k);
    } else {
      for (int k : n.children) t = std::max(t, natural(k));
    }
    if (n.start && n.end && *n.end > *n.start) t = *n.end - *n.start;
    return t;
  }

  // A sequence's child takes its natural time; one without (static postures, one after another) is held
  // for the static stroke's time.
  double step(int node) const { return std::max(natural(node), p_.static_duration); }

  void place(int node, double begin, double duration) {
    const TimingNode& n = g_.timing_tree[node];
    if (n.start && n.end && *n.end > *n.start && node != 0) {
      begin = *n.start;
      duration = *n.end - *n.start;
    }
    if (n.kind == TimingNode::Kind::kConstraint) {
      place_[n.constraint] = {begin, begin + duration};
      return;
    }
    if (n.kind == TimingNode::Kind::kParallel) {
      for (int k : n.children) place(k, begin, duration);
      return;
    }
    double total = 0.0;
    for (int k : n.children) total += step(k);
    double t = begin;
    for (int k : n.children) {
      const double share = total > 0.0 ? duration * step(k) / total : duration / n.children.size();
      place(k, t, share);
      t += share;
    }
  }

  ArmStroke plan_arm(spec::Arm arm) {
    ArmStroke s;
    s.arm = arm;
    const Part part = part_of(arm);
    // The arm's location constraints in time order: movements (dynamic) and places (static; several in a
    // sequence are visited one after another).
    std::vector<int> moves;
    for (std::size_t i = 0; i < g_.constraints.size(); ++i) {
      const ResolvedConstraint& c = g_.constraints[i];
      if (c.part == part && c.slot == spec::Slot::kHandLocation && !c.locations.empty()) {
        moves.push_back(static_cast<int>(i));
      }
    }
    std::stable_sort(moves.begin(), moves.end(),
                     [&](int a, int b) { return place_[a].begin < place_[b].begin; });

    // Where the stroke starts: the first movement's start or the first place, else the hand.
    bool known = false;
    if (!moves.empty()) {
      const ResolvedConstraint& first = g_.constraints[moves.front()];
      if (!first.dynamic) {
        s.start = d(first.locations.front().end);
        known = true;
      } else {
        for (const auto& seg : first.locations) {
          if (seg.kind == SegmentKind::kTarget) continue;
          if (seg.has_start && !seg.relative) {
            s.start = d(seg.start);
            known = true;
          }
          break;
        }
        // A movement without a start begins at a place given beside it.
        for (std::size_t k = 1; !known && k < moves.size(); ++k) {
          const ResolvedConstraint& c = g_.constraints[moves[k]];
          if (!c.dynamic && place_[moves[k]].begin <= place_[moves.front()].begin + 1e-9) {
            s.start = d(c.locations.front().end);
            known = true;
          }
        }
      }
    }
    s.start_from_current = !known;

    // The guiding strokes, in time order; a movement that does not start where the last one ended is joined
    // to it by a connecting stroke, which delays what follows.
    Vec3d at = known ? s.start : Vec3d::Zero();
    double delay = 0.0;
    for (int m : moves) {
      const ResolvedConstraint& c = g_.constraints[m];
      if (!c.dynamic) {
        // A later place: the hand moves there at the beginning of its time and stays.
        const Vec3d target = d(c.locations.front().end);
        if (!known || (target - at).norm() < 1e-3) continue;
        const Placement pl = place_[m];
        const double from = std::max(pl.begin + delay, s.strokes.empty() ? 0.0 : s.strokes.back().end_time);
        const double move =
            std::max(p_.min_segment, segment_time((target - at).norm(), SegmentKind::kLinear));
        const double arrive = from + std::min(move, std::max(pl.end - pl.begin, p_.min_segment));
        s.strokes.push_back(motor::GuidingStroke::linear(target, arrive));
        at = target;
        continue;
      }
      std::vector<const murml::LocationSegment*> segs;
      for (const auto& seg : c.locations) {
        if (seg.kind != SegmentKind::kTarget) segs.push_back(&seg);
      }
      if (segs.empty()) continue;
      double natural_total = 0.0;
      std::vector<double> natural_each;
      Vec3d from = at;
      for (const auto* seg : segs) {
        const Vec3d a = seg->has_start && !seg->relative ? d(seg->start) : from;
        const Vec3d b = seg->relative ? from + d(seg->end) : d(seg->end);
        natural_each.push_back(segment_time((b - a).norm(), seg->kind));
        natural_total += natural_each.back();
        from = b;
      }
      const Placement pl = place_[m];
      const double span = std::max(pl.end - pl.begin, 1e-3);
      double t = std::max(pl.begin + delay, s.strokes.empty() ? 0.0 : s.strokes.back().end_time);
      for (std::size_t k = 0; k < segs.size(); ++k) {
        const auto* seg = segs[k];
        if (seg->has_start && !seg->relative && (d(seg->start) - at).norm() > 1e-3) {
          // A jump between movements: bridge it.
          const double bridge = segment_time((d(seg->start) - at).norm(), SegmentKind::kLinear);
          t += bridge;
          delay += bridge;
          s.strokes.push_back(motor::GuidingStroke::linear(d(seg->start), t));
          at = d(seg->start);
        }
        const Vec3d end = seg->relative ? at + d(seg->end) : d(seg->end);
        t += span * natural_each[k] / natural_total;
        if (seg->kind == SegmentKind::kCurve) {
          s.strokes.push_back(motor::GuidingStroke::curve(end, t, d(seg->curve.normal), seg->curve.shape,
                                                          std::clamp<double>(seg->curve.extent, 0.05, 1.0),
                                                          seg->curve.roundness, seg->curve.skewedness));
        } else {
          s.strokes.push_back(motor::GuidingStroke::linear(
              end, t, seg->kind == SegmentKind::kVia ? p_.via_gain : motor::kNaN));
        }
        at = end;
      }
    }
    s.dynamic = !s.strokes.empty();
    double duration = s.dynamic ? s.strokes.back().end_time : p_.static_duration;
    if (s.dynamic) {
      s.repeatable =
          (s.strokes.back().end_position - (s.start_from_current ? Vec3d::Zero() : s.start)).norm() <
          p_.repeat_closure;
    }
    // Hand orientation and shape keyed over the stroke.
    plan_orientation(arm, s, duration);
    plan_hand_shape(arm, s, duration);
    for (const auto& k : s.orientation) duration = std::max(duration, k.time);
    for (const auto& k : s.hand_shape) duration = std::max(duration, k.time);
    s.duration = duration;
    return s;
  }

  // A direction constraint as keys: (time, direction) on the stroke's clock.
  std::vector<std::pair<double, Vec3>> direction_keys(Part part, spec::Slot slot, double duration) const {
    // Static directions hold from the beginning of their time (several in a sequence follow each other);
    // a dynamic one moves through its segments over its time.
    std::vector<std::pair<double, Vec3>> keys;
    for (std::size_t i = 0; i < g_.constraints.size(); ++i) {
      const ResolvedConstraint& c = g_.constraints[i];
      if (c.part != part || c.slot != slot || c.directions.empty()) continue;
      Placement pl = place_[i];
      if (!c.dynamic) {
        keys.push_back({pl.begin, c.directions.front().end.normalized()});
        continue;
      }
      if (pl.end - pl.begin < 1e-6) pl = {pl.begin, pl.begin + duration};
      const int n = static_cast<int>(c.directions.size());
      const auto& first = c.directions.front();
      keys.push_back({pl.begin, (first.has_start ? first.start : first.end).normalized()});
      for (int k = 0; k < n; ++k) {
        keys.push_back({pl.begin + (pl.end - pl.begin) * (k + 1) / n, c.directions[k].end.normalized()});
      }
    }
    std::stable_sort(keys.begin(), keys.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    // One direction per time: a later constraint at the same time replaces an earlier one.
    std::vector<std::pair<double, Vec3>> out;
    for (const auto& k : keys) {
      if (!out.empty() && k.first - out.back().first < 1e-6) {
        out.back() = k;
      } else {
        out.push_back(k);
      }
    }
    return out;
  }

  static Vec3 direction_at(const std::vector<std::pair<double, Vec3>>& keys, double t) {
    if (keys.empty()) return Vec3::Zero();
    if (t <= keys.front().first) return keys.front().second;
    for (std::size_t k = 1; k < keys.size(); ++k) {
      if (t <= keys[k].first) {
        const double u = (t - keys[k - 1].first) / std::max(keys[k].first - keys[k - 1].first, 1e-9);
        const Quat r = Quat::FromTwoVectors(keys[k - 1].second, keys[k].second);
        return Quat::Identity().slerp(static_cast<float>(u), r) * keys[k - 1].second;
      }
    }
    return keys.back().second;
  }

  void plan_orientation(spec::Arm arm, ArmStroke& s, double duration) const {
    const Part part = part_of(arm);
    const auto palm = direction_keys(part, spec::Slot::kPalmOrientation, duration);
    const auto fingers = direction_keys(part, spec::Slot::kExtFingerOrientation, duration);
    if (palm.empty() && fingers.empty()) return;
    std::vector<double> times;
    times.reserve(palm.size() + fingers.size());
    for (const auto& k : palm) times.push_back(k.first);
    for (const auto& k : fingers) times.push_back(k.first);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end(), [](double a, double b) { return b - a < 1e-6; }),
                times.end());
    const float out = arm == spec::Arm::kRight ? -1.0f : 1.0f;
    for (const double t : times) {
      Vec3 p = palm.empty() ? Vec3::Zero() : direction_at(palm, t);
      Vec3 f = fingers.empty() ? Vec3::Zero() : direction_at(fingers, t);
      // A direction left open takes a natural default: palm down (inwards when the fingers point down or
      // up), fingers forward (up when the palm faces forward or back).
      if (palm.empty()) p = std::abs(f.y()) > 0.9f ? Vec3(-out, 0.0f, 0.0f) : Vec3(0.0f, -1.0f, 0.0f);
      if (fingers.empty()) f = std::abs(p.z()) > 0.9f ? Vec3::UnitY() : Vec3::UnitZ();
      std::optional<Quat> q = v_.hand_orientation(arm, f, p);
      // Fingers along the palm's normal ask the impossible: keep the palm, fingers as by default.
      if (!q) q = v_.hand_orientation(arm, std::abs(p.z()) > 0.9f ? Vec3::UnitY() : Vec3::UnitZ(), p);
      if (q) s.orientation.push_back({t, *q});
    }
  }

  void plan_hand_shape(spec::Arm arm, ArmStroke& s, double duration) const {
    const Part part = part_of(arm);
    for (std::size_t i = 0; i < g_.constraints.size(); ++i) {
      const ResolvedConstraint& c = g_.constraints[i];
      if (c.part != part || c.slot != spec::Slot::kHandShape || c.hand_shapes.empty()) continue;
      Placement pl = place_[i];
      if (!c.dynamic) {
        s.hand_shape.push_back({pl.begin, c.hand_shapes.front().end});
        continue;
      }
      if (pl.end - pl.begin < 1e-6) pl = {pl.begin, pl.begin + duration};
      const auto& first = c.hand_shapes.front();
      s.hand_shape.push_back({pl.begin, first.has_start ? first.start : first.end});
      const int n = static_cast<int>(c.hand_shapes.size());
      for (int k = 0; k < n; ++k) {
        s.hand_shape.push_back({pl.begin + (pl.end - pl.begin) * (k + 1) / n, c.hand_shapes[k].end});
      }
    }
    std::stable_sort(s.hand_shape.begin(), s.hand_shape.end(),
                     [](const PostureKey& a, const PostureKey& b) { return a.time < b.time; });
    std::vector<PostureKey> out;
    for (const auto& k : s.hand_shape) {
      if (!out.empty() && k.time - out.back().time < 1e-6) {
        out.back() = k;
      } else {
        out.push_back(k);
      }
    }
    s.hand_shape = std::move(out);
  }

  void plan_gaze(GesturePlan& plan) const {
    for (const Part part : {Part::kHead, Part::kNeck}) {
      for (std::size_t i = 0; i < g_.constraints.size(); ++i) {
        const ResolvedConstraint& c = g_.constraints[i];
        if (c.part != part || c.directions.empty()) continue;
        if (c.slot != spec::Slot::kGazeDirection && c.slot != spec::Slot::kNeck) continue;
        plan.gaze_point_to = c.point_to;
        const double dur = std::max(plan.stroke_duration, p_.static_duration);
        if (!c.dynamic) {
          plan.gaze.push_back({0.0, c.directions.front().end});
        } else {
          const auto& first = c.directions.front();
          plan.gaze.push_back({0.0, first.has_start ? first.start : first.end});
          const int n = static_cast<int>(c.directions.size());
          for (int k = 0; k < n; ++k) plan.gaze.push_back({dur * (k + 1) / n, c.directions[k].end});
        }
        return;
      }
    }
  }

  static double keyframes_duration(const murml::Keyframes& k) {
    double t = 0.0;
    for (const murml::KeyframePhase& p : k.phases) {
      if (!p.frames.empty()) t += p.frames.back().time;
    }
    return t;
  }

  // Each keyframed constraint as a track from its place on the stroke's clock: its frames in time order,
  // every joint and channel it names in every frame.
  void plan_keyframes(GesturePlan& plan) const {
    for (std::size_t i = 0; i < g_.constraints.size(); ++i) {
      for (const murml::Keyframes& k : g_.constraints[i].keyframes) {
        KeyframeTrack track;
        track.mode = k.mode;
        for (const murml::KeyframePhase& p : k.phases) {
          for (const murml::Keyframe& f : p.frames) {
            for (const murml::JointRotation& j : f.joints) {
              if (std::find(track.joints.begin(), track.joints.end(), j.joint) == track.joints.end())
                track.joints.push_back(j.joint);
            }
            for (const murml::FaceWeight& w : f.face) {
              if (std::find(track.channels.begin(), track.channels.end(), w.channel) == track.channels.end())
                track.channels.push_back(w.channel);
            }
          }
        }
        const std::size_t nj = track.joints.size(), nc = track.channels.size();
        std::vector<Quat> rotation(nj, Quat::Identity());
        std::vector<float> weight(nc, 0.0f);
        double phase_start = place_[i].begin;
        for (const murml::KeyframePhase& p : k.phases) {
          for (const murml::Keyframe& f : p.frames) {
            for (const murml::JointRotation& j : f.joints) {
              const auto at = std::find(track.joints.begin(), track.joints.end(), j.joint);
              rotation[static_cast<std::size_t>(at - track.joints.begin())] = j.rotation;
            }
            for (const murml::FaceWeight& w : f.face) {
              const auto at = std::find(track.channels.begin(), track.channels.end(), w.channel);
              weight[static_cast<std::size_t>(at - track.channels.begin())] = w.weight;
            }
            const double t = phase_start + f.time;
            if (!track.times.empty() && t <= track.times.back() + 1e-6) {
              // Frames at one time: the last one counts.
              std::copy(rotation.begin(), rotation.end(), track.rotations.end() - static_cast<long>(nj));
              std::copy(weight.begin(), weight.end(), track.weights.end() - static_cast<long>(nc));
              continue;
            }
            track.times.push_back(t);
            track.rotations.insert(track.rotations.end(), rotation.begin(), rotation.end());
            track.weights.insert(track.weights.end(), weight.begin(), weight.end());
          }
          if (!p.frames.empty()) phase_start += p.frames.back().time;
        }
        if (track.times.empty() || (nj == 0 && nc == 0)) continue;
        plan.stroke_duration = std::max(plan.stroke_duration, track.end());
        plan.keyframes.push_back(std::move(track));
      }
    }
  }

  const murml::ResolvedGesture& g_;
  const ProductionParams& p_;
  const murml::BodyVocabulary& v_;
  std::vector<Placement> place_;
};

}  // namespace

void scale_stroke(GesturePlan& plan, double factor) {
  for (auto& a : plan.arms) {
    for (auto& s : a.strokes) s.end_time *= factor;
    for (auto& k : a.orientation) k.time *= factor;
    for (auto& k : a.hand_shape) k.time *= factor;
    a.duration *= factor;
  }
  for (auto& k : plan.gaze) k.time *= factor;
  for (auto& track : plan.keyframes) {
    for (double& t : track.times) t *= factor;
  }
  for (auto& b : plan.breakpoints) b *= factor;
  plan.stroke_duration *= factor;
}

bool GesturePlan::uses(spec::Arm a) const { return arm(a) != nullptr; }

const ArmStroke* GesturePlan::arm(spec::Arm a) const {
  for (const auto& s : arms) {
    if (s.arm == a) return &s;
  }
  return nullptr;
}

GesturePlan plan_gesture(const murml::ResolvedGesture& gesture, int index, const ProductionParams& params,
                         const murml::BodyVocabulary& vocabulary) {
  return Planner(gesture, params, vocabulary).run(index);
}

}  // namespace coverbal::production
