// The joint-angle channels of a set of joints, for the LMPs that work in joint space (hand shape, neck,
// eyes): each joint with Euler limits contributes its free angles, each hinge its one angle, in the order of
// the skeleton's limits. Angles are clamped to their ranges, so a pose written from channels is within the
// joints' limits by construction.
#pragma once

#include <array>
#include <span>
#include <string_view>
#include <vector>

#include "body/skeleton.h"

namespace coverbal::motor {

class JointChannels {
 public:
  static constexpr int kMaxAngles = 64;  // channels in one set

  struct Joint {
    int index = -1;  // in the skeleton
    body::LimitKind kind = body::LimitKind::kEuler;
    int first = 0;  // its first channel
    int count = 0;  // its channels
    // What its rotation is made of: a hinge's axis, an Euler joint's coordinate axes (0 x, 1 y, 2 z) in the
    // order of its channels.
    body::Vec3 hinge_axis = body::Vec3::UnitX();
    std::array<int, 3> axes{0, 1, 2};
  };

  JointChannels() = default;
  // The channels of the named joints; throws coverbal::Error for an unknown joint or one whose limits are
  // not Euler angles or a hinge (reach cones and free joints have no angle channels), and for more than
  // kMaxAngles channels.
  JointChannels(const body::Skeleton& skeleton, std::span<const std::string_view> names);

  int channels() const { return channels_; }
  std::span<const Joint> joints() const { return joints_; }

  // The angles of joint j's local rotation q (clamped into its ranges), written to its channels of `out`.
  void angles(int j, const body::Quat& q, std::span<float> out) const;
  // The angles of every joint from a whole pose's local rotations.
  void angles(std::span<const body::Quat> local, std::span<float> out) const;
  // Clamps every channel into its joint's range.
  void clamp(std::span<float> angles) const;
  // Joint j's local rotation from (clamped) angles.
  body::Quat rotation(int j, std::span<const float> angles) const;
  // Writes the local rotations of every joint from (clamped) angles into a whole pose's local rotations.
  void write(std::span<const float> angles, std::span<body::Quat> local) const;

 private:
  const body::Skeleton* skeleton_ = nullptr;
  std::vector<Joint> joints_;
  std::vector<body::AngleRange> ranges_;  // per channel
  int channels_ = 0;
};

}  // namespace coverbal::motor
