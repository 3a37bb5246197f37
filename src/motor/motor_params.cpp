#include "motor/motor_params.h"

#include <algorithm>
#include <cmath>

#include "common/embedded_data.h"
#include "common/json_reader.h"

namespace coverbal::motor {

MotorParams MotorParams::from_json(std::string_view text, std::string_view source) {
  return data::read_json(text, source, [](const data::JsonObject& root) {
    // A wrist position in the body frame, metres.
    auto wrist_of = [](const data::JsonObject& o) {
      o.comment("description");
      const auto x = o.numbers<3>("wrist", -10.0, 10.0);
      return Vec3d(x[0], x[1], x[2]);
    };
    root.comment("description");
    MotorParams p;
    p.rest_wrist = wrist_of(root.object("rest"));
    p.interim_rest_wrist = wrist_of(root.object("interim_rest"));
    const auto ret = root.object("retraction");
    ret.comment("description");
    p.retraction_c = ret.number("c", 0.0, 100.0);
    p.retraction_min = ret.number("min_duration", 0.01, 10.0);
    const auto swivel = root.object("swivel");
    swivel.comment("description");
    p.max_swivel_rate = swivel.number("max_rate", 1.0, 10000.0) * (3.14159265358979323846 / 180.0);
    const auto head = root.object("head");
    head.comment("description");
    p.head_share = head.number("head_share", 0.0, 1.0);
    p.neck_share = head.number("neck_share", 0.0, 1.0);
    return p;
  });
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
