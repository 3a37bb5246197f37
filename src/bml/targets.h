// The scene's targets that BML behaviours name (gaze, gazeShift and pointing: target="bluebox"): a position
// each in the agent's body frame (metres). The model carries a table (data/bml/targets.json, `listener` and
// the BMLRealizerTester's `bluebox`); an engine copies it and may add or move targets while it runs.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "body/math.h"

namespace coverbal::bml {

inline constexpr std::string_view kTargetsPath = "bml/targets.json";

// The target every scene has: the person the agent talks to, where its rest gaze looks.
inline constexpr std::string_view kListener = "listener";

struct Target {
  std::string name;
  body::Vec3 position = body::Vec3::Zero();
};

class Targets {
 public:
  // Reads a table in the format of data/bml/targets.json; throws coverbal::Error naming `source` and the
  // key of a malformed entry, a duplicate name, or a table without `listener`.
  static Targets from_json(std::string_view text, std::string_view source = kTargetsPath);

  const Target* find(std::string_view name) const;
  // Adds the target or moves it. False (nothing changed) for an empty name or a non-finite position.
  bool set(std::string_view name, const body::Vec3& position);
  // Their names, comma-separated, for messages.
  std::string names() const;

 private:
  std::vector<Target> targets_;
};

}  // namespace coverbal::bml
