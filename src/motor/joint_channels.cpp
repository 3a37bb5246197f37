#include "motor/joint_channels.h"

#include <string>

#include "common/error.h"

namespace coverbal::motor {
namespace {

// sin and cos of x for |x| <= pi/2 (half of any joint angle) by their Taylor series to the 11th and 12th
// order: errors below 4e-7, a few multiplications instead of a libm call per angle.
void sincos_half(float x, float* s, float* c) {
  const float x2 = x * x;
  *s = x * (1.0f + x2 * (-1.0f / 6 +
                         x2 * (1.0f / 120 + x2 * (-1.0f / 5040 + x2 * (1.0f / 362880 - x2 / 39916800)))));
  *c = 1.0f +
       x2 * (-0.5f + x2 * (1.0f / 24 + x2 * (-1.0f / 720 +
                                             x2 * (1.0f / 40320 + x2 * (-1.0f / 3628800 + x2 / 479001600)))));
}

// The rotation by `angle` about a coordinate axis (0 x, 1 y, 2 z).
body::Quat basis_rotation(int axis, float angle) {
  float s, c;
  sincos_half(0.5f * angle, &s, &c);
  body::Quat q(c, 0.0f, 0.0f, 0.0f);
  q.vec()[axis] = s;
  return q;
}

}  // namespace

JointChannels::JointChannels(const body::Skeleton& skeleton, std::span<const std::string_view> names)
    : skeleton_(&skeleton) {
  for (std::string_view name : names) {
    const int j = skeleton.require(name);
    const auto kind = skeleton.limit(j).kind;
    Joint joint{j, kind, channels_, 0};
    if (kind == body::LimitKind::kEuler) {
      const auto& e = skeleton.euler(j);
      joint.count = e.count;
      for (int a = 0; a < e.count; ++a) ranges_.push_back(e.range[a]);
    } else if (kind == body::LimitKind::kHinge) {
      joint.count = 1;
      ranges_.push_back(skeleton.hinge(j).range);
    } else {
      throw Error("motor: joint '" + std::string(name) +
                  "' has no angle channels (not Euler or hinge limits)");
    }
    channels_ += joint.count;
    joints_.push_back(joint);
  }
}

void JointChannels::angles(int j, const body::Quat& q, std::span<float> out) const {
  const Joint& joint = joints_[j];
  if (joint.kind == body::LimitKind::kHinge) {
    out[joint.first] = ranges_[joint.first].clamp(skeleton_->hinge(joint.index).angle(q));
    return;
  }
  const auto a = skeleton_->euler(joint.index).angles(q);
  for (int k = 0; k < joint.count; ++k) out[joint.first + k] = ranges_[joint.first + k].clamp(a[k]);
}

void JointChannels::angles(std::span<const body::Quat> local, std::span<float> out) const {
  for (int j = 0; j < static_cast<int>(joints_.size()); ++j) angles(j, local[joints_[j].index], out);
}

void JointChannels::clamp(std::span<float> angles) const {
  for (int c = 0; c < channels_; ++c) angles[c] = ranges_[c].clamp(angles[c]);
}

body::Quat JointChannels::rotation(int j, std::span<const float> angles) const {
  const Joint& joint = joints_[j];
  if (joint.kind == body::LimitKind::kHinge) {
    const auto& h = skeleton_->hinge(joint.index);
    float s, c;
    sincos_half(0.5f * ranges_[joint.first].clamp(angles[joint.first]), &s, &c);
    return body::Quat(c, s * h.axis.x(), s * h.axis.y(), s * h.axis.z());
  }
  // As EulerLimit::rotation: R = R_axis[0](a0) R_axis[1](a1) R_axis[2](a2), the free angles first.
  const auto& e = skeleton_->euler(joint.index);
  body::Quat q = basis_rotation(e.axis[0], ranges_[joint.first].clamp(angles[joint.first]));
  for (int k = 1; k < joint.count; ++k) {
    q = q * basis_rotation(e.axis[k], ranges_[joint.first + k].clamp(angles[joint.first + k]));
  }
  return q;
}

void JointChannels::write(std::span<const float> angles, std::span<body::Quat> local) const {
  for (int j = 0; j < static_cast<int>(joints_.size()); ++j) local[joints_[j].index] = rotation(j, angles);
}

}  // namespace coverbal::motor
