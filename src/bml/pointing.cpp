#include "bml/pointing.h"

#include <string>

namespace coverbal::bml {

namespace {

// A vector as MURML writes numeric values: "x y z".
std::string numeric(const body::Vec3& v) {
  return std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z());
}

// Every static constraint of a slot in a tree.
void statics(spec::Constraint& c, spec::Slot slot, std::vector<spec::Constraint*>& out) {
  if (c.kind == spec::NodeKind::kStatic && c.slot == slot) out.push_back(&c);
  for (spec::Constraint& child : c.children) statics(child, slot, out);
}

}  // namespace

std::optional<spec::Gesture> pointing_form(const Behavior& behavior, const body::Vec3& target,
                                           const Gestuary& gestuary, const murml::BodyVocabulary& bv,
                                           std::vector<spec::Diagnostic>& notes) {
  spec::Arm arm = target.x() > bv.origin().x() ? spec::Arm::kLeft : spec::Arm::kRight;  // x: the agent's left
  if (const Attribute* mode = behavior.attribute("mode")) {
    if (mode->value == "RIGHT_HAND") arm = spec::Arm::kRight;
    if (mode->value == "LEFT_HAND") arm = spec::Arm::kLeft;
    if (mode->value == "BOTH_HANDS") {
      notes.push_back({spec::Severity::kWarning, mode->where,
                       "pointing with both hands is made with the hand on the target's side"});
    }
  }
  Behavior point;
  point.kind = BehaviorKind::kGesture;
  point.id = behavior.id;
  point.where = behavior.where;
  point.attributes = {{"lexeme", "POINT", behavior.where},
                      {"mode", arm == spec::Arm::kRight ? "RIGHT_HAND" : "LEFT_HAND", behavior.where}};
  Instance instance = gestuary.instantiate(point);
  notes.insert(notes.end(), instance.diagnostics.begin(), instance.diagnostics.end());
  if (!instance.gesture || !instance.gesture->constraints) return std::nullopt;
  spec::Gesture g = std::move(*instance.gesture);
  const body::Vec3 shoulder = bv.shoulder(arm);
  body::Vec3 toward = target - shoulder;
  if (toward.norm() < 1e-3f) toward = body::Vec3::UnitZ();
  const body::Vec3 wrist = shoulder + toward.normalized() * (kPointReach * bv.arm_length(arm));
  body::Vec3 finger = target - wrist;
  if (finger.norm() < 1e-3f) finger = toward;
  finger.normalize();
  // The palm down, perpendicular to the finger.
  body::Vec3 palm = -body::Vec3::UnitY() + body::Vec3::UnitY().dot(finger) * finger;
  if (palm.norm() < 1e-3f) palm = body::Vec3::UnitZ();  // pointing straight up or down: the palm forward
  palm.normalize();
  const auto set = [&](spec::Slot slot, const std::string& value) {
    std::vector<spec::Constraint*> found;
    statics(*g.constraints, slot, found);
    for (spec::Constraint* c : found) {
      c->value = value;
      c->mode = spec::StaticMode::kDefault;
    }
  };
  set(spec::Slot::kHandLocation, numeric((wrist - bv.origin()) * 100.0f));
  set(spec::Slot::kExtFingerOrientation, numeric(finger));
  set(spec::Slot::kPalmOrientation, numeric(palm));
  return g;
}

}  // namespace coverbal::bml
