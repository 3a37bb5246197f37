// One agent's motor layer: the MCPs of both arms, of the head and of keyframed postures over one pose, and
// the frame that runs them (Kopp & Wachsmuth 2004, Figure 4): the head (its gaze may turn the torso), forward
// kinematics of the torso, each arm's external LMPs, IK and joint-angle LMPs, keyframed postures over them,
// forward kinematics of the rest of the 57 joints. Per-agent data; the skeleton
// and parameters are shared. Nothing is allocated per frame.
#pragma once

#include <span>
#include <vector>

#include "body/pose.h"
#include "body/torso_hull.h"
#include "motor/arm_mcp.h"
#include "motor/events.h"
#include "motor/head_mcp.h"
#include "motor/keyframe_mcp.h"

namespace coverbal::motor {

class Agent {
 public:
  // `hull` (kept by the caller; nullptr: none) is the torso the arms stay out of.
  Agent(const body::Skeleton& skeleton, const MotorParams& params, const TrajectoryParams& trajectory,
        const ik::ArmParameters& ik, const body::TorsoHull* hull = nullptr);
  // Not copyable (as its ArmMcps).
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  ArmMcp& arm(spec::Arm side) { return side == spec::Arm::kRight ? right_ : left_; }
  const ArmMcp& arm(spec::Arm side) const { return side == spec::Arm::kRight ? right_ : left_; }
  HeadMcp& head() { return head_; }
  KeyframeMcp& keyframes() { return keyframes_; }
  const KeyframeMcp& keyframes() const { return keyframes_; }

  // The frame at time t (seconds, non-decreasing): every MCP, then the model transforms of all joints.
  void update(double t);

  const body::Skeleton& skeleton() const { return skeleton_; }
  const body::Pose& pose() const { return pose_; }
  // For joints no MCP drives (the jaw, moved by the face): written before update(), they are part of that
  // frame's forward kinematics.
  body::Pose& mutable_pose() { return pose_; }
  std::span<const body::Transform> model() const { return model_; }
  // The model-space position of an arm's wrist joint after the last frame.
  Vec3d wrist_position(spec::Arm side) const;
  EventQueue& events() { return events_; }

 private:
  const body::Skeleton& skeleton_;
  body::Pose pose_;
  std::vector<body::Transform> model_;
  ArmMcp right_, left_;
  HeadMcp head_;
  KeyframeMcp keyframes_;
  EventQueue events_;
  body::TorsoHullPose hull_;
  int torso_end_ = 0;  // joints [0, torso_end_) hold both arms' torso joints and none of the arms or neck
};

}  // namespace coverbal::motor
