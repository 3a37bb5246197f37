// The moving parts of the avatar's face (data/avatar/face.json): lips and the mouth opening, brows, eyelids
// and eyeballs, placed on the head surface of body.json. Every morph target is the face built with that
// target's shape parameters minus the neutral face, so the targets share one topology by construction.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "avatar/avatar.h"
#include "avatar/head.h"
#include "avatar/mesh_builder.h"
#include "common/error.h"

namespace coverbal::avatar::detail {

namespace {

using body::kDegToRad;
using body::Vec3;
using data::JsonObject;
using data::JsonValue;

struct MouthShape {
  float open = 0, width = 0, protrude = 0, upper_raise = 0, lower_drop = 0, corner_up = 0, press = 0;
};
struct BrowShape {
  float raise = 0, inner_raise = 0, inner_in = 0;
};
struct FaceShape {
  MouthShape mouth;
  BrowShape brows;
  float lid_close = 0;
};

// The named numbers of one group of a target (metres, or fractions for press and close); a parameter left
// out stays 0.
void read_group(const JsonObject& target, const char* group,
                std::initializer_list<std::pair<const char*, float*>> fields) {
  const auto g = target.find(group);
  if (!g) return;
  const JsonObject o = g->object();
  for (const auto& [name, out] : fields) *out = static_cast<float>(o.number_or(name, -1.0, 1.0, 0.0));
  o.finish();
}

FaceShape read_shape(const JsonObject& t) {
  FaceShape s;
  auto& m = s.mouth;
  read_group(t, "mouth",
             {{"open", &m.open},
              {"width", &m.width},
              {"protrude", &m.protrude},
              {"upper_raise", &m.upper_raise},
              {"lower_drop", &m.lower_drop},
              {"corner_up", &m.corner_up},
              {"press", &m.press}});
  read_group(
      t, "brows",
      {{"raise", &s.brows.raise}, {"inner_raise", &s.brows.inner_raise}, {"inner_in", &s.brows.inner_in}});
  read_group(t, "lids", {{"close", &s.lid_close}});
  return s;
}

// A length of the face, in metres.
float length(const JsonObject& o, const char* key) {
  return static_cast<float>(o.number(key, -kMaxLength, kMaxLength));
}

// An angle on the eye, in degrees from its up axis.
float polar(const JsonObject& o, const char* key) { return static_cast<float>(o.number(key, 0.0, 180.0)); }

template <std::size_t N>
std::array<float, N> floats(const JsonObject& o, const char* key, double lo, double hi) {
  const auto x = o.numbers<N>(key, lo, hi);
  std::array<float, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = static_cast<float>(x[i]);
  return out;
}

class FaceGeometry {
 public:
  FaceGeometry(const body::Skeleton& skeleton, const HeadShape& head, int head_joint, const JsonObject& face)
      : head_(head), head_joint_(head_joint) {
    origin_ = skeleton.rest_positions()[head_joint];
    jaw_ = skeleton.find("temporomandibular");
    if (jaw_ < 0) jaw_ = head_joint;
    const JsonObject colors = face.object("colors");
    auto color = [&](const char* name) { return detail::color(colors.at(name)); };
    lips_ = color("lips"), mouth_ = color("mouth"), brow_ = color("brow"), lid_ = color("lid");
    eye_white_ = color("eye_white"), iris_ = color("iris"), pupil_ = color("pupil");
    colors.finish();

    const JsonObject m = face.object("mouth");
    const auto center = floats<2>(m, "center", -kMaxLength, kMaxLength);
    mouth_center_ = {center[0], center[1]};
    half_width_ = length(m, "half_width");
    lip_height_ = floats<2>(m, "lip_height", -kMaxLength, kMaxLength);
    lip_lift_ = floats<3>(m, "lift", -kMaxLength, kMaxLength);
    mouth_segments_ = m.integer_or("segments", 8, 64, 28);
    m.finish();
    if (!(half_width_ > 0.0f)) m.at("half_width").fail("must be positive");
    if (!(lip_height_[0] > 0.0f && lip_height_[1] > 0.0f)) m.at("lip_height").fail("must be positive");

    const JsonObject b = face.object("brows");
    brow_inner_ = floats<2>(b, "inner", -kMaxLength, kMaxLength);
    brow_outer_ = floats<2>(b, "outer", -kMaxLength, kMaxLength);
    brow_arch_ = length(b, "arch");
    brow_thickness_ = floats<2>(b, "thickness", -kMaxLength, kMaxLength);
    brow_lift_ = length(b, "lift");
    brow_points_ = b.integer_or("points", 3, 32, 6);
    b.finish();
    if (!(brow_thickness_[0] > 0.0f && brow_thickness_[1] > 0.0f)) b.at("thickness").fail("must be positive");

    const JsonObject e = face.object("eyes");
    for (const JsonValue name_value : e.array("joints")) {
      const std::string name = name_value.string();
      const int j = skeleton.find(name);
      if (j < 0) name_value.fail("the skeleton has no joint '" + name + "'");
      eye_joints_.push_back(j);
      eye_centers_.push_back(skeleton.rest_positions()[j]);
    }
    eye_radius_ = length(e, "radius");
    iris_deg_ = polar(e, "iris");
    pupil_deg_ = polar(e, "pupil");
    lid_radius_ = length(e, "lid_radius");
    upper_lid_ = floats<3>(e, "upper_lid", 0.0, 180.0);
    lower_lid_ = floats<3>(e, "lower_lid", 0.0, 180.0);
    lid_width_ = polar(e, "lid_width");
    e.finish();
    if (eye_radius_ <= 0.0f) e.at("radius").fail("must be positive");
    if (lid_radius_ <= eye_radius_) e.at("lid_radius").fail("must exceed radius");
    if (!(lid_width_ > 0.0f)) e.at("lid_width").fail("must be positive");
  }

