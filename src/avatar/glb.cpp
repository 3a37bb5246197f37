#include "avatar/glb.h"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <string>

#include "common/error.h"
#include "io/atomic_file.h"

namespace coverbal::avatar {

namespace {

using body::Quat;
using body::Vec3;

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

// Appends typed arrays to the one binary buffer, one buffer view and accessor each.
class BufferWriter {
 public:
  explicit BufferWriter(tinygltf::Model* model) : m_(model) { m_->buffers.emplace_back(); }

  int view(const void* data, std::size_t bytes, int target) {
    auto& buf = m_->buffers[0].data;
    while (buf.size() % 4 != 0) buf.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = buf.size();
    v.byteLength = bytes;
    if (target != 0) v.target = target;
    const auto* p = static_cast<const std::uint8_t*>(data);
    buf.insert(buf.end(), p, p + bytes);
    m_->bufferViews.push_back(v);
    return static_cast<int>(m_->bufferViews.size()) - 1;
  }

  // An accessor over `count` elements of `components` floats each; min/max when asked (POSITION and
  // animation inputs need them).
  int floats(const std::vector<float>& data, int components, int type, bool bounds, int target = 0) {
    const std::size_t count = data.size() / components;
    tinygltf::Accessor a;
    a.bufferView = view(data.data(), data.size() * sizeof(float), target);
    a.componentType = kFloat;
    a.count = count;
    a.type = type;
    if (bounds && count > 0) {
      a.minValues.assign(components, std::numeric_limits<double>::max());
      a.maxValues.assign(components, std::numeric_limits<double>::lowest());
      for (std::size_t i = 0; i < count; ++i) {
        for (int c = 0; c < components; ++c) {
          const double v = data[i * components + c];
          a.minValues[c] = std::min(a.minValues[c], v);
          a.maxValues[c] = std::max(a.maxValues[c], v);
        }
      }
    }
    m_->accessors.push_back(a);
    return static_cast<int>(m_->accessors.size()) - 1;
  }

  template <class T>
  int integers(const std::vector<T>& data, int component_type, int type, std::size_t count, int target) {
    tinygltf::Accessor a;
    a.bufferView = view(data.data(), data.size() * sizeof(T), target);
    a.componentType = component_type;
    a.count = count;
    a.type = type;
    m_->accessors.push_back(a);
    return static_cast<int>(m_->accessors.size()) - 1;
  }

