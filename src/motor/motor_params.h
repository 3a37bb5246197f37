// The constants of the motor control programs (data/motor/mcp.json): rest and interim rest positions of the
// wrists, the retraction's duration law, the swivel's rate limit, the gaze split between head and eyes.
#pragma once

#include <string_view>

#include "ik/arm_ik.h"
#include "motor/guiding_stroke.h"

namespace coverbal::motor {

// Where a gesture's retraction goes: to the rest position, to an interim rest (between chunks, Kopp &
// Wachsmuth 2004: "gesture retraction is planned to lead into an interim rest position"), or nowhere (the
// hand holds until the next gesture's preparation takes over: a direct transition).
enum class Retraction : std::uint8_t { kRest, kInterimRest, kNone };

struct MotorParams {
  Vec3d rest_wrist = Vec3d(-0.2, 0.89, 0.03);           // right arm, body frame
  Vec3d interim_rest_wrist = Vec3d(-0.14, 1.02, 0.27);  // right arm
  double retraction_c = 2.2;                            // T = c ln(|x - x_rest| + 1)
  double retraction_min = 0.3;
  double max_swivel_rate = 240.0 * 0.017453292519943295;  // rad/s
  double head_share = 0.7;
  double neck_share = 0.4;

  // Reads the JSON of data/motor/mcp.json; throws coverbal::Error naming the path of a missing, mistyped or
  // out-of-range value and of any unknown key.
  static MotorParams from_json(std::string_view json, std::string_view source = "motor/mcp.json");

  // The wrist target of a retraction for an arm (the left one mirrors x); the current position for kNone.
  Vec3d retraction_target(spec::Arm side, Retraction r, const Vec3d& current) const;
  // Its duration from the current position.
  double retraction_duration(const Vec3d& from, const Vec3d& to) const;
};

}  // namespace coverbal::motor
