// The MURML vocabulary as data (data/murml/vocabulary.json, data/murml/handshapes.json): which symbols exist
// and what they mean relative to a body, independent of any particular skeleton. BodyVocabulary
// (murml/body_vocabulary.h) places it on one. Built once, constant afterwards.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/curve_shape.h"
#include "murml/handshape.h"

namespace coverbal::murml {

// A height between two landmarks: from + at * (to - from), in the body's vertical.
struct HeightSymbol {
  std::string name;
  std::string from;
  std::string to;
  float at = 0.0f;
};

// A named number: a lateral or distance in body units, a curve parameter, ...
struct ScalarSymbol {
  std::string name;
  float value = 0.0f;
  std::string description;
};

struct Landmark {
  std::string name;
  std::vector<std::string> joints;  // averaged rest positions
  bool end_site = false;            // the end of the (single) joint's bone
  bool head_top = false;            // the skeleton's head top, relative to the joint
  std::string description;
};

struct ArmJoints {
  std::string name;  // right_arm, left_arm
  std::string shoulder, elbow, wrist;
  int side = -1;  // -1 right (-x), +1 left (+x)
};

struct DirectionLetter {
  char letter = 'A';
  std::array<float, 3> vector{};
  std::string description;
};

struct PalmSymbol {
  std::string name;
  std::string letters;  // a direction in Dir letters, e.g. "LU"
};

// A curve shape symbol: one of coverbal's shapes (common/curve_shape.h: its side and arcs) by MURML's name.
struct CurveShapeSymbol {
  std::string name;
  CurveShape shape = CurveShape::kLeftC;
  std::string description;
};

// An alternative spelling read with a warning.
struct Alias {
  std::string kind;  // symbol, value_type, form
  std::string alias;
  std::string canonical;
  std::string reason;
};

struct PostureFrame {
  std::string name;
  std::array<std::string, 3> axes;  // e.g. {"z", "-x", "-y"}
};

struct PostureFrameRule {
  std::string frame;
  std::vector<std::string> joints;  // names, or prefixes ending in '*'
};

struct PostureJoint {
  std::string name;   // as the posture writes it
  std::string joint;  // coverbal's joint
};

struct FaceControl {
  std::string name;
  std::string positive;  // channel for positive values ("" none)
  std::string negative;  // channel for negative values ("" none)
  float scale = 1.0f;
  std::string joint;  // drives this hinge instead, `degrees` per unit
  float degrees = 0.0f;
  bool ignored() const { return positive.empty() && negative.empty() && joint.empty(); }
};

struct NumericLimits {
  double distance_cm = 300;
  double vector_cm = 100000;
  double seconds = 3600;
  double degrees = 1080;
  double face_value = 1000;
};

class Vocabulary {
 public:
  // Builds the vocabulary from the two tables; throws coverbal::Error naming the table (murml/vocabulary.json,
  // murml/handshapes.json), the path of the value and the problem when malformed. Unknown keys are errors.
  static Vocabulary from_json(std::string_view vocabulary_json, std::string_view handshapes_json);

  const std::vector<Landmark>& landmarks() const { return landmarks_; }
  const std::vector<ArmJoints>& arms() const { return arms_; }
  const std::vector<HeightSymbol>& heights() const { return heights_; }
  const std::vector<ScalarSymbol>& laterals() const { return laterals_; }
  const std::vector<ScalarSymbol>& distances() const { return distances_; }
  const std::vector<ScalarSymbol>& movement_distances() const { return movement_distances_; }
  const std::string& direction_prefix() const { return direction_prefix_; }
  const std::vector<DirectionLetter>& direction_letters() const { return direction_letters_; }
  const std::vector<PalmSymbol>& palm_orientations() const { return palms_; }
  const std::vector<CurveShapeSymbol>& curve_shapes() const { return curve_shapes_; }
  const std::vector<ScalarSymbol>& curve_extents() const { return curve_extents_; }
  const std::vector<ScalarSymbol>& curve_roundness() const { return curve_roundness_; }
  const std::vector<ScalarSymbol>& curve_skewedness() const { return curve_skewedness_; }
  // Defaults and ranges of extent, roundness, skewedness (in that order).
  const std::array<float, 3>& curve_defaults() const { return curve_defaults_; }
  const std::array<std::array<float, 2>, 3>& curve_ranges() const { return curve_ranges_; }
  float relative_distance() const { return relative_distance_; }
  float reach() const { return reach_; }
  const NumericLimits& limits() const { return limits_; }
  const std::vector<Alias>& aliases() const { return aliases_; }
  const std::vector<PostureFrame>& posture_frames() const { return posture_frames_; }
  const std::vector<PostureFrameRule>& posture_frame_rules() const { return posture_frame_rules_; }
  const std::vector<PostureJoint>& posture_joints() const { return posture_joints_; }
  const std::vector<std::string>& face_channels() const { return face_channels_; }
  const std::vector<FaceControl>& face_controls() const { return face_controls_; }
  const HandShapeTable& hand_shapes() const { return hand_shapes_; }
  // Free-text explanations of the tables, for the docs.
  const std::string& text(std::string_view key) const;

  // The alias of that kind, or null.
  const Alias* alias(std::string_view kind, std::string_view name) const;
  // The frame a keyframe posture uses for coverbal joint `joint`.
  const PostureFrame& posture_frame_of(std::string_view joint) const;

 private:
  std::vector<Landmark> landmarks_;
  std::vector<ArmJoints> arms_;
  std::vector<HeightSymbol> heights_;
  std::vector<ScalarSymbol> laterals_, distances_, movement_distances_;
  std::string direction_prefix_;
  std::vector<DirectionLetter> direction_letters_;
  std::vector<PalmSymbol> palms_;
  std::vector<CurveShapeSymbol> curve_shapes_;
  std::vector<ScalarSymbol> curve_extents_, curve_roundness_, curve_skewedness_;
  std::array<float, 3> curve_defaults_{};
  std::array<std::array<float, 2>, 3> curve_ranges_{};
  float relative_distance_ = 0.15f;
  float reach_ = 0.97f;
  NumericLimits limits_;
  std::vector<Alias> aliases_;
  std::vector<PostureFrame> posture_frames_;
  std::vector<PostureFrameRule> posture_frame_rules_;
  std::vector<PostureJoint> posture_joints_;
  std::vector<std::string> face_channels_;
  std::vector<FaceControl> face_controls_;
  HandShapeTable hand_shapes_;
  std::vector<std::pair<std::string, std::string>> texts_;
};

}  // namespace coverbal::murml