  // The whole face with the given shape; the same sequence of vertices and triangles for every shape.
  SkinnedMesh build(const FaceShape& shape) const {
    SkinnedMesh mesh;
    MeshBuilder b(&mesh);
    lips(shape.mouth, b);
    for (std::size_t i = 0; i < eye_joints_.size(); ++i) {
      const float side = eye_centers_[i].x() >= origin_.x() ? 1.0f : -1.0f;
      const std::string tag = side > 0 ? ":l" : ":r";
      brow(shape.brows, side, tag, b);
      eye(i, tag, b);
      lids(i, shape.lid_close, tag, b);
    }
    b.finish();
    return mesh;
  }

 private:
  Vec3 on_surface(float x, float y, float lift) const {
    return origin_ + Vec3(x, y, head_.front_z(x, y) + lift);
  }

  // The lips as three rows around the mouth (inner edge, ridge, outer edge) and the dark opening inside
  // the inner edge, which has no area while the lips are closed.
  void lips(const MouthShape& m, MeshBuilder& b) const {
    const int n = mouth_segments_;
    const float a = half_width_ + m.width;
    const float gap_up = 0.4f * m.open + m.upper_raise, gap_down = 0.6f * m.open + m.lower_drop;
    const float hu = lip_height_[0] * (1.0f - 0.55f * m.press),
                hl = lip_height_[1] * (1.0f - 0.55f * m.press);
    const std::array<float, 3> rise = {0.0f, 0.55f, 1.0f}, spread = {0.9f, 0.97f, 1.06f};
    std::vector<Vec3> inner;
    std::vector<Skin> inner_skin;
    b.begin_part("lips");
    std::uint32_t row0 = 0;
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k <= n; ++k) {
        const float theta = 2.0f * body::kPi * static_cast<float>(k % n) / n;
        const float c = std::cos(theta), s = std::sin(theta);
        const float corner = m.corner_up * c * c * c * c;
        const float y_mid = mouth_center_[1] + corner;
        float y_in = s >= 0.0f ? y_mid + gap_up * s : y_mid + gap_down * s;
        if (s < 0.0f) y_in = std::min(y_in, y_mid - gap_up * s);  // the lower lip stays below the upper
        const float sgn = s > 1e-4f ? 1.0f : (s < -1e-4f ? -1.0f : 0.0f);
        const float h = s >= 0.0f ? hu : hl;
        const float x = mouth_center_[0] + spread[r] * a * c;
        const float y = y_in + sgn * rise[r] * h * (0.35f + 0.65f * std::abs(s));
        const float forward =
            m.protrude * (r < 2 ? 1.0f : 0.5f) * (1.0f - 0.5f * c * c) - (r == 0 ? 0.0008f * m.press : 0.0f);
        const Vec3 p = on_surface(x, y, lip_lift_[r] + forward);
        // The lower lip rides on the jaw; the corners half.
        const float w = std::clamp(0.5f - 1.5f * s, 0.0f, 1.0f);
        Skin skin;
        skin.add(head_joint_, 1.0f - w).add(jaw_, w);
        const Vec3 color = r == 2 ? Vec3(0.5f * (lips_ + lid_)) : lips_;
        const std::uint32_t v = b.vertex(p, color, skin);
        if (r == 0 && k == 0) row0 = v;
        if (r == 0 && k < n) {
          inner.push_back(p);
          inner_skin.push_back(skin);
        }
      }
    }
    b.grid(row0, 3, n + 1, Vec3::UnitZ());

