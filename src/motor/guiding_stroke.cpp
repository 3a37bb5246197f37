#include "motor/guiding_stroke.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace coverbal::motor {
namespace {

constexpr double kPi = std::numbers::pi;

// A curvilinear stroke's normal must keep this much of its length after removing its chord component.
constexpr double kMinNormalSine = 0.1;

// Shape constants of curvilinear strokes, chosen so that every curve of the parameter range keeps one
// bell-shaped speed profile (docs/motor.md shows the measurements).
constexpr double kRectangularBlend = 0.7;  // how far roundness -1 goes towards the squarish superellipse
constexpr double kTriangularBlend = 0.5;   // how far roundness +1 goes towards the triangle
constexpr double kSkewWarp = 0.4;          // a -> a - k s a (1 - a)
// An S of curvature c: two arcs as high over their half chords as a C of kSHeight * c (0.45 pi each at 1).
const double kSHeight = std::tan(0.45 * kPi / 4.0);

// The ideal curve of a curvilinear stroke in chord coordinates: a in [0, 1] along the chord from start to
// end, y towards the mover's left, both in chord lengths.
struct IdealCurve {
  bool s_form = false;
  double theta = 0.0;      // central angle of the circular arc (of each half, for an S)
  double roundness = 0.0;  // [-1, 1]
  double skewness = 0.0;   // [-1, 1]

  // The height of the (half-)curve over the unit chord at x in [0, 1]: the circular arc, blended towards a
  // squarish superellipse (roundness < 0) or a triangle (roundness > 0) of the same height.
  double height(double x) const {
    if (theta < 1e-6) return 0.0;
    const double r = 0.5 / std::sin(0.5 * theta), c = r * std::cos(0.5 * theta), sagitta = r - c;
    const double u = x - 0.5;
    const double arc = std::sqrt(std::max(0.0, r * r - u * u)) - c;
    const double e = std::abs(2.0 * u);
    if (roundness < 0.0) {
      const double square = sagitta * std::cbrt(std::max(0.0, 1.0 - e * e * e));
      return arc + kRectangularBlend * -roundness * (square - arc);
    }
    return arc + kTriangularBlend * roundness * (sagitta * (1.0 - e) - arc);
  }
  Eigen::Vector2d at(double a) const {
    const double y = !s_form ? height(a) : (a < 0.5 ? 0.5 * height(2.0 * a) : -0.5 * height(2.0 * a - 1.0));
    // Skewness warps the chord coordinate monotonically: positive moves the bulge towards the start.
    return {a - kSkewWarp * skewness * a * (1.0 - a), y};
  }
};

// The point of a circular arc of central angle theta over the unit chord at arc-length fraction f.
Eigen::Vector2d arc_point(double theta, double f) {
  if (theta < 1e-6) return {f, 0.0};
  const double r = 0.5 / std::sin(0.5 * theta), phi = theta * (f - 0.5);
  return {0.5 + r * std::sin(phi), r * (std::cos(phi) - std::cos(0.5 * theta))};
}

// The points of the ideal curve at arc-length fractions f and 1 - f: in closed form for round, symmetric
// curves, else along a fine polyline of it.
std::array<Eigen::Vector2d, 2> sample_at_length(const IdealCurve& c, double f) {
  if (c.roundness == 0.0 && c.skewness == 0.0) {
    if (!c.s_form) return {arc_point(c.theta, f), arc_point(c.theta, 1.0 - f)};
    // An S is two equal arcs: the fraction f of its length lies at 2f of the first one.
    const Eigen::Vector2d q = 0.5 * arc_point(c.theta, 2.0 * f);
    return {q, Eigen::Vector2d(1.0 - q.x(), -q.y())};
  }
  constexpr int kPieces = 48;
  std::array<Eigen::Vector2d, kPieces + 1> p;
  std::array<double, kPieces + 1> length;
  p[0] = c.at(0.0);
  length[0] = 0.0;
  for (int i = 1; i <= kPieces; ++i) {
    p[i] = c.at(static_cast<double>(i) / kPieces);
    length[i] = length[i - 1] + (p[i] - p[i - 1]).norm();
  }
  std::array<Eigen::Vector2d, 2> out;
  for (int k = 0; k < 2; ++k) {
    const double target = (k == 0 ? f : 1.0 - f) * length[kPieces];
    int i = 1;
    while (i < kPieces && length[i] < target) ++i;
    const double w = (target - length[i - 1]) / std::max(length[i] - length[i - 1], 1e-15);
    out[k] = p[i - 1] + w * (p[i] - p[i - 1]);
  }
  return out;
}

}  // namespace

