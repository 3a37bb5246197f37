// The body of the avatar (data/avatar/body.json): a lofted torso, tapered capsules along the bones, a few
// ellipsoids over the joints, and the head; the face parts are built in face.cpp.
#include "avatar/avatar.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "avatar/head.h"
#include "avatar/mesh_builder.h"
#include "common/embedded_data.h"
#include "common/error.h"

namespace coverbal::avatar {

namespace detail {
void build_face(const body::Skeleton& skeleton, const HeadShape& head, int head_joint,
                const nlohmann::json& face, std::string_view source, Avatar* avatar);
}  // namespace detail

namespace {

using body::Vec3;
using detail::MeshBuilder;
using detail::Ring;
using detail::Skin;
using detail::vec3;
using json = nlohmann::json;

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

std::vector<Side> sides_of(const json& entry) {
  if (entry.dump().find("{s}") != std::string::npos || entry.value("mirror", false)) {
    return {{"l", 1.0f}, {"r", -1.0f}};
  }
  return {{"", 1.0f}};
}

class BodyBuilder {
 public:
  BodyBuilder(const body::Skeleton& skeleton, const json& doc, std::string_view source, SkinnedMesh* mesh)
      : s_(skeleton), doc_(doc), source_(source), out_(mesh) {}

  void build() {
    torso();
    for (std::size_t i = 0; i < list("capsules").size(); ++i) capsule(list("capsules")[i], i);
    for (std::size_t i = 0; i < list("ellipsoids").size(); ++i) ellipsoid(list("ellipsoids")[i], i);
    head();
  }

  detail::HeadShape head_shape;
  int head_joint = -1;

 private:
  [[noreturn]] void fail(const std::string& what) const { throw Error(std::string(source_) + ": " + what); }

  const json& list(const char* key) const {
    if (!doc_.contains(key) || !doc_[key].is_array()) fail(std::string(key) + " must be a list");
    return doc_[key];
  }

  int joint(const std::string& name, const std::string& where) const {
    const int j = s_.find(name);
    if (j < 0) fail(where + ": the skeleton has no joint '" + name + "'");
    return j;
  }

  Vec3 color(const json& entry, const std::string& where) const {
    const std::string name = entry.value("color", "");
    if (!doc_.contains("colors") || !doc_["colors"].contains(name))
      fail(where + ": unknown color '" + name + "'");
    return detail::linear_from_srgb(vec3(doc_["colors"][name], source_, "colors." + name));
  }

  Vec3 offset(const json& entry, const char* key, const std::string& where) const {
    return entry.contains(key) ? vec3(entry[key], source_, where + "." + key) : Vec3::Zero();
  }

  std::array<float, 2> pair(const json& entry, const char* key, std::array<float, 2> fallback,
                            const std::string& where) const {
    if (!entry.contains(key)) return fallback;
    const json& p = entry[key];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      fail(where + "." + key + " must be [first, second]");
    }
    return {p[0].get<float>(), p[1].get<float>()};
  }

  Skin weights(const json& entry, const Side& side, int fallback, const std::string& where) const {
    if (!entry.contains("weights")) return Skin::of(fallback);
    Skin skin;
    for (const auto& [name, w] : entry["weights"].items()) {
      if (!w.is_number() || w.get<float>() < 0.0f)
        fail(where + ".weights: '" + name + "' needs a weight >= 0");
      skin.add(joint(side.name(name), where), w.get<float>());
    }
    return skin;
  }

  void torso() {
    if (!doc_.contains("torso")) fail("torso is missing");
    const json& t = doc_["torso"];
    const std::string where = "torso";
    if (!t.contains("rings") || !t["rings"].is_array() || t["rings"].size() < 2)
      fail("torso needs two rings or more");
    std::vector<Ring> rings;
    std::vector<Vec3> colors;
    for (std::size_t i = 0; i < t["rings"].size(); ++i) {
      const json& r = t["rings"][i];
      const std::string w = where + ".rings[" + std::to_string(i) + "]";
      const int j = joint(r.value("joint", ""), w);
      const auto radii = pair(r, "radii", {0, 0}, w);
      if (radii[0] <= 0.0f || radii[1] <= 0.0f) fail(w + ".radii must be positive");
      // u x v = +y: the rings run upwards.
      rings.push_back({s_.rest_positions()[j] + offset(r, "offset", w), Vec3::UnitX(), -Vec3::UnitZ(),
                       radii[0], radii[1], weights(r, Side{}, j, w)});
      colors.push_back(color(r.contains("color") ? r : t, w));
    }
    Ring bottom = rings.front(), top = rings.back();
    bottom.center.y() -= 0.5f * bottom.rv;
    top.center.y() += 0.3f * top.rv;
    bottom.ru = bottom.rv = top.ru = top.rv = 0.0f;
    rings.insert(rings.begin(), bottom);
    rings.push_back(top);
    b_.begin_part("torso");
    const int segments = t.value("segments", 24);
    std::uint32_t v = b_.loft(rings, segments, colors.front(), t.value("exponent", 2.0f));
    // Each ring in its own colour (trousers below the waist); the closing poles take their ring's.
    auto& m = *out_;
    m.colors[v++] = colors.front();
    for (const Vec3& c : colors) {
      for (int k = 0; k < segments; ++k) m.colors[v++] = c;
    }
    m.colors[v] = colors.back();
  }