    b.begin_part("mouth");
    const float yc = 0.5f * (inner[n / 4].y() + inner[3 * n / 4].y()) - origin_.y();
    Skin mid;
    mid.add(head_joint_, 0.5f).add(jaw_, 0.5f);
    const std::uint32_t center = b.vertex(on_surface(mouth_center_[0], yc, 0.002f), mouth_, mid);
    // A middle ring on the surface too: a flat fan from the center would sink behind the curved skin.
    std::vector<std::uint32_t> middle, ring;
    for (int k = 0; k < n; ++k) {
      const Vec3 q =
          0.5f * (inner[k] + Vec3(mouth_center_[0], yc, 0) + Vec3(origin_.x(), origin_.y(), 0)) - origin_;
      middle.push_back(
          b.vertex(on_surface(q.x(), q.y(), 0.0018f), mouth_, Skin::mix(mid, inner_skin[k], 0.5f)));
    }
    for (int k = 0; k < n; ++k)
      ring.push_back(b.vertex(inner[k] - Vec3(0, 0, lip_lift_[0] - 0.0009f), mouth_, inner_skin[k]));
    for (int k = 0; k < n; ++k) {  // counter-clockwise seen from +z
      const int k1 = (k + 1) % n;
      b.triangle(center, middle[k], middle[k1]);
      b.triangle(middle[k], ring[k], ring[k1]);
      b.triangle(middle[k], ring[k1], middle[k1]);
    }
  }

  void brow(const BrowShape& s, float side, const std::string& tag, MeshBuilder& b) const {
    std::vector<Ring> rings;
    const int n = brow_points_;
    std::vector<Vec3> points;
    for (int i = 0; i < n; ++i) {
      const float t = static_cast<float>(i) / (n - 1);
      const float x =
          side * (brow_inner_[0] + (brow_outer_[0] - brow_inner_[0]) * t - s.inner_in * (1.0f - t));
      const float y = brow_inner_[1] + (brow_outer_[1] - brow_inner_[1]) * t +
                      brow_arch_ * std::sin(body::kPi * t) + s.raise +
                      s.inner_raise * (1.0f - t) * (1.0f - t);
      points.push_back(on_surface(x, y, brow_lift_));
    }
    const Skin skin = Skin::of(head_joint_);
    rings.push_back({points[0] + (points[0] - points[1]).normalized() * 0.001f, Vec3::UnitY(), Vec3::UnitZ(),
                     0, 0, skin});
    for (int i = 0; i < n; ++i) {
      const float t = static_cast<float>(i) / (n - 1);
      rings.push_back({points[i], Vec3::UnitY(), Vec3::UnitZ(), brow_thickness_[0] * (1.0f - 0.35f * t),
                       brow_thickness_[1], skin});
    }
    rings.push_back({points[n - 1] + (points[n - 1] - points[n - 2]).normalized() * 0.001f, Vec3::UnitY(),
                     Vec3::UnitZ(), 0, 0, skin});
    b.begin_part("brow" + tag);
    b.loft(rings, 8, brow_);
  }

  // An eyeball looking along +z: rings about the gaze, sharp edges at the iris and the pupil.
  void eye(std::size_t i, const std::string& tag, MeshBuilder& b) const {
    const float p = pupil_deg_, q = iris_deg_;
    const std::array<float, 17> polar = {180,      150,      125,      105,       90,       75,
                                         60,       45,       34,       q + 0.8f,  q - 0.8f, 0.5f * (p + q),
                                         p + 0.6f, p - 0.6f, 0.5f * p, 0.25f * p, 0};
    std::vector<Ring> rings;
    const Skin skin = Skin::of(eye_joints_[i]);
    b.begin_part("eye" + tag);
    for (float deg : polar) {
      const float a = deg * kDegToRad;
      const float r = deg <= 0.0f || deg >= 180.0f ? 0.0f : eye_radius_ * std::sin(a);
      rings.push_back({eye_centers_[i] + Vec3(0, 0, eye_radius_ * std::cos(a)), Vec3::UnitX(), Vec3::UnitY(),
                       r, r, skin});
    }
    const std::uint32_t start = b.loft(rings, 16, eye_white_);
    SkinnedMesh& mesh = b.mesh();
    for (std::size_t v = start; v < mesh.positions.size(); ++v) {
      const Vec3 d = (mesh.positions[v] - eye_centers_[i]).normalized();
      const float deg = std::acos(std::clamp(d.z(), -1.0f, 1.0f)) / kDegToRad;
      mesh.colors[v] = deg < p ? pupil_ : (deg < q ? iris_ : eye_white_);
    }
  }

