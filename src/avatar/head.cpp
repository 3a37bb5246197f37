#include "avatar/head.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"

namespace coverbal::avatar::detail {

using body::Vec3;

Vec3 vec3(const nlohmann::json& j, std::string_view source, std::string_view what) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number()) {
    throw Error(std::string(source) + ": " + std::string(what) + " must be [x, y, z]");
  }
  return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()};
}

HeadShape HeadShape::from_json(const nlohmann::json& head, std::string_view source) {
  HeadShape h;
  auto ellipsoid = [&](const char* key) {
    if (!head.contains(key)) throw Error(std::string(source) + ": head." + key + " is missing");
    Ellipsoid e{
        vec3(head[key].value("center", nlohmann::json()), source, std::string("head.") + key + ".center"),
        vec3(head[key].value("radii", nlohmann::json()), source, std::string("head.") + key + ".radii")};
    if (e.radii.minCoeff() <= 0.0f)
      throw Error(std::string(source) + ": head." + key + ".radii must be positive");
    return e;
  };
  h.cranium = ellipsoid("cranium");
  h.lower_face = ellipsoid("lower_face");
  return h;
}

float HeadShape::front_z(float x, float y) const {
  auto front = [&](const Ellipsoid& e) {
    const float dx = (x - e.center.x()) / e.radii.x(), dy = (y - e.center.y()) / e.radii.y();
    return e.center.z() + e.radii.z() * std::sqrt(std::max(0.0f, 1.0f - dx * dx - dy * dy));
  };
  return std::max(front(cranium), front(lower_face));
}

}  // namespace coverbal::avatar::detail
