// The constants of the motor control programs (data/motor/mcp.json): rest and interim rest positions of the
// wrists, the retraction's duration law, the swivel's rate limit, the gaze's split between torso, head and
// eyes per influence level.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ik/arm_ik.h"
#include "motor/guiding_stroke.h"

namespace coverbal::motor {

// Where a gesture's retraction goes: to the rest position, to an interim rest (between chunks, Kopp &
// Wachsmuth 2004: "gesture retraction is planned to lead into an interim rest position"), or nowhere (the
// hand holds until the next gesture's preparation takes over: a direct transition).
enum class Retraction : std::uint8_t { kRest, kInterimRest, kNone };

// How much of the body turns to a gaze (BML's influence levels): the eyes only, up to the whole body.
enum class GazeInfluence : std::uint8_t { kEyes, kHead, kNeck, kShoulder, kWaist, kWhole };
inline constexpr int kGazeInfluences = 6;
// BML's names of the levels, in the enum's order.
std::string_view to_string(GazeInfluence i);
std::optional<GazeInfluence> gaze_influence(std::string_view name);

// The split of a gaze turn (data/motor/mcp.json, head): torso_share of its yaw by the first torso_joints of
// MotorParams::torso_joints, head_share of the rest by the head, the eyes the remainder; neck_share of the
// head's rotation by the neck (vc4), the skull base the rest.
struct GazeShares {
  int torso_joints = 0;
  double torso_share = 0.0;
  double head_share = 0.7;
  double neck_share = 0.4;
};

// The most torso joints a gaze may turn (their angle channels share the head's track with the neck's and
// eyes').
inline constexpr std::size_t kMaxTorsoJoints = 6;

struct MotorParams {
  Vec3d rest_wrist = Vec3d(-0.2, 0.89, 0.03);           // right arm, body frame
  Vec3d interim_rest_wrist = Vec3d(-0.14, 1.02, 0.27);  // right arm
  double retraction_c = 2.2;                            // T = c ln(|x - x_rest| + 1)
  double retraction_min = 0.3;
  double max_swivel_rate = 240.0 * 0.017453292519943295;  // rad/s
  // The torso's joints that turn with a gaze, from the neck down.
  std::vector<std::string> torso_joints = {"vt1", "vt6", "vt10", "vl1", "vl3", "vl5"};
  std::array<GazeShares, kGazeInfluences> gaze = {GazeShares{0, 0.0, 0.0, 0.0}, GazeShares{0, 0.0, 0.7, 0.0},
                                                  GazeShares{0, 0.0, 0.7, 0.4}, GazeShares{3, 0.3, 0.7, 0.4},
                                                  GazeShares{6, 0.5, 0.7, 0.4}, GazeShares{6, 0.8, 0.8, 0.4}};
  const GazeShares& shares(GazeInfluence i) const { return gaze[static_cast<int>(i)]; }

  // Reads the JSON of data/motor/mcp.json; throws coverbal::Error naming the path of a missing, mistyped or
  // out-of-range value and of any unknown key.
  static MotorParams from_json(std::string_view json, std::string_view source = "motor/mcp.json");

  // The wrist target of a retraction for an arm (the left one mirrors x); the current position for kNone.
  Vec3d retraction_target(spec::Arm side, Retraction r, const Vec3d& current) const;
  // Its duration from the current position.
  double retraction_duration(const Vec3d& from, const Vec3d& to) const;
};

}  // namespace coverbal::motor
