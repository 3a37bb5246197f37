#include "ik/arm_ik.h"

#include "common/embedded_data.h"
#include "common/error.h"
#include "common/json_reader.h"

namespace coverbal::ik {

using body::kDegToRad;
using body::kPi;
using body::wrap_angle;

namespace {

float smoothstep(float from, float to, float x) {
  const float t = body::clampf((x - from) / (to - from), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// The data describe the right arm; the left one mirrors them in the sagittal plane (x -> -x).
Vec3 for_side(const Vec3& right, float outward) {
  return outward > 0 ? Vec3(-right.x(), right.y(), right.z()) : right;
}

// Orthonormal frame about the shoulder-wrist axis n in which the swivel is measured: u is the elbow
// direction at phi = 0, v = outward * (n x u) the one at phi = +90 degrees (outwards for either arm). u is
// carried from the reference direction along the great circle to n, so it is smooth for every n but the
// reference's opposite (behind, above and across the body: out of any arm's reach).
struct SwivelFrame {
  Vec3 u, v;
};

SwivelFrame swivel_frame(const ArmModel& arm, const Vec3& n) {
  Vec3 u = body::shortest_rotation(arm.reference_direction, n) * arm.reference_elbow;
  u = (u - u.dot(n) * n).normalized();
  return {u, arm.outward * n.cross(u)};
}

}  // namespace

ArmParameters ArmParameters::from_json(std::string_view text, std::string_view source) {
  return data::read_json(text, source, [](const data::JsonObject& root) {
    auto f = [](double x) { return static_cast<float>(x); };
    auto vec3 = [](const data::JsonValue& v) {
      const auto x = v.numbers<3>(-1e3, 1e3);
      return Vec3(static_cast<float>(x[0]), static_cast<float>(x[1]), static_cast<float>(x[2]));
    };
    root.comment("description");
    ArmParameters p;
    const auto s = root.object("swivel");
    s.comment("description");
    p.a = f(s.number("a", 0.0, 10.0));
    p.b = f(s.number("b", 0.0, 10.0));
    p.d_min = f(s.number("d_min", -1.0, 2.0));
    const auto d_max = s.at("d_max");
    p.d_max = f(d_max.number(-1.0, 2.0));
    const auto direction_value = s.at("reference_direction");
    const Vec3 direction = vec3(direction_value);
    const auto elbow_value = s.at("reference_elbow");
    p.reference_elbow = vec3(elbow_value);
    s.finish();
    if (!(p.d_max > p.d_min)) d_max.fail("must exceed d_min");
    if (!(direction.norm() > 1e-3f)) direction_value.fail("must not be the zero vector");
    p.reference_direction = direction.normalized();
    if (!(p.reference_elbow.cross(p.reference_direction).norm() > 1e-3f * p.reference_elbow.norm()) ||
        !(p.reference_elbow.norm() > 1e-3f)) {
      elbow_value.fail("must be a direction not parallel to reference_direction");
    }

    const auto sf = root.object("soechting_flanders");
    sf.comment("description");
    const auto th = sf.object("theta");
    const auto et = sf.object("eta");
    p.theta_c = f(th.number("constant", -360.0, 360.0));
    p.theta_R = f(th.number("R", -10.0, 10.0));
    p.theta_psi = f(th.number("psi", -10.0, 10.0));
    p.eta_c = f(et.number("constant", -360.0, 360.0));
    p.eta_chi = f(et.number("chi", -10.0, 10.0));
    p.eta_psi = f(et.number("psi", -10.0, 10.0));

    const auto c = root.object("clavicle");
    c.comment("description");
    p.clavicle_elevation_max = f(c.number("elevation_max", 0.0, 90.0)) * kDegToRad;
    p.clavicle_elevation_from = f(c.number("elevation_from", -2.0, 2.0));
    const auto elevation_to = c.at("elevation_to");
    p.clavicle_elevation_to = f(elevation_to.number(-2.0, 2.0));
    p.clavicle_protraction_max = f(c.number("protraction_max", 0.0, 90.0)) * kDegToRad;
    p.clavicle_protraction_from = f(c.number("protraction_from", -2.0, 2.0));
    const auto protraction_to = c.at("protraction_to");
    p.clavicle_protraction_to = f(protraction_to.number(-2.0, 2.0));
    c.finish();
    if (!(p.clavicle_elevation_to > p.clavicle_elevation_from))
      elevation_to.fail("must exceed elevation_from");
    if (!(p.clavicle_protraction_to > p.clavicle_protraction_from)) {
      protraction_to.fail("must exceed protraction_from");
    }

    const auto collision = root.object("collision");
    collision.comment("description");
    p.collision_contact = f(collision.number("contact", 0.0, 0.1));
    auto fractions = [&](const char* key, std::array<float, ArmParameters::kMaxCollisionPoints>& out) {
      const auto list = collision.array(key);
      if (list.size() > out.size()) list.fail("takes at most " + std::to_string(out.size()) + " points");
      int count = 0;
      for (const auto value : list) out[count++] = f(value.number(0.0, 1.0));
      return count;
    };
    p.upper_arm_points = fractions("upper_arm", p.upper_arm_fraction);
    p.forearm_points = fractions("forearm", p.forearm_fraction);
    collision.finish();

    const auto search = root.object("search");
    search.comment("description");
    p.search_samples = search.integer("samples", 8, 720);
    p.search_bisections = search.integer("bisections", 1, 40);
    return p;
  });
}

ArmModel ArmModel::build(const body::Skeleton& s, Arm side, const ArmParameters& p) {
  const char* prefix = side == Arm::kLeft ? "l_" : "r_";
  auto joint = [&](const char* name) { return s.require(std::string(prefix) + name); };
  ArmModel a;
  a.skeleton = &s;
  a.side = side;
  a.outward = side == Arm::kLeft ? 1.0f : -1.0f;
  a.clavicle = joint("sternoclavicular");
  a.shoulder = joint("shoulder");
  a.elbow = joint("elbow");
  a.wrist = joint("wrist");
  a.torso = s.parent(a.clavicle);
  if (s.parent(a.shoulder) != a.clavicle || s.parent(a.elbow) != a.shoulder || s.parent(a.wrist) != a.elbow) {
    throw Error("arm IK: expected the chain sternoclavicular - shoulder - elbow - wrist");
  }
  if (s.limit(a.shoulder).kind != body::LimitKind::kReachCone ||
      s.limit(a.wrist).kind != body::LimitKind::kReachCone ||
      s.limit(a.elbow).kind != body::LimitKind::kHinge ||
      s.limit(a.clavicle).kind != body::LimitKind::kEuler) {
    throw Error(
        "arm IK: expected reach cones at shoulder and wrist, a hinge at the elbow, Euler clavicle limits");
  }
  a.clavicle_offset = s.offset(a.clavicle);
  a.shoulder_offset = s.offset(a.shoulder);
  a.upper_length = s.offset(a.elbow).norm();
  a.forearm_length = s.offset(a.wrist).norm();
  a.upper_axis = s.offset(a.elbow).normalized();
  a.forearm_axis = s.offset(a.wrist).normalized();
  const int middle = joint("middle1");
  if (!(a.upper_length > 1e-4f) || !(a.forearm_length > 1e-4f) || !(s.offset(middle).norm() > 1e-4f)) {
    throw Error("arm IK: the upper arm, the forearm and the hand must have a length");
  }
  a.hand_axis = s.offset(middle).normalized();
  a.hinge_axis = s.hinge(a.elbow).axis;
  a.flexion = s.hinge(a.elbow).range;
  if (!(std::abs(a.upper_axis.dot(a.hinge_axis)) <= 1e-3f) ||
      !(std::abs(a.forearm_axis.dot(a.hinge_axis)) <= 1e-3f)) {
    throw Error("arm IK: the elbow's hinge axis must be perpendicular to upper arm and forearm");
  }
  body::Mat3 rest;
  rest.col(0) = a.upper_axis;
  rest.col(1) = a.hinge_axis;
  rest.col(2) = a.upper_axis.cross(a.hinge_axis);
  a.rest_frame_inverse = Quat(rest).conjugate();
  a.hanging_height = -(a.upper_length + a.forearm_length);
  a.reference_direction = for_side(p.reference_direction, a.outward).normalized();
  const Vec3 e = for_side(p.reference_elbow, a.outward);
  a.reference_elbow = (e - e.dot(a.reference_direction) * a.reference_direction).normalized();
  return a;
}

namespace {

// Eq. 1 with the shoulder-wrist axis n = d / |d| and its swivel frame already at hand.
float swivel_estimate(const ArmModel& arm, const ArmParameters& p, const Vec3& d, float distance,
                      const SwivelFrame& f, const Vec3& hand_axis) {
  const Vec3 n = d / distance;
  // lambda(h): no swivel while the arm hangs, full swivel from d_max above the hanging height.
  const float h = d.y() - arm.hanging_height;
  float lambda = 1.0f;
  if (h < p.d_min) {
    return 0.0f;
  } else if (h < p.d_max) {
    lambda = std::sqrt((h - p.d_min) / (p.d_max - p.d_min));
  }
  // phi_S: the elbow predicted by Soechting & Flanders' sensorimotor transformation.
  const float r_cm = distance * 100.0f;
  const float horizontal = std::sqrt(d.x() * d.x() + d.z() * d.z());
  const float psi = body::fast_atan2(d.y(), horizontal) * body::kRadToDeg;
  const float chi = body::fast_atan2(arm.outward * d.x(), d.z()) * body::kRadToDeg;
  const float theta = (p.theta_c + p.theta_R * r_cm + p.theta_psi * psi) * kDegToRad;
  const float eta = (p.eta_c + p.eta_chi * chi + p.eta_psi * psi) * kDegToRad;
  const float st = std::sin(theta), ct = std::cos(theta), se = std::sin(eta), ce = std::cos(eta);
  const Vec3 upper(arm.outward * st * se, -ct, st * ce);
  const Vec3 e_perp = upper - upper.dot(n) * n;
  const float phi_s =
      e_perp.squaredNorm() < 1e-8f ? 0.0f : body::fast_atan2(e_perp.dot(f.v), e_perp.dot(f.u));
  // phi_G: the swivel that aligns the forearm best with the hand's axis (least wrist bending). Undefined
  // when the hand axis is parallel to the shoulder-wrist axis: there it fades into phi_S.
  float phi_g = phi_s;
  const float zu = hand_axis.dot(f.u), zv = hand_axis.dot(f.v);
  const float m = std::sqrt(zu * zu + zv * zv);
  if (m > 1e-4f) {
    const float g = phi_s + wrap_angle(body::fast_atan2(-zv, -zu) - phi_s);
    const float w = smoothstep(0.05f, 0.25f, m);
    phi_g = w * g + (1.0f - w) * phi_s;
  }
  return wrap_angle(p.a * lambda * (phi_s + p.b * phi_g));
}

}  // namespace

float estimate_swivel(const ArmModel& arm, const ArmParameters& p, const Vec3& d, const Vec3& hand_axis) {
  const float distance = d.norm();
  if (distance < 1e-4f) return 0.0f;
  return swivel_estimate(arm, p, d, distance, swivel_frame(arm, d / distance), hand_axis);
}

Quat clavicle_rotation(const ArmModel& arm, const ArmParameters& p, const body::Transform& torso,
                       const Vec3& wrist_target) {
  const Vec3 rest_shoulder = arm.clavicle_offset + arm.shoulder_offset;
  const Vec3 t = torso.rotation.conjugate() * (wrist_target - torso.translation) - rest_shoulder;
  const float elevation =
      p.clavicle_elevation_max * smoothstep(p.clavicle_elevation_from, p.clavicle_elevation_to, t.y());
  const float protraction =
      p.clavicle_protraction_max * smoothstep(p.clavicle_protraction_from, p.clavicle_protraction_to, t.z());
  // Right clavicle: protraction about +y, elevation about -z; the left one mirrored. Each angle is kept
  // within its range before composing, so the rotation is within the joint's limits by construction.
  const body::EulerLimit& e = arm.skeleton->euler(arm.clavicle);
  Quat q = Quat::Identity();
  for (int k = 0; k < e.count; ++k) {
    float angle = 0.0f;
    if (e.axis[k] == 1) angle = -arm.outward * protraction;
    if (e.axis[k] == 2) angle = arm.outward * elevation;
    q = q * body::axis_angle(Vec3::Unit(e.axis[k]), e.range[k].clamp(angle));
  }
  return q;
}

namespace {

// One evaluation of the closed form at a swivel angle.
struct Candidate {
  float phi = 0.0f;
  Quat shoulder = Quat::Identity();
  Quat wrist = Quat::Identity();
  bool shoulder_ok = true;
  bool wrist_ok = true;
  float shoulder_margin = 1.0f;  // signed limit margins (ReachCone::margin): >= 0 within the limits
  float wrist_margin = 1.0f;
  float margin = 1.0f;  // the smaller of both
  // Radians the wrist's rotation lies outside its limits (cone plus twist), about how far the clamped hand
  // orientation will be from the goal; computed only when the wrist is out of its limits.
  float wrist_violation = 0.0f;
  // Torso avoidance: the deepest and the summed penetration of the arm's tested points into the torso
  // beyond each point's limb radius (metres; 0 when out of it); clear when the deepest is within contact.
  bool clear = true;
  float penetration = 0.0f;
  float penetration_sum = 0.0f;
  bool feasible() const { return shoulder_ok && clear && wrist_ok; }
};

// Penetrations (summed, metres) within this of each other do not rank candidates: the orientation does.
constexpr float kPenetrationTie = 1e-3f;

// The arm's points tested against the torso, in model space, for one solve.
struct Collision {
  const body::TorsoHullPose* hull = nullptr;
  const ArmParameters* params = nullptr;
  Quat to_model = Quat::Identity();  // the clavicle's model rotation: the closed form's frame to model space
  Vec3 shoulder = Vec3::Zero(), wrist = Vec3::Zero();
  std::array<float, 2> upper_radius{}, forearm_radius{};
};

// The arm at swivel phi is the arm at swivel 0 turned rigidly by phi about the shoulder-wrist axis n: the
// shoulder rotation is R_n(phi) * shoulder_0, the wrist's F_0^-1 * R_n(-phi) * goal. One closed-form set-up,
// then each evaluation costs a rotation about n and two limit tests.
class ClosedForm {
 public:
  ClosedForm(const ArmModel& arm, const Vec3& n, const SwivelFrame& f, float cos_a, float sin_a,
             const Quat& elbow, const Quat* goal, const Collision* collision)
      : shoulder_cone_(arm.skeleton->cone(arm.shoulder)),
        wrist_cone_(arm.skeleton->cone(arm.wrist)),
        n_(n),
        goal_(goal),
        collision_(collision) {
    const Vec3 e = cos_a * n + sin_a * f.u;  // upper arm direction at phi = 0
    const Vec3 h = f.u.cross(n);             // elbow hinge axis: normal of the arm's plane
    body::Mat3 m;
    m.col(0) = e;
    m.col(1) = h;
    m.col(2) = e.cross(h);
    shoulder_0_ = (Quat(m) * arm.rest_frame_inverse).normalized();
    forearm_0_inverse_ = (shoulder_0_ * elbow).conjugate();
    // The swivel frame's v is outward * (n x u): positive phi turns about n by outward * phi.
    sense_ = arm.outward * (f.v.dot(n.cross(f.u)) > 0.0f ? 1.0f : -1.0f) * arm.outward;
    if (collision_) {
      // The elbow at phi = 0 relative to the shoulder, in model space, split along and across n: turning by
      // phi turns the part across n.
      const Vec3 n_model = collision_->to_model * n;
      const Vec3 e = collision_->to_model * (shoulder_0_ * (arm.upper_axis * arm.upper_length));
      along_ = n_model * n_model.dot(e);
      across_ = e - along_;
      across_normal_ = n_model.cross(across_);
      inverse_upper_length_ = 1.0f / arm.upper_length;
    }
  }

  // The closed form at swivel phi and its limit margins; with `violation`, also how far the wrist is out of
  // its limits and the arm's whole penetration (what ranks candidates when none is feasible; skipped where
  // only feasibility counts). With a `rival` (shoulder within its limits) that the candidate is to beat,
  // the ranking stops as soon as the torso shows it cannot (better(c, *rival) is then false).
  void evaluate(float phi, Candidate& c, bool violation = false, const Candidate* rival = nullptr) const {
    const Quat turn = body::axis_angle(n_, sense_ * phi);
    c.phi = phi;
    c.shoulder = turn * shoulder_0_;
    c.shoulder_margin = shoulder_cone_.margin(c.shoulder, &shoulder_sector_);
    c.shoulder_ok = c.shoulder_margin >= 0.0f;
    c.margin = c.shoulder_margin;
    c.wrist_violation = 0.0f;
    if (goal_ && c.shoulder_margin < -0.05f) {
      // Clearly outside the shoulder's cone: infeasible whatever the wrist does (and the fallbacks rank such
      // candidates by the shoulder alone), so the wrist is not even looked at.
      c.wrist_ok = false;
      c.wrist_margin = -1.0f;
      c.wrist_violation = kPi;
    } else if (goal_) {
      c.wrist = forearm_0_inverse_ * (turn.conjugate() * *goal_);
      c.wrist_margin = wrist_cone_.margin(c.wrist, &wrist_sector_);
      c.wrist_ok = c.wrist_margin >= 0.0f;
      c.margin = std::min(c.margin, c.wrist_margin);
    } else {
      c.wrist = Quat::Identity();
      c.wrist_ok = true;
      c.wrist_margin = 1.0f;
    }
    c.clear = true;
    c.penetration = c.penetration_sum = 0.0f;
    // The torso only where it can decide: with the shoulder within its limits (the fallbacks rank others by
    // the shoulder alone), and, where only feasibility counts, with the wrist within its limits too.
    bool beaten = false;
    if (collision_ && c.shoulder_ok && (c.wrist_ok || violation)) {
      // The turn's angle from its half-angle quaternion: cos = 2 w^2 - 1, sin = 2 w (v . n).
      beaten = touch(2.0f * turn.w() * turn.w() - 1.0f, 2.0f * turn.w() * turn.vec().dot(n_), violation,
                     rival && rival->shoulder_ok ? rival : nullptr, c);
      c.margin =
          std::min(c.margin, (collision_->params->collision_contact - c.penetration) * inverse_upper_length_);
    }
    if (violation && !c.wrist_ok && !beaten && c.wrist_violation == 0.0f) {
      c.wrist_violation = wrist_cone_.violation(c.wrist);
    }
  }

 private:
  const body::ReachCone& shoulder_cone_;
  const body::ReachCone& wrist_cone_;
  Vec3 n_;
  // How far the arm turned about n from phi = 0 (by the angle of this cosine and sine) lies inside the torso.
  // With `whole` false (only feasibility counts) it stops at the first point deeper than contact; with a
  // rival, where the arm is deeper than contact and deeper in all than the rival (or the rival is clear), and
  // returns true then: the candidate cannot rank above the rival.
  bool touch(float cos_turn, float sin_turn, bool whole, const Candidate* rival, Candidate& c) const {
    const Collision& k = *collision_;
    const ArmParameters& p = *k.params;
    const Vec3 elbow = k.shoulder + along_ + cos_turn * across_ + sin_turn * across_normal_;
    // As better(): a rival is beaten by a deeper sum only beyond the tie.
    const float beaten_sum = !rival         ? std::numeric_limits<float>::infinity()
                             : rival->clear ? 0.0f
                                            : rival->penetration_sum + kPenetrationTie;
    bool beaten = false;
    // False once no more is needed: the arm is known not to be clear and (with a rival) not to beat it.
    auto test = [&](const Vec3& point, float radius) {
      const float depth = k.hull->depth(point, radius);
      if (depth > 0.0f) {
        c.penetration = std::max(c.penetration, depth);
        c.penetration_sum += depth;
      }
      if (c.penetration <= p.collision_contact) return true;
      beaten = c.penetration_sum > beaten_sum;
      return whole && !beaten;
    };
    bool go = test(elbow, std::max(k.upper_radius[1], k.forearm_radius[0]));
    for (int i = 0; go && i < p.upper_arm_points; ++i) {
      const float t = p.upper_arm_fraction[i];
      go = test(k.shoulder + t * (elbow - k.shoulder),
                k.upper_radius[0] + t * (k.upper_radius[1] - k.upper_radius[0]));
    }
    for (int i = 0; go && i < p.forearm_points; ++i) {
      const float t = p.forearm_fraction[i];
      go = test(elbow + t * (k.wrist - elbow),
                k.forearm_radius[0] + t * (k.forearm_radius[1] - k.forearm_radius[0]));
    }
    c.clear = c.penetration <= p.collision_contact;
    return beaten;
  }

  const Quat* goal_;
  const Collision* collision_;
  Vec3 along_ = Vec3::Zero(), across_ = Vec3::Zero(), across_normal_ = Vec3::Zero();
  float inverse_upper_length_ = 0.0f;
  Quat shoulder_0_, forearm_0_inverse_;
  float sense_ = 1.0f;
  // Successive evaluations are at nearby swivels: each cone's last sector is tried first.
  mutable int shoulder_sector_ = -1, wrist_sector_ = -1;
};

// Lexicographic quality of a candidate: the shoulder's limits first (missing them moves the wrist), then
// the wrist's (missing them only changes the hand's orientation).
bool better(const Candidate& a, const Candidate& b) {
  if (a.shoulder_ok != b.shoulder_ok) return a.shoulder_ok;
  if (!a.shoulder_ok) return a.shoulder_margin > b.shoulder_margin;
  // Then the torso: an arm out of it before any orientation, else the least deep in it (differences within
  // a millimetre do not count: there the orientation decides).
  if (a.clear != b.clear) return a.clear;
  if (!a.clear && std::abs(a.penetration_sum - b.penetration_sum) > kPenetrationTie)
    return a.penetration_sum < b.penetration_sum;
  // Where the wrist cannot take the orientation, the swivel whose clamped hand comes nearest to it.
  if (!a.wrist_ok && !b.wrist_ok) return a.wrist_violation < b.wrist_violation;
  return a.wrist_margin > b.wrist_margin;
}

// The limit boundary between an infeasible and a feasible swivel, by regula falsi (Illinois) on the
// continuous limit margin; returns the feasible end, within 1e-4 rad of the boundary or after the
// configured number of steps.
Candidate boundary(const ClosedForm& form, const ArmParameters& p, float phi_star, const Candidate& out,
                   Candidate in, float tolerance = 1e-4f) {
  float a = out.phi - phi_star, fa = out.margin;
  float b = in.phi - phi_star, fb = in.margin;
  int side = 0;
  Candidate c;
  for (int k = 0; k < p.search_bisections && std::abs(b - a) > tolerance; ++k) {
    float m = (fb - fa) != 0.0f ? b - fb * (b - a) / (fb - fa) : 0.5f * (a + b);
    // Keep the step strictly inside the bracket (regula falsi can stall on an end).
    const float lo = std::min(a, b), hi = std::max(a, b), eps = 1e-3f * (hi - lo);
    m = body::clampf(m, lo + eps, hi - eps);
    form.evaluate(phi_star + m, c);
    if (c.feasible()) {
      b = m;
      fb = c.margin;
      in = c;
      if (side == 1) fa *= 0.5f;
      side = 1;
    } else {
      a = m;
      fa = c.margin;
      if (side == -1) fb *= 0.5f;
      side = -1;
    }
  }
  return in;
}

// The feasible swivel nearest to phi_star, or the least violating one when none is feasible.
Candidate search_swivel(const ClosedForm& form, const ArmParameters& p, float phi_star) {
  Candidate best;
  form.evaluate(phi_star, best);
  if (best.feasible()) return best;
  const int half = p.search_samples / 2;
  const float step = 2.0f * kPi / static_cast<float>(2 * half);
  Candidate c;
  Candidate inner[2] = {best, best};  // the last infeasible sample on either side
  for (int k = 1; k <= half; ++k) {
    for (int side = 0; side < 2; ++side) {
      if (k == half && side == 1) continue;  // the opposite point, already sampled
      const float sign = side == 0 ? 1.0f : -1.0f;
      form.evaluate(phi_star + sign * static_cast<float>(k) * step, c);
      if (c.feasible()) return boundary(form, p, phi_star, inner[side], c);
      inner[side] = c;
    }
  }
  // Nothing feasible: the least violating sample, refined by a local descent.
  Candidate least;
  form.evaluate(phi_star, least, true);
  float least_offset = 0.0f;
  for (int k = 1 - half; k <= half; ++k) {
    const float offset = static_cast<float>(k) * step;
    form.evaluate(phi_star + offset, c, true, &least);
    if (better(c, least)) {
      least = c;
      least_offset = offset;
    }
  }
  float h = 0.5f * step;
  for (int b = 0; b < p.search_bisections && h > 1e-4f; ++b, h *= 0.5f) {
    for (const float sign : {1.0f, -1.0f}) {
      form.evaluate(phi_star + least_offset + sign * h, c, true, &least);
      if (better(c, least)) {
        least = c;
        least_offset += sign * h;
        break;
      }
    }
  }
  return least;
}

// Frame-to-frame tracking: from the previous swivel, towards phi_star by at most max_step, staying within
// the feasible interval that holds the previous swivel; where that interval has vanished, the least
// violating swivel near the previous one.
Candidate track_swivel(const ClosedForm& form, const ArmParameters& p, float phi_star, float previous,
                       float max_step) {
  const float delta = body::clampf(wrap_angle(phi_star - previous), -max_step, max_step);
  // A stride shorter than any feasible interval of interest: the way is checked at this resolution.
  constexpr float kStride = 1.0f * body::kDegToRad;
  // Frame by frame a twentieth of a degree is finer than any pose shows (and each step costs a limit test).
  constexpr float kTrackingTolerance = 1e-3f;
  // With the violation: the same verdict (touch() stops early only for an arm already known not clear), and
  // where it is infeasible, what the descent ranks.
  Candidate from, c;
  form.evaluate(previous, from, true);
  if (from.feasible()) {
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(delta) / kStride)));
    for (int i = 1; i <= n; ++i) {
      form.evaluate(previous + delta * static_cast<float>(i) / static_cast<float>(n), c);
      if (!c.feasible()) return boundary(form, p, previous, c, from, kTrackingTolerance);
      from = c;
    }
    return from;
  }
  // The previous swivel is infeasible now: the nearest feasible swivel within max_step, else the least
  // violating one there (a local descent of the violation, which moves continuously with the goal).
  Candidate least = from;
  const int n = std::max(1, static_cast<int>(std::ceil(max_step / kStride)));
  Candidate inner[2] = {from, from};
  for (int i = 1; i <= n; ++i) {
    for (int side = 0; side < 2; ++side) {
      const float sign = side == 0 ? 1.0f : -1.0f;
      form.evaluate(previous + sign * max_step * static_cast<float>(i) / static_cast<float>(n), c, true,
                    &least);
      if (c.feasible()) return boundary(form, p, previous, inner[side], c, kTrackingTolerance);
      inner[side] = c;
      if (better(c, least)) least = c;
    }
  }
  // The wrist position comes first: where no swivel within reach of the last one keeps the shoulder in its
  // cone, a jump to the nearest one that does is better than missing the target.
  if (!least.shoulder_ok) return search_swivel(form, p, phi_star);
  // A local descent from there: a step of the tolerance either way tells whether (and which way) it still
  // descends, then steps doubling that way while they do. Frame after frame the least violating swivel moves
  // little, so most frames end after the first two probes.
  const auto within = [&](float phi) { return std::abs(wrap_angle(phi - previous)) <= max_step; };
  float way = 0.0f;
  for (const float sign : {1.0f, -1.0f}) {
    const float phi = least.phi + sign * kTrackingTolerance;
    if (!within(phi)) continue;
    form.evaluate(phi, c, true, &least);
    if (better(c, least)) {
      least = c;
      way = sign;
      break;
    }
  }
  float step = 2.0f * kTrackingTolerance;
  for (int b = 0; way != 0.0f && b < p.search_bisections; ++b, step *= 2.0f) {
    const float phi = least.phi + way * step;
    if (!within(phi)) break;
    form.evaluate(phi, c, true, &least);
    if (!better(c, least)) break;
    least = c;
  }
  return least;
}

}  // namespace

