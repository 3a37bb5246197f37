// MURML hand shapes: the table of basic and specific shapes, finger and thumb forms
// (data/murml/handshapes.json) and the grammar of shape expressions such as `BSflat (FBround all o) (ThCpart
// o)`: a shape name followed by modifiers in parentheses. Parsing gives a HandConfig (per finger: form,
// opening, spread; the thumb's form and opening), independent of any hand; BodyVocabulary turns it into joint
// rotations of one hand.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace coverbal::murml {

inline constexpr int kFingerCount = 4;  // index, middle, ring, pinky (the thumb is apart)

struct FingerDef {
  std::string name;                    // index
  std::string selector;                // p (MURML's finger parameter)
  int number = 2;                      // 2..5 (FB2angle ...)
  std::array<std::string, 3> joints;   // joint names without the side prefix: index1, index2, index3
  std::array<float, 3> spread_axis{};  // right hand: turns the finger away from the middle finger
  float abduction = 0.0f;              // degrees of spread under FAbd
};

struct FingerForm {
  std::string name;                    // round (written FBround, FB2round)
  std::vector<std::string> spellings;  // further accepted spellings (rol)
  std::array<float, 3> flex{};         // degrees at the three joints, closed
  std::string opening;                 // default opening ("" for forms that do not open)
  std::string description;
};

struct Opening {
  std::string name;    // c, no, o, wo
  float value = 1.0f;  // fraction of the closed form's bending
  std::string description;
};

struct SpreadModifier {
  std::string name;  // FAdd, FAbd
  bool abduct = false;
  std::string description;
};

// Thumb angles in degrees, right hand: thumb1 about x (towards the index finger in the palm's plane), about y
// and about z (composed in that order), thumb2, thumb3.
inline constexpr int kThumbAngleCount = 5;
using ThumbAngles = std::array<float, kThumbAngleCount>;

struct ThumbForm {
  std::string name;
  bool modifier = true;  // written by users as (ThExt ...); false: used by the table's shapes only
  ThumbAngles closed{};
  std::optional<ThumbAngles> open;  // with an open pose the form interpolates by the opening
  std::string opening;              // default opening
  std::string description;
};

struct FingerConfig {
  int form = 0;          // index into finger_forms
  float opening = 1.0f;  // 1 closed ... 0 straight
  bool abducted = false;
};

struct ThumbConfig {
  int form = 0;  // index into thumb_forms
  float opening = 1.0f;
};

struct HandConfig {
  std::array<FingerConfig, kFingerCount> fingers{};
  ThumbConfig thumb;
};

struct ShapeDef {
  std::string name;
  std::string klass;  // basic, specific
  std::vector<std::string> modifiers;
  std::string thumb;
  std::string thumb_opening;
  std::string description;
  HandConfig config;  // the shape with its own modifiers applied
};

struct HandShapeError {
  std::size_t offset = 0;  // into the parsed text
  std::string message;
};

class HandShapeTable {
 public:
  HandShapeTable() = default;
  // Throws coverbal::Error naming the path in murml/handshapes.json when the table is malformed (including
  // shapes whose modifiers do not parse, and unknown keys).
  static HandShapeTable from_json(std::string_view json);

  const std::vector<FingerDef>& fingers() const { return fingers_; }
  const std::vector<FingerForm>& finger_forms() const { return forms_; }
  const std::vector<Opening>& openings() const { return openings_; }
  const std::vector<SpreadModifier>& spread_modifiers() const { return spreads_; }
  const std::vector<ThumbForm>& thumb_forms() const { return thumbs_; }
  const std::vector<ShapeDef>& shapes() const { return shapes_; }
  const std::array<std::string, 3>& thumb_joints() const { return thumb_joints_; }
  const std::array<float, 3>& flex_axis() const { return flex_axis_; }
  const std::string& all_fingers() const { return all_; }
  const std::string& description() const { return description_; }
  const std::string& axes_description() const { return axes_description_; }
  const std::string& thumb_description() const { return thumb_description_; }

  const ShapeDef* find_shape(std::string_view name) const;

  // Parses a shape expression. On failure returns nullopt and, if given, fills `error` (offset into text).
  std::optional<HandConfig> parse(std::string_view text, HandShapeError* error = nullptr) const;

 private:
  bool apply_modifier(std::string_view inner, std::size_t offset, HandConfig& config,
                      HandShapeError* error) const;
  int find_form(std::string_view name) const;
  int find_thumb(std::string_view name, bool modifiers_only) const;
  const Opening* find_opening(std::string_view name) const;
  std::vector<std::string> modifier_names() const;

  std::vector<FingerDef> fingers_;
  std::vector<FingerForm> forms_;
  std::vector<Opening> openings_;
  std::vector<SpreadModifier> spreads_;
  std::vector<ThumbForm> thumbs_;
  std::vector<ShapeDef> shapes_;
  std::array<std::string, 3> thumb_joints_;
  std::array<float, 3> flex_axis_{};
  std::string all_;
  std::string description_, axes_description_, thumb_description_;
};

}  // namespace coverbal::murml
