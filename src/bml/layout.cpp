#include "bml/layout.h"

#include <algorithm>
#include <limits>

namespace coverbal::bml {

namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

Segment rigid(double s) { return {s, s, s}; }

}  // namespace

Layout estimated_layout(const Behavior& behavior, const LayoutParams& p) {
  Layout l;
  const std::size_t points = behavior.sync_points().size();
  switch (behavior.kind) {
    case BehaviorKind::kSpeech: {
      double since = 0.0;
      for (const TextItem& t : behavior.text) {
        if (t.kind == TextItem::Kind::kWord) {
          since += p.seconds_per_word;
        } else {
          l.segments.push_back(rigid(since));
          since = 0.0;
        }
      }
      l.segments.push_back(rigid(since));
      return l;
    }
    case BehaviorKind::kGesture:
    case BehaviorKind::kPointing:
    case BehaviorKind::kHead:
    case BehaviorKind::kMurmlGesture: {
      // start, ready, strokeStart, stroke, strokeEnd, relax, end.
      const double peak = std::min(p.stroke_offset, p.stroke);
      // The motor layer prepares right before the stroke (no pre-stroke hold) and plays a stroke at its
      // natural speed or faster, to half (timed_synchrony); the post-stroke hold lasts as long as asked.
      l.segments = {{p.preparation, 0.5 * p.preparation, 2.0 * p.preparation},
                    {0.0, 0.0, 0.0},
                    {peak, 0.5 * peak, peak},
                    {p.stroke - peak, 0.5 * (p.stroke - peak), p.stroke - peak},
                    {0.0, 0.0, kUnbounded},
                    {p.retraction, 0.5 * p.retraction, 2.0 * p.retraction}};
      break;
    }
    case BehaviorKind::kGaze:
    case BehaviorKind::kFaceLexeme:
    case BehaviorKind::kFaceFacs:
    case BehaviorKind::kMurmlFace:
      // start, ready/attackPeak, relax, end.
      l.segments = {{p.attack, p.attack / 3.0, 2.0 * p.attack},
                    {p.sustain, 0.0, kUnbounded},
                    {p.decay, p.decay / 3.0, 2.0 * p.decay}};
      break;
    case BehaviorKind::kGazeShift:
    case BehaviorKind::kFaceShift:
      // start, end: the change takes an attack, or as long as asked.
      l.segments = {{p.attack, p.attack / 3.0, kUnbounded}};
      break;
    default:
      break;
  }
  if (l.segments.size() + 1 != points)
    l.segments.assign(points > 0 ? points - 1 : 0, Segment{0.0, 0.0, kUnbounded});
  return l;
}

FullStrength full_strength(std::span<const double> strength, double tolerance) {
  FullStrength out;
  for (const double s : strength) out.full = std::max(out.full, s);
  out.first = strength.size();
  for (std::size_t i = 0; i < strength.size(); ++i) {
    if (strength[i] < out.full - tolerance) continue;
    out.first = std::min(out.first, i);
    out.last = i;
  }
  if (out.first == strength.size()) out.first = 0;
  return out;
}

}  // namespace coverbal::bml
