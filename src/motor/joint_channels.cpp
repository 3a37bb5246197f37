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

// q * R_axis, R_axis the rotation about a coordinate axis (0 x, 1 y, 2 z) of half-angle sine s and cosine c,
// in scalars: R_axis is c + s e_axis, so the product is (w c - s v_axis, c v + s (w e_axis + v x e_axis)).
body::Quat times_basis(const body::Quat& q, int axis, float s, float c) {
  const float w = q.w(), x = q.x(), y = q.y(), z = q.z();
  switch (axis) {
    case 0:
      return body::Quat(w * c - x * s, x * c + w * s, y * c + z * s, z * c - y * s);
    case 1:
      return body::Quat(w * c - y * s, x * c - z * s, y * c + w * s, z * c + x * s);
    default:
      return body::Quat(w * c - z * s, x * c + y * s, y * c - x * s, z * c + w * s);
  }
}

// A joint's rotation from the sines and cosines of its channels' half angles (as EulerLimit::rotation for an
// Euler joint: R = R_axis[0](a0) R_axis[1](a1) R_axis[2](a2), the free angles first).
inline body::Quat compose(const JointChannels::Joint& joint, const float* sin_half, const float* cos_half) {
  if (joint.kind == body::LimitKind::kHinge) {
    const float s = sin_half[0];
    return body::Quat(cos_half[0], s * joint.hinge_axis.x(), s * joint.hinge_axis.y(),
                      s * joint.hinge_axis.z());
  }
  body::Quat q(cos_half[0], 0.0f, 0.0f, 0.0f);
  q.vec()[joint.axes[0]] = sin_half[0];
  for (int k = 1; k < joint.count; ++k) q = times_basis(q, joint.axes[k], sin_half[k], cos_half[k]);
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
      for (int a = 0; a < e.count; ++a) {
        ranges_.push_back(e.range[a]);
        joint.axes[a] = e.axis[a];
      }
    } else if (kind == body::LimitKind::kHinge) {
      joint.count = 1;
      ranges_.push_back(skeleton.hinge(j).range);
      joint.hinge_axis = skeleton.hinge(j).axis;
    } else {
      throw Error("motor: joint '" + std::string(name) +
                  "' has no angle channels (not Euler or hinge limits)");
    }
    channels_ += joint.count;
    if (channels_ > kMaxAngles) {
      throw Error("motor: more than " + std::to_string(kMaxAngles) + " angle channels in one set of joints");
    }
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
  std::array<float, 3> s{}, c{};
  for (int k = 0; k < joint.count; ++k) {
    sincos_half(0.5f * ranges_[joint.first + k].clamp(angles[joint.first + k]), &s[k], &c[k]);
  }
  return compose(joint, s.data(), c.data());
}

void JointChannels::write(std::span<const float> angles, std::span<body::Quat> local) const {
  // The half-angles' sines and cosines first, all channels in one loop (independent of each other, so
  // evaluated side by side), then each joint's product.
  std::array<float, kMaxAngles> half, sin_half, cos_half;
  for (int k = 0; k < channels_; ++k) half[k] = 0.5f * ranges_[k].clamp(angles[k]);
  for (int k = 0; k < channels_; ++k) sincos_half(half[k], &sin_half[k], &cos_half[k]);
  for (const Joint& joint : joints_) {
    local[joint.index] = compose(joint, &sin_half[joint.first], &cos_half[joint.first]);
  }
}

}  // namespace coverbal::motor
