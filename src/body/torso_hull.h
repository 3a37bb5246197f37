// The torso as a body the arms must stay out of: the lofted rings of the avatar's torso
// (data/avatar/body.json, the surface the viewer shows), each carried by its joint, and the radii of the
// arm's capsules there. Constant and shared; TorsoHullPose places it in one frame of one agent.
#pragma once

#include <array>
#include <span>
#include <string_view>
#include <vector>

#include "body/math.h"
#include "body/pose.h"
#include "body/skeleton.h"

namespace coverbal::data {
class JsonObject;
}

namespace coverbal::body {

// The shape of one ring of data/avatar/body.json's torso, read alike by the avatar (which lofts it) and the
// hull (which keeps the arms out of it): its joint, its offset from it and its half-axes (x to the left,
// z forward). Throws coverbal::Error naming the path of a missing or wrong value.
struct TorsoRingShape {
  int joint = -1;
  Vec3 offset = Vec3::Zero();
  std::array<float, 2> radii{0.0f, 0.0f};
};
TorsoRingShape read_torso_ring(const data::JsonObject& ring, const Skeleton& skeleton);
// The torso's superellipse exponent (2 when not given).
float read_torso_exponent(const data::JsonObject& torso);

struct TorsoHull {
  static constexpr int kMaxRings = 16;
  static constexpr int kAngles = 64;  // the ring's radius is tabulated at this many polar angles

  struct Ring {
    int joint = -1;
    Vec3 offset = Vec3::Zero();  // from the joint, in its frame (the body frame at rest)
    float height = 0.0f;         // of the ring's centre at rest, metres
    // Distance from the centre to the superellipse in the ring's plane (x left, z forward) at polar angle
    // k * 2 pi / kAngles from +x towards +z, one entry more closing the circle.
    std::array<float, kAngles + 1> radius{};
    float max_radius = 0.0f;  // the largest entry: no interpolation between entries reaches farther
  };
  std::vector<Ring> rings;  // bottom to top, heights increasing
  // The arm's capsules (body.json's {s}_shoulder - {s}_elbow and {s}_elbow - {s}_wrist): their radius at
  // the proximal and the distal joint.
  std::array<float, 2> upper_arm_radius{0.0f, 0.0f};
  std::array<float, 2> forearm_radius{0.0f, 0.0f};

  bool empty() const { return rings.empty(); }

  // Reads the torso and the arm capsules of data/avatar/body.json (the rest of the file is the avatar's).
  // Throws coverbal::Error naming the path of a missing or malformed value, a joint the skeleton lacks,
  // rings that do not rise, and more than kMaxRings rings.
  static TorsoHull from_body_json(std::string_view json, const Skeleton& skeleton,
                                  std::string_view source = "avatar/body.json");
};

// The hull in one frame: each ring where its joint carries it. Nothing is allocated. Per agent: queries
// remember where the last one was (a hint), so one pose is not for concurrent queries.
class TorsoHullPose {
 public:
  TorsoHullPose() = default;
  explicit TorsoHullPose(const TorsoHull& hull) : hull_(&hull) {}

  // Places the rings from the model transforms of the frame (at least their joints must be current).
  void update(std::span<const Transform> model);

  const TorsoHull* hull() const { return hull_; }
  // Signed distance in metres from the torso's surface to p (model space), measured from the torso's axis
  // in the plane of the rings: negative inside. Above the top ring and below the bottom one: +infinity.
  float clearance(const Vec3& p) const;
  // How deep a ball of `radius` about p lies in the torso: max(0, radius - clearance(p)), the same number,
  // but skipping the ring's shape where p lies farther from the axis than the rings' widest.
  float depth(const Vec3& p, float radius) const;

 private:
  // Where p lies between rings k and k + 1 (false above and below them): its offset across the axis in the
  // lower ring's frame and its fraction of the way up.
  bool locate(const Vec3& p, int* k, float* qx, float* qz, float* w) const;
  // The signed distance of a point located so, at `distance` from the axis.
  float surface_distance(int k, float qx, float qz, float w, float distance) const;

  const TorsoHull* hull_ = nullptr;
  int count_ = 0;
  mutable int hint_ = 0;  // the ring the last query found itself above (a starting point, nothing more)
  std::array<Vec3, TorsoHull::kMaxRings> centre_{};
  std::array<Vec3, TorsoHull::kMaxRings> rise_{};  // from each ring's centre to the next one's
  // The ring plane's axes in model space (the joint's x and z): a point's coordinates in the ring's frame.
  std::array<Vec3, TorsoHull::kMaxRings> x_axis_{}, z_axis_{};
};

}  // namespace coverbal::body
