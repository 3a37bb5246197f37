// Internal to src/avatar: the head's shape, shared by the body mesh (skull, jaw, nose) and the face parts
// that sit on its surface (lips, brows). Coordinates relative to the head joint in the rest pose.
#pragma once

#include "body/math.h"
#include "common/json_reader.h"

namespace coverbal::avatar::detail {

struct Ellipsoid {
  body::Vec3 center = body::Vec3::Zero();
  body::Vec3 radii = body::Vec3::Ones();
};

// The head: the union of the cranium and the lower face (two ellipsoids), seen from the front.
struct HeadShape {
  Ellipsoid cranium, lower_face;

  // The cranium and lower_face members of body.json's head; asks for no other key.
  static HeadShape from_json(const data::JsonObject& head);
  // z of the front surface at (x, y): the larger of the two ellipsoids' fronts (a point outside both gets
  // the nearest rim).
  float front_z(float x, float y) const;
};

// Lengths of the avatar's shapes in metres, and its colours' sRGB components.
inline constexpr double kMaxLength = 10.0;

// [x, y, z], each in [lo, hi].
body::Vec3 vec3(const data::JsonValue& v, double lo = -kMaxLength, double hi = kMaxLength);
// An sRGB colour [r, g, b] in [0, 1], made linear.
body::Vec3 color(const data::JsonValue& v);

}  // namespace coverbal::avatar::detail