  void capsule(const json& c, std::size_t index) {
    for (const Side& side : sides_of(c)) {
      const std::string where = "capsules[" + std::to_string(index) + "]";
      const int from = joint(side.name(c.value("from", "")), where);
      const std::string to_name = side.name(c.value("to", ""));
      const bool to_end = to_name == "end";
      int to = -1;
      Vec3 b;
      if (to_end) {
        const auto end = s_.end_site(from);
        if (!end) fail(where + ": joint '" + s_.name(from) + "' has no end site");
        b = s_.rest_positions()[from] + *end;
      } else {
        to = joint(to_name, where);
        b = s_.rest_positions()[to];
      }
      const Vec3 a = s_.rest_positions()[from] + side.vec(offset(c, "from_offset", where));
      b += side.vec(offset(c, "to_offset", where));
      const auto radius = pair(c, "radius", {0, 0}, where);
      if (radius[0] <= 0.0f || radius[1] <= 0.0f) fail(where + ".radius must be positive");
      const auto flatten = pair(c, "flatten", {1, 1}, where);
      const auto blend = pair(c, "blend", {0.5f, 0.5f}, where);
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
      const Vec3 width_axis = side.vec(offset(c, "width_axis", where));
      b_.begin_part(s_.name(from) + ">" + (to_end ? std::string("end") : s_.name(to)));
      b_.capsule(a, b, radius[0], radius[1], flatten, width_axis, color(c, where), skin_at);
    }
  }

  void ellipsoid(const json& e, std::size_t index) {
    for (const Side& side : sides_of(e)) {
      const std::string where = "ellipsoids[" + std::to_string(index) + "]";
      const int j = joint(side.name(e.value("joint", "")), where);
      const Vec3 radii = offset(e, "radii", where);
      if (radii.minCoeff() <= 0.0f) fail(where + ".radii must be positive");
      b_.begin_part("ellipsoid:" + s_.name(j) + (side.prefix.empty() ? "" : ":" + side.prefix));
      b_.ellipsoid(s_.rest_positions()[j] + side.vec(offset(e, "offset", where)), radii, color(e, where),
                   weights(e, side, j, where), detail::segments_for_radius(radii.maxCoeff()), 8);
    }
  }

  void head() {
    if (!doc_.contains("head")) fail("head is missing");
    const json& h = doc_["head"];
    head_joint = joint(h.value("joint", ""), "head");
    const int jaw = joint(h.value("jaw", ""), "head");
    head_shape = detail::HeadShape::from_json(h, source_);
    const Vec3 origin = s_.rest_positions()[head_joint];
    const auto segments = pair(h, "segments", {32, 24}, "head");
    const int around = static_cast<int>(segments[0]), rings = static_cast<int>(segments[1]);
    const Vec3 skin_color = color(json{{"color", "skin"}}, "head");
    const Vec3 hair_color = color(json{{"color", "hair"}}, "head");
    auto& m = *out_;

    b_.begin_part("cranium");
    const auto& cr = head_shape.cranium;
    const std::uint32_t c0 = static_cast<std::uint32_t>(m.positions.size());
    b_.ellipsoid(origin + cr.center, cr.radii, skin_color, Skin::of(head_joint), around, rings);
    // Hair above a line that runs from the forehead down to the back of the head.
    const auto hairline = pair(h, "hairline", {0.15f, 0.5f}, "head");
    for (std::size_t i = c0; i < m.positions.size(); ++i) {
      const Vec3 n = (m.positions[i] - origin - cr.center).cwiseQuotient(cr.radii);
      const float t = smoothstep((n.y() - (hairline[0] + hairline[1] * n.z())) / 0.2f + 0.5f);
      m.colors[i] = skin_color * (1.0f - t) + hair_color * t;
    }

    b_.begin_part("lower_face");
    const auto& lf = head_shape.lower_face;
    const std::uint32_t f0 = static_cast<std::uint32_t>(m.positions.size());
    b_.ellipsoid(origin + lf.center, lf.radii, skin_color, Skin::of(head_joint), around, rings);
    // The chin and the skin below the mouth follow the jaw.
    const auto line = pair(h, "jaw_line", {-0.005f, -0.013f}, "head");
    const auto front = pair(h, "jaw_front", {0.0f, 0.03f}, "head");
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

    if (h.contains("nose")) {
      const json& n = h["nose"];
      const auto r = pair(n, "radius", {0.008f, 0.011f}, "head.nose");
      b_.begin_part("nose");
      b_.capsule(origin + offset(n, "from", "head.nose"), origin + offset(n, "to", "head.nose"), r[0], r[1],
                 {1, 1}, Vec3::UnitX(), skin_color, [&](float) { return Skin::of(head_joint); });
    }
  }

 public:
  void finish() { b_.finish(); }

 private:
  const body::Skeleton& s_;
  const json& doc_;
  std::string_view source_;
  SkinnedMesh* out_;
  MeshBuilder b_{out_};
};

json parse(std::string_view text, std::string_view source) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw Error(std::string(source) + ": " + e.what());
  }
}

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
  const json body_doc = parse(body_json, "avatar/body.json");
  const json face_doc = parse(face_json, "avatar/face.json");
  Avatar avatar;
  BodyBuilder body(skeleton, body_doc, "avatar/body.json", &avatar.body);
  body.build();
  body.finish();
  detail::build_face(skeleton, body.head_shape, body.head_joint, face_doc, "avatar/face.json", &avatar);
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
