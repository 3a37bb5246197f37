// The body of the avatar (data/avatar/body.json): a lofted torso, tapered capsules along the bones, a few
// ellipsoids over the joints, and the head; the face parts are built in face.cpp.
#include "avatar/avatar.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "avatar/head.h"
#include "avatar/mesh_builder.h"
#include "body/torso_hull.h"
#include "common/embedded_data.h"
#include "common/error.h"

namespace coverbal::avatar {

namespace detail {
void build_face(const body::Skeleton& skeleton, const HeadShape& head, int head_joint,
                const data::JsonObject& face, Avatar* avatar);
}  // namespace detail

namespace {

using body::Vec3;
using data::JsonArray;
using data::JsonObject;
using data::JsonValue;
using detail::kMaxLength;
using detail::MeshBuilder;
using detail::Ring;
using detail::Skin;
using detail::vec3;

float smoothstep(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// An entry of body.json, once per side it stands for: names with {s} made l_/r_, x of vectors mirrored.
struct Side {
  std::string prefix;  // "l", "r" or "" for an entry of the midline
  float mirror = 1.0f;

  std::string name(std::string n) const {
    const auto at = n.find("{s}");
    if (at != std::string::npos) n.replace(at, 3, prefix);
    return n;
  }
  Vec3 vec(Vec3 v) const {
    v.x() *= mirror;
    return v;
  }
};

// Entries that name {s} in a joint name, or say "mirror": true, stand for both sides.
std::vector<Side> sides_of(const JsonObject& entry, const std::vector<std::string>& names) {
  bool mirror = entry.boolean_or("mirror", false);
  for (const std::string& n : names) mirror = mirror || n.find("{s}") != std::string::npos;
  if (mirror) return {{"l", 1.0f}, {"r", -1.0f}};
  return {{"", 1.0f}};
}

class BodyBuilder {
 public:
  BodyBuilder(const body::Skeleton& skeleton, const JsonObject& doc, SkinnedMesh* mesh)
      : s_(skeleton), doc_(doc), out_(mesh) {}

  void build() {
    doc_.comment("description");
    for (const auto& [name, value] : doc_.object("colors").entries())
      colors_.emplace(name, detail::color(value));
    torso();
    const JsonArray capsules = doc_.array("capsules");
    for (std::size_t i = 0; i < capsules.size(); ++i) capsule(capsules[i].object());
    const JsonArray ellipsoids = doc_.array("ellipsoids");
    for (std::size_t i = 0; i < ellipsoids.size(); ++i) ellipsoid(ellipsoids[i].object());
    head();
    doc_.finish();
  }

  detail::HeadShape head_shape;
  int head_joint = -1;

 private:
  int joint(const JsonValue& name_value, const std::string& name) const {
    const int j = s_.find(name);
    if (j < 0) name_value.fail("the skeleton has no joint '" + name + "'");
    return j;
  }

  Vec3 color(const JsonValue& name_value) const {
    const std::string name = name_value.string();
    const auto it = colors_.find(name);
    if (it == colors_.end()) name_value.fail("unknown color '" + name + "' (not in colors)");
    return it->second;
  }

  Vec3 color_named(const char* name) const {
    const auto it = colors_.find(name);
    if (it == colors_.end()) doc_.at("colors").fail(std::string("has no color '") + name + "'");
    return it->second;
  }

  static Vec3 offset(const JsonObject& entry, const char* key) {
    const auto v = entry.find(key);
    return v ? vec3(*v) : Vec3::Zero();
  }

  static std::array<float, 2> pair(const JsonObject& entry, const char* key, std::array<float, 2> fallback,
                                   double lo = -kMaxLength, double hi = kMaxLength) {
    const auto v = entry.find(key);
    if (!v) return fallback;
    const auto x = v->numbers<2>(lo, hi);
    return {static_cast<float>(x[0]), static_cast<float>(x[1])};
  }

  static std::array<float, 2> positive_pair(const JsonObject& entry, const char* key) {
    const auto x = pair(entry, key, {0, 0});
    if (x[0] <= 0.0f || x[1] <= 0.0f) entry.at(key).fail("must be positive");
    return x;
  }

  Skin weights(const JsonObject& entry, const Side& side, int fallback) const {
    const auto w = entry.find("weights");
    if (!w) return Skin::of(fallback);
    Skin skin;
    for (const auto& [name, value] : w->object().entries()) {
      skin.add(joint(value, side.name(name)), static_cast<float>(value.number(0.0, 1e3)));
    }
    return skin;
  }

  void torso() {
    const JsonObject t = doc_.object("torso");
    const JsonArray ring_list = t.array("rings");
    const auto torso_color = t.find("color");  // of the rings that name none
    const int segments = t.integer_or("segments", 3, 256, 24);
    const float exponent = body::read_torso_exponent(t);
    t.finish();
    if (ring_list.size() < 2) ring_list.fail("needs two rings or more");
    std::vector<Ring> rings;
    std::vector<Vec3> colors;
    for (const JsonValue ring_value : ring_list) {
      const JsonObject r = ring_value.object();
      const body::TorsoRingShape shape = body::read_torso_ring(r, s_);
      // u x v = +y: the rings run upwards.
      rings.push_back({s_.rest_positions()[shape.joint] + shape.offset, Vec3::UnitX(), -Vec3::UnitZ(),
                       shape.radii[0], shape.radii[1], weights(r, Side{}, shape.joint)});
      const auto ring_color = r.find("color");
      if (!ring_color && !torso_color) r.fail("names no color, and the torso none either");
      colors.push_back(color(ring_color ? *ring_color : *torso_color));
      r.finish();
    }
    // A ring the way from a to b (everything interpolated).
    const auto between = [](const Ring& a, const Ring& b, float t) {
      return Ring{
          a.center + t * (b.center - a.center), a.u, a.v, a.ru + t * (b.ru - a.ru), a.rv + t * (b.rv - a.rv),
          Skin::mix(a.skin, b.skin, t)};
    };
    // Where the colour changes (the shirt's hem on the trousers), a seam halfway between the two rings: two
    // coincident rings, one in each colour, so that the edge is a level line rather than a blend along the
    // triangles' diagonals.
    for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
      if (colors[i] == colors[i + 1]) continue;
      const Ring seam = between(rings[i], rings[i + 1], 0.5f);
      const Vec3 below = colors[i], above = colors[i + 1];
      const auto at = static_cast<std::ptrdiff_t>(i) + 1;
      rings.insert(rings.begin() + at, {seam, seam});
      colors.insert(colors.begin() + at, {below, above});
      i += 2;  // past the seam, to the upper ring
    }
    // Rings about every 2 cm up the torso (each span divided evenly), so that the surface is as fine up as
    // round and its crossings with the limbs' capsules are smooth lines.
    constexpr float kRingSpacing = 0.02f;
    std::vector<Ring> fine;
    std::vector<Vec3> fine_colors;
    for (std::size_t i = 0; i < rings.size(); ++i) {
      fine.push_back(rings[i]);
      fine_colors.push_back(colors[i]);
      if (i + 1 == rings.size()) break;
      const int spans =
          static_cast<int>(std::ceil((rings[i + 1].center - rings[i].center).norm() / kRingSpacing));
      for (int k = 1; k < spans; ++k) {
        fine.push_back(between(rings[i], rings[i + 1], static_cast<float>(k) / static_cast<float>(spans)));
        fine_colors.push_back(colors[i]);
      }
    }
    rings = std::move(fine);
    colors = std::move(fine_colors);
    Ring bottom = rings.front(), top = rings.back();
    bottom.center.y() -= 0.5f * bottom.rv;
    top.center.y() += 0.3f * top.rv;
    bottom.ru = bottom.rv = top.ru = top.rv = 0.0f;
    rings.insert(rings.begin(), bottom);
    rings.push_back(top);
    b_.begin_part("torso");
    std::uint32_t v = b_.loft(rings, segments, colors.front(), exponent);
    // Each ring in its own colour (trousers below the waist); the closing poles take their ring's.
    auto& m = *out_;
    m.colors[v++] = colors.front();
    for (const Vec3& c : colors) {
      for (int k = 0; k < segments; ++k) m.colors[v++] = c;
    }
    m.colors[v] = colors.back();
  }

  void capsule(const JsonObject& c) {
    const JsonValue from_value = c.at("from"), to_value = c.at("to");
    const std::string from_template = from_value.string(), to_template = to_value.string();
    const Vec3 from_offset = offset(c, "from_offset"), to_offset = offset(c, "to_offset");
    const auto radius = positive_pair(c, "radius");
    const auto flatten = pair(c, "flatten", {1, 1}, 0.0, 10.0);
    if (!(flatten[0] > 0.0f && flatten[1] > 0.0f)) c.at("flatten").fail("must be positive");
    const auto blend = pair(c, "blend", {0.5f, 0.5f}, 0.0, 1.0);
    const Vec3 width_axis_left = offset(c, "width_axis");
    const Vec3 color_value = color(c.at("color"));
    const auto sides = sides_of(c, {from_template, to_template});
    c.finish();
    for (const Side& side : sides) {
      const int from = joint(from_value, side.name(from_template));
      const std::string to_name = side.name(to_template);
      const bool to_end = to_name == "end";
      int to = -1;
      Vec3 b;
      if (to_end) {
        const auto end = s_.end_site(from);
        if (!end) to_value.fail("joint '" + s_.name(from) + "' has no end site");
        b = s_.rest_positions()[from] + *end;
      } else {
        to = joint(to_value, to_name);
        b = s_.rest_positions()[to];
      }
      const Vec3 a = s_.rest_positions()[from] + side.vec(from_offset);
      b += side.vec(to_offset);
      const int parent = s_.parent(from);
      // The bone's joint, blended towards its parent near the start and its child near the end, so the
      // surfaces of neighbouring bones move together at the joint between them.
      auto skin_at = [&](float sv) {
        const float wp = parent >= 0 ? blend[0] * std::max(0.0f, 1.0f - sv / 0.3f) : 0.0f;
        const float wc = to >= 0 ? blend[1] * std::max(0.0f, (sv - 0.7f) / 0.3f) : 0.0f;
        Skin skin;
        skin.add(from, 1.0f - wp - wc).add(parent, wp).add(to, wc);
        return skin;
      };
      const Vec3 width_axis = side.vec(width_axis_left);
      b_.begin_part(s_.name(from) + ">" + (to_end ? std::string("end") : s_.name(to)));
      b_.capsule(a, b, radius[0], radius[1], flatten, width_axis, color_value, skin_at);
    }
  }

  void ellipsoid(const JsonObject& e) {
    const JsonValue joint_value = e.at("joint");
    const std::string joint_template = joint_value.string();
    const JsonValue radii_value = e.at("radii");
    const Vec3 radii = vec3(radii_value);
    if (radii.minCoeff() <= 0.0f) radii_value.fail("must be positive");
    const Vec3 offset_left = offset(e, "offset");
    const Vec3 color_value = color(e.at("color"));
    std::vector<std::string> names{joint_template};
    if (const auto w = e.find("weights")) {
      for (const auto& [name, value] : w->object().entries()) names.push_back(name);
    }
    const std::vector<Side> sides = sides_of(e, names);
    std::vector<Skin> skins;
    skins.reserve(sides.size());
    for (const Side& side : sides)
      skins.push_back(weights(e, side, joint(joint_value, side.name(joint_template))));
    e.finish();
    for (std::size_t k = 0; k < sides.size(); ++k) {
      const Side& side = sides[k];
      const int j = joint(joint_value, side.name(joint_template));
      b_.begin_part("ellipsoid:" + s_.name(j) + (side.prefix.empty() ? "" : ":" + side.prefix));
      b_.ellipsoid(s_.rest_positions()[j] + side.vec(offset_left), radii, color_value, skins[k],
                   detail::segments_for_radius(radii.maxCoeff()), 8);
    }
  }

  void head() {
    const JsonObject h = doc_.object("head");
    head_joint = joint(h.at("joint"), h.string("joint"));
    const int jaw = joint(h.at("jaw"), h.string("jaw"));
    head_shape = detail::HeadShape::from_json(h);
    const Vec3 origin = s_.rest_positions()[head_joint];
    const auto segments = pair(h, "segments", {32, 24}, 3.0, 256.0);
    const int around = static_cast<int>(segments[0]), rings = static_cast<int>(segments[1]);
    // Hair above a line that runs from the forehead down to the back of the head.
    const auto hairline = pair(h, "hairline", {0.15f, 0.5f});
    // The chin and the skin below the mouth follow the jaw.
    const auto line = pair(h, "jaw_line", {-0.005f, -0.013f});
    const auto front = pair(h, "jaw_front", {0.0f, 0.03f});
    // The blend divides by both spans.
    if (!(line[0] > line[1])) h.at("jaw_line").fail("the first height must lie above the second");
    if (!(front[1] > front[0])) h.at("jaw_front").fail("the second depth must lie in front of the first");
    const auto nose_value = h.find("nose");
    h.finish();
    const Vec3 skin_color = color_named("skin");
    const Vec3 hair_color = color_named("hair");
    auto& m = *out_;

    b_.begin_part("cranium");
    const auto& cr = head_shape.cranium;
    const std::uint32_t c0 = static_cast<std::uint32_t>(m.positions.size());
    b_.ellipsoid(origin + cr.center, cr.radii, skin_color, Skin::of(head_joint), around, rings);
    for (std::size_t i = c0; i < m.positions.size(); ++i) {
      const Vec3 n = (m.positions[i] - origin - cr.center).cwiseQuotient(cr.radii);
      const float t = smoothstep((n.y() - (hairline[0] + hairline[1] * n.z())) / 0.2f + 0.5f);
      m.colors[i] = skin_color * (1.0f - t) + hair_color * t;
    }

    b_.begin_part("lower_face");
    const auto& lf = head_shape.lower_face;
    const std::uint32_t f0 = static_cast<std::uint32_t>(m.positions.size());
    b_.ellipsoid(origin + lf.center, lf.radii, skin_color, Skin::of(head_joint), around, rings);
    for (std::size_t i = f0; i < m.positions.size(); ++i) {
      const Vec3 p = m.positions[i] - origin;
      const float w = smoothstep((line[0] - p.y()) / (line[0] - line[1])) *
                      smoothstep((p.z() - front[0]) / (front[1] - front[0]));
      Skin skin;
      skin.add(head_joint, 1.0f - w).add(jaw, w);
      for (int k = 0; k < 4; ++k) {
        m.joints[i][k] = static_cast<std::uint8_t>(std::max(0, skin.joint[k]));
        m.weights[i][k] = skin.joint[k] < 0 ? 0.0f : skin.weight[k];
      }
    }

    if (nose_value) {
      const JsonObject n = nose_value->object();
      const auto r = pair(n, "radius", {0.008f, 0.011f});
      const Vec3 nose_from = offset(n, "from"), nose_to = offset(n, "to");
      n.finish();
      b_.begin_part("nose");
      b_.capsule(origin + nose_from, origin + nose_to, r[0], r[1], {1, 1}, Vec3::UnitX(), skin_color,
                 [&](float) { return Skin::of(head_joint); });
    }
  }

 public:
  void finish() { b_.finish(); }

 private:
  const body::Skeleton& s_;
  JsonObject doc_;
  std::map<std::string, Vec3> colors_;
  SkinnedMesh* out_;
  MeshBuilder b_{out_};
};

}  // namespace

const MeshPart* SkinnedMesh::part(std::string_view name) const {
  for (const auto& p : parts) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

int Avatar::target_index(std::string_view name) const {
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (targets[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Avatar build_avatar(const body::Skeleton& skeleton, std::string_view body_json, std::string_view face_json) {
  if (skeleton.size() == 0 || skeleton.size() > 256)
    throw Error("avatar: the skeleton needs 1 to 256 joints");
  Avatar avatar;
  detail::HeadShape head;
  int head_joint = -1;
  data::read_json(body_json, "avatar/body.json", [&](const JsonObject& doc) {
    BodyBuilder body(skeleton, doc, &avatar.body);
    body.build();
    body.finish();
    head = body.head_shape;
    head_joint = body.head_joint;
  });
  data::read_json(face_json, "avatar/face.json", [&](const JsonObject& doc) {
    detail::build_face(skeleton, head, head_joint, doc, &avatar);
  });
  return avatar;
}

Avatar build_avatar(const body::Skeleton& skeleton) {
  return build_avatar(skeleton, data::file("avatar/body.json"), data::file("avatar/face.json"));
}

body::Vec3 skin_position(const SkinnedMesh& mesh, int vertex, std::span<const body::Transform> model,
                         std::span<const body::Vec3> rest_positions, const body::Vec3& offset) {
  const Vec3 p = mesh.positions[vertex] + offset;
  Vec3 out = Vec3::Zero();
  for (int k = 0; k < 4; ++k) {
    const float w = mesh.weights[vertex][k];
    if (w == 0.0f) continue;
    const int j = mesh.joints[vertex][k];
    // The inverse bind matrix of joint j is a translation by -rest_position (rest rotations are identity).
    out += w * (model[j].rotation * (p - rest_positions[j]) + model[j].translation);
  }
  return out;
}

}  // namespace coverbal::avatar
