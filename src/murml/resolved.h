// Resolved gestures: a spec::Gesture with its symbols placed on a body, as the gesture planner of the
// production layer takes it. Per body part (the arms after symmetry, head, neck, face, body): wrist positions
// (metres, body frame), unit directions for palm, extended fingers and gaze, hand shapes as finger joint
// rotations within their limits, keyframed postures as joint rotations and face channels, and the relative
// timing structure (what runs in parallel, in sequence, and repetitions).
#pragma once

#include <coverbal/spec.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "body/math.h"
#include "common/curve_shape.h"

namespace coverbal::murml {

enum class Part : std::uint8_t { kRightArm, kLeftArm, kHead, kNeck, kFace, kBody };
inline constexpr int kPartCount = 6;
// The part's MURML scope name: right_arm, left_arm, head, neck, face, body.
std::string_view part_name(Part p);
Part part_of(spec::Arm arm);
// The arm a part is; nullopt for the head, neck, face and body.
std::optional<spec::Arm> arm_of(Part p);

// One finger joint of a hand shape: its local rotation within the joint's limits and the same rotation as the
// limit's angles (radians; Euler angles in the limit's axis order, or the hinge angle).
struct FingerJointRotation {
  int joint = -1;
  body::Quat rotation = body::Quat::Identity();
  std::array<float, 3> angles{};
  int angle_count = 0;
};

inline constexpr int kHandJointCount = 15;

// A hand shape on one hand: thumb1..3, index1..3, middle1..3, ring1..3, pinky1..3.
struct HandPosture {
  std::array<FingerJointRotation, kHandJointCount> joints{};
};

enum class SegmentKind : std::uint8_t {
  kTarget,  // a static target (no movement)
  kLinear,
  kCurve,
  kChop,
  kVia,  // a point passed through
};

// A curvilinear guiding stroke's form features (paper, "Trajectory Formation"): the movement plane's normal,
// the shape (LeftC/RightC: one arc; LeftS/RightS: two opposite arcs), the degree of curvature, roundness and
// skewness. The motor layer places the curve's two inner data points from these when it forms the
// trajectory (motor::curve_inner_points), from wherever the stroke then starts.
struct CurveForm {
  CurveShape shape = CurveShape::kLeftC;
  body::Vec3 normal = body::Vec3::UnitY();  // unit and perpendicular to the chord once the start is known
  float extent = 0.5f;      // 0 nearly straight .. 1 semicircle: the arc's height is extent * chord / 2
  float roundness = 0.0f;   // -1 nearly rectangular .. 1 nearly triangular
  float skewedness = 0.0f;  // -1 flattened at the start .. 1 at the end
};

// One segment of a wrist movement (or a static target). Positions are body-frame metres of the wrist; when
// `relative` they are offsets from wherever the wrist is when the segment starts.
struct LocationSegment {
  SegmentKind kind = SegmentKind::kTarget;
  bool has_start = false;
  bool relative = false;
  bool reach_clamped = false;  // a position lay beyond the arm's reach and was pulled in
  body::Vec3 start = body::Vec3::Zero();
  body::Vec3 end = body::Vec3::Zero();
  CurveForm curve;  // kCurve
  spec::SourceLocation where;
};

// A static direction (has_start false) or the end of one dynamic segment from `start`. Unit vectors in the
// body frame, or points (metres) to aim at when the constraint is point_to.
struct DirectionSegment {
  bool has_start = false;
  body::Vec3 start = body::Vec3::UnitZ();
  body::Vec3 end = body::Vec3::UnitZ();
  spec::SourceLocation where;
};

struct HandShapeSegment {
  bool has_start = false;
  std::string start_symbol;
  std::string end_symbol;
  HandPosture start;
  HandPosture end;
  spec::SourceLocation where;
};

struct JointRotation {
  int joint = -1;
  body::Quat rotation = body::Quat::Identity();  // local, within the joint's limits
};

struct FaceWeight {
  std::string channel;  // a face channel (brow_up, blink, ...)
  float weight = 0.0f;  // 0..1
};

struct Keyframe {
  double time = 0.0;  // seconds from the start of its phase
  std::vector<JointRotation> joints;
  std::vector<FaceWeight> face;
  spec::SourceLocation where;
};

struct KeyframePhase {
  std::vector<Keyframe> frames;
};

struct Keyframes {
  spec::KeyframeMode mode = spec::KeyframeMode::kSpline;
  std::string applymode;
  std::string name;
  double easescale = 0.0;         // 0 when not given
  double easeturningpoint = 0.5;  // default: the middle
  int priority = 0;
  std::vector<KeyframePhase> phases;
};

// One resolved constraint: one slot of one body part. Which payload is filled depends on the slot:
// HandLocation -> locations; PalmOrientation, ExtFingerOrientation, GazeDirection, Neck -> directions;
// HandShape -> hand_shapes; keyframed dynamics -> keyframes.
struct ResolvedConstraint {
  Part part = Part::kRightArm;
  spec::Slot slot = spec::Slot::kNone;
  bool dynamic = false;
  bool point_to = false;   // directions are points to aim at (mode="pointTo")
  int mirrored_from = -1;  // derived by symmetry from this constraint of the dominant arm
  std::string parameter;   // "$refloc": the value is a parameter of the gesture (bound or not)
  bool parameter_bound = false;
  std::string value;  // the value as written (static), for messages and display
  std::vector<LocationSegment> locations;
  std::vector<DirectionSegment> directions;
  std::vector<HandShapeSegment> hand_shapes;
  std::vector<Keyframes> keyframes;
  spec::SourceLocation where;
};

// The timing structure: parallel nodes hold at the same time, sequence nodes one after another, a leaf is one
// constraint. A sequence (or a movement's segments) whose children repeat a period is marked with it.
struct TimingNode {
  enum class Kind : std::uint8_t { kParallel, kSequence, kConstraint };
  Kind kind = Kind::kParallel;
  int parent = -1;
  std::vector<int> children;
  int constraint = -1;               // kConstraint
  bool symmetric = false;            // a parallel node made by symmetry: the dominant subtree and its mirror
  int period = 0;                    // > 0: the children repeat every `period` children ...
  int repetitions = 1;               // ... this many times
  std::optional<double> start, end;  // seconds, when the MURML gave them
  spec::SourceLocation where;
};

struct ResolvedGesture {
  std::string id;
  std::string behavior_id;
  spec::GestureForm form = spec::GestureForm::kUtterance;
  std::optional<spec::Affiliate> affiliate;
  std::optional<spec::Timing> timing;
  std::string bml_start;
  bool point_stroke = false;
  std::vector<ResolvedConstraint> constraints;
  std::vector<TimingNode> timing_tree;  // [0] is the root
  spec::SourceLocation where;

  bool uses(Part p) const;
  int count(Part p, spec::Slot slot) const;
  // Dynamic wrist segments (guiding strokes) of one arm.
  int stroke_count(Part arm) const;
};

}  // namespace coverbal::murml
