#include "body/torso_hull.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "common/error.h"
#include "common/json_reader.h"

namespace coverbal::body {

namespace {

// The superellipse |x/a|^e + |z/b|^e = 1 crossed by the ray at polar angle theta.
float superellipse_radius(float a, float b, float exponent, float theta) {
  const float c = std::abs(std::cos(theta)), s = std::abs(std::sin(theta));
  const float f = std::pow(c / a, exponent) + std::pow(s / b, exponent);
  return std::pow(f, -1.0f / exponent);
}

std::array<float, 2> capsule_radius(const data::JsonArray& capsules, const std::string& from,
                                    const std::string& to) {
  std::optional<std::array<float, 2>> radius;
  for (const data::JsonValue value : capsules) {
    const data::JsonObject c = value.object();
    const auto f = c.find("from"), t = c.find("to");
    if (!radius && f && t && f->string() == from && t->string() == to) {
      const auto r = c.at("radius").numbers<2>(1e-3, 1.0);
      radius = {static_cast<float>(r[0]), static_cast<float>(r[1])};
    }
    c.leave_rest();
  }
  if (!radius) capsules.fail("has no capsule from " + from + " to " + to + " (the arm's collision radius)");
  return *radius;
}

}  // namespace

TorsoRingShape read_torso_ring(const data::JsonObject& r, const Skeleton& skeleton) {
  TorsoRingShape ring;
  const data::JsonValue joint_value = r.at("joint");
  const std::string name = joint_value.string();
  ring.joint = skeleton.find(name);
  if (ring.joint < 0) joint_value.fail("the skeleton has no joint '" + name + "'");
  if (const auto o = r.find("offset")) {
    const auto x = o->numbers<3>(-10.0, 10.0);
    ring.offset = Vec3(static_cast<float>(x[0]), static_cast<float>(x[1]), static_cast<float>(x[2]));
  }
  const data::JsonValue radii_value = r.at("radii");
  const auto radii = radii_value.numbers<2>(-10.0, 10.0);
  if (!(radii[0] > 0.0) || !(radii[1] > 0.0)) radii_value.fail("must be positive");
  ring.radii = {static_cast<float>(radii[0]), static_cast<float>(radii[1])};
  return ring;
}

float read_torso_exponent(const data::JsonObject& torso) {
  return static_cast<float>(torso.number_or("exponent", 0.1, 20.0, 2.0));
}

TorsoHull TorsoHull::from_body_json(std::string_view json, const Skeleton& skeleton,
                                    std::string_view source) {
  return data::read_json(json, source, [&](const data::JsonObject& root) {
    TorsoHull hull;
    const data::JsonObject torso = root.object("torso");
    const float exponent = read_torso_exponent(torso);
    const data::JsonArray rings = torso.array("rings");
    if (rings.size() < 2) rings.fail("needs two rings or more");
    if (rings.size() > static_cast<std::size_t>(kMaxRings))
      rings.fail("has more than " + std::to_string(kMaxRings) + " rings");
    for (const data::JsonValue value : rings) {
      const data::JsonObject r = value.object();
      const TorsoRingShape shape = read_torso_ring(r, skeleton);
      Ring ring;
      ring.joint = shape.joint;
      ring.offset = shape.offset;
      ring.height = skeleton.rest_positions()[ring.joint].y() + ring.offset.y();
      if (!hull.rings.empty() && !(ring.height > hull.rings.back().height))
        r.fail("must lie above the ring before it (the torso's rings rise)");
      for (int k = 0; k <= kAngles; ++k) {
        const float theta = 2.0f * kPi * static_cast<float>(k) / static_cast<float>(kAngles);
        ring.radius[k] = superellipse_radius(shape.radii[0], shape.radii[1], exponent, theta);
        ring.max_radius = std::max(ring.max_radius, ring.radius[k]);
      }
      hull.rings.push_back(ring);
      r.leave_rest();
    }
    torso.leave_rest();
    const data::JsonArray capsules = root.array("capsules");
    hull.upper_arm_radius = capsule_radius(capsules, "{s}_shoulder", "{s}_elbow");
    hull.forearm_radius = capsule_radius(capsules, "{s}_elbow", "{s}_wrist");
    root.leave_rest();
    return hull;
  });
}

void TorsoHullPose::update(std::span<const Transform> model) {
  count_ = 0;
  if (!hull_) return;
  for (const TorsoHull::Ring& r : hull_->rings) {
    if (r.joint >= static_cast<int>(model.size())) return;
    const Transform& t = model[r.joint];
    centre_[count_] = t.translation + t.rotation * r.offset;
    const Mat3 m = t.rotation.toRotationMatrix();
    x_axis_[count_] = m.col(0);
    z_axis_[count_] = m.col(2);
    ++count_;
  }
  for (int k = 0; k + 1 < count_; ++k) rise_[k] = centre_[k + 1] - centre_[k];
}

bool TorsoHullPose::locate(const Vec3& p, int* ring, float* qx, float* qz, float* w) const {
  if (count_ < 2 || !(p.y() >= centre_[0].y()) || !(p.y() < centre_[count_ - 1].y())) return false;
  // The ring below p: successive queries (points along one arm) are at nearby heights, so from the last one.
  int k = std::min(hint_, count_ - 2);
  while (k > 0 && p.y() < centre_[k].y()) --k;
  while (k + 2 < count_ && p.y() >= centre_[k + 1].y()) ++k;
  hint_ = k;
  const float span = rise_[k].y();
  *w = span > 1e-6f ? (p.y() - centre_[k].y()) / span : 0.0f;
  // In the frame of the ring below (the rings turn little against each other).
  const Vec3 d = p - centre_[k] - *w * rise_[k];
  *qx = x_axis_[k].dot(d);
  *qz = z_axis_[k].dot(d);
  *ring = k;
  return true;
}

float TorsoHullPose::surface_distance(int k, float qx, float qz, float w, float distance) const {
  float theta = fast_atan2(qz, qx);
  if (theta < 0.0f) theta += 2.0f * kPi;
  const float at = theta * (static_cast<float>(TorsoHull::kAngles) / (2.0f * kPi));
  const int i = std::min(TorsoHull::kAngles - 1, static_cast<int>(at));
  const float f = at - static_cast<float>(i);
  const auto& lo = hull_->rings[k].radius;
  const auto& hi = hull_->rings[k + 1].radius;
  const float r_lo = lo[i] + f * (lo[i + 1] - lo[i]);
  const float r_hi = hi[i] + f * (hi[i + 1] - hi[i]);
  return distance - (r_lo + w * (r_hi - r_lo));
}

float TorsoHullPose::clearance(const Vec3& p) const {
  int k;
  float qx, qz, w;
  if (!locate(p, &k, &qx, &qz, &w)) return std::numeric_limits<float>::infinity();
  return surface_distance(k, qx, qz, w, std::sqrt(qx * qx + qz * qz));
}

float TorsoHullPose::depth(const Vec3& p, float radius) const {
  int k;
  float qx, qz, w;
  if (!locate(p, &k, &qx, &qz, &w)) return 0.0f;
  // The surface between two rings lies within the wider one's widest radius from the axis.
  const float reach = radius + std::max(hull_->rings[k].max_radius, hull_->rings[k + 1].max_radius);
  const float distance2 = qx * qx + qz * qz;
  if (distance2 >= reach * reach) return 0.0f;
  return std::max(0.0f, radius - surface_distance(k, qx, qz, w, std::sqrt(distance2)));
}

}  // namespace coverbal::body
