#include "production/orientation_check.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "body/pose.h"
#include "ik/arm_ik.h"

namespace coverbal::production {

namespace {

using body::Quat;
using body::Vec3;

float angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

std::string degrees(float radians) {
  return std::to_string(static_cast<int>(std::lround(radians * body::kRadToDeg))) + "°";
}

// The wrist's place at `t` seconds into the stroke: through its start and its guiding strokes' end points.
Vec3 wrist_at(const ArmStroke& s, double t) {
  motor::Vec3d from = s.start;
  double from_time = 0.0;
  for (const motor::GuidingStroke& g : s.strokes) {
    if (t <= g.end_time) {
      const double u = g.end_time - from_time > 1e-9 ? (t - from_time) / (g.end_time - from_time) : 1.0;
      return (from + (g.end_position - from) * std::clamp(u, 0.0, 1.0)).cast<float>();
    }
    from = g.end_position;
    from_time = g.end_time;
  }
  return from.cast<float>();
}

const murml::ResolvedConstraint* orientation_constraint(const murml::ResolvedGesture& g, murml::Part part,
                                                        spec::Slot slot) {
  for (const auto& c : g.constraints) {
    if (c.part == part && c.slot == slot) return &c;
  }
  return nullptr;
}

}  // namespace

ReachedOrientation reach_orientation(const Model::Parts& model, spec::Arm arm, const Vec3& wrist,
                                     const Quat& hand, bool torso) {
  const body::Skeleton& s = model.skeleton;
  const ik::ArmModel arm_model = ik::ArmModel::build(s, arm, model.arm);
  body::Pose pose(s);
  std::vector<body::Transform> rest(s.size());
  body::local_to_model(s, pose, rest);
  // As a performance solves it: out of the torso first.
  body::TorsoHullPose hull(model.torso_hull);
  hull.update(rest);
  ik::ArmGoal goal;
  goal.wrist_position = wrist;
  goal.hand_orientation = hand;
  goal.has_orientation = true;
  goal.torso_hull = torso ? &hull : nullptr;
  ik::solve_arm(arm_model, model.arm, rest[arm_model.torso], goal, pose.local);
  std::vector<body::Transform> solved(s.size());
  body::local_to_model(s, pose, solved);
  const Quat reached = solved[arm_model.wrist].rotation;
  const murml::BodyVocabulary& v = model.body_vocabulary;
  ReachedOrientation r;
  r.palm = reached * v.rest_palm(arm);
  r.fingers = reached * v.rest_fingers(arm);
  r.palm_error = angle_between(r.palm, hand * v.rest_palm(arm));
  r.fingers_error = angle_between(r.fingers, hand * v.rest_fingers(arm));
  return r;
}

void check_orientations(const murml::ResolvedGesture& gesture, const GesturePlan& plan,
                        const Model::Parts& model, std::vector<spec::Diagnostic>& out) {
  const float tolerance = static_cast<float>(model.production.orientation_tolerance * body::kDegToRad);
  for (const ArmStroke& s : plan.arms) {
    if (s.start_from_current || s.orientation.empty()) continue;
    const murml::Part part = murml::part_of(s.arm);
    const auto* palm = orientation_constraint(gesture, part, spec::Slot::kPalmOrientation);
    const auto* fingers = orientation_constraint(gesture, part, spec::Slot::kExtFingerOrientation);
    // Only what was asked counts: a direction left open is the planner's default.
    const auto error = [&](const ReachedOrientation& r) {
      return std::max(palm != nullptr ? r.palm_error : 0.0f, fingers != nullptr ? r.fingers_error : 0.0f);
    };
    // The worst orientation of the stroke: one warning per arm.
    ReachedOrientation worst;
    const OrientationKey* worst_key = nullptr;
    for (const OrientationKey& k : s.orientation) {
      const ReachedOrientation r = reach_orientation(model, s.arm, wrist_at(s, k.time), k.hand);
      if (error(r) > error(worst)) {
        worst = r;
        worst_key = &k;
      }
    }
    if (error(worst) <= tolerance) continue;
    // What forbids it: the joint limits alone, or keeping the arm out of the torso (the limits would allow
    // it with the elbow in the body).
    const bool torso = error(reach_orientation(model, s.arm, wrist_at(s, worst_key->time), worst_key->hand,
                                               false)) <= tolerance;
    const auto* at = palm != nullptr ? palm : fingers;
    // As written (a mirrored constraint keeps the dominant hand's words).
    const auto asked = [](const murml::ResolvedConstraint* c, const char* what) {
      if (c == nullptr) return std::string(what) + " (by default)";
      if (c->dynamic || c->value.empty()) return std::string(what) + " (as its movement turns it)";
      return std::string(what) + " " + c->value + (c->mirrored_from >= 0 ? " mirrored" : "");
    };
    // At the orientation where the user wrote it; a lexeme's (written in the gestuary) at the behaviour.
    const spec::SourceLocation where =
        at != nullptr && at->where.file == gesture.where.file ? at->where : gesture.where;
    out.push_back({spec::Severity::kWarning, where,
                   (plan.id.empty() ? std::string("the gesture") : "gesture '" + plan.id + "'") + ": the " +
                       (s.arm == spec::Arm::kRight ? "right" : "left") +
                       " hand cannot take the orientation asked (" + asked(palm, "palm") + ", " +
                       asked(fingers, "fingers") + ") where its wrist is: " +
                       (torso ? "with the arm kept out of the torso, its joint limits leave the palm "
                              : "the arm's joint limits leave the palm ") +
                       degrees(worst.palm_error) + " and the fingers " + degrees(worst.fingers_error) +
                       " off; the nearest orientation is performed"});
  }
}

}  // namespace coverbal::production
