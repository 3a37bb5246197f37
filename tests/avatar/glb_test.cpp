// The GLB writer: what Blender or three.js will find in animation.glb, read back with tinygltf.
#include "avatar/glb.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "../support/builtin.h"
#include "common/error.h"

namespace coverbal::avatar {
namespace {

using body::Quat;
using body::Skeleton;
using body::Vec3;
namespace fs = std::filesystem;

const Skeleton& skel() { return builtin::skeleton(); }

// A clip of `frames` frames: the right elbow bending from 0 to 90 degrees, the root rising 1 cm.
io::MotionClip elbow_clip(int frames) {
  io::MotionClip m;
  m.fps = 30.0f;
  m.joint_count = skel().size();
  const int elbow = skel().require("r_elbow");
  for (int f = 0; f < frames; ++f) {
    for (int j = 0; j < skel().size(); ++j) {
      const float t = frames > 1 ? static_cast<float>(f) / (frames - 1) : 0.0f;
      m.local_rotations.push_back(j == elbow ? skel().hinge(elbow).rotation(t * 90.0f * body::kDegToRad)
                                             : Quat::Identity());
    }
    m.root_translations.push_back(Vec3(0, 0.01f * static_cast<float>(f) / frames, 0));
  }
  return m;
}

io::FaceClip blink_clip(int frames) {
  io::FaceClip c;
  c.fps = 30.0f;
  c.channels = {"blink", "viseme_aa"};
  for (int f = 0; f < frames; ++f) c.weights.insert(c.weights.end(), {f == frames / 2 ? 1.0f : 0.0f, 0.25f});
  return c;
}

tinygltf::Model load(const std::vector<std::uint8_t>& bytes) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  EXPECT_TRUE(
      loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size())))
      << err;
  EXPECT_TRUE(err.empty()) << err;
  return model;
}

// The floats of accessor a (tightly packed, as the writer lays them out).
std::vector<float> floats(const tinygltf::Model& m, int a) {
  const auto& acc = m.accessors[a];
  const auto& view = m.bufferViews[acc.bufferView];
  const int comps = tinygltf::GetNumComponentsInType(acc.type);
  std::vector<float> out(acc.count * comps);
  std::memcpy(out.data(), m.buffers[view.buffer].data.data() + view.byteOffset + acc.byteOffset,
              out.size() * 4);
  return out;
}

const tinygltf::AnimationChannel* channel(const tinygltf::Model& m, int node, const std::string& path) {
  for (const auto& c : m.animations[0].channels) {
    if (c.target_node == node && c.target_path == path) return &c;
  }
  return nullptr;
}

TEST(Glb, RejectsClipsThatDoNotFit) {
  const Avatar& a = builtin::avatar();
  const io::FaceClip face = blink_clip(4);
  io::MotionClip m = elbow_clip(4);
  EXPECT_NO_THROW(glb_bytes(skel(), a, m, face));
  io::MotionClip bad = m;
  bad.joint_count = 56;
  EXPECT_THROW(glb_bytes(skel(), a, bad, face), Error);
  bad = m;
  bad.local_rotations.clear();
  EXPECT_THROW(glb_bytes(skel(), a, bad, face), Error);  // no frames
  bad = m;
  bad.local_rotations.pop_back();
  EXPECT_THROW(glb_bytes(skel(), a, bad, face), Error);  // a partial frame
  bad = m;
  bad.fps = 0.0f;
  EXPECT_THROW(glb_bytes(skel(), a, bad, face), Error);
  bad = m;
  bad.local_rotations[7].coeffs() *= 3.0f;
  EXPECT_THROW(glb_bytes(skel(), a, bad, face), Error);  // not a rotation
  bad = m;
  bad.local_rotations[9].x() = std::nanf("");
  EXPECT_THROW(glb_bytes(skel(), a, bad, face), Error);
  bad = m;
  bad.root_translations.pop_back();
  EXPECT_THROW(glb_bytes(skel(), a, bad, face), Error);
  io::FaceClip f = face;
  f.channels[1] = "viseme_xx";
  EXPECT_THROW(glb_bytes(skel(), a, m, f), Error);
  f = face;
  f.channels[1] = "blink";
  EXPECT_THROW(glb_bytes(skel(), a, m, f), Error);  // twice
  f = face;
  f.weights[3] = 1.5f;
  EXPECT_THROW(glb_bytes(skel(), a, m, f), Error);
  f = face;
  f.weights.pop_back();
  EXPECT_THROW(glb_bytes(skel(), a, m, f), Error);
  f = face;
  f.fps = -1.0f;
  EXPECT_THROW(glb_bytes(skel(), a, m, f), Error);
}

