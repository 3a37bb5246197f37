#include "body/pose.h"

#include <cmath>
#include <limits>

namespace coverbal::body {

bool local_to_model(const Skeleton& skeleton, std::span<const Quat> local, const Vec3& root_translation,
                    std::span<Transform> model) {
  const int n = skeleton.size();
  if (static_cast<int>(local.size()) != n || static_cast<int>(model.size()) != n || n == 0) return false;
  const std::int16_t* parents = skeleton.parents().data();
  const Vec3* offsets = skeleton.offsets().data();
  model[0].rotation = local[0];
  model[0].translation = offsets[0] + root_translation;
  for (int j = 1; j < n; ++j) {
    const Transform& p = model[parents[j]];
    model[j].rotation = p.rotation * local[j];
    model[j].translation = p.translation + p.rotation * offsets[j];
  }
  return true;
}

bool local_to_model_range(const Skeleton& skeleton, std::span<const Quat> local, const Vec3& root_translation,
                          std::span<Transform> model, int first, int last) {
  const int n = skeleton.size();
  if (static_cast<int>(local.size()) != n || static_cast<int>(model.size()) != n || first < 0 || last > n ||
      first > last) {
    return false;
  }
  const std::int16_t* parents = skeleton.parents().data();
  const Vec3* offsets = skeleton.offsets().data();
  int j = first;
  if (j == 0 && last > 0) {
    model[0].rotation = local[0];
    model[0].translation = offsets[0] + root_translation;
    j = 1;
  }
  for (; j < last; ++j) {
    const Transform& p = model[parents[j]];
    model[j].rotation = p.rotation * local[j];
    model[j].translation = p.translation + p.rotation * offsets[j];
  }
  return true;
}

PoseViolation worst_violation(const Skeleton& skeleton, std::span<const Quat> local) {
  PoseViolation worst;
  for (int j = 0; j < skeleton.size() && j < static_cast<int>(local.size()); ++j) {
    const float v = skeleton.violation(j, local[j]);
    // A rotation that is not finite violates every limit.
    if (!std::isfinite(v) || !local[j].coeffs().allFinite())
      return {std::numeric_limits<float>::infinity(), j};
    if (v > worst.radians) worst = {v, j};
  }
  return worst;
}

}  // namespace coverbal::body
