#include "motor/motor_params.h"

#include <algorithm>
#include <cmath>

#include "common/embedded_data.h"
#include "common/json_reader.h"

namespace coverbal::motor {

MotorParams MotorParams::from_json(std::string_view text, std::string_view source) {
  const JsonReader r(text, source);
  MotorParams p;
  p.rest_wrist = r.vec3(r.object(r.root(), "rest"), "wrist");
  p.interim_rest_wrist = r.vec3(r.object(r.root(), "interim_rest"), "wrist");
  const auto& ret = r.object(r.root(), "retraction");
  p.retraction_c = r.number(ret, "c", 0.0, 100.0);
  p.retraction_min = r.number(ret, "min_duration", 0.01, 10.0);
  p.max_swivel_rate =
      r.number(r.object(r.root(), "swivel"), "max_rate", 1.0, 10000.0) * (3.14159265358979323846 / 180.0);
  const auto& head = r.object(r.root(), "head");
  p.head_share = r.number(head, "head_share", 0.0, 1.0);
  p.neck_share = r.number(head, "neck_share", 0.0, 1.0);
  return p;
}

Vec3d MotorParams::retraction_target(spec::Arm side, Retraction r, const Vec3d& current) const {
  if (r == Retraction::kNone) return current;
  Vec3d p = r == Retraction::kRest ? rest_wrist : interim_rest_wrist;
  if (side == spec::Arm::kLeft) p.x() = -p.x();
  return p;
}

double MotorParams::retraction_duration(const Vec3d& from, const Vec3d& to) const {
  return std::max(retraction_min, retraction_c * std::log((to - from).norm() + 1.0));
}

}  // namespace coverbal::motor
