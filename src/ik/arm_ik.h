// Analytic inverse kinematics of the 7-DOF human arm (3 shoulder, 1 elbow, 3 wrist) after Tolani, Goswami &
// Badler, "Real-time inverse kinematics techniques for anthropomorphic limbs" (2000) — the paper's
// "analytical algorithm from the IKAN package" — with the swivel angle estimated by Kopp & Wachsmuth's Eq. 1
// and every joint kept within its limits (reach cones for shoulder and wrist, a hinge range for the elbow).
//
// The elbow flexion follows from the shoulder-wrist distance alone; the remaining redundancy is the swivel
// angle phi of the elbow about the shoulder-wrist axis. phi = 0 puts the elbow on the side of a reference
// direction (about "down" for every target of the gesture space); positive phi turns the elbow outwards,
// away from the body, for either arm. The shoulder rotation is then fixed by the upper arm's direction and
// the elbow's plane, and the wrist's by the hand orientation goal.
#pragma once

#include <coverbal/spec.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>

#include "body/math.h"
#include "body/pose.h"
#include "body/skeleton.h"
#include "body/torso_hull.h"

namespace coverbal::ik {

using body::Quat;
using body::Vec3;

// The arm is the spec's (one type for "an arm" everywhere).
using spec::Arm;

// The constant parameters of arm IK (data/ik/arm.json): Eq. 1's a, b, d_min, d_max, the Soechting-Flanders
// regression, the shoulder girdle rule and the swivel search resolution.
struct ArmParameters {
  float a = 0.6667f;
  float b = 0.5f;
  float d_min = 0.08f;
  float d_max = 0.40f;
  Vec3 reference_direction = Vec3(-0.35f, -0.5f, 0.8f).normalized();  // right arm; mirrored for the left
  Vec3 reference_elbow = Vec3(0.0f, -1.0f, 0.0f);
  // theta = c0 + cR * R + cpsi * psi; eta = e0 + echi * chi + epsi * psi (degrees, R in cm).
  float theta_c = -4.0f, theta_R = 1.10f, theta_psi = 0.90f;
  float eta_c = 13.2f, eta_chi = 0.86f, eta_psi = 0.11f;
  float clavicle_elevation_max = 18.0f * body::kDegToRad;
  float clavicle_elevation_from = -0.05f, clavicle_elevation_to = 0.40f;
  float clavicle_protraction_max = 12.0f * body::kDegToRad;
  float clavicle_protraction_from = 0.30f, clavicle_protraction_to = 0.55f;
  int search_samples = 36;
  int search_bisections = 16;
  // Torso avoidance: how deep a limb's surface may press into the torso, and the points tested besides the
  // elbow (fractions along the upper arm from the shoulder and the forearm from the elbow).
  static constexpr int kMaxCollisionPoints = 4;
  float collision_contact = 0.012f;
  int upper_arm_points = 1, forearm_points = 3;
  std::array<float, kMaxCollisionPoints> upper_arm_fraction{0.75f};
  std::array<float, kMaxCollisionPoints> forearm_fraction{0.25f, 0.5f, 0.75f};

  // Reads the JSON of data/ik/arm.json; `source` names it in errors. Throws coverbal::Error naming the path
  // of a missing, mistyped or out-of-range value, of one that would give NaN, and of any unknown key.
  static ArmParameters from_json(std::string_view json, std::string_view source = "ik/arm.json");
};

// One arm of a skeleton: its joints and the geometry the closed form needs. Constant; shared by all agents.
struct ArmModel {
  // The swivel's reference frame comes from `params` (reference_direction, reference_elbow).
  static ArmModel build(const body::Skeleton& skeleton, Arm side, const ArmParameters& params);

