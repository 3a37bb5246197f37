#include "body/skeleton.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "common/embedded_data.h"
#include "common/error.h"

namespace coverbal::body {

namespace {

using nlohmann::json;

[[noreturn]] void fail(std::string_view source, const std::string& what) {
  throw Error(std::string(source) + ": " + what);
}

// A number of a body's size: lengths in metres and angles in degrees are far below 1e6.
float read_float(const json& v, std::string_view source, const std::string& where) {
  const double d = v.get<double>();
  if (!(std::abs(d) < 1e6)) fail(source, where + ": number out of range");
  return static_cast<float>(d);
}

Vec3 read_vec3(const json& v, std::string_view source, const std::string& where) {
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number()) {
    fail(source, where + ": expected [x, y, z]");
  }
  return Vec3(read_float(v[0], source, where), read_float(v[1], source, where),
              read_float(v[2], source, where));
}

Vec3 read_direction(const json& v, std::string_view source, const std::string& where) {
  const Vec3 d = read_vec3(v, source, where);
  if (!(d.norm() > 1e-6f)) fail(source, where + ": expected a direction, not the zero vector");
  return d.normalized();
}

AngleRange read_range_deg(const json& lo, const json& hi, std::string_view source, const std::string& where) {
  if (!lo.is_number() || !hi.is_number()) fail(source, where + ": expected numeric min and max (degrees)");
  AngleRange r{read_float(lo, source, where) * kDegToRad, read_float(hi, source, where) * kDegToRad};
  if (r.min > r.max) fail(source, where + ": min > max");
  return r;
}

AngleRange read_pair_deg(const json& v, std::string_view source, const std::string& where) {
  if (!v.is_array() || v.size() != 2) fail(source, where + ": expected [min, max] in degrees");
  return read_range_deg(v[0], v[1], source, where);
}

}  // namespace

// Wrongly typed values (a string where a number or object belongs) surface as nlohmann's exceptions from
// value() and get(): the function-try-block turns them into the loader's own errors.
Skeleton Skeleton::from_json(std::string_view text, std::string_view source) try {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    fail(source, std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object() || !doc.contains("joints") || !doc["joints"].is_array()) {
    fail(source, "expected an object with a \"joints\" array");
  }
  Skeleton s;
  s.height_ = doc.contains("height") ? read_float(doc["height"], source, "height") : 0.0f;
  if (doc.contains("head_top")) s.head_top_ = read_vec3(doc["head_top"], source, "head_top");
  const json& joints = doc["joints"];
  if (joints.empty() || joints.size() > 512) fail(source, "expected 1 to 512 joints");
  for (std::size_t n = 0; n < joints.size(); ++n) {
    const json& j = joints[n];
    if (!j.is_object() || !j.contains("name") || !j["name"].is_string()) {
      fail(source, "joint " + std::to_string(n) + ": expected an object with a \"name\"");
    }
    const std::string name = j["name"].get<std::string>();
    const std::string where = "joint '" + name + "'";
    if (s.find(name) >= 0) fail(source, where + ": defined twice");
    int parent = -1;
    if (j.contains("parent") && !j["parent"].is_null()) {
      if (!j["parent"].is_string()) fail(source, where + ": parent must be a joint name or null");
      parent = s.find(j["parent"].get<std::string>());
      if (parent < 0)
        fail(source, where + ": parent '" + j["parent"].get<std::string>() + "' is not defined before it");
    } else if (n != 0) {
      fail(source, where + ": only the first joint may be the root");
    }
    if (!j.contains("dof") || !j["dof"].is_number_integer())
      fail(source, where + ": expected an integer \"dof\"");
    const int dof = j["dof"].get<int>();
    const Vec3 offset =
        j.contains("offset") ? read_vec3(j["offset"], source, where + " offset") : Vec3::Zero();
    if (!j.contains("limits") || !j["limits"].is_object())
      fail(source, where + ": expected a \"limits\" object");
    const json& l = j["limits"];
    const std::string type = l.value("type", "");
    JointLimit limit;
    int limit_dof = 0;
    if (type == "free") {
      limit.kind = LimitKind::kFree;
      limit_dof = dof;
      if (parent >= 0 || dof != 6) fail(source, where + ": only the root is free, with 6 DOF");
    } else if (type == "hinge") {
      HingeLimit h;
      h.axis = read_direction(l.value("axis", json()), source, where + " hinge axis");
      h.range = read_range_deg(l.value("min", json()), l.value("max", json()), source, where + " hinge");
      limit = {LimitKind::kHinge, static_cast<std::uint16_t>(s.hinges_.size())};
      s.hinges_.push_back(h);
      limit_dof = 1;
    } else if (type == "euler") {
      const json& axes = l.value("axes", json());
      if (!axes.is_array() || axes.empty() || axes.size() > 3)
        fail(source, where + ": euler needs 1 to 3 axes");
      EulerLimit e;
      e.count = static_cast<int>(axes.size());
      bool used[3] = {false, false, false};
      for (int a = 0; a < e.count; ++a) {
        const std::string ax = axes[a].value("axis", "");
        if (ax.size() != 1 || ax[0] < 'x' || ax[0] > 'z')
          fail(source, where + ": euler axis must be x, y or z");
        const int index = ax[0] - 'x';
        if (used[index]) fail(source, where + ": euler axis repeated");
        used[index] = true;
        e.axis[a] = static_cast<std::uint8_t>(index);
        e.range[a] =
            read_range_deg(axes[a].value("min", json()), axes[a].value("max", json()), source, where);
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
      const json& b = l.value("boundary", json());
      if (!b.is_array()) fail(source, where + ": reach_cone needs a boundary array");
      std::vector<Vec3> dirs;
      std::vector<AngleRange> twists;
      for (const json& p : b) {
        dirs.push_back(read_vec3(p.value("direction", json()), source, where + " boundary direction"));
        twists.push_back(read_pair_deg(p.value("twist", json()), source, where + " boundary twist"));
      }
      try {
        s.cones_.emplace_back(read_vec3(l.value("axis", json()), source, where + " axis"),
                              read_vec3(l.value("center", json()), source, where + " center"),
                              read_pair_deg(l.value("center_twist", json()), source, where + " center_twist"),
                              dirs, twists);
      } catch (const Error& e) {
        fail(source, where + ": " + e.what());
      }
      limit = {LimitKind::kReachCone, static_cast<std::uint16_t>(s.cones_.size() - 1)};
      limit_dof = 3;
    } else {
      fail(source,
           where + ": unknown limits type '" + type + "' (expected free, hinge, euler or reach_cone)");
    }
    if (limit_dof != dof) fail(source, where + ": dof " + std::to_string(dof) + " does not match its limits");
    s.names_.push_back(name);
    s.parents_.push_back(static_cast<std::int16_t>(parent));
    s.dofs_.push_back(static_cast<std::uint8_t>(dof));
    s.offsets_.push_back(offset);
    s.limits_.push_back(limit);
    s.end_sites_.push_back(
        j.contains("end_site") ? std::optional<Vec3>(read_vec3(j["end_site"], source, where)) : std::nullopt);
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
} catch (const nlohmann::json::exception& e) {
  fail(source, std::string("unexpected JSON value: ") + e.what());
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
