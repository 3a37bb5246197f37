// The stances of BML postureShift (<stance type="SITTING"/>): each a set of joint rotations and a
// translation of the body's root that hold the body in it (data/bml/postures.json), read onto a skeleton.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "body/skeleton.h"

namespace coverbal::bml {

inline constexpr std::string_view kPosturesPath = "bml/postures.json";

struct Stance {
  std::string name;
  body::Vec3 root = body::Vec3::Zero();  // the root's translation from its rest, body frame, metres
  std::vector<int> joints;               // skeleton indices
  std::vector<body::Quat> rotations;     // their local rotations, within their limits
};

class Postures {
 public:
  // Reads the table onto `skeleton`; throws coverbal::Error naming `source` and the key of a malformed
  // entry, an unknown joint, a rotation outside the joint's limits, or a stance named twice.
  static Postures from_json(std::string_view text, const body::Skeleton& skeleton,
                            std::string_view source = kPosturesPath);
  const Stance* find(std::string_view name) const;
  std::string names() const;  // comma-separated

 private:
  std::vector<Stance> stances_;
};

}  // namespace coverbal::bml