 private:
  tinygltf::Model* m_;
};

std::vector<float> flat(const std::vector<Vec3>& v) {
  std::vector<float> out;
  out.reserve(v.size() * 3);
  for (const auto& p : v) out.insert(out.end(), {p.x(), p.y(), p.z()});
  return out;
}

// The primitive's vertex attributes and indices; `targets` become its morph targets.
tinygltf::Primitive primitive(BufferWriter& w, const SkinnedMesh& mesh,
                              const std::vector<MorphTarget>& targets, int material) {
  tinygltf::Primitive p;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  p.material = material;
  p.attributes["POSITION"] =
      w.floats(flat(mesh.positions), 3, TINYGLTF_TYPE_VEC3, true, TINYGLTF_TARGET_ARRAY_BUFFER);
  p.attributes["NORMAL"] =
      w.floats(flat(mesh.normals), 3, TINYGLTF_TYPE_VEC3, false, TINYGLTF_TARGET_ARRAY_BUFFER);
  p.attributes["COLOR_0"] =
      w.floats(flat(mesh.colors), 3, TINYGLTF_TYPE_VEC3, false, TINYGLTF_TARGET_ARRAY_BUFFER);
  std::vector<std::uint8_t> joints;
  std::vector<float> weights;
  for (std::size_t v = 0; v < mesh.joints.size(); ++v) {
    for (int k = 0; k < 4; ++k) {
      // glTF wants unused influences as joint 0, weight 0.
      joints.push_back(mesh.weights[v][k] > 0.0f ? mesh.joints[v][k] : 0);
      weights.push_back(mesh.weights[v][k]);
    }
  }
  p.attributes["JOINTS_0"] = w.integers(joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4,
                                        mesh.joints.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
  p.attributes["WEIGHTS_0"] = w.floats(weights, 4, TINYGLTF_TYPE_VEC4, false, TINYGLTF_TARGET_ARRAY_BUFFER);
  if (mesh.positions.size() <= 65535) {
    std::vector<std::uint16_t> idx(mesh.indices.begin(), mesh.indices.end());
    p.indices = w.integers(idx, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, idx.size(),
                           TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  } else {
    p.indices = w.integers(mesh.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                           mesh.indices.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  }
  for (const auto& t : targets) {
    p.targets.push_back(
        {{"POSITION", w.floats(flat(t.deltas), 3, TINYGLTF_TYPE_VEC3, true, TINYGLTF_TARGET_ARRAY_BUFFER)}});
  }
  return p;
}

void check_mesh(const SkinnedMesh& mesh, const body::Skeleton& skeleton, const char* name) {
  for (std::size_t v = 0; v < mesh.joints.size(); ++v) {
    for (int k = 0; k < 4; ++k) {
      if (mesh.weights[v][k] > 0.0f && mesh.joints[v][k] >= skeleton.size()) {
        throw Error(std::string("glb: the avatar's ") + name + " mesh names joint " +
                    std::to_string(mesh.joints[v][k]) + ", beyond the skeleton's " +
                    std::to_string(skeleton.size()));
      }
    }
  }
}

void check_motion(const body::Skeleton& skeleton, const io::MotionClip& motion) {
  if (!(motion.fps > 0.0f) || !std::isfinite(motion.fps))
    throw Error("glb: the motion's frame rate must be positive");
  if (motion.joint_count != skeleton.size()) {
    throw Error("glb: the motion has " + std::to_string(motion.joint_count) + " joints, the skeleton " +
                std::to_string(skeleton.size()));
  }
  const int frames = motion.frame_count();
  if (frames < 1 || motion.local_rotations.size() != static_cast<std::size_t>(frames) * motion.joint_count) {
    throw Error("glb: the motion needs whole frames of " + std::to_string(motion.joint_count) +
                " rotations, at least one");
  }
  if (!motion.root_translations.empty() &&
      motion.root_translations.size() != static_cast<std::size_t>(frames)) {
    throw Error("glb: the motion has " + std::to_string(motion.root_translations.size()) +
                " root translations for " + std::to_string(frames) + " frames");
  }
  for (std::size_t i = 0; i < motion.local_rotations.size(); ++i) {
    const float n = motion.local_rotations[i].norm();
    if (!std::isfinite(n) || std::abs(n - 1.0f) > 1e-2f) {
      throw Error("glb: frame " + std::to_string(i / motion.joint_count) + ", joint " +
                  skeleton.name(static_cast<int>(i % motion.joint_count)) + ": not a unit quaternion");
    }
  }
  for (std::size_t f = 0; f < motion.root_translations.size(); ++f) {
    if (!motion.root_translations[f].allFinite()) {
      throw Error("glb: frame " + std::to_string(f) + ": the root translation is not finite");
    }
  }
}

// Face channel c -> morph target index, checking the clip.
std::vector<int> face_targets(const Avatar& avatar, const io::FaceClip& face) {
  std::vector<int> target_of;
  if (face.channels.empty()) {
    if (!face.weights.empty()) throw Error("glb: the face clip has weights but no channels");
    return target_of;
  }
  if (!(face.fps > 0.0f) || !std::isfinite(face.fps))
    throw Error("glb: the face clip's frame rate must be positive");
  if (face.weights.size() % face.channels.size() != 0) {
    throw Error("glb: the face clip's weights are not whole frames of " +
                std::to_string(face.channels.size()));
  }
  for (std::size_t c = 0; c < face.channels.size(); ++c) {
    const int t = avatar.target_index(face.channels[c]);
    if (t < 0) throw Error("glb: the avatar has no morph target for face channel '" + face.channels[c] + "'");
    for (std::size_t d = 0; d < c; ++d) {
      if (face.channels[d] == face.channels[c])
        throw Error("glb: face channel '" + face.channels[c] + "' appears twice");
    }
    target_of.push_back(t);
  }
  for (std::size_t i = 0; i < face.weights.size(); ++i) {
    const float w = face.weights[i];
    if (!std::isfinite(w) || w < -1e-3f || w > 1.0f + 1e-3f) {
      throw Error("glb: face channel '" + face.channels[i % face.channels.size()] + "', frame " +
                  std::to_string(i / face.channels.size()) + ": weight " + std::to_string(w) +
                  " outside [0, 1]");
    }
  }
  return target_of;
}

std::vector<float> times(int frames, float fps) {
  std::vector<float> t(frames);
  for (int f = 0; f < frames; ++f) t[f] = static_cast<float>(static_cast<double>(f) / fps);
  return t;
}

}  // namespace

std::vector<std::uint8_t> glb_bytes(const body::Skeleton& skeleton, const Avatar& avatar,
                                    const io::MotionClip& motion, const io::FaceClip& face) {
  check_motion(skeleton, motion);
  check_mesh(avatar.body, skeleton, "body");
  check_mesh(avatar.face, skeleton, "face");
  const std::vector<int> target_of = face_targets(avatar, face);
  const int n = skeleton.size();
  const int frames = motion.frame_count();

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "coverbal";
  BufferWriter w(&model);

  tinygltf::Material material;
  material.name = "avatar";
  material.pbrMetallicRoughness.baseColorFactor = {1, 1, 1, 1};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.8;
  model.materials.push_back(material);

  // Joint nodes: node j is joint j, at its rest offset (every rest rotation is the identity).
  for (int j = 0; j < n; ++j) {
    tinygltf::Node node;
    node.name = skeleton.name(j);
    const Vec3& o = skeleton.offset(j);
    node.translation = {o.x(), o.y(), o.z()};
    for (int c : skeleton.children(j)) node.children.push_back(c);
    model.nodes.push_back(node);
  }

  tinygltf::Skin skin;
  skin.name = "coverbal";
  skin.skeleton = 0;
  std::vector<float> inverse_bind;
  for (int j = 0; j < n; ++j) {
    skin.joints.push_back(j);
    const Vec3& p = skeleton.rest_positions()[j];
    // Column-major translation by -p.
    inverse_bind.insert(inverse_bind.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -p.x(), -p.y(), -p.z(), 1});
  }
  skin.inverseBindMatrices = w.floats(inverse_bind, 16, TINYGLTF_TYPE_MAT4, false);
  model.skins.push_back(skin);

  tinygltf::Mesh body_mesh;
  body_mesh.name = "avatar_body";
  body_mesh.primitives.push_back(primitive(w, avatar.body, {}, 0));
  model.meshes.push_back(body_mesh);

  tinygltf::Mesh face_mesh;
  face_mesh.name = "avatar_face";
  face_mesh.primitives.push_back(primitive(w, avatar.face, avatar.targets, 0));
  face_mesh.weights.assign(avatar.targets.size(), 0.0);
  tinygltf::Value::Array names;
  for (const auto& t : avatar.targets) names.emplace_back(t.name);
  face_mesh.extras = tinygltf::Value(tinygltf::Value::Object{{"targetNames", tinygltf::Value(names)}});
  model.meshes.push_back(face_mesh);

  // Skinned meshes at the scene root, beside the skeleton (their own transforms are ignored).
  const int body_node = static_cast<int>(model.nodes.size());
  for (int m = 0; m < 2; ++m) {
    tinygltf::Node node;
    node.name = m == 0 ? "avatar_body" : "avatar_face";
    node.mesh = m;
    node.skin = 0;
    model.nodes.push_back(node);
  }

  tinygltf::Animation anim;
  anim.name = "utterance";
  const int time_accessor = w.floats(times(frames, motion.fps), 1, TINYGLTF_TYPE_SCALAR, true);
  auto channel = [&](int input, int output, int node, const char* path) {
    tinygltf::AnimationSampler s;
    s.input = input;
    s.output = output;
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel c;
    c.sampler = static_cast<int>(anim.samplers.size()) - 1;
    c.target_node = node;
    c.target_path = path;
    anim.channels.push_back(c);
  };
  for (int j = 0; j < n; ++j) {
    std::vector<float> q;
    q.reserve(static_cast<std::size_t>(frames) * 4);
    Quat previous = Quat::Identity();
    for (int f = 0; f < frames; ++f) {
      Quat r = motion.frame(f)[j].normalized();
      // The same hemisphere as the frame before, so interpolating between frames takes the short way.
      if (f > 0 && r.dot(previous) < 0.0f) r.coeffs() = -r.coeffs();
      previous = r;
      q.insert(q.end(), {r.x(), r.y(), r.z(), r.w()});
    }
    channel(time_accessor, w.floats(q, 4, TINYGLTF_TYPE_VEC4, false), j, "rotation");
  }
  if (!motion.root_translations.empty()) {
    std::vector<Vec3> t;
    for (const Vec3& d : motion.root_translations) t.push_back(skeleton.offset(0) + d);
    channel(time_accessor, w.floats(flat(t), 3, TINYGLTF_TYPE_VEC3, false), 0, "translation");
  }
  if (!target_of.empty() && face.frame_count() > 0) {
    const int face_frames = face.frame_count();
    const std::size_t k = avatar.targets.size(), channels = face.channels.size();
    std::vector<float> weights(static_cast<std::size_t>(face_frames) * k, 0.0f);
    for (int f = 0; f < face_frames; ++f) {
      for (std::size_t c = 0; c < channels; ++c) {
        weights[f * k + target_of[c]] = std::clamp(face.weights[f * channels + c], 0.0f, 1.0f);
      }
    }
    const bool same_clock = face_frames == frames && face.fps == motion.fps;
    const int input =
        same_clock ? time_accessor : w.floats(times(face_frames, face.fps), 1, TINYGLTF_TYPE_SCALAR, true);
    channel(input, w.floats(weights, 1, TINYGLTF_TYPE_SCALAR, false), body_node + 1, "weights");
  }
  model.animations.push_back(anim);

  tinygltf::Scene scene;
  scene.name = "coverbal";
  scene.nodes = {0, body_node, body_node + 1};
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  // The BIN chunk is padded to 4 bytes; declare the buffer at that length.
  auto& buf = model.buffers[0].data;
  while (buf.size() % 4 != 0) buf.push_back(0);

  std::ostringstream out;
  tinygltf::TinyGLTF gltf;
  if (!gltf.WriteGltfSceneToStream(&model, out, false, true))
    throw Error("glb: tinygltf could not serialize the model");
  const std::string s = out.str();
  return std::vector<std::uint8_t>(s.begin(), s.end());
}

void write_glb(const std::filesystem::path& path, const body::Skeleton& skeleton, const Avatar& avatar,
               const io::MotionClip& motion, const io::FaceClip& face) {
  const std::vector<std::uint8_t> bytes = glb_bytes(skeleton, avatar, motion, face);
  io::write_file_atomically(path,
                            std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void write_glb(const std::filesystem::path& path, const body::Skeleton& skeleton,
               const io::MotionClip& motion, const io::FaceClip& face) {
  write_glb(path, skeleton, build_avatar(skeleton), motion, face);
}

}  // namespace coverbal::avatar
