#include "ik/arm_sampling.h"

namespace coverbal::ik {

namespace {

Quat random_in_cone(const body::ReachCone& c, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), u01(0.0f, 1.0f);
  for (;;) {
    Vec3 d(u(rng), u(rng), u(rng));
    const float n2 = d.squaredNorm();
    if (n2 > 1.0f || n2 < 1e-4f) continue;
    d /= std::sqrt(n2);
    if (!c.contains(d)) continue;
    const body::AngleRange r = c.twist_range(d);
    return c.compose(d, r.min + u01(rng) * (r.max - r.min));
  }
}

}  // namespace

ArmSample sample_arm(const ArmModel& arm, const ArmParameters& params, const body::Transform& torso,
                     std::mt19937& rng, float min_flexion) {
  const body::Skeleton& s = *arm.skeleton;
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  ArmSample out;
  out.shoulder = random_in_cone(s.cone(arm.shoulder), rng);
  const body::HingeLimit& hinge = s.hinge(arm.elbow);
  const float lo = std::max(hinge.range.min, min_flexion);
  out.elbow = hinge.rotation(lo + u01(rng) * (hinge.range.max - lo));
  out.wrist = random_in_cone(s.cone(arm.wrist), rng);
  out.clavicle = Quat::Identity();
  // The chain from the torso: clavicle, shoulder, elbow, wrist.
  auto hand = [&](body::Transform* t) {
    const Quat c = torso.rotation * out.clavicle;
    const Vec3 shoulder_pos =
        torso.translation + torso.rotation * arm.clavicle_offset + c * arm.shoulder_offset;
    const Quat sh = c * out.shoulder;
    const Vec3 elbow_pos = shoulder_pos + sh * (arm.upper_axis * arm.upper_length);
    const Quat el = sh * out.elbow;
    t->translation = elbow_pos + el * (arm.forearm_axis * arm.forearm_length);
    t->rotation = (el * out.wrist).normalized();
  };
  body::Transform h;
  Vec3 last(1e9f, 1e9f, 1e9f);
  for (int it = 0; it < 50; ++it) {
    hand(&h);
    if ((h.translation - last).norm() < 1e-6f) {
      out.consistent = true;
      break;
    }
    last = h.translation;
    out.clavicle = clavicle_rotation(arm, params, torso, h.translation);
  }
  hand(&h);
  out.goal.wrist_position = h.translation;
  out.goal.hand_orientation = h.rotation;
  out.goal.has_orientation = true;
  return out;
}

}  // namespace coverbal::ik