bool strokes_valid(const HandState& start, std::span<const GuidingStroke> strokes, std::string* why) {
  // `why` is written only on failure, so the check allocates nothing on the frame path.
  auto fail = [&](std::size_t i, const char* what) {
    if (why) *why = (i == 0 ? std::string("start state") : "stroke " + std::to_string(i)) + ": " + what;
    return false;
  };
  if (!std::isfinite(start.time) || !start.position.allFinite() || !start.velocity.allFinite()) {
    return fail(0, "time, position and velocity must be finite");
  }
  double t = start.time;
  Vec3d from = start.position;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const GuidingStroke& s = strokes[i];
    if (!s.end_position.allFinite() || !std::isfinite(s.end_time)) {
      return fail(i + 1, "end position and end time must be finite");
    }
    if (!(s.end_time >= t + kMinStrokeDuration)) {
      return fail(i + 1, "end time is not after the previous stroke's end (or the start)");
    }
    if (!std::isnan(s.gain) && !(s.gain > 0.0 && std::isfinite(s.gain))) {
      return fail(i + 1, "velocity gain factor must be positive");
    }
    if (!s.end_velocity.array().isNaN().all() && !s.end_velocity.allFinite()) {
      return fail(i + 1, "end velocity must be finite in all three components, or NaN in all");
    }
    if (s.kind == StrokeKind::kCurvilinear) {
      const Vec3d chord = s.end_position - from;
      if (chord.norm() < kMinCurveChord)
        return fail(i + 1, "a curvilinear stroke needs distinct start and end");
      if (!s.normal.allFinite() || s.normal.norm() < 1e-9)
        return fail(i + 1, "movement plane normal is zero");
      if (!curve_well_posed(from, s))
        return fail(i + 1, "movement plane normal is parallel to the stroke's chord");
      if (!std::isnan(s.curvature) && !(s.curvature > 0.0 && s.curvature <= 1.0)) {
        return fail(i + 1, "curvature must lie in (0, 1]");
      }
      if (!(s.roundness >= -1.0 && s.roundness <= 1.0)) return fail(i + 1, "roundness must lie in [-1, 1]");
      if (!(s.skewness >= -1.0 && s.skewness <= 1.0)) return fail(i + 1, "skewness must lie in [-1, 1]");
    } else if (s.kind != StrokeKind::kLinear) {
      return fail(i + 1, "unknown stroke kind");
    }
    t = s.end_time;
    from = s.end_position;
  }
  return true;
}

std::string validate_strokes(const HandState& start, std::span<const GuidingStroke> strokes) {
  std::string why;
  return strokes_valid(start, strokes, &why) ? std::string() : why;
}

bool curve_well_posed(const Vec3d& start, const GuidingStroke& stroke) {
  const Vec3d chord = stroke.end_position - start;
  const double length = chord.norm();
  const double normal = stroke.normal.norm();
  if (!(length >= kMinCurveChord) || !std::isfinite(length) || !(normal >= 1e-9) || !std::isfinite(normal)) {
    return false;
  }
  return (stroke.normal / normal).cross(chord / length).norm() >= kMinNormalSine;
}

std::array<Vec3d, 2> curve_inner_points(const Vec3d& start, const GuidingStroke& stroke, double curvature) {
  const Vec3d chord = stroke.end_position - start;
  const double length = chord.norm();
  if (!curve_well_posed(start, stroke)) {
    return {start + kInnerArcFraction * chord, start + (1.0 - kInnerArcFraction) * chord};
  }
  const Vec3d along = chord / length;
  const Vec3d normal = (stroke.normal - stroke.normal.dot(along) * along).normalized();
  const Vec3d left = normal.cross(along);  // the mover's left, seen from the normal's side
  IdealCurve c;
  c.s_form = arcs(stroke.form) == 2;
  // The documented extent is the arc's height over half its chord: tan(theta / 4) for a circular arc.
  c.theta = 4.0 * std::atan(std::clamp(curvature, 0.0, 1.0) * (c.s_form ? kSHeight : 1.0));
  c.roundness = stroke.roundness;
  c.skewness = stroke.skewness;
  const auto bulge = static_cast<double>(side(stroke.form)) * left;
  const auto q = sample_at_length(c, kInnerArcFraction);
  return {start + length * (q[0].x() * along + q[0].y() * bulge),
          start + length * (q[1].x() * along + q[1].y() * bulge)};
}

}  // namespace coverbal::motor
