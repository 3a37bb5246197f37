#include "avatar/mesh_builder.h"

#include <cmath>

#include "common/error.h"

namespace coverbal::avatar::detail {

using body::Vec3;

Skin& Skin::add(int j, float w) {
  if (j < 0 || w <= 0.0f) return *this;
  for (int i = 0; i < 4; ++i) {
    if (joint[i] == j) {
      weight[i] += w;
      return *this;
    }
  }
  // Replace the weakest influence if the new one is stronger (an empty slot has weight 0).
  int weakest = 0;
  for (int i = 1; i < 4; ++i) {
    if (weight[i] < weight[weakest]) weakest = i;
  }
  if (w > weight[weakest]) {
    joint[weakest] = j;
    weight[weakest] = w;
  }
  return *this;
}

Skin Skin::mix(const Skin& a, const Skin& b, float t) {
  Skin s;
  for (int i = 0; i < 4; ++i) s.add(a.joint[i], a.weight[i] * (1.0f - t));
  for (int i = 0; i < 4; ++i) s.add(b.joint[i], b.weight[i] * t);
  return s;
}

Vec3 linear_from_srgb(const Vec3& c) {
  auto f = [](float x) { return x <= 0.04045f ? x / 12.92f : std::pow((x + 0.055f) / 1.055f, 2.4f); };
  return {f(c.x()), f(c.y()), f(c.z())};
}

int segments_for_radius(float r) {
  const int n = static_cast<int>(std::ceil(2.0f * body::kPi * r / 0.012f));
  return std::clamp(n, 8, 40);
}

void perpendicular_frame(const Vec3& d, const Vec3& hint, Vec3* u, Vec3* v) {
  Vec3 h = hint - d * hint.dot(d);
  if (h.norm() < 1e-4f) {
    const Vec3 other = std::abs(d.x()) < 0.8f ? Vec3::UnitX() : Vec3::UnitZ();
    h = other - d * other.dot(d);
  }
  *u = h.normalized();
  *v = d.cross(*u);  // u x v = d
}

std::uint32_t MeshBuilder::vertex(const Vec3& p, const Vec3& color, const Skin& skin) {
  const auto index = static_cast<std::uint32_t>(mesh_->positions.size());
  mesh_->positions.push_back(p);
  mesh_->normals.push_back(Vec3::Zero());
  mesh_->colors.push_back(color);
  std::array<std::uint8_t, 4> j{};
  std::array<float, 4> w{};
  for (int i = 0; i < 4; ++i) {
    if (skin.joint[i] > 255) throw Error("avatar: joint index above 255 in a skin");
    j[i] = skin.joint[i] < 0 ? 0 : static_cast<std::uint8_t>(skin.joint[i]);
    w[i] = skin.joint[i] < 0 ? 0.0f : skin.weight[i];
  }
  mesh_->joints.push_back(j);
  mesh_->weights.push_back(w);
  return index;
}

void MeshBuilder::triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh_->indices.insert(mesh_->indices.end(), {a, b, c});
}

void MeshBuilder::begin_part(std::string name) {
  close_part();
  mesh_->parts.push_back({std::move(name), static_cast<std::uint32_t>(mesh_->positions.size()), 0});
  part_open_ = true;
}

void MeshBuilder::close_part() {
  if (!part_open_) return;
  MeshPart& p = mesh_->parts.back();
  p.vertex_count = static_cast<std::uint32_t>(mesh_->positions.size()) - p.first_vertex;
  part_open_ = false;
}