TEST(Glb, HoldsTheSkinnedAvatarAndItsAnimation) {
  const Avatar& a = builtin::avatar();
  const io::MotionClip motion = elbow_clip(5);
  const tinygltf::Model m = load(glb_bytes(skel(), a, motion, blink_clip(5)));
  ASSERT_EQ(m.skins.size(), 1u);
  const auto& skin = m.skins[0];
  ASSERT_EQ(static_cast<int>(skin.joints.size()), skel().size());
  const std::vector<float> ibm = floats(m, skin.inverseBindMatrices);
  for (int j = 0; j < skel().size(); ++j) {
    const auto& node = m.nodes[skin.joints[j]];
    EXPECT_EQ(node.name, skel().name(j));
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(node.translation[c], skel().offset(j)[c]);
    // The inverse bind matrix undoes the rest position.
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(ibm[j * 16 + 12 + c], -skel().rest_positions()[j][c]);
    if (skel().parent(j) >= 0) {
      const auto& kids = m.nodes[skin.joints[skel().parent(j)]].children;
      EXPECT_NE(std::find(kids.begin(), kids.end(), skin.joints[j]), kids.end()) << skel().name(j);
    }
  }
  ASSERT_EQ(m.meshes.size(), 2u);
  const auto& face = m.meshes[1];
  ASSERT_EQ(face.primitives[0].targets.size(), a.targets.size());
  const auto& names = face.extras.Get("targetNames");
  ASSERT_TRUE(names.IsArray());
  ASSERT_EQ(names.ArrayLen(), a.targets.size());
  for (std::size_t t = 0; t < a.targets.size(); ++t)
    EXPECT_EQ(names.Get(static_cast<int>(t)).Get<std::string>(), a.targets[t].name);
  EXPECT_EQ(m.accessors[m.meshes[0].primitives[0].attributes.at("POSITION")].count,
            static_cast<std::size_t>(a.body.vertex_count()));

  ASSERT_EQ(m.animations.size(), 1u);
  // A rotation channel for every joint, the root's translation, the face's weights.
  EXPECT_EQ(m.animations[0].channels.size(), static_cast<std::size_t>(skel().size()) + 2);
  const int elbow = skel().require("r_elbow");
  const auto* rot = channel(m, skin.joints[elbow], "rotation");
  ASSERT_NE(rot, nullptr);
  const auto& sampler = m.animations[0].samplers[rot->sampler];
  const std::vector<float> t = floats(m, sampler.input), q = floats(m, sampler.output);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_FLOAT_EQ(t[4], 4.0f / 30.0f);
  for (int f = 0; f < 5; ++f) {
    const Quat expected = motion.frame(f)[elbow];
    const Quat got(q[f * 4 + 3], q[f * 4], q[f * 4 + 1], q[f * 4 + 2]);  // glTF stores x, y, z, w
    EXPECT_LT(body::rotation_distance(expected, got), 1e-5f);
  }
  const auto* tr = channel(m, skin.joints[0], "translation");
  ASSERT_NE(tr, nullptr);
  const std::vector<float> root = floats(m, m.animations[0].samplers[tr->sampler].output);
  EXPECT_NEAR(root[4 * 3 + 1], skel().offset(0).y() + 0.008f, 1e-6f);

  const int face_node = static_cast<int>(m.nodes.size()) - 1;
  EXPECT_EQ(m.nodes[face_node].mesh, 1);
  const auto* wch = channel(m, face_node, "weights");
  ASSERT_NE(wch, nullptr);
  const std::vector<float> w = floats(m, m.animations[0].samplers[wch->sampler].output);
  const std::size_t k = a.targets.size();
  ASSERT_EQ(w.size(), 5 * k);
  const int blink = a.target_index("blink"), aa = a.target_index("viseme_aa"),
            sil = a.target_index("viseme_sil");
  EXPECT_FLOAT_EQ(w[2 * k + blink], 1.0f);
  EXPECT_FLOAT_EQ(w[1 * k + blink], 0.0f);
  EXPECT_FLOAT_EQ(w[3 * k + aa], 0.25f);
  EXPECT_FLOAT_EQ(w[3 * k + sil], 0.0f);  // channels the clip lacks stay 0
}

TEST(Glb, FaceClockMayDifferFromTheBody) {
  io::FaceClip face = blink_clip(3);
  face.fps = 10.0f;
  const tinygltf::Model m = load(glb_bytes(skel(), builtin::avatar(), elbow_clip(6), face));
  const auto* wch = channel(m, static_cast<int>(m.nodes.size()) - 1, "weights");
  ASSERT_NE(wch, nullptr);
  const std::vector<float> t = floats(m, m.animations[0].samplers[wch->sampler].input);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_FLOAT_EQ(t[2], 0.2f);
  // No face clip: no weights channel.
  const tinygltf::Model bare = load(glb_bytes(skel(), builtin::avatar(), elbow_clip(2), io::FaceClip{}));
  EXPECT_EQ(bare.animations[0].channels.size(), static_cast<std::size_t>(skel().size()) + 1);
}

TEST(Glb, WritesAtomically) {
  const fs::path dir = fs::path(COVERBAL_BINARY_DIR) / "glb_test_out";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "animation.glb";
  write_glb(file, skel(), elbow_clip(3), blink_clip(3));
  ASSERT_TRUE(fs::exists(file));
  const auto size = fs::file_size(file);
  char magic[4] = {};
  std::ifstream(file, std::ios::binary).read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), "glTF");
  // A clip that does not fit leaves the earlier file as it was and nothing else behind.
  io::MotionClip bad = elbow_clip(3);
  bad.joint_count = 3;
  EXPECT_THROW(write_glb(file, skel(), bad, blink_clip(3)), Error);
  EXPECT_EQ(fs::file_size(file), size);
  EXPECT_THROW(write_glb(dir / "missing" / "a.glb", skel(), elbow_clip(3), blink_clip(3)), Error);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace coverbal::avatar