ArmSolution solve_arm(const ArmModel& arm, const ArmParameters& p, const body::Transform& torso,
                      const ArmGoal& goal, std::span<Quat> local) {
  ArmSolution sol;
  const body::Skeleton& s = *arm.skeleton;
  if (static_cast<int>(local.size()) != s.size() || !goal.wrist_position.allFinite() ||
      !goal.hand_orientation.coeffs().allFinite() || !torso.translation.allFinite() ||
      !torso.rotation.coeffs().allFinite() || std::isinf(goal.swivel) || std::isinf(goal.previous_swivel)) {
    sol.status = kInvalidGoal;
    return sol;
  }

  // Shoulder girdle first: it places the shoulder for the rest of the chain.
  const Quat clavicle = clavicle_rotation(arm, p, torso, goal.wrist_position);
  const Quat clavicle_model = torso.rotation * clavicle;
  const Vec3 shoulder_position =
      torso.translation + torso.rotation * arm.clavicle_offset + clavicle_model * arm.shoulder_offset;
  const Quat to_local = clavicle_model.conjugate();
  const Vec3 d = to_local * (goal.wrist_position - shoulder_position);
  const Quat goal_local = (to_local * goal.hand_orientation).normalized();

  // Elbow flexion from the shoulder-wrist distance (law of cosines), within the hinge's range.
  const float l1 = arm.upper_length, l2 = arm.forearm_length;
  float distance = d.norm();
  const float cos_interior =
      body::clampf((l1 * l1 + l2 * l2 - distance * distance) / (2.0f * l1 * l2), -1.0f, 1.0f);
  float flexion = kPi - std::acos(cos_interior);
  const float clamped_flexion = arm.flexion.clamp(flexion);
  if (clamped_flexion != flexion || distance > l1 + l2 || distance < std::abs(l1 - l2)) {
    sol.status |= kOutOfReach;
  }
  flexion = clamped_flexion;
  const float reach = std::sqrt(std::max(0.0f, l1 * l1 + l2 * l2 + 2.0f * l1 * l2 * std::cos(flexion)));
  const Vec3 n = distance > 1e-6f ? Vec3(d / distance) : arm.upper_axis;
  distance = reach;
  // Angle at the shoulder between the shoulder-wrist axis and the upper arm.
  const float cos_a =
      distance > 1e-6f
          ? body::clampf((l1 * l1 + distance * distance - l2 * l2) / (2.0f * l1 * distance), -1.0f, 1.0f)
          : 1.0f;
  const float sin_a = std::sqrt(std::max(0.0f, 1.0f - cos_a * cos_a));
  const Quat elbow = s.hinge(arm.elbow).rotation(flexion);

  // The swivel: given, or Eq. 1.
  const Vec3 hand_axis = goal.has_orientation ? Vec3(goal_local * arm.hand_axis) : Vec3::Zero();
  const SwivelFrame frame = swivel_frame(arm, n);
  const float d_norm = d.norm();
  float phi_star = 0.0f;
  if (std::isfinite(goal.swivel)) {
    phi_star = wrap_angle(goal.swivel);
  } else if (d_norm >= 1e-4f) {
    phi_star = swivel_estimate(arm, p, d, d_norm, frame, hand_axis);
  }
  sol.requested_swivel = phi_star;

  Collision collision;
  const bool avoid = goal.torso_hull && goal.torso_hull->hull() && !goal.torso_hull->hull()->empty();
  if (avoid) {
    const body::TorsoHull& hull = *goal.torso_hull->hull();
    collision = {goal.torso_hull,
                 &p,
                 clavicle_model,
                 shoulder_position,
                 shoulder_position + clavicle_model * (n * reach),
                 hull.upper_arm_radius,
                 hull.forearm_radius};
  }
  const ClosedForm form(arm, n, frame, cos_a, sin_a, elbow, goal.has_orientation ? &goal_local : nullptr,
                        avoid ? &collision : nullptr);
  // A step of half a turn or more allows any swivel (and keeps the tracking's walk short); NaN means that.
  const float max_step =
      std::isnan(goal.max_swivel_step) ? kPi : std::clamp(goal.max_swivel_step, 1e-4f, kPi);
  Candidate c = std::isfinite(goal.previous_swivel)
                    ? track_swivel(form, p, phi_star, goal.previous_swivel, max_step)
                    : search_swivel(form, p, phi_star);
  if (std::abs(wrap_angle(c.phi - phi_star)) > 1e-6f) sol.status |= kSwivelLimited;
  if (!c.clear) sol.status |= kTorsoContact;
  sol.penetration = c.penetration;
  sol.swivel = wrap_angle(c.phi);

  Quat shoulder = c.shoulder;
  Quat wrist = c.wrist;
  bool wrist_ok = c.wrist_ok;
  if (!c.shoulder_ok) {
    sol.status |= kShoulderLimited;
    shoulder = s.cone(arm.shoulder).clamp(shoulder);
    if (goal.has_orientation) {
      wrist = ((shoulder * elbow).conjugate() * goal_local).normalized();
      wrist_ok = s.cone(arm.wrist).admits(wrist);
    }
  }
  if (!wrist_ok) {
    sol.status |= kOrientationLimited;
    wrist = s.cone(arm.wrist).clamp(wrist);
  }

  local[arm.clavicle] = clavicle;
  local[arm.shoulder] = shoulder;
  local[arm.elbow] = elbow;
  local[arm.wrist] = wrist;

  // Report what was reached, from the chain itself.
  const Vec3 reached = shoulder * (arm.upper_axis * l1 + elbow * (arm.forearm_axis * l2));
  sol.position_error = (reached - d).norm();
  sol.orientation_error =
      goal.has_orientation ? body::rotation_distance(shoulder * elbow * wrist, goal_local) : 0.0f;
  return sol;
}

}  // namespace coverbal::ik
