// The avatar: a simple human figure skinned to the 57-joint skeleton, generated from the skeleton and the
// shapes of data/avatar/ (body.json: torso, limbs, hands with separate fingers, head; face.json: lips, brows,
// eyelids and one morph target per face channel). Built once; the GLB writer and the tests read it.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "body/math.h"
#include "body/pose.h"
#include "body/skeleton.h"

namespace coverbal::avatar {

// A named range of vertices (a finger segment, the lips, the left upper lid, ...).
struct MeshPart {
  std::string name;
  std::uint32_t first_vertex = 0;
  std::uint32_t vertex_count = 0;
};

// A triangle mesh in the rest pose (body frame, metres) with linear blend skinning: up to four joints per
// vertex (indices into the skeleton), weights summing to 1. Colours are linear RGB. Triangles wind
// counter-clockwise seen from outside.
struct SkinnedMesh {
  std::vector<body::Vec3> positions;
  std::vector<body::Vec3> normals;
  std::vector<body::Vec3> colors;
  std::vector<std::array<std::uint8_t, 4>> joints;
  std::vector<std::array<float, 4>> weights;
  std::vector<std::uint32_t> indices;
  std::vector<MeshPart> parts;

  int vertex_count() const { return static_cast<int>(positions.size()); }
  const MeshPart* part(std::string_view name) const;  // nullptr if none
};

// A morph target of the face mesh: one position offset per vertex, named after its face channel.
struct MorphTarget {
  std::string name;
  std::vector<body::Vec3> deltas;
};

struct Avatar {
  SkinnedMesh body;                  // everything but the moving parts of the face; no morph targets
  SkinnedMesh face;                  // lips, mouth opening, brows, eyelids
  std::vector<MorphTarget> targets;  // of `face`, in the order of data/avatar/face.json

  int target_index(std::string_view name) const;  // -1 if none
};

// Builds the avatar over `skeleton` from the JSON of body.json and face.json. Throws coverbal::Error naming
// the file and the path on malformed data, unknown keys or joints the skeleton lacks.
Avatar build_avatar(const body::Skeleton& skeleton, std::string_view body_json, std::string_view face_json);
// The avatar of data/avatar/ over `skeleton`.
Avatar build_avatar(const body::Skeleton& skeleton);

// Linear blend skinning of one vertex: the posed position given every joint's model transform
// (body::Transform of local_to_model) and the rest positions of the joints. For tests and tools; the viewer
// skins on the GPU.
body::Vec3 skin_position(const SkinnedMesh& mesh, int vertex, std::span<const body::Transform> model,
                         std::span<const body::Vec3> rest_positions,
                         const body::Vec3& offset = body::Vec3::Zero());

}  // namespace coverbal::avatar
