#include "motor/trajectory.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/embedded_data.h"
#include "common/error.h"
#include "common/json_reader.h"

namespace coverbal::motor {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTinyLength = 1e-9;                           // metres
constexpr double kMinPreparation = 10.0 * kMinStrokeDuration;  // seconds: log_law.min_duration at least

// The times of a curvilinear stroke's two inner data points (the paper's t_1 and t_2).
std::array<double, 2> inner_times(double ts, double te) {
  return {ts + 2.0 * (te - ts) / 5.0, ts + 3.0 * (te - ts) / 5.0};
}

}  // namespace

// ---------------------------------------------------------------------------------------------- params

TrajectoryParams TrajectoryParams::from_json(std::string_view text, const body::Skeleton& skeleton,
                                             std::string_view source) {
  return data::read_json(text, source, [&](const data::JsonObject& root) {
    auto vec3 = [](const data::JsonValue& v) {
      const auto x = v.numbers<3>(-10.0, 10.0);
      return Vec3d(x[0], x[1], x[2]);
    };
    root.comment("description");
    root.comment("tangent_description");
    TrajectoryParams p;
    const auto law = root.object("log_law");
    law.comment("description");
    p.log_law_c = law.number("c", 0.0, 100.0);
    const auto min_duration = law.at("min_duration");
    p.min_preparation = min_duration.number(0.0, 10.0);
    law.finish();
    // Shorter preparations would fall below the shortest stroke trajectory formation accepts (the gesture
    // would fail to form, or be dropped as already at its start).
    if (p.min_preparation < kMinPreparation) {
      static_assert(kMinPreparation == 0.01, "the message below names it");
      min_duration.fail("must be at least 0.01 s (10 times the shortest stroke duration)");
    }
    p.velocity_gain = root.number("velocity_gain", 1e-3, 100.0);
    p.curvature = root.number("curvature", 1e-3, 1.0);
    p.clearance = root.number("clearance", 0.0, 1.0);
    const auto tangent_value = root.at("tangent");
    const std::string tangent = tangent_value.string();
    if (tangent == "bisector") {
      p.tangent = Tangent::kBisector;
    } else if (tangent == "chord") {
      p.tangent = Tangent::kChord;
    } else {
      tangent_value.fail("must be \"bisector\" or \"chord\", not \"" + tangent + "\"");
    }

    const auto torso = root.object("torso");
    torso.comment("description");
    const auto joints = torso.array("joints");
    const Vec3d pad_min = vec3(torso.at("pad_min"));
    const Vec3d pad_max = vec3(torso.at("pad_max"));
    torso.finish();
    if (joints.empty()) joints.fail("must name at least one joint");
    Vec3d lo = Vec3d::Constant(1e30), hi = Vec3d::Constant(-1e30);
    for (const data::JsonValue name_value : joints) {
      const std::string name = name_value.string();
      const int j = skeleton.find(name);
      if (j < 0) name_value.fail("no joint '" + name + "' in the skeleton");
      const Vec3d q = skeleton.rest_positions()[j].cast<double>();
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    p.torso.min = lo + pad_min;
    p.torso.max = hi + pad_max;
    if (!(p.torso.min.array() < p.torso.max.array()).all()) torso.fail("the padded box is empty");

    const auto avoid = root.object("avoidance");
    avoid.comment("description");
    p.resolution = avoid.number("resolution", 1e-5, 0.1);
    p.max_avoidance_passes = avoid.integer("max_passes", 0, 100);
    p.max_split_depth = avoid.integer("max_split_depth", 0, 8);
    return p;
  });
}

// ---------------------------------------------------------------------------------------------- step 1

double preparation_duration(const TrajectoryParams& params, const Vec3d& x, const Vec3d& x_s) {
  const double d = (x - x_s).norm();
  if (!(d > kTinyLength)) return 0.0;
  return std::max(params.min_preparation, params.log_law_c * std::log(d + 1.0));
}

GuidingStroke preparatory_stroke(const TrajectoryParams& params, const Vec3d& x_s, double t_s) {
  GuidingStroke s = GuidingStroke::linear(x_s, t_s, params.velocity_gain);
  s.lead_in = true;
  return s;
}

// ---------------------------------------------------------------------------------------------- step 4

namespace {

// The direction in which a stroke leaves `a` towards its next position constraint `b`: the line to it, or,
// with a further constraint `c` (a curvilinear stroke's second inner point), the tangent at `a` of the
// circle through a, b and c (proportional to ab / |ab|^2 - ac / |ac|^2), turned towards b. Unit length;
// zero when b coincides with a.
Vec3d start_tangent(const Vec3d& a, const Vec3d& b, const Vec3d* c) {
  const Vec3d ab = b - a;
  if (ab.norm() < kTinyLength) return Vec3d::Zero();
  if (c != nullptr) {
    const Vec3d ac = *c - a;
    const Vec3d t = ab / ab.squaredNorm() - ac / std::max(ac.squaredNorm(), kTinyLength * kTinyLength);
    if (t.norm() > 1e-9 && ac.norm() > kTinyLength) {
      const Vec3d u = t.normalized();
      return u.dot(ab) < 0.0 ? -u : u;
    }
  }
  return ab.normalized();
}

}  // namespace

Vec3d segmentation_velocity(const Vec3d& d_prev, double u_prev, const Vec3d& d, double u, const Vec3d& d_next,
                            double u_next, double k, Tangent tangent) {
  const Vec3d in = d - d_prev, out = d_next - d, chord = d_next - d_prev;
  // A stroke of no length is a rest at its end point, and a full reversal (alpha = pi) stops the hand too.
  if (in.norm() < kTinyLength || out.norm() < kTinyLength || chord.norm() < kTinyLength) return Vec3d::Zero();
  const double nu = 0.5 * (in.norm() / (u - u_prev) + out.norm() / (u_next - u));  // Eq. 2
  const double alpha = std::atan2(in.cross(out).norm(), in.dot(out));
  const double r = std::max(0.0, 1.0 - alpha / kPi);  // Eq. 3
  // The paper's tangent is parallel to the chord d_{i+1} - d_{i-1}; the bisector is the chord through the
  // neighbours' directions at equal distance from d_i (the same where both spans are equally long).
  const Vec3d bisector = in.normalized() + out.normalized();
  if (tangent == Tangent::kBisector && bisector.norm() < kTinyLength) return Vec3d::Zero();
  const Vec3d direction = tangent == Tangent::kChord ? chord.normalized() : bisector.normalized();
  return direction * (k * nu * std::cbrt(r));  // Eq. 4
}

// ---------------------------------------------------------------------------------------------- Trajectory

const char* to_string(FormStatus status) {
  switch (status) {
    case FormStatus::kOk:
      return "ok";
    case FormStatus::kInvalidStrokes:
      return "invalid guiding strokes";
    case FormStatus::kTooManyStrokes:
      return "too many guiding strokes for the trajectory's capacity";
    case FormStatus::kSingular:
      return "the trajectory's constraints have no unique solution";
    case FormStatus::kNonFinite:
      return "the trajectory's constraints are not finite";
  }
  return "?";
}

Trajectory::Trajectory(int max_strokes) : capacity_(0) { reserve(std::max(1, max_strokes)); }

void Trajectory::reserve(int max_strokes) {
  if (max_strokes <= capacity_) return;
  capacity_ = max_strokes;
  const auto n = static_cast<std::size_t>(capacity_);
  strokes_.reserve(n);
  origins_.reserve(n);
  stroke_start_.reserve(n);
  inner_.reserve(n);
  positions_.reserve(3 * n + 1);
  velocities_.reserve(n + 1);
  breakpoints_.reserve(n + 1);
  knots_.reserve(4 * n + 6);
  rows_.reserve(4 * n + 2);
  spline_.reserve(static_cast<int>(4 * n + 2));
}

void Trajectory::evaluate(double t, Vec3d* position, Vec3d* velocity) const {
  spline_.evaluate(t, position, velocity);
  if (velocity && !(t >= start_time() && t <= end_time())) velocity->setZero();
}

Vec3d Trajectory::velocity(double t) const {
  if (!(t >= start_time() && t <= end_time())) return Vec3d::Zero();
  return spline_.evaluate(t, 1);
}

int Trajectory::circumventions() const {
  return static_cast<int>(std::count(origins_.begin(), origins_.end(), StrokeOrigin::kCircumvention));
}

namespace {

// The deepest point of the curve over [t0, t1] inside the torso box, to `resolution` seconds: each span is
// subdivided, and every piece whose Bezier control points' box misses the torso box is discarded (the
// convex hull property); the midpoints of the pieces left at the resolution are measured. Returns the
// depth (0: the curve stays out) and its time.
class Penetration {
 public:
  Penetration(const CubicBSpline& curve, const TorsoBox& box, double resolution)
      : curve_(curve), box_(box), resolution_(resolution) {}

  // Successive calls must come in time order (t0 not before the previous call's): the spans are walked once.
  double deepest(double t0, double t1, double* t_deep) {
    best_ = 0.0;
    t_best_ = t0;
    while (next_ < curve_.span_count() && curve_.span_end(next_) <= t0) ++next_;
    for (int k = next_; k < curve_.span_count() && curve_.span_start(k) < t1; ++k) {
      const double a = std::max(t0, curve_.span_start(k)), b = std::min(t1, curve_.span_end(k));
      if (a < b) piece(curve_.span_polynomial(k), curve_.span_start(k), a - curve_.span_start(k), b - a);
    }
    *t_deep = t_best_;
    return best_;
  }

 private:
  // The piece [u, u + h] (local time) of the polynomial c of the span starting at `start`.
  void piece(const std::array<Vec3d, 4>& c, double start, double u, double h) {
    const Vec3d d0 = c[0] + u * (c[1] + u * (c[2] + u * c[3]));
    const Vec3d d1 = c[1] + u * (2.0 * c[2] + 3.0 * u * c[3]);
    const Vec3d d2 = c[2] + 3.0 * u * c[3];
    const Vec3d b1 = d0 + (h / 3.0) * d1, b2 = b1 + (h / 3.0) * d1 + (h * h / 3.0) * d2;
    const Vec3d b3 = d0 + h * (d1 + h * (d2 + h * c[3]));
    const Vec3d lo = d0.cwiseMin(b1).cwiseMin(b2).cwiseMin(b3),
                hi = d0.cwiseMax(b1).cwiseMax(b2).cwiseMax(b3);
    if (!((lo.array() < box_.max.array()).all() && (hi.array() > box_.min.array()).all())) return;
    if (h <= resolution_) {
      const double m = u + 0.5 * h;
      const double d = box_.depth(c[0] + m * (c[1] + m * (c[2] + m * c[3])));
      if (d > best_) {
        best_ = d;
        t_best_ = start + m;
      }
      return;
    }
    piece(c, start, u, 0.5 * h);
    piece(c, start, u + 0.5 * h, 0.5 * h);
  }

  const CubicBSpline& curve_;
  const TorsoBox& box_;
  double resolution_;
  int next_ = 0;  // the first span not yet passed
  double best_ = 0.0, t_best_ = 0.0;
};

// The working state of one formation, over the Trajectory's own (reserved) storage.
class Former {
 public:
  Former(const TrajectoryParams& params, std::vector<GuidingStroke>& strokes,
         std::vector<StrokeOrigin>& origins, std::vector<Vec3d>& starts,
         std::vector<std::array<Vec3d, 2>>& inner, int capacity, const HandState& start)
      : p_(params),
        strokes_(strokes),
        origins_(origins),
        starts_(starts),
        inner_(inner),
        capacity_(capacity),
        start_(start) {}

  // Step 2, before the curve exists: targets inside the torso moved out of it, linear strokes that would
  // cross it split by via points beside it, inner points of curves moved out of it.
  void avoid_torso_polyline() {
    const TorsoBox& box = p_.torso;
    for (auto& s : strokes_) {
      if (box.contains(s.end_position)) {
        s.end_position = box.push_out(s.end_position, p_.clearance);
        ++displaced_;
      }
    }
    update_geometry();
    std::size_t i = 0;
    while (i < strokes_.size()) {
      if (strokes_[i].kind == StrokeKind::kCurvilinear) {
        for (auto& q : inner_[i]) {
          if (!box.contains(q, 1.5 * p_.clearance)) continue;
          q = box.push_out(q, 1.5 * p_.clearance);
          ++displaced_;
        }
        ++i;
        continue;
      }
      double enter = 0.0, leave = 0.0;
      const Vec3d a = starts_[i], b = strokes_[i].end_position;
      // Strokes that would enter the torso box itself are split; the via point keeps the clearance. After a
      // split, stroke i is the first piece: it is checked again.
      const bool crosses = !box.contains(a) && box.intersects(a, b, 0.0, &enter, &leave);
      if (!crosses) {
        ++i;
        continue;
      }
      const Vec3d via =
          box.detour(a, b, a + 0.5 * (enter + leave) * (b - a), 0.5 * p_.clearance, 1.5 * p_.clearance);
      if (!split(i, via)) ++i;
    }
  }

  // Step 2, on the formed curve: where a sample of it lies in the torso box, a linear stroke is split
  // there by a via point beside the box, a curvilinear stroke's inner points are moved out.
  enum class Check { kClear, kChanged, kStuck };
  Check avoid_torso_curve(const CubicBSpline& curve, bool fix) {
    const TorsoBox& box = p_.torso;
    Check result = Check::kClear;
    Penetration penetration(curve, box, p_.resolution);
    for (std::size_t i = 0; i < strokes_.size(); ++i) {
      const double ts = i == 0 ? start_.time : strokes_[i - 1].end_time, te = strokes_[i].end_time;
      const bool curved = strokes_[i].kind == StrokeKind::kCurvilinear;
      double t_deep = ts;
      const double deepest = penetration.deepest(ts, te, &t_deep);
      if (deepest <= 0.0 || (i == 0 && box.contains(start_.position))) continue;
      if (!fix) return Check::kStuck;
      const Vec3d q = curve.evaluate(t_deep);
      if (curved) {
        const Vec3d push = box.push_out(q, 2.0 * p_.clearance) - q;
        for (auto& inner : inner_[i]) inner += push;
        result = Check::kChanged;
      } else if (split_at(
                     i, box.detour(starts_[i], strokes_[i].end_position, q, p_.clearance, 2.0 * p_.clearance),
                     t_deep)) {
        result = Check::kChanged;
        ++i;  // the second piece is checked in the next pass
      } else if (result == Check::kClear) {
        result = Check::kStuck;
      }
    }
    return result;
  }

  bool overflow() const { return overflow_; }
  int displaced() const { return displaced_; }

  // Stroke starts and curvilinear inner points from the current strokes. A curvilinear stroke whose ends
  // the torso avoidance moved together (or made its chord parallel to its plane normal) has no curve any
  // more: it becomes a linear stroke.
  void update_geometry() {
    starts_.resize(strokes_.size());
    inner_.resize(strokes_.size());
    for (std::size_t i = 0; i < strokes_.size(); ++i) {
      starts_[i] = i == 0 ? start_.position : strokes_[i - 1].end_position;
      if (strokes_[i].kind == StrokeKind::kCurvilinear && !curve_well_posed(starts_[i], strokes_[i])) {
        strokes_[i].kind = StrokeKind::kLinear;
      }
      if (strokes_[i].kind == StrokeKind::kCurvilinear) {
        inner_[i] = curve_inner_points(starts_[i], strokes_[i], strokes_[i].curvature);
      }
    }
  }

 private:
  // Splits linear stroke i at `via`, timing the pieces by their lengths.
  bool split(std::size_t i, const Vec3d& via) {
    const Vec3d a = starts_[i], b = strokes_[i].end_position;
    const double la = (via - a).norm(), lb = (b - via).norm();
    const double ts = i == 0 ? start_.time : strokes_[i - 1].end_time;
    const double t = ts + (strokes_[i].end_time - ts) * la / std::max(la + lb, kTinyLength);
    return split_at(i, via, t);
  }

  bool split_at(std::size_t i, const Vec3d& via, double t) {
    const double ts = i == 0 ? start_.time : strokes_[i - 1].end_time;
    if (t - ts < kMinStrokeDuration || strokes_[i].end_time - t < kMinStrokeDuration) return false;
    if (pieces_before(i) >= (1 << p_.max_split_depth) - 1) return false;
    if (static_cast<int>(strokes_.size()) >= capacity_) {
      overflow_ = true;
      return false;
    }
    // Insert the piece before stroke i, which then starts at the via point (inner points of curvilinear
    // strokes, possibly moved by earlier checks, are kept).
    const auto at = static_cast<std::ptrdiff_t>(i);
    strokes_.insert(strokes_.begin() + at, GuidingStroke::linear(via, t, strokes_[i].gain));
    origins_.insert(origins_.begin() + at, StrokeOrigin::kCircumvention);
    starts_.insert(starts_.begin() + at, starts_[i]);
    inner_.insert(inner_.begin() + at, inner_[i]);
    starts_[i + 1] = via;
    return true;
  }

  // How many circumventing strokes the given stroke that stroke i is (a piece of) already has: splitting
  // one stroke ends at 2^max_split_depth pieces.
  int pieces_before(std::size_t i) const {
    std::size_t g = i;
    while (g < origins_.size() && origins_[g] == StrokeOrigin::kCircumvention) ++g;
    int n = 0;
    for (std::size_t k = g; k-- > 0 && origins_[k] == StrokeOrigin::kCircumvention;) ++n;
    return n;
  }

  const TrajectoryParams& p_;
  std::vector<GuidingStroke>& strokes_;
  std::vector<StrokeOrigin>& origins_;
  std::vector<Vec3d>& starts_;
  std::vector<std::array<Vec3d, 2>>& inner_;
  int capacity_;
  HandState start_;
  bool overflow_ = false;
  int displaced_ = 0;
};

}  // namespace

FormStatus form_trajectory(const TrajectoryParams& params, const HandState& start,
                           std::span<const GuidingStroke> strokes, Trajectory& out) {
  out.strokes_.clear();
  out.origins_.clear();
  out.positions_.clear();
  out.velocities_.clear();
  out.breakpoints_.clear();
  out.collision_free_ = true;
  out.displaced_ = 0;
  out.start_ = start;
  out.spline_.interpolate({}, {});  // empty until formed
  if (strokes.empty() || !strokes_valid(start, strokes)) return FormStatus::kInvalidStrokes;
  if (static_cast<int>(strokes.size()) > out.capacity_) return FormStatus::kTooManyStrokes;

  // The strokes with their defaults made explicit.
  for (const GuidingStroke& s : strokes) {
    GuidingStroke g = s;
    if (std::isnan(g.gain)) g.gain = params.velocity_gain;
    if (std::isnan(g.curvature)) g.curvature = params.curvature;
    out.strokes_.push_back(g);
    out.origins_.push_back(StrokeOrigin::kGiven);
  }

  Former former(params, out.strokes_, out.origins_, out.stroke_start_, out.inner_, out.capacity_, start);
  former.avoid_torso_polyline();

  for (int pass = 0;; ++pass) {
    // Step 3: position constraints; breakpoints.
    const auto& s = out.strokes_;
    out.positions_.clear();
    out.breakpoints_.clear();
    out.velocities_.clear();
    out.positions_.push_back({start.time, start.position, true});
    out.breakpoints_.push_back(start.time);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i].kind == StrokeKind::kCurvilinear) {
        const double ts = i == 0 ? start.time : s[i - 1].end_time;
        const auto t = inner_times(ts, s[i].end_time);
        out.positions_.push_back({t[0], out.inner_[i][0], false});
        out.positions_.push_back({t[1], out.inner_[i][1], false});
      }
      out.positions_.push_back({s[i].end_time, s[i].end_position, true});
      out.breakpoints_.push_back(s[i].end_time);
    }

    // Step 4: velocities at the breakpoints. The neighbours d_{i-1}, d_{i+1} of Eqs. 2 and 3 are the
    // neighbouring position constraints (the paper indexes their times u_0 .. u_{3c+g}): next to a
    // curvilinear stroke, its inner point, so that the tangent follows the curve.
    out.velocities_.push_back({start.time, start.velocity});
    for (std::size_t i = 0, j = 0; i < s.size(); ++i) {
      j += s[i].kind == StrokeKind::kCurvilinear ? 3 : 1;  // index of stroke i's end among the positions
      Vec3d v = Vec3d::Zero();
      if (s[i].has_end_velocity()) {
        v = s[i].end_velocity;
      } else if (i + 1 < s.size()) {
        const auto& prev = out.positions_[j - 1];
        const auto& next = out.positions_[j + 1];
        v = segmentation_velocity(prev.position, prev.time, s[i].end_position, s[i].end_time, next.position,
                                  next.time, 0.5 * (s[i].gain + s[i + 1].gain), params.tangent);
        if (s[i].lead_in) {
          const Vec3d along = start_tangent(
              s[i].end_position, out.positions_[j + 1].position,
              s[i + 1].kind == StrokeKind::kCurvilinear ? &out.positions_[j + 2].position : nullptr);
          v = along * v.norm();
        }
      }
      out.velocities_.push_back({s[i].end_time, v});
    }

    // Step 5: the knot vector and the constraint rows, in time order; then the banded solve.
    out.knots_.clear();
    out.rows_.clear();
    for (int k = 0; k < 4; ++k) out.knots_.push_back(start.time);
    out.rows_.push_back({start.time, 0, start.position});
    out.rows_.push_back({start.time, 1, start.velocity});
    std::size_t pi = 1;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i].kind == StrokeKind::kCurvilinear) {
        for (int k = 0; k < 2; ++k, ++pi) {
          out.knots_.push_back(out.positions_[pi].time);
          out.rows_.push_back({out.positions_[pi].time, 0, out.positions_[pi].position});
        }
      }
      const int multiplicity = i + 1 < s.size() ? 2 : 4;
      for (int k = 0; k < multiplicity; ++k) out.knots_.push_back(s[i].end_time);
      out.rows_.push_back({s[i].end_time, 0, s[i].end_position});
      out.rows_.push_back({s[i].end_time, 1, out.velocities_[i + 1].velocity});
      ++pi;
    }
    for (const SplineConstraint& row : out.rows_) {
      if (!row.value.allFinite()) {
        out.spline_.interpolate({}, {});
        return FormStatus::kNonFinite;
      }
    }
    if (!out.spline_.interpolate(out.knots_, out.rows_)) return FormStatus::kSingular;

    const auto check = former.avoid_torso_curve(out.spline_, pass < params.max_avoidance_passes);
    if (check == Former::Check::kChanged) continue;
    out.collision_free_ = check == Former::Check::kClear;
    break;
  }
  out.displaced_ = former.displaced();
  if (former.overflow()) return FormStatus::kTooManyStrokes;
  return FormStatus::kOk;
}

}  // namespace coverbal::motor
