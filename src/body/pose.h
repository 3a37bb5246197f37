// Per-agent pose data: the local rotation of every joint (and the root's translation), and the model-space
// transforms forward kinematics computes from it. Allocated once per agent; the frame loop only writes.
#pragma once

#include <span>
#include <vector>

#include "body/math.h"
#include "body/skeleton.h"

namespace coverbal::body {

struct Transform {
  Quat rotation = Quat::Identity();
  Vec3 translation = Vec3::Zero();
};

struct Pose {
  Pose() = default;
  explicit Pose(const Skeleton& skeleton) : local(skeleton.size(), Quat::Identity()) {}

  Vec3 root_translation = Vec3::Zero();  // added to the root's rest offset
  std::vector<Quat> local;               // rotation of each joint in its parent's frame; identity = rest
};

// Forward kinematics, the LocalToModel job: model-space transforms of all joints in one pass over the
// depth-first joint order (parents precede children). Returns false, writing nothing, when the spans do
// not match the skeleton. Allocates nothing.
bool local_to_model(const Skeleton& skeleton, std::span<const Quat> local, const Vec3& root_translation,
                    std::span<Transform> model);

// The same for joints [first, last) only: their parents' model transforms must be current already. Lets a
// frame compute the torso, solve the arms' IK on it, then finish the rest of the body.
bool local_to_model_range(const Skeleton& skeleton, std::span<const Quat> local, const Vec3& root_translation,
                          std::span<Transform> model, int first, int last);

inline bool local_to_model(const Skeleton& skeleton, const Pose& pose, std::span<Transform> model) {
  return local_to_model(skeleton, pose.local, pose.root_translation, model);
}

// The largest limit violation of a pose (radians; 0 when every joint is within its limits), and the joint.
struct PoseViolation {
  float radians = 0.0f;
  int joint = -1;
};
PoseViolation worst_violation(const Skeleton& skeleton, std::span<const Quat> local);

}  // namespace coverbal::body
