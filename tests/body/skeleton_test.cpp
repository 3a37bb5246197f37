#include "body/skeleton.h"

#include <gtest/gtest.h>

#include <set>

#include "../support/builtin.h"
#include "../support/json_mutations.h"
#include "common/embedded_data.h"
#include "common/error.h"

namespace coverbal::body {
namespace {

TEST(Skeleton, RejectsInvalidData) {
  // Wrongly typed values, a zero hinge axis, numbers beyond any body: the loader's own error each time.
  for (const char* text : {
           R"({"height": "tall", "joints": [{"name": "a", "dof": 6, "limits": {"type": "free"}}]})",
           R"({"joints": [{"name": "a", "dof": 6, "limits": {"type": 7}}]})",
           R"({"joints": [{"name": "a", "dof": 6, "limits": {"type": "free"}},
               {"name": "b", "parent": "a", "dof": 1, "limits": {"type": "euler", "axes": [3]}}]})",
           R"({"joints": [{"name": "a", "dof": 6, "limits": {"type": "free"}},
               {"name": "b", "parent": "a", "dof": 1, "limits": {"type": "hinge", "axis": [0,0,0], "min": 0, "max": 1}}]})",
           R"({"joints": [{"name": "a", "dof": 6, "offset": [1e300, 0, 0], "limits": {"type": "free"}}]})",
       }) {
    try {
      Skeleton::from_json(text, "test.json");
      ADD_FAILURE() << text;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("test.json: ", 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a coverbal::Error: " << e.what();
    }
  }
  EXPECT_THROW(Skeleton::from_json(""), Error);
  EXPECT_THROW(Skeleton::from_json("[]"), Error);
  EXPECT_THROW(Skeleton::from_json(R"({"joints": []})"), Error);
  EXPECT_THROW(Skeleton::from_json(R"({"joints": [{"name": "a", "dof": 6, "limits": {"type": "free"}},
      {"name": "b", "parent": "c", "dof": 1, "limits": {"type": "hinge", "axis": [1,0,0], "min": 0, "max": 1}}]})"),
               Error);
  EXPECT_THROW(Skeleton::from_json(R"({"joints": [{"name": "a", "dof": 6, "limits": {"type": "free"}},
      {"name": "b", "parent": "a", "dof": 2, "limits": {"type": "hinge", "axis": [1,0,0], "min": 0, "max": 1}}]})"),
               Error);
  EXPECT_THROW(Skeleton::from_json(R"({"joints": [{"name": "a", "dof": 6, "limits": {"type": "free"}},
      {"name": "b", "parent": "a", "dof": 1, "limits": {"type": "hinge", "axis": [1,0,0], "min": 5, "max": 1}}]})"),
               Error);
  EXPECT_THROW(Skeleton::from_json(R"({"joints": [{"name": "a", "dof": 6, "limits": {"type": "free"}},
      {"name": "a", "parent": "a", "dof": 1, "limits": {"type": "hinge", "axis": [1,0,0], "min": 0, "max": 1}}]})"),
               Error);
  EXPECT_THROW(Skeleton::from_json(R"({"joints": [{"name": "a", "dof": 6, "limits": {"type": "free"}},
      {"name": "b", "parent": "a", "dof": 3, "limits": {"type": "reach_cone", "axis": [0,-1,0], "center": [0,-1,0],
       "center_twist": [-10, 10], "boundary": [{"direction": [1,-1,0], "twist": [0,1]},
       {"direction": [-1,-1,0], "twist": [0,1]}]}}]})"),
               Error);
}

// Unknown keys are errors at every level of data/skeleton.json, and every value of the wrong type or out of
// range is refused with its path.
TEST(Skeleton, EveryMistakeInTheBuiltInFileIsNamed) {
  coverbal::testing::expect_every_mistake_refused(data::file("skeleton.json"), "skeleton.json", {},
                                                  [](const std::string& text) { Skeleton::from_json(text); });
}

TEST(Skeleton, AMisspeltKeyIsNamedWithTheKeysOfItsObject) {
  std::string text(data::file("skeleton.json"));
  const std::string hinge = R"("type": "hinge")";
  text.replace(text.find(hinge), hinge.size(), R"("knd": "hinge", "type": "hinge")");
  try {
    Skeleton::from_json(text);
    FAIL() << "a misspelt key was accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "skeleton.json: joints[3].limits.knd: unknown key (expected type, axis, min, max)");
  }
}

TEST(Skeleton, BuiltInFileLoads) {
  const Skeleton s = Skeleton::from_json(data::file("skeleton.json"));
  EXPECT_EQ(s.size(), 57);
  EXPECT_FLOAT_EQ(s.height(), 1.75f);
}

