#include "avatar/head.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "avatar/mesh_builder.h"
#include "common/error.h"

namespace coverbal::avatar::detail {

using body::Vec3;

Vec3 vec3(const data::JsonValue& v, double lo, double hi) {
  const auto x = v.numbers<3>(lo, hi);
  return {static_cast<float>(x[0]), static_cast<float>(x[1]), static_cast<float>(x[2])};
}

Vec3 color(const data::JsonValue& v) { return linear_from_srgb(vec3(v, 0.0, 1.0)); }

HeadShape HeadShape::from_json(const data::JsonObject& head) {
  auto ellipsoid = [&](const char* key) {
    const data::JsonObject o = head.object(key);
    const data::JsonValue radii = o.at("radii");
    Ellipsoid e{vec3(o.at("center")), vec3(radii)};
    o.finish();
    if (e.radii.minCoeff() <= 0.0f) radii.fail("must be positive");
    return e;
  };
  HeadShape h;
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
