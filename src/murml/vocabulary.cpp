#include "murml/vocabulary.h"

#include <cmath>

#include "common/embedded_data.h"
#include "common/error.h"
#include "common/json_reader.h"

namespace coverbal::murml {
namespace {

using data::JsonArray;
using data::JsonObject;
using data::JsonValue;

// Positions in body units (half shoulder widths, arm lengths), curve parameters, direction components:
// anything beyond this is a mistake.
constexpr double kMaxValue = 10.0;

std::vector<ScalarSymbol> scalars(const JsonObject& root, const char* key, const char* value_key) {
  std::vector<ScalarSymbol> out;
  root.each_object(key, [&](const JsonObject& e) {
    ScalarSymbol s;
    s.name = e.string("name");
    s.value = static_cast<float>(e.number(value_key, -kMaxValue, kMaxValue));
    s.description = e.string_or("description", "");
    out.push_back(std::move(s));
  });
  return out;
}

bool valid_axis(const std::string& a) {
  return a == "x" || a == "y" || a == "z" || a == "-x" || a == "-y" || a == "-z";
}

}  // namespace

Vocabulary Vocabulary::from_json(std::string_view vocabulary_json, std::string_view handshapes_json) {
  Vocabulary v = data::read_json(vocabulary_json, "murml/vocabulary.json", [](const JsonObject& j) {
    Vocabulary v;
    for (const char* key :
         {"description", "laterals_unit", "distances_unit", "movement_distances_unit",
          "posture_frames_description", "posture_joints_description", "face_controls_description"}) {
      v.texts_.emplace_back(key, j.string_or(key, ""));
    }

    j.each_object("landmarks", [&](const JsonObject& e) {
      Landmark l;
      l.name = e.string("name");
      const JsonValue joints = e.at("joints");
      l.joints = joints.strings();
      l.end_site = e.boolean_or("end_site", false);
      l.head_top = e.boolean_or("head_top", false);
      l.description = e.string_or("description", "");
      e.finish();
      if (l.joints.empty()) joints.fail("a landmark needs joints");
      if ((l.end_site || l.head_top) && l.joints.size() != 1) joints.fail("end_site/head_top take one joint");
      v.landmarks_.push_back(std::move(l));
    });
    const auto has_landmark = [&](const std::string& name) {
      for (const auto& l : v.landmarks_) {
        if (l.name == name) return true;
      }
      return false;
    };
    const JsonArray arms = j.array("arms");
    j.each_object("arms", [&](const JsonObject& e) {
      ArmJoints a;
      a.name = e.string("name");
      a.shoulder = e.string("shoulder");
      a.elbow = e.string("elbow");
      a.wrist = e.string("wrist");
      const JsonValue side = e.at("side");
      a.side = side.integer(-1, 1);
      if (a.side == 0) side.fail("must be -1 (right) or 1 (left)");
      v.arms_.push_back(std::move(a));
    });
    if (v.arms_.size() != 2 || v.arms_[0].name != "right_arm" || v.arms_[1].name != "left_arm") {
      arms.fail("expected right_arm then left_arm");
    }
    j.each_object("heights", [&](const JsonObject& e) {
      HeightSymbol h;
      h.name = e.string("name");
      const JsonValue from = e.at("from"), to = e.at("to");
      h.from = from.string();
      h.to = to.string();
      h.at = static_cast<float>(e.number("at", -kMaxValue, kMaxValue));
      e.finish();
      if (!has_landmark(h.from)) from.fail("unknown landmark '" + h.from + "'");
      if (!has_landmark(h.to)) to.fail("unknown landmark '" + h.to + "'");
      v.heights_.push_back(std::move(h));
    });
    v.laterals_ = scalars(j, "laterals", "at");
    v.distances_ = scalars(j, "distances", "at");
    v.movement_distances_ = scalars(j, "movement_distances", "at");
    v.direction_prefix_ = j.string("direction_prefix");
    j.each_object("direction_letters", [&](const JsonObject& e) {
      const JsonValue letter_value = e.at("letter");
      const std::string letter = letter_value.string();
      const auto vector = e.numbers<3>("vector", -kMaxValue, kMaxValue);
      if (letter.size() != 1) letter_value.fail("a direction letter is one character");
      DirectionLetter d{
          letter[0],
          {static_cast<float>(vector[0]), static_cast<float>(vector[1]), static_cast<float>(vector[2])},
          e.string_or("description", "")};
      v.direction_letters_.push_back(d);
    });
    const auto letters_valid = [&](const std::string& s) {
      for (char c : s) {
        bool found = false;
        for (const auto& d : v.direction_letters_) found = found || d.letter == c;
        if (!found) return false;
      }
      return !s.empty();
    };
    j.each_object("palm_orientations", [&](const JsonObject& e) {
      PalmSymbol p{e.string("name"), ""};
      const JsonValue direction = e.at("direction");
      p.letters = direction.string();
      if (!letters_valid(p.letters)) direction.fail("unknown direction letters '" + p.letters + "'");
      v.palms_.push_back(std::move(p));
    });
    j.each_object("curve_shapes", [&](const JsonObject& e) {
      CurveShapeSymbol c;
      const JsonValue name = e.at("name");
      c.name = name.string();
      const auto shape = curve_shape_from_string(c.name);
      if (!shape) name.fail("not a curve shape: expected " + curve_shape_choices());
      c.shape = *shape;
      // The table states each shape's side and halves for its readers; the shape itself decides them.
      const JsonValue side = e.at("side"), halves = e.at("halves");
      if (side.integer(-1, 1) != coverbal::side(c.shape)) {
        side.fail("must be " + std::to_string(coverbal::side(c.shape)) + " for " + c.name);
      }
      if (halves.integer(1, 2) != arcs(c.shape)) {
        halves.fail("must be " + std::to_string(arcs(c.shape)) + " for " + c.name);
      }
      c.description = e.string_or("description", "");
      v.curve_shapes_.push_back(std::move(c));
    });
    v.curve_extents_ = scalars(j, "curve_extents", "value");
    v.curve_roundness_ = scalars(j, "curve_roundness", "value");
    v.curve_skewedness_ = scalars(j, "curve_skewedness", "value");
    const JsonObject defaults = j.object("curve_defaults");
    const JsonObject ranges = j.object("curve_ranges");
    const char* curve_keys[3] = {"extent", "roundness", "skewedness"};
    for (int k = 0; k < 3; ++k) {
      v.curve_defaults_[k] = static_cast<float>(defaults.number(curve_keys[k], -kMaxValue, kMaxValue));
      const auto range = ranges.numbers<2>(curve_keys[k], -kMaxValue, kMaxValue);
      v.curve_ranges_[k] = {static_cast<float>(range[0]), static_cast<float>(range[1])};
      if (!(v.curve_ranges_[k][0] <= v.curve_defaults_[k] && v.curve_defaults_[k] <= v.curve_ranges_[k][1])) {
        defaults.at(curve_keys[k]).fail("must lie within curve_ranges." + std::string(curve_keys[k]));
      }
    }
    defaults.finish();
    ranges.finish();
    v.relative_distance_ = static_cast<float>(j.number("relative_distance", 0.0, kMaxValue));
    const JsonValue reach = j.at("reach");
    v.reach_ = static_cast<float>(reach.number(0.0, 1.0));
    if (!(v.reach_ > 0.5f && v.reach_ <= 1.0f)) reach.fail("expected a fraction of the arm in (0.5, 1]");
    // The largest values MURML may write (the resolver's limits); read as floats, as they always were.
    const JsonObject limits = j.object("limits");
    auto limit = [&](const char* key) { return static_cast<float>(limits.number(key, 1e-3, 1e9)); };
    v.limits_.distance_cm = limit("distance_cm");
    v.limits_.vector_cm = limit("vector_cm");
    v.limits_.seconds = limit("seconds");
    v.limits_.degrees = limit("degrees");
    v.limits_.face_value = limit("face_value");
    limits.finish();

    j.each_object("aliases", [&](const JsonObject& e) {
      Alias a;
      a.kind = e.string("kind");
      a.alias = e.string("alias");
      a.canonical = e.string("canonical");
      a.reason = e.string("reason");
      v.aliases_.push_back(std::move(a));
    });

    j.each_object("posture_frames", [&](const JsonObject& e) {
      PostureFrame f;
      f.name = e.string("name");
      const JsonValue axes_value = e.at("axes");
      const auto axes = axes_value.strings();
      if (axes.size() != 3) axes_value.fail("a frame has three axes");
      for (int k = 0; k < 3; ++k) {
        if (!valid_axis(axes[k])) axes_value.fail("axes are x, y, z, -x, -y or -z");
        f.axes[k] = axes[k];
      }
      v.posture_frames_.push_back(std::move(f));
    });
    const JsonArray rules = j.array("posture_frame_of");
    j.each_object("posture_frame_of", [&](const JsonObject& e) {
      const JsonValue frame = e.at("frame");
      PostureFrameRule r{frame.string(), e.at("joints").strings()};
      bool known = false;
      for (const auto& f : v.posture_frames_) known = known || f.name == r.frame;
      if (!known) frame.fail("unknown posture frame '" + r.frame + "'");
      v.posture_frame_rules_.push_back(std::move(r));
    });
    if (v.posture_frame_rules_.empty() ||
        v.posture_frame_rules_.back().joints != std::vector<std::string>{"*"}) {
      rules.fail("the last rule must be the catch-all [\"*\"]");
    }
    j.each_object("posture_joints", [&](const JsonObject& e) {
      PostureJoint p{e.string("name"), e.string("joint")};
      v.posture_joints_.push_back(std::move(p));
    });
    v.face_channels_ = j.at("face_channels").strings();
    const auto channel_valid = [&](const std::string& c) {
      if (c.empty()) return true;
      for (const auto& k : v.face_channels_) {
        if (k == c) return true;
      }
      return false;
    };
    j.each_object("face_controls", [&](const JsonObject& e) {
      FaceControl c;
      c.name = e.string("name");
      c.positive = e.string_or("positive", "");
      c.negative = e.string_or("negative", "");
      c.scale = static_cast<float>(e.number_or("scale", -1e3, 1e3, 1.0));
      c.joint = e.string_or("joint", "");
      c.degrees = static_cast<float>(e.number_or("degrees", -360.0, 360.0, 0.0));
      e.finish();
      if (!channel_valid(c.positive)) e.at("positive").fail("unknown face channel '" + c.positive + "'");
      if (!channel_valid(c.negative)) e.at("negative").fail("unknown face channel '" + c.negative + "'");
      v.face_controls_.push_back(std::move(c));
    });
    return v;
  });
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
