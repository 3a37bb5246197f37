// The built-in data's parts for the tests of modules below the production layer (which cannot reach
// coverbal::Model): each built once per test program from the embedded data/ files, as Model::builtin()
// builds them. Only the functions a test calls are compiled into it, so a test links only its modules.
#pragma once

#include "avatar/avatar.h"
#include "body/skeleton.h"
#include "common/embedded_data.h"
#include "face/face_model.h"
#include "ik/arm_ik.h"
#include "motor/motor_params.h"
#include "motor/trajectory.h"
#include "murml/body_vocabulary.h"
#include "murml/vocabulary.h"
#include "production/params.h"

namespace coverbal::builtin {

inline const body::Skeleton& skeleton() {
  static const body::Skeleton s = body::Skeleton::from_json(data::file("skeleton.json"), "skeleton.json");
  return s;
}

inline const ik::ArmParameters& arm_parameters() {
  static const ik::ArmParameters p = ik::ArmParameters::from_json(data::file("ik/arm.json"), "ik/arm.json");
  return p;
}

inline const motor::MotorParams& motor_params() {
  static const motor::MotorParams p =
      motor::MotorParams::from_json(data::file("motor/mcp.json"), "motor/mcp.json");
  return p;
}

inline const motor::TrajectoryParams& trajectory_params() {
  static const motor::TrajectoryParams p = motor::TrajectoryParams::from_json(
      data::file("motor/trajectory.json"), skeleton(), "motor/trajectory.json");
  return p;
}

inline const murml::Vocabulary& vocabulary() {
  static const murml::Vocabulary v =
      murml::Vocabulary::from_json(data::file("murml/vocabulary.json"), data::file("murml/handshapes.json"));
  return v;
}

inline const murml::BodyVocabulary& body_vocabulary() {
  static const murml::BodyVocabulary v = murml::BodyVocabulary::build(skeleton(), vocabulary());
  return v;
}

inline const face::FaceModel& face_model() {
  static const face::FaceModel m = face::FaceModel::from_json(
      data::file("face/channels.json"), data::file("face/visemes.json"), data::file("face/face.json"));
  return m;
}

inline const production::ProductionParams& production_params() {
  static const production::ProductionParams p = production::ProductionParams::from_json(
      data::file("production/production.json"), "production/production.json");
  return p;
}

inline const avatar::Avatar& avatar() {
  static const avatar::Avatar a = avatar::build_avatar(skeleton());
  return a;
}

}  // namespace coverbal::builtin
