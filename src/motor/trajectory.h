// Formation of wrist trajectories (Kopp & Wachsmuth 2004, "Formation of Arm Trajectories"): for one
// continuous movement phase, given as guiding strokes, the paper's five steps
//   1. a preparatory guiding stroke from the current hand position, of duration T = c log(|x - x_s| + 1);
//   2. each stroke checked against the torso box and replaced by circumventing strokes where it would pass
//      through it;
//   3. position constraints: the start point and every breakpoint, plus two inner points at
//      t_s + 2(t_e - t_s)/5 and t_s + 3(t_e - t_s)/5 for each curvilinear stroke (3c + g + 1 in all, c + g +
//      1 of them breakpoints);
//   4. velocities at the interior breakpoints, of speed k nu r^(1/3) (Eqs. 2-4) from the neighbouring
//      position constraints d_{i-1}, d_{i+1}, parallel to their chord d_{i+1} - d_{i-1} or (by default) to
//      the bisector of the incoming and outgoing directions (see Tangent); zero (or the hand's current
//      velocity) at the start and zero at the end;
//   5. a non-uniform cubic B-spline on a clamped knot vector with double knots at the interior breakpoints
//      and single knots at the inner points, its control points solved directly from the constraints.
//
// Knot count (the paper's text is loose here): 4 + 4 end knots, 2 (c + g - 1) at interior breakpoints and
// 2c at inner points make 4c + 2g + 6 knots, hence 4c + 2g + 2 control points p_0 .. p_n with n = 4c + 2g + 1
// (the paper's "n = 4c + 2g + 1 control points p_0, ..., p_n" counts the last index, not the points), and
// the 3c + g + 1 position plus c + g + 1 velocity constraints are exactly 4c + 2g + 2: the curve is
// determined.
//
// The set-up (Trajectory's constructor, TrajectoryParams::load) allocates; forming a trajectory into an
// existing Trajectory of sufficient capacity does not, so an LMP may do it in the frame it activates.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "body/skeleton.h"
#include "motor/bspline.h"
#include "motor/guiding_stroke.h"
#include "motor/torso.h"

namespace coverbal::motor {

// The direction of the velocity at an interior breakpoint (step 4): the paper's chord d_{i+1} - d_{i-1},
// or the bisector of the incoming and outgoing directions (the chord through the neighbours' directions at
// equal distance from d_i). The chord leans towards the longer neighbour, so the curve overshoots into the
// shorter stroke and its speed dips after the breakpoint (docs/motor.md measures it); the default is the
// bisector.
enum class Tangent : std::uint8_t { kBisector, kChord };

// The constants of trajectory formation (data/motor/trajectory.json).
struct TrajectoryParams {
  double log_law_c = 2.0;         // seconds: T = c ln(|x - x_s| + 1), distance in metres
  double min_preparation = 0.12;  // seconds: the shortest preparatory stroke
  double velocity_gain = 1.0;     // the default k of a stroke
  double curvature = 0.6;         // the default degree of curvature of a curvilinear stroke
  Tangent tangent = Tangent::kBisector;
  TorsoBox torso;                // body frame, metres
  double clearance = 0.03;       // metres a circumventing stroke keeps from the torso box
  double resolution = 5e-4;      // seconds: how finely the formed curve is checked against the torso
  int max_avoidance_passes = 4;  // checks of the formed curve (each may add circumventing strokes)
  int max_split_depth = 3;       // circumventing strokes per original stroke: up to 2^depth pieces

  // Reads the JSON of data/motor/trajectory.json; the torso box is given there relative to joints of
  // `skeleton` (the box around their rest positions, padded). Throws coverbal::Error naming the path of a bad
  // value and of any unknown key.
  static TrajectoryParams from_json(std::string_view json, const body::Skeleton& skeleton,
                                    std::string_view source = "motor/trajectory.json");
};

// Step 1's logarithmic law: the duration of a goal-directed movement from x to x_s (at least
// min_preparation when the distance is not zero; zero when it is).
double preparation_duration(const TrajectoryParams& params, const Vec3d& x, const Vec3d& x_s);

// Step 1: the preparatory linear stroke from the current hand state to the start x_s of a gesture's
// strokes, ending at t_s (a lead_in stroke: the first stroke begins along its own tangent).
GuidingStroke preparatory_stroke(const TrajectoryParams& params, const Vec3d& x_s, double t_s);

// Why a guiding stroke of a formed trajectory is there.
enum class StrokeOrigin : std::uint8_t { kGiven, kCircumvention };

struct PositionConstraint {
  double time = 0.0;
  Vec3d position = Vec3d::Zero();
  bool breakpoint = false;  // false: an inner point of a curvilinear stroke
};

struct VelocityConstraint {
  double time = 0.0;
  Vec3d velocity = Vec3d::Zero();
};

enum class FormStatus : std::uint8_t {
  kOk,
  kInvalidStrokes,  // validate_strokes() fails, or no stroke
  kTooManyStrokes,  // more than the Trajectory's capacity (given strokes plus circumventing ones)
  kSingular,        // the constraint system has no unique solution (should not happen for valid strokes)
  kNonFinite,       // a constraint is not finite (should not happen for valid strokes)
};
const char* to_string(FormStatus status);

class Trajectory {
 public:
  static constexpr int kDefaultCapacity = 64;

