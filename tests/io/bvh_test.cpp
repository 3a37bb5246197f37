#include "io/bvh.h"

#include <gtest/gtest.h>

#include <random>

#include "../support/builtin.h"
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
