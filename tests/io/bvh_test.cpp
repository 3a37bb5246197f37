#include "io/bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../support/builtin.h"
#include "../support/bvh_channels.h"
#include "body/pose.h"
#include "common/error.h"

namespace coverbal::io {
namespace {

using body::Quat;
using body::Vec3;

MotionClip random_clip(const body::Skeleton& s, int frames, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  MotionClip clip;
  clip.fps = 60.0f;
  clip.joint_count = s.size();
  for (int f = 0; f < frames; ++f) {
    for (int j = 0; j < s.size(); ++j) {
      // Any rotation, also beyond 90 degrees of the middle Euler angle.
      clip.local_rotations.push_back(Quat(u(rng), u(rng), u(rng), u(rng)).normalized());
    }
    clip.root_translations.push_back(Vec3(u(rng), u(rng), u(rng)) * 0.2f);
  }
  return clip;
}

TEST(Bvh, RoundTripKeepsHierarchyAndMotion) {
  const body::Skeleton& s = builtin::skeleton();
  const MotionClip clip = random_clip(s, 25, 3);
  const BvhFile f = parse_bvh(bvh_text(s, clip));
  ASSERT_EQ(f.joints.size(), static_cast<std::size_t>(s.size()));
  EXPECT_NEAR(f.frame_time, 1.0f / 60.0f, 1e-7f);
  ASSERT_EQ(f.motion.frame_count(), 25);
  // Map the file's joint order to the skeleton's by name.
  std::vector<int> index(f.joints.size());
  for (std::size_t k = 0; k < f.joints.size(); ++k) {
    index[k] = s.find(f.joints[k].name);
    ASSERT_GE(index[k], 0) << f.joints[k].name;
    const BvhJoint& j = f.joints[k];
    if (k == 0) {
      EXPECT_EQ(j.channels.size(), 6u);
      EXPECT_EQ(j.offset, Vec3::Zero());
    } else {
      EXPECT_EQ(j.channels, (std::vector<std::string>{"Zrotation", "Xrotation", "Yrotation"}));
      EXPECT_LT((j.offset - s.offset(index[k])).norm(), 1e-6f);
      EXPECT_EQ(s.name(s.parent(index[k])), f.joints[j.parent].name);
    }
    EXPECT_EQ(j.has_end_site, s.children(index[k]).empty());
  }
  for (int fr = 0; fr < 25; ++fr) {
    const auto in = clip.frame(fr);
    const auto out = f.motion.frame(fr);
    for (std::size_t k = 0; k < f.joints.size(); ++k) {
      // 4 decimals of a degree: within 1e-4 degrees.
      EXPECT_LT(body::rotation_distance(in[index[k]], out[k]), 2e-5f) << f.joints[k].name;
    }
    EXPECT_LT((f.motion.root_translations[fr] - (s.offset(0) + clip.root_translations[fr])).norm(), 1e-6f);
  }
}

TEST(Bvh, PosesFromTheFileGiveTheSameBody) {
  // FK of the pose read back equals FK of the pose written: positions within 0.01 mm.
  const body::Skeleton& s = builtin::skeleton();
  const MotionClip clip = random_clip(s, 3, 9);
  const BvhFile f = parse_bvh(bvh_text(s, clip));
  std::vector<body::Transform> a(s.size()), b(s.size());
  for (int fr = 0; fr < 3; ++fr) {
    std::vector<Quat> read(s.size());
    for (std::size_t k = 0; k < f.joints.size(); ++k) read[s.find(f.joints[k].name)] = f.motion.frame(fr)[k];
    body::local_to_model(s, clip.frame(fr), clip.root_translations[fr], a);
    body::local_to_model(s, read, f.motion.root_translations[fr] - s.offset(0), b);
    for (int j = 0; j < s.size(); ++j) EXPECT_LT((a[j].translation - b[j].translation).norm(), 1e-5f);
  }
}

TEST(Bvh, RejectsMalformedFiles) {
  const body::Skeleton& s = builtin::skeleton();
  MotionClip bad;
  bad.joint_count = 3;
  EXPECT_THROW(bvh_text(s, bad), Error);
  EXPECT_THROW(parse_bvh(""), Error);
  EXPECT_THROW(parse_bvh("HIERARCHY\nROOT a\n{\nOFFSET 0 0 x\n"), Error);
  EXPECT_THROW(parse_bvh("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n}\n"
                         "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2\n"),
               Error);
  EXPECT_THROW(parse_bvh("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n}\n"
                         "MOTION\nFrames: 1\nFrame Time: 0\n1 2 3\n"),
               Error);
  try {
    parse_bvh("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 4 a b c d\n");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 5"), std::string::npos) << e.what();
  }
  // Channel names are checked in the hierarchy: an unknown axis letter, and positions below the root.
  for (const char* channels :
       {"CHANNELS 3 Qposition Xrotation Yrotation", "CHANNELS 3 Zrotation Xrotation Wrotation",
        "CHANNELS 3 Zrot Xrotation Yrotation"}) {
    try {
      parse_bvh(std::string("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\n") + channels +
                "\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3\n");
      ADD_FAILURE() << channels;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("unknown channel"), std::string::npos) << e.what();
    }
  }
  try {
    parse_bvh(
        "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nJOINT b\n{\nOFFSET 0 "
        "1 "
        "0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n}\n}\n"
        "MOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 1 2 3 0 0 0\n");
    ADD_FAILURE() << "a position channel below the root";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("only the root"), std::string::npos) << e.what();
  }
  // A frame count far beyond what the text holds fails on the text, not on a giant allocation.
  EXPECT_THROW(parse_bvh("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n}\n"
                         "MOTION\nFrames: 9999999\nFrame Time: 0.1\n1 2 3\n"),
               Error);
  const BvhFile ok = parse_bvh(
      "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 1 "
      "0\n}\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n90 0 0\n");
  EXPECT_EQ(ok.motion.frame_count(), 1);
  EXPECT_LT((ok.motion.frame(0)[0] * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-6f);
}

TEST(Bvh, RefusesToWriteNonFiniteMotion) {
  const body::Skeleton& s = builtin::skeleton();
  MotionClip clip = random_clip(s, 3, 7);
  EXPECT_NO_THROW(bvh_text(s, clip));
  MotionClip nan_rotation = clip;
  nan_rotation.local_rotations[s.size() + 5] = Quat(std::numeric_limits<float>::quiet_NaN(), 0, 0, 0);
  try {
    bvh_text(s, nan_rotation);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("frame 1, joint '" + s.name(5) + "'"), std::string::npos)
        << e.what();
  }
  MotionClip far = clip;
  far.root_translations[2].x() = std::numeric_limits<float>::infinity();
  EXPECT_THROW(bvh_text(s, far), Error);
  far.root_translations[2].x() = 1e9f;
  EXPECT_THROW(bvh_text(s, far), Error);
}