TEST(Skeleton, StandardBodyHas57JointsAnd105Dof) {
  const Skeleton& s = builtin::skeleton();
  EXPECT_EQ(s.size(), 57);
  EXPECT_EQ(s.dof_count(), 105);
  EXPECT_EQ(s.parent(0), -1);
  for (int j = 1; j < s.size(); ++j) EXPECT_LT(s.parent(j), j) << s.name(j);
}

TEST(Skeleton, UsesHAnimNamesWithFullHands) {
  const Skeleton& s = builtin::skeleton();
  for (const char* name :
       {"humanoid_root", "sacroiliac", "vl5", "vt1", "vc4", "skullbase", "temporomandibular",
        "l_sternoclavicular", "l_shoulder", "l_elbow", "l_wrist", "r_sternoclavicular", "r_shoulder",
        "r_elbow", "r_wrist", "l_hip", "l_knee", "l_ankle"}) {
    EXPECT_GE(s.find(name), 0) << name;
  }
  for (const char* side : {"l_", "r_"}) {
    for (const char* finger : {"thumb", "index", "middle", "ring", "pinky"}) {
      for (int k = 1; k <= 3; ++k) {
        const std::string name = std::string(side) + finger + std::to_string(k);
        EXPECT_GE(s.find(name), 0) << name;
      }
    }
  }
  EXPECT_EQ(s.find("no_such_joint"), -1);
  EXPECT_THROW(s.require("no_such_joint"), Error);
}

TEST(Skeleton, AdultProportionsWithArmsHanging) {
  const Skeleton& s = builtin::skeleton();
  const auto rest = s.rest_positions();
  const float top = (rest[s.require("skullbase")] + s.head_top()).y();
  EXPECT_NEAR(top, 1.75f, 0.03f);
  EXPECT_NEAR(s.height(), 1.75f, 1e-6f);
  const Vec3 shoulder = rest[s.require("r_shoulder")];
  const Vec3 elbow = rest[s.require("r_elbow")];
  const Vec3 wrist = rest[s.require("r_wrist")];
  EXPECT_GT(shoulder.y(), 1.35f);
  EXPECT_LT(shoulder.y(), 1.50f);
  EXPECT_LT(shoulder.x(), -0.15f);  // the right side is -x
  // Hanging: elbow and wrist straight below the shoulder.
  EXPECT_NEAR(elbow.x(), shoulder.x(), 1e-6f);
  EXPECT_NEAR(wrist.z(), shoulder.z(), 1e-6f);
  EXPECT_LT(wrist.y(), elbow.y());
  EXPECT_NEAR((shoulder - elbow).norm() + (elbow - wrist).norm(), 0.555f, 0.03f);
  // Mirror symmetry of the two sides.
  for (int j = 0; j < s.size(); ++j) {
    const std::string& n = s.name(j);
    if (n.rfind("l_", 0) != 0) continue;
    const int m = s.require("r_" + n.substr(2));
    EXPECT_NEAR(rest[j].x(), -rest[m].x(), 1e-5f) << n;
    EXPECT_NEAR(rest[j].y(), rest[m].y(), 1e-5f) << n;
    EXPECT_NEAR(rest[j].z(), rest[m].z(), 1e-5f) << n;
    EXPECT_EQ(s.dof(j), s.dof(m)) << n;
  }
}

TEST(Skeleton, EveryJointHasLimitsAndTheRestPoseIsWithinThem) {
  const Skeleton& s = builtin::skeleton();
  std::set<LimitKind> kinds;
  for (int j = 0; j < s.size(); ++j) {
    kinds.insert(s.limit(j).kind);
    EXPECT_TRUE(s.within_limits(j, Quat::Identity())) << s.name(j);
    if (j > 0) {
      EXPECT_NE(s.limit(j).kind, LimitKind::kFree) << s.name(j);
    }
  }
  EXPECT_EQ(s.limit(s.require("r_shoulder")).kind, LimitKind::kReachCone);
  EXPECT_EQ(s.limit(s.require("l_wrist")).kind, LimitKind::kReachCone);
  EXPECT_EQ(s.limit(s.require("r_elbow")).kind, LimitKind::kHinge);
  EXPECT_EQ(s.limit(s.require("r_index2")).kind, LimitKind::kEuler);
  EXPECT_EQ(kinds.size(), 4u);
}

TEST(Skeleton, ChildrenAreListed) {
  const Skeleton& s = builtin::skeleton();
  const auto c = s.children(s.require("r_wrist"));
  EXPECT_EQ(c.size(), 5u);
  EXPECT_TRUE(s.end_site(s.require("r_index3")).has_value());
  EXPECT_FALSE(s.end_site(s.require("r_index2")).has_value());
}

}  // namespace
}  // namespace coverbal::body
