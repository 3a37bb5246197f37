// Internal to src/avatar: the head's shape, shared by the body mesh (skull, jaw, nose) and the face parts
// that sit on its surface (lips, brows). Coordinates relative to the head joint in the rest pose.
#pragma once

#include <nlohmann/json.hpp>
#include <string_view>

#include "body/math.h"

namespace coverbal::avatar::detail {

struct Ellipsoid {
  body::Vec3 center = body::Vec3::Zero();
  body::Vec3 radii = body::Vec3::Ones();
};

// The head: the union of the cranium and the lower face (two ellipsoids), seen from the front.
struct HeadShape {
  Ellipsoid cranium, lower_face;

  static HeadShape from_json(const nlohmann::json& head, std::string_view source);
  // z of the front surface at (x, y): the larger of the two ellipsoids' fronts (a point outside both gets
  // the nearest rim).
  float front_z(float x, float y) const;
};

// Reads [x, y, z] from j; throws coverbal::Error naming `what` in `source` when it is not three numbers.
body::Vec3 vec3(const nlohmann::json& j, std::string_view source, std::string_view what);

}  // namespace coverbal::avatar::detail