using test::largest_rotation_step;
using test::rotation_channels;

// A clip of the skeleton at rest but for joint `j`, rotated by rotation(t) over `frames` frames, t in [0, 1].
template <class Rotation>
MotionClip one_joint(const body::Skeleton& s, int j, int frames, Rotation rotation) {
  MotionClip clip;
  clip.fps = 60.0f;
  clip.joint_count = s.size();
  for (int f = 0; f < frames; ++f) {
    for (int k = 0; k < s.size(); ++k)
      clip.local_rotations.push_back(k == j ? rotation(static_cast<float>(f) / (frames - 1))
                                            : Quat::Identity());
    clip.root_translations.push_back(Vec3::Zero());
  }
  return clip;
}

// Flexion about X through 90 degrees (where the principal triple flips z and y by 180), with a little
// twist and deviation: the curves stay continuous, and each frame is still its rotation exactly.
TEST(Bvh, EulerCurvesStayContinuousThroughNinetyDegrees) {
  const body::Skeleton& s = builtin::skeleton();
  const int elbow = s.find("r_elbow");
  const int frames = 121;
  const MotionClip clip = one_joint(s, elbow, frames, [](float t) {
    return Quat(Eigen::AngleAxisf(0.2f * t, Vec3::UnitZ()) * Eigen::AngleAxisf(2.8f * t, Vec3::UnitX()) *
                Eigen::AngleAxisf(0.3f - 0.4f * t, Vec3::UnitY()));
  });
  const std::string text = bvh_text(s, clip);
  // 2.8 rad over 120 frames: 1.34 degrees a frame, so no channel may step by more than a few degrees.
  EXPECT_LT(largest_rotation_step(rotation_channels(text)), 3.0);
  const BvhFile f = parse_bvh(text);
  const int k = [&] {
    for (std::size_t n = 0; n < f.joints.size(); ++n)
      if (f.joints[n].name == "r_elbow") return static_cast<int>(n);
    return -1;
  }();
  ASSERT_GE(k, 0);
  for (int fr = 0; fr < frames; ++fr)
    EXPECT_LT(body::rotation_distance(clip.frame(fr)[elbow], f.motion.frame(fr)[k]), 2e-5f) << fr;
}

// Through gimbal lock (x exactly 90) and a full turn about Z: no jump either.
TEST(Bvh, EulerCurvesStayContinuousThroughGimbalLockAndWholeTurns) {
  const body::Skeleton& s = builtin::skeleton();
  const int j = s.find("l_shoulder");
  const int frames = 241;
  const MotionClip lock = one_joint(s, j, frames, [](float t) {
    return Quat(Eigen::AngleAxisf(1.5707963f, Vec3::UnitX()) * Eigen::AngleAxisf(1.0f * t, Vec3::UnitY()));
  });
  EXPECT_LT(largest_rotation_step(rotation_channels(bvh_text(s, lock))), 1.0);
  const MotionClip turn =
      one_joint(s, j, frames, [](float t) { return Quat(Eigen::AngleAxisf(7.0f * t, Vec3::UnitZ())); });
  const auto rows = rotation_channels(bvh_text(s, turn));
  EXPECT_LT(largest_rotation_step(rows), 2.5);
  // The turn's Z channel goes on past 180 degrees rather than wrapping to -180.
  double z_max = 0.0;
  for (const auto& r : rows)
    for (double v : r) z_max = std::max(z_max, v);
  EXPECT_NEAR(z_max, 7.0 * 180.0 / 3.14159265, 0.01);
}

TEST(Bvh, TextIsDeterministicAndLocaleFree) {
  const body::Skeleton& s = builtin::skeleton();
  const MotionClip clip = random_clip(s, 2, 4);
  const std::string a = bvh_text(s, clip), b = bvh_text(s, clip);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.find(','), std::string::npos);
  EXPECT_NE(a.find("ROOT humanoid_root"), std::string::npos);
  EXPECT_NE(a.find("JOINT r_index3"), std::string::npos);
  EXPECT_EQ(a.find("-0 "), std::string::npos);
}

}  // namespace
}  // namespace coverbal::io
