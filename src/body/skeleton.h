// The body model: an H-Anim skeleton of joints in depth-first order with parent indices, rest offsets, and
// limits. Built once from data (data/skeleton.json) and constant afterwards; any number of agents share it.
#pragma once

#include <cassert>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "body/limits.h"
#include "body/math.h"

namespace coverbal::body {

struct JointLimit {
  LimitKind kind = LimitKind::kFree;
  std::uint16_t index = 0;  // into the skeleton's table of that kind
};

class Skeleton {
 public:
  // Builds a skeleton from the JSON of data/skeleton.json; `source` names it in errors. Throws
  // coverbal::Error naming the path of the value on malformed data (unknown parent, parent after child, bad
  // limits, ...); a key the format does not have is an error too (common/json_reader.h).
  static Skeleton from_json(std::string_view json, std::string_view source = "skeleton.json");

  int size() const { return static_cast<int>(names_.size()); }
  int dof_count() const { return dof_total_; }
  float height() const { return height_; }

  const std::string& name(int j) const { return names_[j]; }
  int parent(int j) const { return parents_[j]; }
  int dof(int j) const { return dofs_[j]; }
  const Vec3& offset(int j) const { return offsets_[j]; }
  std::span<const std::int16_t> parents() const { return parents_; }
  std::span<const Vec3> offsets() const { return offsets_; }
  // Rest-pose position of every joint in the body frame (all joint rotations identity).
  std::span<const Vec3> rest_positions() const { return rest_positions_; }
  // The end of a leaf's bone (fingertip, toe, chin), relative to the joint; nullopt if not a leaf.
  std::optional<Vec3> end_site(int j) const;
  // The top of the head, relative to skullbase.
  const Vec3& head_top() const { return head_top_; }
  std::span<const int> children(int j) const;

  int find(std::string_view name) const;     // -1 if none
  int require(std::string_view name) const;  // throws coverbal::Error if none

  const JointLimit& limit(int j) const { return limits_[j]; }
  // The limits of joint j, which must be of that kind (limit(j).kind).
  const HingeLimit& hinge(int j) const {
    assert(limits_[j].kind == LimitKind::kHinge);
    return hinges_[limits_[j].index];
  }
  const EulerLimit& euler(int j) const {
    assert(limits_[j].kind == LimitKind::kEuler);
    return eulers_[limits_[j].index];
  }
  const ReachCone& cone(int j) const {
    assert(limits_[j].kind == LimitKind::kReachCone);
    return cones_[limits_[j].index];
  }
  // The hinge of the joint named `name`; throws coverbal::Error if there is no such joint or it is no hinge.
  const HingeLimit& require_hinge(std::string_view name) const;

  // Radians by which a local rotation of joint j lies outside its limits (0 within them).
  float violation(int j, const Quat& local) const;
  bool within_limits(int j, const Quat& local, float tolerance = 1e-4f) const {
    return violation(j, local) <= tolerance;
  }
  // The nearest local rotation of joint j within its limits.
  Quat clamp(int j, const Quat& local) const;
  // From a to b (both within joint j's limits) by u in [0, 1], staying within them: angle ranges are
  // interpolated in their own angles (a box is convex), reach cones by slerp then clamped.
  Quat interpolate(int j, const Quat& a, const Quat& b, float u) const;

 private:
  std::vector<std::string> names_;
  std::vector<std::int16_t> parents_;
  std::vector<std::uint8_t> dofs_;
  std::vector<Vec3> offsets_;
  std::vector<Vec3> rest_positions_;
  std::vector<std::optional<Vec3>> end_sites_;
  std::vector<int> child_list_;
  std::vector<int> child_begin_;  // children of j: child_list_[child_begin_[j] .. child_begin_[j + 1])
  std::vector<JointLimit> limits_;
  std::vector<HingeLimit> hinges_;
  std::vector<EulerLimit> eulers_;
  std::vector<ReachCone> cones_;
  Vec3 head_top_ = Vec3::Zero();
  float height_ = 0.0f;
  int dof_total_ = 0;
};

}  // namespace coverbal::body