  void lids(std::size_t i, float close, const std::string& tag, MeshBuilder& b) const {
    const Skin skin = Skin::of(head_joint_);
    const int rows = 6, cols = 13;
    auto patch = [&](const char* name, float from_deg, float edge_deg, const Vec3& edge_color) {
      b.begin_part(std::string(name) + tag);
      std::uint32_t first = 0;
      for (int r = 0; r < rows; ++r) {
        const float phi = (from_deg + (edge_deg - from_deg) * static_cast<float>(r) / (rows - 1)) * kDegToRad;
        for (int c = 0; c < cols; ++c) {
          const float lambda =
              (-lid_width_ + 2.0f * lid_width_ * static_cast<float>(c) / (cols - 1)) * kDegToRad;
          const Vec3 d(std::sin(phi) * std::sin(lambda), std::cos(phi), std::sin(phi) * std::cos(lambda));
          const std::uint32_t v =
              b.vertex(eye_centers_[i] + lid_radius_ * d, r == rows - 1 ? edge_color : lid_, skin);
          if (r == 0 && c == 0) first = v;
        }
      }
      b.grid(first, rows, cols, Vec3::UnitZ());
    };
    patch("upper_lid", upper_lid_[0], upper_lid_[1] + close * (upper_lid_[2] - upper_lid_[1]), brow_);
    patch("lower_lid", lower_lid_[0], lower_lid_[1] + close * (lower_lid_[2] - lower_lid_[1]),
          Vec3(0.7f * lid_ + 0.3f * brow_));
  }

  const HeadShape& head_;
  int head_joint_;
  int jaw_ = -1;
  Vec3 origin_;
  Vec3 lips_, mouth_, brow_, lid_, eye_white_, iris_, pupil_;
  std::array<float, 2> mouth_center_{}, lip_height_{};
  std::array<float, 3> lip_lift_{};
  float half_width_ = 0;
  int mouth_segments_ = 28;
  std::array<float, 2> brow_inner_{}, brow_outer_{}, brow_thickness_{};
  float brow_arch_ = 0, brow_lift_ = 0;
  int brow_points_ = 6;
  std::vector<int> eye_joints_;
  std::vector<Vec3> eye_centers_;
  float eye_radius_ = 0, iris_deg_ = 0, pupil_deg_ = 0, lid_radius_ = 0, lid_width_ = 0;
  std::array<float, 3> upper_lid_{}, lower_lid_{};
};

}  // namespace

void build_face(const body::Skeleton& skeleton, const HeadShape& head, int head_joint, const JsonObject& face,
                Avatar* avatar) {
  face.comment("description");
  const FaceGeometry geometry(skeleton, head, head_joint, face);
  // Every target read before any is built: a mistake in the last one costs no geometry.
  std::vector<std::pair<std::string, FaceShape>> shapes;
  std::set<std::string> seen;
  for (const JsonValue target_value : face.array("targets")) {
    const JsonObject t = target_value.object();
    const JsonValue name_value = t.at("name");
    const std::string name = name_value.string();
    shapes.emplace_back(name, read_shape(t));
    t.finish();
    if (name.empty()) name_value.fail("a target needs a name");
    if (!seen.insert(name).second) name_value.fail("target '" + name + "' appears twice");
  }
  face.finish();
  avatar->face = geometry.build(FaceShape{});
  for (const auto& [name, shape] : shapes) {
    const SkinnedMesh shaped = geometry.build(shape);
    MorphTarget target{name, {}};
    target.deltas.reserve(shaped.positions.size());
    for (std::size_t v = 0; v < shaped.positions.size(); ++v) {
      target.deltas.push_back(shaped.positions[v] - avatar->face.positions[v]);
    }
    avatar->targets.push_back(std::move(target));
  }
}

}  // namespace coverbal::avatar::detail
