// The avatar mesh: skinned to the skeleton, fingers apart, a face whose morph targets do what they say.
#include "avatar/avatar.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/builtin.h"
#include "../support/json_mutations.h"
#include "body/pose.h"
#include "common/embedded_data.h"
#include "common/error.h"

namespace coverbal::avatar {
namespace {

using body::Quat;
using body::Skeleton;
using body::Vec3;

const Skeleton& skel() { return builtin::skeleton(); }

// The joint carrying most of a vertex's weight.
int dominant_joint(const SkinnedMesh& m, int v) {
  int best = 0;
  for (int k = 1; k < 4; ++k) {
    if (m.weights[v][k] > m.weights[v][best]) best = k;
  }
  return m.joints[v][best];
}

TEST(Avatar, RejectsBadData) {
  const std::string face(data::file("avatar/face.json"));
  const std::string body(data::file("avatar/body.json"));
  EXPECT_THROW(build_avatar(skel(), "{", face), Error);
  EXPECT_THROW(build_avatar(skel(), body, "[]"), Error);
  std::string unknown_joint = body;
  unknown_joint.replace(unknown_joint.find("\"{s}_hip\""), 9, "\"{s}_hipp\"");
  try {
    build_avatar(skel(), unknown_joint, face);
    FAIL() << "an unknown joint was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("l_hipp"), std::string::npos) << e.what();
  }
  std::string unknown_param = face;
  unknown_param.replace(unknown_param.find("\"press\": 1.0"), 12, "\"squeeze\": 1");
  EXPECT_THROW(build_avatar(skel(), body, unknown_param), Error);
  std::string twice = face;
  twice.replace(twice.find("\"viseme_PP\""), 11, "\"viseme_sil\"");
  EXPECT_THROW(build_avatar(skel(), body, twice), Error);
}

TEST(Avatar, SkinWeightsAreNormalizedAndNameRealJoints) {
  const Avatar& a = builtin::avatar();
  for (const SkinnedMesh* m : {&a.body, &a.face}) {
    ASSERT_GT(m->vertex_count(), 0);
    ASSERT_EQ(m->normals.size(), m->positions.size());
    ASSERT_EQ(m->indices.size() % 3, 0u);
    for (int v = 0; v < m->vertex_count(); ++v) {
      float sum = 0;
      for (int k = 0; k < 4; ++k) {
        EXPECT_GE(m->weights[v][k], 0.0f);
        EXPECT_LT(m->joints[v][k], skel().size());
        sum += m->weights[v][k];
      }
      EXPECT_NEAR(sum, 1.0f, 1e-5f);
      EXPECT_NEAR(m->normals[v].norm(), 1.0f, 1e-4f);
    }
    for (std::uint32_t i : m->indices) EXPECT_LT(i, static_cast<std::uint32_t>(m->vertex_count()));
  }
}

// Every bone of the arms, hands, legs, spine and head moves some of the surface.
TEST(Avatar, EveryMovingJointCarriesSurface) {
  const Avatar& a = builtin::avatar();
  std::vector<int> count(skel().size(), 0);
  for (const SkinnedMesh* m : {&a.body, &a.face}) {
    for (int v = 0; v < m->vertex_count(); ++v) ++count[dominant_joint(*m, v)];
  }
  for (int j = 0; j < skel().size(); ++j) {
    const std::string& n = skel().name(j);
    if (n == "humanoid_root" || n == "vl3" || n == "vt10" || n == "vt6") continue;  // covered by blends
    EXPECT_GT(count[j], 0) << n;
  }
}

// Normals point away from the inside: outward from each capsule's own joint axis on average.
TEST(Avatar, TrianglesFaceOutwards) {
  const Avatar& a = builtin::avatar();
  const SkinnedMesh& m = a.body;
  for (const char* name : {"torso", "r_shoulder>r_elbow", "r_index2>r_index3", "l_ankle>end", "cranium"}) {
    const MeshPart* p = m.part(name);
    ASSERT_NE(p, nullptr) << name;
    Vec3 c = Vec3::Zero();
    for (std::uint32_t v = p->first_vertex; v < p->first_vertex + p->vertex_count; ++v) c += m.positions[v];
    c /= static_cast<float>(p->vertex_count);
    int outward = 0;
    for (std::uint32_t v = p->first_vertex; v < p->first_vertex + p->vertex_count; ++v) {
      outward += m.normals[v].dot(m.positions[v] - c) > 0.0f ? 1 : -1;
    }
    EXPECT_GT(outward, static_cast<int>(p->vertex_count) * 8 / 10) << name;
  }
}

TEST(Avatar, TheShirtsHemIsALevelEdge) {
  // Where the shirt meets the trousers, no triangle blends the two colours (a blend along the triangles'
  // diagonals is what made the hem jagged), and the shirt's lowest vertices lie at one height at rest.
  const SkinnedMesh& m = builtin::avatar().body;
  const MeshPart* p = m.part("torso");
  ASSERT_NE(p, nullptr);
  const std::uint32_t first = p->first_vertex, end = p->first_vertex + p->vertex_count;
  const Vec3 trousers = m.colors[first];  // the bottom pole's
  int triangles = 0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    if (a < first || a >= end) continue;
    ++triangles;
    EXPECT_TRUE(m.colors[a] == m.colors[b] && m.colors[b] == m.colors[c]) << "triangle " << t / 3;
  }
  EXPECT_GT(triangles, 1000);
  float low = 1e9f, high = -1e9f, trousers_top = -1e9f;
  for (std::uint32_t v = first; v < end; ++v) {
    const float y = m.positions[v].y();
    if (m.colors[v] == trousers) {
      trousers_top = std::max(trousers_top, y);
    } else {
      low = std::min(low, y);
    }
  }
  for (std::uint32_t v = first; v < end; ++v) {
    if (!(m.colors[v] == trousers) && m.positions[v].y() < low + 0.01f)
      high = std::max(high, m.positions[v].y());
  }
  EXPECT_LT(high - low, 1e-4f);           // the shirt's lowest ring is level
  EXPECT_NEAR(trousers_top, low, 1e-4f);  // and meets the trousers' top there
  // Rings about every 2 cm up the torso: no gap over 2 cm between the heights of its ring vertices (the
  // closing poles, its first and last vertex, apart).
  std::vector<float> heights;
  for (std::uint32_t v = first + 1; v + 1 < end; ++v) heights.push_back(m.positions[v].y());
  std::sort(heights.begin(), heights.end());
  for (std::size_t i = 1; i < heights.size(); ++i) EXPECT_LE(heights[i] - heights[i - 1], 0.0201f) << i;
}

// Hand shapes show only if fingers are apart: at rest no point of one finger lies within 1 mm of the next.
TEST(Avatar, FingersAreSeparate) {
  const SkinnedMesh& m = builtin::avatar().body;
  const char* fingers[] = {"index", "middle", "ring", "pinky"};
  for (const char* side : {"l", "r"}) {
    for (int f = 0; f + 1 < 4; ++f) {
      float nearest = 1.0f;
      for (int seg = 1; seg <= 3; ++seg) {
        const std::string a = std::string(side) + "_" + fingers[f] + std::to_string(seg);
        const std::string b = std::string(side) + "_" + fingers[f + 1] + std::to_string(seg);
        const std::string end_a =
            seg < 3 ? std::string(side) + "_" + fingers[f] + std::to_string(seg + 1) : "end";
        const std::string end_b =
            seg < 3 ? std::string(side) + "_" + fingers[f + 1] + std::to_string(seg + 1) : "end";
        const MeshPart* pa = m.part(a + ">" + end_a);
        const MeshPart* pb = m.part(b + ">" + end_b);
        ASSERT_TRUE(pa && pb) << a << " " << b;
        for (std::uint32_t i = pa->first_vertex; i < pa->first_vertex + pa->vertex_count; ++i) {
          for (std::uint32_t k = pb->first_vertex; k < pb->first_vertex + pb->vertex_count; ++k) {
            nearest = std::min(nearest, (m.positions[i] - m.positions[k]).norm());
          }
        }
      }
      EXPECT_GT(nearest, 0.001f) << side << " " << fingers[f] << "/" << fingers[f + 1];
    }
  }
}

// Skinning carries the surface with the bones: with the right elbow bent 90 degrees, the fingertips' surface
// follows the wrist, and the left hand stays where it was.
TEST(Avatar, SkinningFollowsTheBones) {
  const Skeleton& s = skel();
  const SkinnedMesh& m = builtin::avatar().body;
  body::Pose pose(s);
  const int elbow = s.require("r_elbow");
  pose.local[elbow] = s.hinge(elbow).rotation(90.0f * body::kDegToRad);
  ASSERT_TRUE(s.within_limits(elbow, pose.local[elbow]));
  std::vector<body::Transform> model(s.size());
  ASSERT_TRUE(body::local_to_model(s, pose, model));
  const MeshPart* tip = m.part("r_middle3>end");
  const MeshPart* left = m.part("l_middle3>end");
  ASSERT_TRUE(tip && left);
  const int wrist = s.require("r_wrist");
  for (std::uint32_t v = tip->first_vertex; v < tip->first_vertex + tip->vertex_count; ++v) {
    const Vec3 posed = skin_position(m, static_cast<int>(v), model, s.rest_positions());
    const Vec3 rest_from_wrist = m.positions[v] - s.rest_positions()[wrist];
    const Vec3 posed_from_wrist = model[wrist].rotation.conjugate() * (posed - model[wrist].translation);
    EXPECT_NEAR((posed_from_wrist - rest_from_wrist).norm(), 0.0f, 0.03f);
    // The forearm now points forward: the fingertips moved forward by more than 20 cm.
    EXPECT_GT(posed.z() - m.positions[v].z(), 0.2f);
  }
  for (std::uint32_t v = left->first_vertex; v < left->first_vertex + left->vertex_count; ++v) {
    EXPECT_NEAR((skin_position(m, static_cast<int>(v), model, s.rest_positions()) - m.positions[v]).norm(),
                0.0f, 1e-5f);
  }
}

TEST(Avatar, FigureIsHumanSized) {
  const SkinnedMesh& m = builtin::avatar().body;
  Vec3 lo = Vec3::Constant(1e9f), hi = Vec3::Constant(-1e9f);
  for (const Vec3& p : m.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_NEAR(hi.y() - lo.y(), skel().height(), 0.05f);  // head top to soles
  EXPECT_NEAR(lo.y(), 0.0f, 0.03f);                      // standing on the floor
  EXPECT_GT(hi.z(), 0.1f);                               // the feet and nose point forward (+z)
  EXPECT_NEAR(hi.x(), -lo.x(), 1e-3f);                   // left-right symmetric
}

const char* const kChannels[] = {
    "viseme_sil", "viseme_PP", "viseme_FF", "viseme_TH", "viseme_DD", "viseme_kk", "viseme_CH", "viseme_SS",
    "viseme_nn",  "viseme_RR", "viseme_aa", "viseme_E",  "viseme_ih", "viseme_oh", "viseme_ou", "brow_up",
    "brow_down",  "blink",     "happy",     "sad",       "angry",     "surprised"};

TEST(Face, HasOneTargetPerFaceChannel) {
  const Avatar& a = builtin::avatar();
  ASSERT_EQ(a.targets.size(), std::size(kChannels));
  for (std::size_t i = 0; i < std::size(kChannels); ++i) {
    EXPECT_EQ(a.targets[i].name, kChannels[i]);
    EXPECT_EQ(a.targets[i].deltas.size(), a.face.positions.size());
    float largest = 0;
    for (const Vec3& d : a.targets[i].deltas) largest = std::max(largest, d.norm());
    // Silence is the neutral face; every other target moves something by 1 mm or more, under 3 cm.
    if (i == 0) {
      EXPECT_EQ(largest, 0.0f);
    } else {
      EXPECT_GT(largest, 0.001f) << kChannels[i];
      EXPECT_LT(largest, 0.03f) << kChannels[i];
    }
  }
}

// The face module's channels (data/face/channels.json) are exactly the avatar's targets, in order.
TEST(Face, TargetsAreTheFaceModulesChannels) {
  const auto doc = nlohmann::json::parse(data::file("face/channels.json"));
  const Avatar& a = builtin::avatar();
  ASSERT_EQ(doc.at("channels").size(), a.targets.size());
  for (std::size_t i = 0; i < a.targets.size(); ++i)
    EXPECT_EQ(doc["channels"][i].get<std::string>(), a.targets[i].name);
}

// The mean y offset a target gives the vertices of a part.
float mean_dy(const Avatar& a, const char* target, const char* part) {
  const MeshPart* p = a.face.part(part);
  const int t = a.target_index(target);
  EXPECT_TRUE(p != nullptr && t >= 0) << target << " " << part;
  if (p == nullptr || t < 0) return 0.0f;
  float sum = 0;
  for (std::uint32_t v = p->first_vertex; v < p->first_vertex + p->vertex_count; ++v)
    sum += a.targets[t].deltas[v].y();
  return sum / static_cast<float>(p->vertex_count);
}

// The vertical opening between the lips' inner edges at the middle of the mouth, with target t at weight 1.
float mouth_opening(const Avatar& a, int t) {
  const MeshPart* mouth = a.face.part("mouth");
  float top = -1e9f, bottom = 1e9f;
  for (std::uint32_t v = mouth->first_vertex + 1; v < mouth->first_vertex + mouth->vertex_count; ++v) {
    Vec3 p = a.face.positions[v];
    if (t >= 0) p += a.targets[t].deltas[v];
    if (std::abs(p.x()) > 0.004f) continue;
    top = std::max(top, p.y());
    bottom = std::min(bottom, p.y());
  }
  return top - bottom;
}

TEST(Face, TargetsMoveThePartsTheyName) {
  const Avatar& a = builtin::avatar();
  EXPECT_GT(mean_dy(a, "brow_up", "brow:l"), 0.005f);
  EXPECT_GT(mean_dy(a, "brow_up", "brow:r"), 0.005f);
  EXPECT_LT(mean_dy(a, "brow_down", "brow:l"), -0.002f);
  EXPECT_LT(mean_dy(a, "blink", "upper_lid:l"), -0.002f);  // the upper lid comes down
  EXPECT_GT(mean_dy(a, "blink", "lower_lid:r"), 0.001f);   // the lower lid comes up
  EXPECT_LT(mouth_opening(a, -1), 1e-4f);                  // closed at rest
  EXPECT_GT(mouth_opening(a, a.target_index("viseme_aa")), 0.012f);
  EXPECT_GT(mouth_opening(a, a.target_index("viseme_aa")), mouth_opening(a, a.target_index("viseme_ih")));
  EXPECT_LT(mouth_opening(a, a.target_index("viseme_PP")), 1e-4f);
  // Smiling lifts the mouth corners, sadness lowers them.
  const MeshPart* lips = a.face.part("lips");
  auto corner_dy = [&](const char* target) {
    const int t = a.target_index(target);
    std::uint32_t corner = lips->first_vertex;  // theta = 0: the left corner of the inner row
    return a.targets[t].deltas[corner].y();
  };
  EXPECT_GT(corner_dy("happy"), 0.003f);
  EXPECT_LT(corner_dy("sad"), -0.003f);
  // Rounded visemes draw the corners in.
  const int ou = a.target_index("viseme_ou");
  EXPECT_LT(a.targets[ou].deltas[lips->first_vertex].x(), -0.005f);
  // Eyes never morph: they turn with their joints.
  for (const char* e : {"eye:l", "eye:r"}) {
    const MeshPart* p = a.face.part(e);
    ASSERT_NE(p, nullptr);
    for (const auto& t : a.targets) {
      for (std::uint32_t v = p->first_vertex; v < p->first_vertex + p->vertex_count; ++v)
        EXPECT_EQ(t.deltas[v].norm(), 0.0f);
    }
  }
}

// The lower lip rides on the jaw joint, the upper lip on the head.
TEST(Face, LowerLipFollowsTheJaw) {
  const Avatar& a = builtin::avatar();
  const int jaw = skel().require("temporomandibular"), head = skel().require("skullbase");
  const MeshPart* lips = a.face.part("lips");
  const int n = static_cast<int>(lips->vertex_count / 3) - 1;  // per row, the seam doubled
  EXPECT_EQ(dominant_joint(a.face, static_cast<int>(lips->first_vertex) + n / 4), head);
  EXPECT_EQ(dominant_joint(a.face, static_cast<int>(lips->first_vertex) + 3 * n / 4), jaw);
}

// Unknown keys at every level of data/avatar/body.json and face.json are errors (colours and skin weights
// of body.json are tables whose keys are data); wrong types and numbers out of range are refused with their
// path.
TEST(Avatar, EveryMistakeInItsFilesIsNamed) {
  const Skeleton skeleton = Skeleton::from_json(data::file("skeleton.json"));
  const std::string body(data::file("avatar/body.json")), face(data::file("avatar/face.json"));
  coverbal::testing::expect_every_mistake_refused(
      body, "avatar/body.json", {"colors", "torso.rings[].weights", "ellipsoids[].weights"},
      [&](const std::string& text) { build_avatar(skeleton, text, face); });
  coverbal::testing::expect_every_mistake_refused(
      face, "avatar/face.json", {}, [&](const std::string& text) { build_avatar(skeleton, body, text); });
}

// Shapes the mesh would divide by, or build without area, are refused where they are written.
TEST(Avatar, RefusesDegenerateShapes) {
  const Skeleton skeleton = Skeleton::from_json(data::file("skeleton.json"));
  const std::string body(data::file("avatar/body.json")), face(data::file("avatar/face.json"));
  auto error_of = [&](const std::string& body_text, const std::string& face_text) {
    try {
      build_avatar(skeleton, body_text, face_text);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  auto edit = [](const std::string& text, const std::string& key, const nlohmann::json& value) {
    nlohmann::json j = nlohmann::json::parse(text);
    j[nlohmann::json::json_pointer(key)] = value;
    return j.dump();
  };
  EXPECT_EQ(error_of(edit(body, "/head/jaw_line", {-0.01, -0.01}), face),
            "avatar/body.json: head.jaw_line: the first height must lie above the second");
  EXPECT_EQ(error_of(edit(body, "/head/jaw_front", {0.03, 0.0}), face),
            "avatar/body.json: head.jaw_front: the second depth must lie in front of the first");
  EXPECT_EQ(error_of(edit(body, "/capsules/2/flatten", {0.9, 0}), face),
            "avatar/body.json: capsules[2].flatten: must be positive");
  EXPECT_EQ(error_of(body, edit(face, "/mouth/half_width", 0)),
            "avatar/face.json: mouth.half_width: must be positive");
  EXPECT_EQ(error_of(body, edit(face, "/brows/thickness", {0.003, -0.001})),
            "avatar/face.json: brows.thickness: must be positive");
  EXPECT_EQ(error_of(body, edit(face, "/eyes/lid_radius", 0.012)),
            "avatar/face.json: eyes.lid_radius: must exceed radius");
  EXPECT_EQ(error_of(edit(body, "/torso/rings/0/radii", {0.1, 0}), face),
            "avatar/body.json: torso.rings[0].radii: must be positive");
  EXPECT_EQ(error_of(edit(body, "/capsules/0/color", "velvet"), face),
            "avatar/body.json: capsules[0].color: unknown color 'velvet' (not in colors)");
}

}  // namespace
}  // namespace coverbal::avatar
