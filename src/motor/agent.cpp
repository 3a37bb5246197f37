#include "motor/agent.h"

#include <algorithm>

namespace coverbal::motor {

Agent::Agent(const body::Skeleton& skeleton, const MotorParams& params, const TrajectoryParams& trajectory,
             const ik::ArmParameters& ik, const body::TorsoHull* hull)
    : skeleton_(skeleton),
      pose_(skeleton),
      model_(static_cast<std::size_t>(skeleton.size())),
      right_(skeleton, spec::Arm::kRight, params, trajectory, ik),
      left_(skeleton, spec::Arm::kLeft, params, trajectory, ik),
      head_(skeleton, params),
      keyframes_(skeleton),
      hull_(hull ? body::TorsoHullPose(*hull) : body::TorsoHullPose()) {
  // The torso must be posed before the arms' IK: the first arm or head joint bounds it (depth-first order).
  torso_end_ = std::min({right_.arm().clavicle, left_.arm().clavicle, skeleton.require("vc4")});
  if (right_.arm().torso >= torso_end_ || left_.arm().torso >= torso_end_) torso_end_ = skeleton.size();
  if (hull) {
    for (const auto& ring : hull->rings) {
      if (ring.joint >= torso_end_) torso_end_ = skeleton.size();  // a ring carried by a joint posed later
    }
  }
  body::local_to_model(skeleton_, pose_, model_);
}

void Agent::update(double t) {
  // The head first: a gaze may turn the torso, which the arms' IK then starts from. Keyframed postures
  // last, over what the others wrote; the forward kinematics of the rest from the lowest joint they moved.
  head_.update(t, pose_.local, events_);
  body::local_to_model_range(skeleton_, pose_.local, pose_.root_translation, model_, 0, torso_end_);
  const body::TorsoHullPose* hull = nullptr;
  if (hull_.hull()) {
    hull_.update(model_);
    hull = &hull_;
  }
  right_.update(t, model_[right_.arm().torso], pose_.local, events_, pose_.root_translation, hull);
  left_.update(t, model_[left_.arm().torso], pose_.local, events_, pose_.root_translation, hull);
  const int keyframed = keyframes_.update(t, pose_.local, pose_.root_translation);
  body::local_to_model_range(skeleton_, pose_.local, pose_.root_translation, model_,
                             std::min(torso_end_, keyframed), skeleton_.size());
}

Vec3d Agent::wrist_position(spec::Arm side) const {
  return model_[arm(side).arm().wrist].translation.cast<double>();
}

}  // namespace coverbal::motor
