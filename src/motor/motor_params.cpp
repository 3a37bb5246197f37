#include "motor/motor_params.h"

#include <algorithm>
#include <cmath>

#include "common/embedded_data.h"
#include "common/json_reader.h"

namespace coverbal::motor {

namespace {
constexpr std::array<std::string_view, kGazeInfluences> kInfluenceNames = {"EYES",     "HEAD",  "NECK",
                                                                           "SHOULDER", "WAIST", "WHOLE"};
}  // namespace

std::string_view to_string(GazeInfluence i) { return kInfluenceNames[static_cast<int>(i)]; }

std::optional<GazeInfluence> gaze_influence(std::string_view name) {
  for (int i = 0; i < kGazeInfluences; ++i) {
    if (kInfluenceNames[i] == name) return static_cast<GazeInfluence>(i);
  }
  return std::nullopt;
}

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
    p.torso_joints = head.at("torso_joints").strings();
    if (p.torso_joints.size() > kMaxTorsoJoints) {
      head.at("torso_joints").fail("at most " + std::to_string(kMaxTorsoJoints) + " joints");
    }
    const auto influence = head.object("influence");
    for (int i = 0; i < kGazeInfluences; ++i) {
      const auto o = influence.object(kInfluenceNames[i]);
      GazeShares& g = p.gaze[i];
      g.torso_joints = o.integer("torso_joints", 0, static_cast<int>(p.torso_joints.size()));
      g.torso_share = o.number("torso_share", 0.0, 1.0);
      g.head_share = o.number("head_share", 0.0, 1.0);
      g.neck_share = o.number("neck_share", 0.0, 1.0);
      o.finish();
    }
    influence.finish();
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
