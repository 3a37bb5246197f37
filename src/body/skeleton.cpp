#include "body/skeleton.h"

#include <cmath>

#include "common/embedded_data.h"
#include "common/error.h"
#include "common/json_reader.h"

namespace coverbal::body {

namespace {

using data::JsonObject;
using data::JsonValue;

// Lengths in metres and angles in degrees of any body: far beyond a human's, short of float's limits.
constexpr double kMaxLength = 100.0;
constexpr double kMaxDegrees = 360.0;
constexpr int kMaxJoints = 512;

Vec3 read_vec3(const JsonValue& v) {
  const auto x = v.numbers<3>(-kMaxLength, kMaxLength);
  return Vec3(static_cast<float>(x[0]), static_cast<float>(x[1]), static_cast<float>(x[2]));
}

Vec3 read_direction(const JsonValue& v) {
  const Vec3 d = read_vec3(v);
  if (!(d.norm() > 1e-6f)) v.fail("must be a direction, not the zero vector");
  return d.normalized();
}

float degrees(const JsonValue& v) {
  return static_cast<float>(v.number(-kMaxDegrees, kMaxDegrees)) * kDegToRad;
}

// min and max of `o`, in degrees.
AngleRange read_range(const JsonObject& o) {
  const AngleRange r{degrees(o.at("min")), degrees(o.at("max"))};
  if (r.min > r.max) o.fail("min > max");
  return r;
}

// [min, max] in degrees.
AngleRange read_pair(const JsonValue& v) {
  const auto x = v.numbers<2>(-kMaxDegrees, kMaxDegrees);
  const AngleRange r{static_cast<float>(x[0]) * kDegToRad, static_cast<float>(x[1]) * kDegToRad};
  if (r.min > r.max) v.fail("min > max");
  return r;
}

}  // namespace

Skeleton Skeleton::from_json(std::string_view text, std::string_view source) {
  return data::read_json(text, source, [](const JsonObject& doc) {
    Skeleton s;
    doc.comment("description");
    s.height_ = static_cast<float>(doc.number_or("height", 0.0, kMaxLength, 0.0));
    if (const auto top = doc.find("head_top")) s.head_top_ = read_vec3(*top);
    const data::JsonArray joints = doc.array("joints");
    doc.finish();
    if (joints.empty() || joints.size() > kMaxJoints) joints.fail("must hold 1 to 512 joints");
    for (std::size_t n = 0; n < joints.size(); ++n) {
      const JsonObject j = joints[n].object();
      const std::string name = j.string("name");
      const std::optional<JsonValue> parent_name = j.find("parent");
      const JsonValue dof_value = j.at("dof");
      const int dof = dof_value.integer(0, 6);
      const Vec3 offset = j.has("offset") ? read_vec3(j.at("offset")) : Vec3::Zero();
      const std::optional<Vec3> end_site =
          j.has("end_site") ? std::optional<Vec3>(read_vec3(j.at("end_site"))) : std::nullopt;
      const JsonObject l = j.object("limits");
      j.finish();
      if (s.find(name) >= 0) j.fail("joint '" + name + "' is defined twice");
      int parent = -1;
      if (parent_name && !parent_name->is_null()) {
        if (!parent_name->is_string()) parent_name->fail("must be a joint name or null");
        const std::string p = parent_name->string();
        parent = s.find(p);
        if (parent < 0)
          parent_name->fail(
              std::string("no joint '").append(p).append("' is defined before joint '").append(name) + "'");
      } else if (n != 0) {
        j.fail("only the first joint may be the root (parent null or absent)");
      }
      const JsonValue type_value = l.at("type");
      const std::string type = type_value.string();
      JointLimit limit;
      int limit_dof = 0;
      if (type == "free") {
        l.finish();
        limit.kind = LimitKind::kFree;
        limit_dof = dof;
        if (parent >= 0 || dof != 6) l.fail("only the root is free, with 6 DOF");
      } else if (type == "hinge") {
        HingeLimit h;
        h.axis = read_direction(l.at("axis"));
        h.range = read_range(l);
        l.finish();
        limit = {LimitKind::kHinge, static_cast<std::uint16_t>(s.hinges_.size())};
        s.hinges_.push_back(h);
        limit_dof = 1;
      } else if (type == "euler") {
        const data::JsonArray axes = l.array("axes");
        l.finish();
        if (axes.empty() || axes.size() > 3) axes.fail("must hold 1 to 3 axes");
        EulerLimit e;
        e.count = static_cast<int>(axes.size());
        bool used[3] = {false, false, false};
        for (int a = 0; a < e.count; ++a) {
          const JsonObject axis = axes[a].object();
          const JsonValue letter = axis.at("axis");
          const std::string ax = letter.string();
          e.range[a] = read_range(axis);
          axis.finish();
          if (ax.size() != 1 || ax[0] < 'x' || ax[0] > 'z') letter.fail("must be x, y or z");
          const int index = ax[0] - 'x';
          if (used[index]) letter.fail("repeats axis " + ax);
          used[index] = true;
          e.axis[a] = static_cast<std::uint8_t>(index);
        }
        for (int a = e.count, index = 0; a < 3; ++a) {
          while (used[index]) ++index;
          used[index] = true;
          e.axis[a] = static_cast<std::uint8_t>(index);
        }
        limit = {LimitKind::kEuler, static_cast<std::uint16_t>(s.eulers_.size())};
        s.eulers_.push_back(e);
        limit_dof = e.count;
      } else if (type == "reach_cone") {
        std::vector<Vec3> dirs;
        std::vector<AngleRange> twists;
        for (const JsonValue p : l.array("boundary")) {
          const JsonObject point = p.object();
          dirs.push_back(read_vec3(point.at("direction")));
          twists.push_back(read_pair(point.at("twist")));
          point.finish();
        }
        const Vec3 axis = read_vec3(l.at("axis"));
        const Vec3 center = read_vec3(l.at("center"));
        const AngleRange center_twist = read_pair(l.at("center_twist"));
        l.finish();
        try {
          s.cones_.emplace_back(axis, center, center_twist, dirs, twists);
        } catch (const Error& e) {
          l.fail(e.what());
        }
        limit = {LimitKind::kReachCone, static_cast<std::uint16_t>(s.cones_.size() - 1)};
        limit_dof = 3;
      } else {
        type_value.fail("unknown limits type '" + type + "' (expected free, hinge, euler or reach_cone)");
      }
      if (limit_dof != dof) {
        dof_value.fail("joint '" + name + "': dof " + std::to_string(dof) + " does not match its limits");
      }
      s.names_.push_back(name);
      s.parents_.push_back(static_cast<std::int16_t>(parent));
      s.dofs_.push_back(static_cast<std::uint8_t>(dof));
      s.offsets_.push_back(offset);
      s.limits_.push_back(limit);
      s.end_sites_.push_back(end_site);
      s.rest_positions_.push_back(parent < 0 ? offset : s.rest_positions_[parent] + offset);
      s.dof_total_ += dof;
    }
    const int n = s.size();
    s.child_begin_.assign(n + 1, 0);
    for (int j = 1; j < n; ++j) ++s.child_begin_[s.parents_[j] + 1];
    for (int j = 0; j < n; ++j) s.child_begin_[j + 1] += s.child_begin_[j];
    s.child_list_.assign(n > 0 ? n - 1 : 0, 0);
    std::vector<int> fill(s.child_begin_.begin(), s.child_begin_.end() - 1);
    for (int j = 1; j < n; ++j) s.child_list_[fill[s.parents_[j]]++] = j;
    return s;
  });
}

std::optional<Vec3> Skeleton::end_site(int j) const { return end_sites_[j]; }

std::span<const int> Skeleton::children(int j) const {
  return std::span<const int>(child_list_).subspan(child_begin_[j], child_begin_[j + 1] - child_begin_[j]);
}

int Skeleton::find(std::string_view name) const {
  for (int j = 0; j < size(); ++j) {
    if (names_[j] == name) return j;
  }
  return -1;
}

int Skeleton::require(std::string_view name) const {
  const int j = find(name);
  if (j < 0) throw Error("skeleton: no joint named '" + std::string(name) + "'");
  return j;
}

const HingeLimit& Skeleton::require_hinge(std::string_view name) const {
  const int j = require(name);
  if (limits_[j].kind != LimitKind::kHinge) {
    throw Error("skeleton: joint '" + std::string(name) + "' must be a hinge");
  }
  return hinge(j);
}

float Skeleton::violation(int j, const Quat& q) const {
  switch (limits_[j].kind) {
    case LimitKind::kFree:
      return 0.0f;
    case LimitKind::kHinge:
      return hinge(j).violation(q);
    case LimitKind::kEuler:
      return euler(j).violation(q);
    case LimitKind::kReachCone:
      return cone(j).violation(q);
  }
  return 0.0f;
}

Quat Skeleton::clamp(int j, const Quat& q) const {
  switch (limits_[j].kind) {
    case LimitKind::kFree:
      return q;
    case LimitKind::kHinge:
      return hinge(j).clamp(q);
    case LimitKind::kEuler:
      return euler(j).clamp(q);
    case LimitKind::kReachCone:
      return cone(j).clamp(q);
  }
  return q;
}

Quat Skeleton::interpolate(int j, const Quat& a, const Quat& b, float u) const {
  switch (limits_[j].kind) {
    case LimitKind::kFree:
      return a.slerp(u, b).normalized();
    case LimitKind::kHinge: {
      const HingeLimit& h = hinge(j);
      const float x = h.range.clamp(h.angle(a)), y = h.range.clamp(h.angle(b));
      return h.rotation(x + u * (y - x));
    }
    case LimitKind::kEuler: {
      const EulerLimit& e = euler(j);
      const auto x = e.angles(a), y = e.angles(b);
      std::array<float, 3> v{};
      for (int k = 0; k < e.count; ++k) {
        v[k] = e.range[k].clamp(x[k] + u * (y[k] - x[k]));
      }
      return e.rotation(v);
    }
    case LimitKind::kReachCone:
      return cone(j).clamp(a.slerp(u, b).normalized());
  }
  return b;
}

}  // namespace coverbal::body
