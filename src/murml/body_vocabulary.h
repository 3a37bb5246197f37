// The MURML vocabulary placed on one skeleton: landmark heights, shoulder width and arm lengths measured from
// the rest pose, so that every Loc* symbol is a body-frame position that scales with the body; directions;
// hand shapes as finger joint rotations of either hand within their limits; keyframe posture joints. Built
// once per skeleton (set-up path; throws coverbal::Error when the skeleton lacks a joint the tables name),
// constant afterwards and shared by any number of agents.
#pragma once

#include <coverbal/spec.h>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "body/skeleton.h"
#include "murml/resolved.h"
#include "murml/vocabulary.h"

namespace coverbal::murml {

// A problem with a symbol value: where in the value text, and what.
struct SymbolProblem {
  std::size_t offset = 0;
  std::string message;
  bool warning = false;  // an alias was read (the value is usable)
  bool note = false;     // a remark on the problems before it (how many more were left out)
};
// The problems recorded per value; the rest are counted in one note (linear time on hostile values).
inline constexpr std::size_t kMaxProblemsPerValue = 8;
using SymbolProblems = std::vector<SymbolProblem>;

class BodyVocabulary {
 public:
  static BodyVocabulary build(const body::Skeleton& skeleton, const Vocabulary& vocabulary);

  const body::Skeleton& skeleton() const { return *skeleton_; }
  const Vocabulary& vocabulary() const { return *vocabulary_; }

  // The origin of numeric MURML vectors: the midpoint between the shoulder joints.
  const body::Vec3& origin() const { return origin_; }
  float half_shoulder_width() const { return half_shoulder_width_; }
  const body::Vec3& shoulder(spec::Arm arm) const { return shoulder_[index(arm)]; }
  float arm_length(spec::Arm arm) const { return arm_length_[index(arm)]; }
  // Height (body-frame y, metres) of a landmark; throws coverbal::Error for an unknown name.
  float landmark_height(std::string_view name) const;
  // Height of a height symbol (LocChest ...), or nullopt.
  std::optional<float> height(std::string_view symbol) const;

  // "LocChest LocCenterRight LocNorm" (any order, one symbol of each class) or "x y z" (cm from origin()):
  // the wrist position for that arm. Null with problems filled when the value is not a location.
  std::optional<body::Vec3> location(std::string_view text, spec::Arm arm, SymbolProblems& problems) const;
  // "DirAL" (any sequence of A T L R U D), "PalmLU", or "x y z": a unit direction.
  std::optional<body::Vec3> direction(std::string_view text, SymbolProblems& problems) const;
  // True when the text is a direction symbol (Dir..., Palm...) rather than a location.
  bool is_direction_symbol(std::string_view text) const;
  // A movement distance in metres: "DistNorm" or a bare number of centimetres.
  std::optional<float> movement_distance(std::string_view text, spec::Arm arm,
                                         SymbolProblems& problems) const;
  // Curve parameters: extent, roundness or skewedness as a name (Flat, Sharp, FunnelS, ...) or a number.
  enum class CurveParameter { kExtent = 0, kRoundness = 1, kSkewedness = 2 };
  std::optional<float> curve_parameter(CurveParameter which, std::string_view text,
                                       SymbolProblems& problems) const;
  const CurveShapeSymbol* curve_shape(std::string_view text, SymbolProblems& problems) const;
  // A hand shape expression on one hand.
  std::optional<HandPosture> hand_shape(std::string_view text, spec::Arm arm, SymbolProblems& problems) const;
  // The same configuration on one hand (every rotation clamped into the joint's limits).
  HandPosture hand_posture(const HandConfig& config, spec::Arm arm) const;
  // The hand's 15 joints, thumb1..3, index1..3, middle1..3, ring1..3, pinky1..3.
  const std::array<int, kHandJointCount>& hand_joints(spec::Arm arm) const {
    return hand_joints_[index(arm)];
  }

  // The body-frame rotation that turns the hand at rest (fingers hanging down, the palm towards the thigh) so
  // that its extended fingers point along `fingers` and its palm faces `palm` (made perpendicular to the
  // fingers): what PalmOrientation and ExtFingerOrientation ask of the wrist together. Null when the two
  // directions are (nearly) parallel.
  std::optional<body::Quat> hand_orientation(spec::Arm arm, const body::Vec3& fingers,
                                             const body::Vec3& palm) const;
  // The hand's rest directions in the body frame: extended fingers and palm normal.
  const body::Vec3& rest_fingers(spec::Arm arm) const { return rest_fingers_[index(arm)]; }
  const body::Vec3& rest_palm(spec::Arm arm) const { return rest_palm_[index(arm)]; }

  // Pulls a wrist position farther than reach() arm lengths from the arm's shoulder onto that sphere.
  body::Vec3 within_reach(const body::Vec3& p, spec::Arm arm, bool* clamped) const;

  // Keyframe postures: the coverbal joint a posture name drives (its own name or a Max/ASAP alias), or -1.
  int posture_joint(std::string_view name) const;
  // The rotation a posture entry's angles (degrees) describe for joint j, before clamping.
  body::Quat posture_rotation(int joint, const std::vector<double>& degrees) const;
  const FaceControl* face_control(std::string_view name) const;
  // Names accepted in postures (joints, aliases, face controls), for suggestions.
  const std::vector<std::string>& posture_names() const { return posture_names_; }

 private:
  static int index(spec::Arm arm) { return arm == spec::Arm::kRight ? 0 : 1; }
  std::string canonical(std::string_view symbol, std::size_t offset, SymbolProblems& problems) const;

  const body::Skeleton* skeleton_ = nullptr;
  const Vocabulary* vocabulary_ = nullptr;
  std::vector<std::pair<std::string, float>> landmark_heights_;
  std::vector<float> heights_;  // metres, per vocabulary height symbol
  body::Vec3 origin_ = body::Vec3::Zero();
  float half_shoulder_width_ = 0.0f;
  std::array<body::Vec3, 2> shoulder_{body::Vec3::Zero(), body::Vec3::Zero()};
  std::array<float, 2> arm_length_{};
  std::array<body::Vec3, 2> rest_fingers_{body::Vec3::Zero(), body::Vec3::Zero()};
  std::array<body::Vec3, 2> rest_palm_{body::Vec3::Zero(), body::Vec3::Zero()};
  std::array<std::array<int, kHandJointCount>, 2> hand_joints_{};
  std::vector<std::pair<std::string, int>> posture_joints_;
  std::vector<std::string> posture_names_;
  std::vector<std::string> location_names_;
  std::vector<std::string> direction_names_;
};

}  // namespace coverbal::murml