  // Storage for movement phases of up to `max_strokes` guiding strokes, circumventing ones included.
  explicit Trajectory(int max_strokes = kDefaultCapacity);
  // Grows the storage to `max_strokes` if it is smaller (set-up path: allocates; never shrinks).
  void reserve(int max_strokes);
  // Not copyable: a copy would not keep the reserved storage (and allocate when formed again).
  Trajectory(const Trajectory&) = delete;
  Trajectory& operator=(const Trajectory&) = delete;
  Trajectory(Trajectory&&) = default;
  Trajectory& operator=(Trajectory&&) = default;

  int capacity() const { return capacity_; }
  bool empty() const { return spline_.empty(); }
  double start_time() const { return spline_.start_time(); }
  double end_time() const { return spline_.end_time(); }

  // The wrist's position and velocity at time t; before the start, the start position, after the end, the
  // end position, both with zero velocity: outside the curve the wrist holds still (ArmMcp forms the next
  // movement from this state, so a velocity there would not match the held position).
  void evaluate(double t, Vec3d* position, Vec3d* velocity) const;
  Vec3d position(double t) const { return spline_.evaluate(t, 0); }
  Vec3d velocity(double t) const;
  Vec3d acceleration(double t) const { return spline_.evaluate(t, 2); }

  // What the curve was formed from and of: the guiding strokes after steps 1 and 2 (each stroke's start
  // is the previous stroke's end, the first one's the start state), the constraints of steps 3 and 4,
  // and the spline of step 5.
  const HandState& start() const { return start_; }
  std::span<const GuidingStroke> strokes() const { return strokes_; }
  std::span<const StrokeOrigin> origins() const { return origins_; }
  std::span<const PositionConstraint> position_constraints() const { return positions_; }
  std::span<const VelocityConstraint> velocity_constraints() const { return velocities_; }
  // The breakpoint times u_0 < u_1 < ... (the ends of the ballistic segments).
  std::span<const double> breakpoints() const { return breakpoints_; }
  const CubicBSpline& spline() const { return spline_; }
  int circumventions() const;  // strokes inserted by step 2
  // Targets (stroke ends, inner points) step 2 moved out of the torso box: the wrist cannot reach them.
  int displaced_points() const { return displaced_; }
  bool collision_free() const { return collision_free_; }  // false: step 2 gave up (see max_avoidance_passes)

 private:
  friend FormStatus form_trajectory(const TrajectoryParams&, const HandState&, std::span<const GuidingStroke>,
                                    Trajectory&);
  int capacity_;
  HandState start_;
  std::vector<GuidingStroke> strokes_;
  std::vector<StrokeOrigin> origins_;
  std::vector<Vec3d> stroke_start_;          // per stroke
  std::vector<std::array<Vec3d, 2>> inner_;  // per stroke (curvilinear ones)
  std::vector<PositionConstraint> positions_;
  std::vector<VelocityConstraint> velocities_;
  std::vector<double> breakpoints_;
  std::vector<double> knots_;
  std::vector<SplineConstraint> rows_;
  CubicBSpline spline_;
  bool collision_free_ = true;
  int displaced_ = 0;
};

// Steps 2-5 for strokes that start from `start` (the hand's state when the phase begins; its velocity is
// the start velocity, so a phase taking over a moving hand continues it C1). The trajectory spans
// [start.time, last end time]. Never throws; allocates nothing when `out` has the capacity.
FormStatus form_trajectory(const TrajectoryParams& params, const HandState& start,
                           std::span<const GuidingStroke> strokes, Trajectory& out);

// Eqs. 2-4: the velocity at breakpoint d_i (reached at u_i) between the neighbouring position constraints
// d_{i-1} (at u_{i-1}) and d_{i+1} (at u_{i+1}), with k the mean of the adjacent strokes' gains, in the
// direction `tangent` chooses. Zero where a neighbour coincides with d_i (a rest) or the movement reverses
// (alpha = pi).
Vec3d segmentation_velocity(const Vec3d& d_prev, double u_prev, const Vec3d& d, double u, const Vec3d& d_next,
                            double u_next, double k, Tangent tangent = Tangent::kBisector);

}  // namespace coverbal::motor