std::uint32_t MeshBuilder::loft(std::span<const Ring> rings, int segments, const Vec3& color,
                                float exponent) {
  const auto first = static_cast<std::uint32_t>(mesh_->positions.size());
  // Each ring's first vertex (a pole has one vertex, a ring `segments`).
  std::vector<std::uint32_t> start;
  std::vector<bool> pole;
  const float e = 2.0f / exponent;
  for (const Ring& r : rings) {
    start.push_back(static_cast<std::uint32_t>(mesh_->positions.size()));
    const bool is_pole = r.ru < 1e-7f && r.rv < 1e-7f;
    pole.push_back(is_pole);
    if (is_pole) {
      vertex(r.center, color, r.skin);
      continue;
    }
    for (int k = 0; k < segments; ++k) {
      const float a = 2.0f * body::kPi * static_cast<float>(k) / segments;
      const float c = std::cos(a), s = std::sin(a);
      const float x = std::copysign(std::pow(std::abs(c), e), c),
                  y = std::copysign(std::pow(std::abs(s), e), s);
      vertex(r.center + r.u * (r.ru * x) + r.v * (r.rv * y), color, r.skin);
    }
  }
  for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
    if (pole[i] && pole[i + 1]) continue;
    // Coincident rings are a seam (each side its own colour and normals): nothing between them.
    if (rings[i].center == rings[i + 1].center && rings[i].ru == rings[i + 1].ru &&
        rings[i].rv == rings[i + 1].rv)
      continue;
    // The rings' frames satisfy u x v = d; flip the winding where the loft runs against d.
    const Ring& ring = pole[i] ? rings[i + 1] : rings[i];
    const bool forward = ring.u.cross(ring.v).dot(rings[i + 1].center - rings[i].center) >= 0.0f;
    for (int k = 0; k < segments; ++k) {
      const int k1 = (k + 1) % segments;
      const std::uint32_t a0 = pole[i] ? start[i] : start[i] + k, a1 = pole[i] ? start[i] : start[i] + k1;
      const std::uint32_t b0 = pole[i + 1] ? start[i + 1] : start[i + 1] + k;
      const std::uint32_t b1 = pole[i + 1] ? start[i + 1] : start[i + 1] + k1;
      auto tri = [&](std::uint32_t p, std::uint32_t q, std::uint32_t r) {
        if (p == q || q == r || p == r) return;
        if (forward) {
          triangle(p, q, r);
        } else {
          triangle(p, r, q);
        }
      };
      tri(a0, a1, b1);
      tri(a0, b1, b0);
    }
  }
  return first;
}

void MeshBuilder::grid(std::uint32_t first, int rows, int cols, const Vec3& outward) {
  const auto at = [&](int r, int c) { return first + static_cast<std::uint32_t>(r * cols + c); };
  const auto& p = mesh_->positions;
  Vec3 n = Vec3::Zero();
  for (int r = 0; r + 1 < rows; ++r) {
    for (int c = 0; c + 1 < cols; ++c) {
      n += (p[at(r, c + 1)] - p[at(r, c)]).cross(p[at(r + 1, c)] - p[at(r, c)]);
    }
  }
  const bool forward = n.dot(outward) >= 0.0f;
  for (int r = 0; r + 1 < rows; ++r) {
    for (int c = 0; c + 1 < cols; ++c) {
      const std::uint32_t a = at(r, c), b = at(r, c + 1), d = at(r + 1, c), e = at(r + 1, c + 1);
      if (forward) {
        triangle(a, b, e);
        triangle(a, e, d);
      } else {
        triangle(a, e, b);
        triangle(a, d, e);
      }
    }
  }
}

void MeshBuilder::ellipsoid(const Vec3& center, const Vec3& radii, const Vec3& color, const Skin& skin,
                            int segments, int rings) {
  std::vector<Ring> rs;
  for (int i = 0; i <= rings; ++i) {
    const float phi = body::kPi * static_cast<float>(i) / rings;  // from the bottom pole up
    const float ring_radius = i == 0 || i == rings ? 0.0f : std::sin(phi);
    rs.push_back({center - Vec3(0, radii.y() * std::cos(phi), 0), Vec3::UnitX(), -Vec3::UnitZ(),
                  radii.x() * ring_radius, radii.z() * ring_radius, skin});
  }
  loft(rs, segments, color);
}

void MeshBuilder::finish() {
  close_part();
  auto& m = *mesh_;
  for (auto& n : m.normals) n.setZero();
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const Vec3 n = (m.positions[b] - m.positions[a]).cross(m.positions[c] - m.positions[a]);
    m.normals[a] += n;
    m.normals[b] += n;
    m.normals[c] += n;
  }
  for (auto& n : m.normals) n = n.norm() > 1e-12f ? Vec3(n.normalized()) : Vec3(Vec3::UnitY());
  for (auto& w : m.weights) {
    const float sum = w[0] + w[1] + w[2] + w[3];
    if (sum <= 0.0f) throw Error("avatar: a vertex without skin weights");
    for (float& x : w) x /= sum;
  }
}

}  // namespace coverbal::avatar::detail
