#include "murml/vocabulary.h"

#include <cmath>

#include "common/embedded_data.h"
#include "murml/table_json.h"

namespace coverbal::murml {
namespace {

constexpr std::string_view kTable = "vocabulary.json";

std::vector<ScalarSymbol> scalars(const table::json& j, const char* key, const char* value_key) {
  std::vector<ScalarSymbol> out;
  for (const auto& e : table::array_of(j, kTable, "file", key)) {
    ScalarSymbol s;
    s.name = table::string_of(e, kTable, key, "name");
    s.value = table::number_of(e, kTable, s.name, value_key);
    s.description = table::optional_string(e, "description");
    out.push_back(std::move(s));
  }
  return out;
}

bool valid_axis(const std::string& a) {
  return a == "x" || a == "y" || a == "z" || a == "-x" || a == "-y" || a == "-z";
}

}  // namespace

Vocabulary Vocabulary::from_json(std::string_view vocabulary_json, std::string_view handshapes_json) {
  using namespace table;
  const json j = table::parse(vocabulary_json, kTable);
  Vocabulary v;
  for (const char* key :
       {"description", "laterals_unit", "distances_unit", "movement_distances_unit",
        "posture_frames_description", "posture_joints_description", "face_controls_description"}) {
    v.texts_.emplace_back(key, optional_string(j, key));
  }

  for (const auto& e : array_of(j, kTable, "file", "landmarks")) {
    Landmark l;
    l.name = string_of(e, kTable, "landmarks", "name");
    l.joints = strings_of(member(e, kTable, l.name, "joints"), kTable, l.name);
    l.end_site = e.value("end_site", false);
    l.head_top = e.value("head_top", false);
    l.description = optional_string(e, "description");
    if (l.joints.empty()) fail(kTable, l.name, "a landmark needs joints");
    if ((l.end_site || l.head_top) && l.joints.size() != 1)
      fail(kTable, l.name, "end_site/head_top take one joint");
    v.landmarks_.push_back(std::move(l));
  }
  const auto has_landmark = [&](const std::string& name) {
    for (const auto& l : v.landmarks_) {
      if (l.name == name) return true;
    }
    return false;
  };
  for (const auto& e : array_of(j, kTable, "file", "arms")) {
    ArmJoints a;
    a.name = string_of(e, kTable, "arms", "name");
    a.shoulder = string_of(e, kTable, a.name, "shoulder");
    a.elbow = string_of(e, kTable, a.name, "elbow");
    a.wrist = string_of(e, kTable, a.name, "wrist");
    a.side = static_cast<int>(number_of(e, kTable, a.name, "side"));
    v.arms_.push_back(std::move(a));
  }
  if (v.arms_.size() != 2 || v.arms_[0].name != "right_arm" || v.arms_[1].name != "left_arm") {
    fail(kTable, "arms", "expected right_arm then left_arm");
  }
  for (const auto& e : array_of(j, kTable, "file", "heights")) {
    HeightSymbol h;
    h.name = string_of(e, kTable, "heights", "name");
    h.from = string_of(e, kTable, h.name, "from");
    h.to = string_of(e, kTable, h.name, "to");
    h.at = number_of(e, kTable, h.name, "at");
    if (!has_landmark(h.from) || !has_landmark(h.to)) fail(kTable, h.name, "unknown landmark");
    v.heights_.push_back(std::move(h));
  }
  v.laterals_ = scalars(j, "laterals", "at");
  v.distances_ = scalars(j, "distances", "at");
  v.movement_distances_ = scalars(j, "movement_distances", "at");
  v.direction_prefix_ = string_of(j, kTable, "file", "direction_prefix");
  for (const auto& e : array_of(j, kTable, "file", "direction_letters")) {
    const std::string letter = string_of(e, kTable, "direction_letters", "letter");
    if (letter.size() != 1) fail(kTable, letter, "a direction letter is one character");
    DirectionLetter d{letter[0], floats_of<3>(member(e, kTable, letter, "vector"), kTable, letter),
                      optional_string(e, "description")};
    v.direction_letters_.push_back(d);
  }
  const auto letters_valid = [&](const std::string& s) {
    for (char c : s) {
      bool found = false;
      for (const auto& d : v.direction_letters_) found = found || d.letter == c;
      if (!found) return false;
    }
    return !s.empty();
  };
  for (const auto& e : array_of(j, kTable, "file", "palm_orientations")) {
    PalmSymbol p{string_of(e, kTable, "palm_orientations", "name"), ""};
    p.letters = string_of(e, kTable, p.name, "direction");
    if (!letters_valid(p.letters)) fail(kTable, p.name, "unknown direction letters");
    v.palms_.push_back(std::move(p));
  }
  for (const auto& e : array_of(j, kTable, "file", "curve_shapes")) {
    CurveShapeSymbol c;
    c.name = string_of(e, kTable, "curve_shapes", "name");
    const auto shape = curve_shape_from_string(c.name);
    if (!shape) fail(kTable, c.name, "not a curve shape: expected " + curve_shape_choices());
    c.shape = *shape;
    // The table states each shape's side and halves for its readers; the shape itself decides them.
    const int side = static_cast<int>(number_of(e, kTable, c.name, "side"));
    const int halves = static_cast<int>(number_of(e, kTable, c.name, "halves"));
    if (side != coverbal::side(c.shape) || halves != arcs(c.shape)) {
      fail(kTable, c.name,
           "side and halves must be " + std::to_string(coverbal::side(c.shape)) + " and " +
               std::to_string(arcs(c.shape)));
    }
    c.description = optional_string(e, "description");
    v.curve_shapes_.push_back(std::move(c));
  }
  v.curve_extents_ = scalars(j, "curve_extents", "value");
  v.curve_roundness_ = scalars(j, "curve_roundness", "value");
  v.curve_skewedness_ = scalars(j, "curve_skewedness", "value");
  const json& defaults = member(j, kTable, "file", "curve_defaults");
  const json& ranges = member(j, kTable, "file", "curve_ranges");
  const char* curve_keys[3] = {"extent", "roundness", "skewedness"};
  for (int k = 0; k < 3; ++k) {
    v.curve_defaults_[k] = number_of(defaults, kTable, "curve_defaults", curve_keys[k]);
    v.curve_ranges_[k] =
        floats_of<2>(member(ranges, kTable, "curve_ranges", curve_keys[k]), kTable, curve_keys[k]);
  }
  v.relative_distance_ = number_of(j, kTable, "file", "relative_distance");
  v.reach_ = number_of(j, kTable, "file", "reach");
  if (!(v.reach_ > 0.5f && v.reach_ <= 1.0f))
    fail(kTable, "reach", "expected a fraction of the arm in (0.5, 1]");
  const json& limits = member(j, kTable, "file", "limits");
  v.limits_.distance_cm = number_of(limits, kTable, "limits", "distance_cm");
  v.limits_.vector_cm = number_of(limits, kTable, "limits", "vector_cm");
  v.limits_.seconds = number_of(limits, kTable, "limits", "seconds");
  v.limits_.degrees = number_of(limits, kTable, "limits", "degrees");
  v.limits_.face_value = number_of(limits, kTable, "limits", "face_value");

  for (const auto& e : array_of(j, kTable, "file", "aliases")) {
    Alias a;
    a.kind = string_of(e, kTable, "aliases", "kind");
    a.alias = string_of(e, kTable, "aliases", "alias");
    a.canonical = string_of(e, kTable, a.alias, "canonical");
    a.reason = string_of(e, kTable, a.alias, "reason");
    v.aliases_.push_back(std::move(a));
  }

  for (const auto& e : array_of(j, kTable, "file", "posture_frames")) {
    PostureFrame f;
    f.name = string_of(e, kTable, "posture_frames", "name");
    const auto axes = strings_of(member(e, kTable, f.name, "axes"), kTable, f.name);
    if (axes.size() != 3) fail(kTable, f.name, "a frame has three axes");
    for (int k = 0; k < 3; ++k) {
      if (!valid_axis(axes[k])) fail(kTable, f.name, "axes are x, y, z, -x, -y or -z");
      f.axes[k] = axes[k];
    }
    v.posture_frames_.push_back(std::move(f));
  }
  for (const auto& e : array_of(j, kTable, "file", "posture_frame_of")) {
    PostureFrameRule r{string_of(e, kTable, "posture_frame_of", "frame"), {}};
    r.joints = strings_of(member(e, kTable, r.frame, "joints"), kTable, r.frame);
    bool known = false;
    for (const auto& f : v.posture_frames_) known = known || f.name == r.frame;
    if (!known) fail(kTable, r.frame, "unknown posture frame");
    v.posture_frame_rules_.push_back(std::move(r));
  }
  if (v.posture_frame_rules_.empty() ||
      v.posture_frame_rules_.back().joints != std::vector<std::string>{"*"}) {
    fail(kTable, "posture_frame_of", "the last rule must be the catch-all [\"*\"]");
  }
  for (const auto& e : array_of(j, kTable, "file", "posture_joints")) {
    PostureJoint p{string_of(e, kTable, "posture_joints", "name"), ""};
    p.joint = string_of(e, kTable, p.name, "joint");
    v.posture_joints_.push_back(std::move(p));
  }
  v.face_channels_ = strings_of(member(j, kTable, "file", "face_channels"), kTable, "face_channels");
  const auto channel_valid = [&](const std::string& c) {
    if (c.empty()) return true;
    for (const auto& k : v.face_channels_) {
      if (k == c) return true;
    }
    return false;
  };
  for (const auto& e : array_of(j, kTable, "file", "face_controls")) {
    FaceControl c;
    c.name = string_of(e, kTable, "face_controls", "name");
    c.positive = optional_string(e, "positive");
    c.negative = optional_string(e, "negative");
    c.scale = e.contains("scale") ? number_of(e, kTable, c.name, "scale") : 1.0f;
    c.joint = optional_string(e, "joint");
    c.degrees = e.contains("degrees") ? number_of(e, kTable, c.name, "degrees") : 0.0f;
    if (!channel_valid(c.positive) || !channel_valid(c.negative))
      fail(kTable, c.name, "unknown face channel");
    v.face_controls_.push_back(std::move(c));
  }
  v.hand_shapes_ = HandShapeTable::from_json(handshapes_json);
  return v;
}

const std::string& Vocabulary::text(std::string_view key) const {
  static const std::string empty;
  for (const auto& [k, t] : texts_) {
    if (k == key) return t;
  }
  return empty;
}

const Alias* Vocabulary::alias(std::string_view kind, std::string_view name) const {
  for (const auto& a : aliases_) {
    if (a.kind == kind && a.alias == name) return &a;
  }
  return nullptr;
}

const PostureFrame& Vocabulary::posture_frame_of(std::string_view joint) const {
  const auto matches = [&](const std::string& pattern) {
    if (!pattern.empty() && pattern.back() == '*') {
      return joint.substr(0, pattern.size() - 1) == std::string_view(pattern).substr(0, pattern.size() - 1);
    }
    return joint == pattern;
  };
  for (const auto& rule : posture_frame_rules_) {
    for (const auto& p : rule.joints) {
      if (!matches(p)) continue;
      for (const auto& f : posture_frames_) {
        if (f.name == rule.frame) return f;
      }
    }
  }
  return posture_frames_.front();  // unreachable: the last rule matches everything
}

}  // namespace coverbal::murml
