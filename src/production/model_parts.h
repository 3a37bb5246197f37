// What a coverbal::Model holds (include/coverbal/model.h), for the modules that perform with it. Built in
// place once (the body vocabulary points at the skeleton and the vocabulary beside it), then constant.
#pragma once

#include <coverbal/model.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "bml/gestuary.h"
#include "bml/postures.h"
#include "bml/targets.h"
#include "body/skeleton.h"
#include "body/torso_hull.h"
#include "face/face_model.h"
#include "ik/arm_ik.h"
#include "motor/motor_params.h"
#include "motor/trajectory.h"
#include "murml/body_vocabulary.h"
#include "murml/vocabulary.h"
#include "production/params.h"

namespace coverbal {

struct Model::Parts {
  body::Skeleton skeleton;
  ik::ArmParameters arm;
  motor::MotorParams motor;
  motor::TrajectoryParams trajectory;
  murml::Vocabulary vocabulary;
  murml::BodyVocabulary body_vocabulary;  // the vocabulary on the skeleton (both above)
  face::FaceModel face;
  production::ProductionParams production;
  bml::Gestuary gestuary;      // BML's lexemes as MURML templates on the vocabulary
  bml::Targets targets;        // the scene's targets an engine starts with
  bml::Postures postures;      // the stances of postureShift on the skeleton
  body::TorsoHull torso_hull;  // the avatar's torso, which the arms stay out of
  std::vector<std::string> joint_names;

  // A model file's text and the name errors give it ("skeleton.json", or the caller's path).
  struct File {
    std::string_view text;
    std::string name;
  };
  // Builds every part from the files `file` gives by their data/ paths (Model::file_paths()). Throws
  // coverbal::Error naming the file when one is malformed.
  explicit Parts(const std::function<File(std::string_view path)>& file);
  Parts(const Parts&) = delete;
  Parts& operator=(const Parts&) = delete;
};

}  // namespace coverbal
