#include <gtest/gtest.h>

#include <random>

#include "../support/builtin.h"
#include "body/pose.h"

namespace coverbal::body {
namespace {

// An independent forward kinematics: 4x4 double matrices, walking each joint's chain up to the root.
Eigen::Matrix4d chain_transform(const Skeleton& s, const std::vector<Quat>& local, const Vec3& root_t,
                                int j) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int k = j; k >= 0; k = s.parent(k)) {
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    t.block<3, 3>(0, 0) = local[k].cast<double>().toRotationMatrix();
    Eigen::Vector3d o = s.offset(k).cast<double>();
    if (k == 0) o += root_t.cast<double>();
    t.block<3, 1>(0, 3) = o;
    m = t * m;
  }
  return m;
}

TEST(ForwardKinematics, RejectsMismatchedSpans) {
  const Skeleton& s = builtin::skeleton();
  std::vector<Quat> local(s.size() - 1, Quat::Identity());
  std::vector<Transform> model(s.size());
  EXPECT_FALSE(local_to_model(s, local, Vec3::Zero(), model));
  local.resize(s.size(), Quat::Identity());
  std::vector<Transform> short_model(3);
  EXPECT_FALSE(local_to_model(s, local, Vec3::Zero(), short_model));
  EXPECT_TRUE(local_to_model(s, local, Vec3::Zero(), model));
}

TEST(ForwardKinematics, RestPoseGivesRestPositions) {
  const Skeleton& s = builtin::skeleton();
  const Pose pose(s);
  std::vector<Transform> model(s.size());
  ASSERT_TRUE(local_to_model(s, pose, model));
  for (int j = 0; j < s.size(); ++j) {
    EXPECT_LT((model[j].translation - s.rest_positions()[j]).norm(), 1e-6f) << s.name(j);
    EXPECT_LT(rotation_distance(model[j].rotation, Quat::Identity()), 1e-6f);
  }
}

TEST(ForwardKinematics, MatchesAnIndependentMatrixComputation) {
  const Skeleton& s = builtin::skeleton();
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Pose pose(s);
  std::vector<Transform> model(s.size());
  for (int trial = 0; trial < 50; ++trial) {
    for (auto& q : pose.local) q = Quat(1.0f + u(rng), u(rng), u(rng), u(rng)).normalized();
    pose.root_translation = Vec3(u(rng), u(rng), u(rng)) * 0.5f;
    ASSERT_TRUE(local_to_model(s, pose, model));
    for (int j = 0; j < s.size(); ++j) {
      const Eigen::Matrix4d m = chain_transform(s, pose.local, pose.root_translation, j);
      EXPECT_LT((model[j].translation.cast<double>() - m.block<3, 1>(0, 3)).norm(), 2e-5) << s.name(j);
      EXPECT_LT((model[j].rotation.cast<double>().toRotationMatrix() - m.block<3, 3>(0, 0)).norm(), 2e-5);
    }
  }
}

TEST(ForwardKinematics, RangesComposeToTheWholePass) {
  const Skeleton& s = builtin::skeleton();
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Pose pose(s);
  for (auto& q : pose.local) q = Quat(1.0f + u(rng), u(rng), u(rng), u(rng)).normalized();
  std::vector<Transform> whole(s.size()), parts(s.size());
  ASSERT_TRUE(local_to_model(s, pose, whole));
  const int split = s.require("r_sternoclavicular");
  ASSERT_TRUE(local_to_model_range(s, pose.local, pose.root_translation, parts, 0, split));
  ASSERT_TRUE(local_to_model_range(s, pose.local, pose.root_translation, parts, split, s.size()));
  for (int j = 0; j < s.size(); ++j) {
    EXPECT_EQ(whole[j].translation, parts[j].translation);
    EXPECT_EQ(whole[j].rotation.coeffs(), parts[j].rotation.coeffs());
  }
  EXPECT_FALSE(local_to_model_range(s, pose.local, pose.root_translation, parts, 3, 2));
  EXPECT_FALSE(local_to_model_range(s, pose.local, pose.root_translation, parts, 0, s.size() + 1));
}

TEST(ForwardKinematics, WorstViolationFindsTheJoint) {
  const Skeleton& s = builtin::skeleton();
  Pose pose(s);
  EXPECT_EQ(worst_violation(s, pose.local).radians, 0.0f);
  const int elbow = s.require("r_elbow");
  pose.local[elbow] = axis_angle(Vec3(1, 0, 0), 0.5f);  // hyperextension: the wrong way round
  const PoseViolation v = worst_violation(s, pose.local);
  EXPECT_EQ(v.joint, elbow);
  EXPECT_NEAR(v.radians, 0.5f, 1e-4f);
  // A NaN rotation violates every limit: a test that checks poses with worst_violation must not pass it.
  pose.local[elbow] = Quat(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f, 0.0f);
  const PoseViolation n = worst_violation(s, pose.local);
  EXPECT_EQ(n.joint, elbow);
  EXPECT_FALSE(n.radians <= 1e-4f);
}

}  // namespace
}  // namespace coverbal::body
