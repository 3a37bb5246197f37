#include "bml/targets.h"

#include <cmath>

#include "bml/named.h"
#include "common/error.h"
#include "common/json_reader.h"

namespace coverbal::bml {

Targets Targets::from_json(std::string_view text, std::string_view source) {
  return data::read_json(text, source, [](const data::JsonObject& root) {
    root.comment("description");
    Targets t;
    root.each_object("targets", [&](const data::JsonObject& o) {
      o.comment("description");
      const std::string name = o.string("name");
      const auto p = o.numbers<3>("position", -1000.0, 1000.0);
      if (name.empty()) o.at("name").fail("a target needs a name");
      if (t.find(name) != nullptr) o.at("name").fail("the target '" + name + "' is named twice");
      t.targets_.push_back(
          {name, body::Vec3(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]))});
    });
    if (t.find(kListener) == nullptr) {
      root.at("targets").fail("the scene has no '" + std::string(kListener) +
                              "' (the person the agent talks to)");
    }
    return t;
  });
}

const Target* Targets::find(std::string_view name) const { return find_named(targets_, name); }

bool Targets::set(std::string_view name, const body::Vec3& position) {
  if (name.empty() || !position.allFinite()) return false;
  for (Target& t : targets_) {
    if (t.name == name) {
      t.position = position;
      return true;
    }
  }
  targets_.push_back({std::string(name), position});
  return true;
}

std::string Targets::names() const { return names_of(targets_); }

}  // namespace coverbal::bml
