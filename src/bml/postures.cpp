#include "bml/postures.h"

#include "bml/named.h"
#include "common/error.h"
#include "common/json_reader.h"

namespace coverbal::bml {

Postures Postures::from_json(std::string_view text, const body::Skeleton& skeleton, std::string_view source) {
  return data::read_json(text, source, [&](const data::JsonObject& root) {
    root.comment("description");
    Postures p;
    root.each_object("stances", [&](const data::JsonObject& o) {
      o.comment("description");
      Stance s;
      s.name = o.string("name");
      if (s.name.empty()) o.at("name").fail("a stance needs a name");
      if (p.find(s.name) != nullptr) o.at("name").fail("the stance '" + s.name + "' is listed twice");
      const auto r = o.numbers<3>("root", -2.0, 2.0);
      s.root = body::Vec3(static_cast<float>(r[0]), static_cast<float>(r[1]), static_cast<float>(r[2]));
      o.each_object("joints", [&](const data::JsonObject& j) {
        const std::string name = j.string("joint");
        const int index = skeleton.find(name);
        if (index < 0) j.at("joint").fail("the skeleton has no joint '" + name + "'");
        const auto a = j.numbers<3>("axis", -1.0, 1.0);
        const body::Vec3 axis(static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(a[2]));
        if (axis.norm() < 1e-6f) j.at("axis").fail("the axis is zero");
        const double degrees = j.number("degrees", -360.0, 360.0);
        const body::Quat q =
            body::axis_angle(axis.normalized(), static_cast<float>(degrees) * body::kDegToRad);
        if (body::rotation_distance(skeleton.clamp(index, q), q) > 1e-3f) {
          j.at("degrees").fail("the rotation lies outside the limits of '" + name + "'");
        }
        s.joints.push_back(index);
        s.rotations.push_back(q);
      });
      p.stances_.push_back(std::move(s));
    });
    return p;
  });
}

const Stance* Postures::find(std::string_view name) const { return find_named(stances_, name); }

std::string Postures::names() const { return names_of(stances_); }

}  // namespace coverbal::bml
