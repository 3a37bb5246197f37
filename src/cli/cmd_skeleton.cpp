// coverbal skeleton [--json]: the body model as loaded (joints, parents, DOF, offsets, limits).
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "body/skeleton.h"
#include "cli/command.h"
#include "production/model_parts.h"

namespace coverbal::cli {
namespace {

using body::kRadToDeg;
using json = nlohmann::ordered_json;

// Six decimals: the float data read back without binary noise (0.95, not 0.949999988).
double r6(float v) { return std::round(static_cast<double>(v) * 1e6) / 1e6; }

json vec(const body::Vec3& v) { return json::array({r6(v.x()), r6(v.y()), r6(v.z())}); }
json range(const body::AngleRange& r) { return json::array({r6(r.min * kRadToDeg), r6(r.max * kRadToDeg)}); }

json limits_json(const body::Skeleton& s, int j) {
  switch (s.limit(j).kind) {
    case body::LimitKind::kFree:
      return {{"type", "free"}};
    case body::LimitKind::kHinge: {
      const auto& h = s.hinge(j);
      return {{"type", "hinge"},
              {"axis", vec(h.axis)},
              {"min", r6(h.range.min * kRadToDeg)},
              {"max", r6(h.range.max * kRadToDeg)}};
    }
    case body::LimitKind::kEuler: {
      const auto& e = s.euler(j);
      json axes = json::array();
      for (int a = 0; a < e.count; ++a) {
        axes.push_back({{"axis", std::string(1, static_cast<char>('x' + e.axis[a]))},
                        {"min", r6(e.range[a].min * kRadToDeg)},
                        {"max", r6(e.range[a].max * kRadToDeg)}});
      }
      return {{"type", "euler"}, {"axes", axes}};
    }
    case body::LimitKind::kReachCone: {
      const auto& c = s.cone(j);
      json b = json::array();
      for (int i = 0; i < c.boundary_size(); ++i) {
        b.push_back({{"direction", vec(c.boundary(i))}, {"twist", range(c.boundary_twist(i))}});
      }
      return {{"type", "reach_cone"},
              {"axis", vec(c.axis())},
              {"center", vec(c.center())},
              {"center_twist", range(c.center_twist())},
              {"boundary", b}};
    }
  }
  return {};
}

bool as_json = false;

const Register reg{{
    .setup =
        [](CLI::App& app) {
          auto* sub =
              app.add_subcommand("skeleton", "Print the body model: joints, DOF, offsets (m), limits (deg)");
          sub->add_flag("--json", as_json, "Print JSON: {\"joints\": [{name, parent, dof, offset, limits}]}");
          return sub;
        },
    .run =
        [] {
          const auto& s = coverbal::Model::builtin()->parts().skeleton;
          if (as_json) {
            json joints = json::array();
            for (int j = 0; j < s.size(); ++j) {
              joints.push_back({{"name", s.name(j)},
                                {"parent", s.parent(j) < 0 ? json(nullptr) : json(s.name(s.parent(j)))},
                                {"dof", s.dof(j)},
                                {"offset", vec(s.offset(j))},
                                {"limits", limits_json(s, j)}});
            }
            std::cout << json{{"joints", joints}}.dump(1) << "\n";
          } else {
            std::cout << s.size() << " joints, " << s.dof_count() << " degrees of freedom\n";
            for (int j = 0; j < s.size(); ++j) {
              int depth = 0;
              for (int p = s.parent(j); p >= 0; p = s.parent(p)) ++depth;
              std::cout << std::string(2 * depth, ' ') << s.name(j) << " (" << s.dof(j) << " dof)\n";
            }
          }
          return kOk;
        },
    .order = 90,
}};

}  // namespace
}  // namespace coverbal::cli