  const body::Skeleton* skeleton = nullptr;
  Arm side = Arm::kRight;
  float outward = -1.0f;  // x of the arm's lateral (outward) direction: -1 right, +1 left
  int torso = -1;         // the clavicle's parent (vt1)
  int clavicle = -1, shoulder = -1, elbow = -1, wrist = -1;
  Vec3 clavicle_offset, shoulder_offset;  // in the torso and clavicle frames
  float upper_length = 0, forearm_length = 0;
  Vec3 upper_axis, forearm_axis, hand_axis;  // rest directions of upper arm, forearm and hand (fingers)
  Vec3 hinge_axis;                           // elbow flexion axis at rest
  body::AngleRange flexion;                  // elbow flexion range
  Quat rest_frame_inverse;  // inverse of the rotation whose columns are upper_axis, hinge, ...
  Vec3 reference_direction, reference_elbow;  // of this side
  float hanging_height = 0;                   // wrist height below the shoulder when hanging (negative)

  float reach() const { return upper_length + forearm_length; }
};

struct ArmGoal {
  Vec3 wrist_position = Vec3::Zero();        // body frame (model space), metres
  Quat hand_orientation = Quat::Identity();  // body-frame rotation of the hand from its rest orientation
  bool has_orientation = false;              // false: the wrist keeps its rest (straight) posture
  float swivel = std::numeric_limits<float>::quiet_NaN();  // radians; NaN: estimate with Eq. 1
  // Temporal coherence for frame-by-frame use: the swivel this arm had in the previous frame (NaN: none).
  // With it, the swivel moves towards the requested one by at most max_swivel_step per call and stays in
  // the feasible interval it is in, so no limit boundary can make it flip to another interval.
  float previous_swivel = std::numeric_limits<float>::quiet_NaN();
  float max_swivel_step = 4.0f * body::kDegToRad;
  // The torso in this frame (model space, as the torso transform): the swivel keeps the arm out of it.
  // nullptr: no torso avoidance.
  const body::TorsoHullPose* torso_hull = nullptr;
};

// What the solver had to give up, as flags; kReached when the goal was met exactly.
enum ArmStatus : std::uint8_t {
  kReached = 0,
  kOutOfReach = 1 << 0,          // too far (or too near) for the elbow's range: the wrist stops short
  kShoulderLimited = 1 << 1,     // no swivel keeps the shoulder within its cone: the wrist misses the goal
  kSwivelLimited = 1 << 2,       // the swivel differs from the requested one: moved to satisfy limits, or
                                 // (tracking) not yet arrived at it because of max_swivel_step
  kOrientationLimited = 1 << 3,  // the wrist's limits do not allow the hand orientation: nearest one taken
  kInvalidGoal = 1 << 4,         // nothing solved, `local` untouched: a non-finite goal or torso, or a pose
                                 // span that does not cover the skeleton
  kTorsoContact = 1 << 5,        // no swivel the shoulder allows keeps the arm out of the torso: the least
                                 // penetrating one taken
};

struct ArmSolution {
  std::uint8_t status = kReached;
  float swivel = 0.0f;             // the swivel used
  float requested_swivel = 0.0f;   // the one given or estimated by Eq. 1
  float position_error = 0.0f;     // metres between the reached and the requested wrist position
  float orientation_error = 0.0f;  // radians between the reached and the requested hand orientation
  float penetration = 0.0f;        // metres the arm's surface lies deepest inside the torso (0: outside)
  // The wrist position was reached (the orientation may still have been limited).
  bool reached() const { return (status & (kOutOfReach | kShoulderLimited | kInvalidGoal)) == 0; }
};

// Eq. 1: the swivel estimated from the wrist target d (relative to the shoulder, in the shoulder's parent
// frame) and the hand's longitudinal axis z (same frame; zero vector when there is no orientation goal).
float estimate_swivel(const ArmModel& arm, const ArmParameters& params, const Vec3& d, const Vec3& hand_axis);

// The shoulder girdle's local rotation for a wrist target (body frame), given the torso's model transform.
Quat clavicle_rotation(const ArmModel& arm, const ArmParameters& params, const body::Transform& torso,
                       const Vec3& wrist_target);

// Solves the arm: writes the local rotations of clavicle, shoulder, elbow and wrist into `local` (a span over
// all joints of the skeleton), all within their limits. `torso` is the model transform of arm.torso in the
// current frame. Never allocates, never produces NaN.
ArmSolution solve_arm(const ArmModel& arm, const ArmParameters& params, const body::Transform& torso,
                      const ArmGoal& goal, std::span<Quat> local);

}  // namespace coverbal::ik
