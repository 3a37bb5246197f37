// Hand shapes: every shape of the table on both hands within the finger limits, with the geometry its name
// promises (checked by forward kinematics), modifiers, openings and errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../support/builtin.h"
#include "../support/json_mutations.h"
#include "body/pose.h"
#include "common/embedded_data.h"
#include "common/error.h"
#include "murml/body_vocabulary.h"
#include "test_util.h"

namespace coverbal::murml {
namespace {

using body::Vec3;

const BodyVocabulary& bv() { return builtin::body_vocabulary(); }
const body::Skeleton& skeleton() { return builtin::skeleton(); }

HandPosture shape(const std::string& text, spec::Arm arm = spec::Arm::kRight) {
  SymbolProblems problems;
  const auto h = bv().hand_shape(text, arm, problems);
  EXPECT_TRUE(h.has_value()) << text << ": " << (problems.empty() ? "" : problems[0].message);
  return h.value_or(HandPosture{});
}

// Fingertip (and thumb tip) positions relative to the wrist, in the wrist's frame, for a hand posture.
struct Tips {
  std::array<Vec3, 5> tip;  // thumb, index, middle, ring, pinky
  Vec3 palm;  // the palm's centre: halfway to the knuckles, 2 cm out of the hand towards the palm side
};
Tips tips(const HandPosture& h, spec::Arm arm) {
  const body::Skeleton& s = skeleton();
  body::Pose pose(s);
  for (const auto& j : h.joints) pose.local[j.joint] = j.rotation;
  std::vector<body::Transform> model(s.size());
  EXPECT_TRUE(body::local_to_model(s, pose, model));
  const int wrist = s.require(arm == spec::Arm::kRight ? "r_wrist" : "l_wrist");
  Tips t;
  for (int f = 0; f < 5; ++f) {
    const int last = h.joints[3 * f + 2].joint;
    const Vec3 p = model[last].translation + model[last].rotation * *s.end_site(last);
    t.tip[f] = p - model[wrist].translation;
  }
  // The arm hangs at rest, so the palm faces +x (right hand) or -x (left hand).
  const int knuckle = s.require(arm == spec::Arm::kRight ? "r_middle1" : "l_middle1");
  const float side = arm == spec::Arm::kRight ? 1.0f : -1.0f;
  t.palm = 0.5f * (model[knuckle].translation - model[wrist].translation) + Vec3(0.02f * side, 0, 0);
  return t;
}

// The hand at rest (every finger joint unrotated).
HandPosture rest_hand() {
  HandPosture h = shape("BSflat");
  for (auto& j : h.joints) j.rotation = body::Quat::Identity();
  return h;
}

float reach(const HandPosture& h, int finger) { return tips(h, spec::Arm::kRight).tip[finger].norm(); }

TEST(HandShapes, EveryShapeIsWithinTheFingerLimitsOnBothHands) {
  for (const auto& def : builtin::vocabulary().hand_shapes().shapes()) {
    for (const spec::Arm arm : {spec::Arm::kRight, spec::Arm::kLeft}) {
      const HandPosture h = shape(def.name, arm);
      for (const auto& j : h.joints) {
        ASSERT_GE(j.joint, 0);
        EXPECT_TRUE(skeleton().within_limits(j.joint, j.rotation))
            << def.name << " " << skeleton().name(j.joint);
        // The angles say the same as the rotation.
        const body::Quat from_angles =
            skeleton().limit(j.joint).kind == body::LimitKind::kHinge
                ? skeleton().hinge(j.joint).rotation(j.angles[0])
                : skeleton().euler(j.joint).rotation(std::span<const float>(j.angles.data(), j.angle_count));
        EXPECT_LT(body::rotation_distance(from_angles, j.rotation), 1e-3f)
            << def.name << " " << skeleton().name(j.joint);
      }
    }
  }
}

TEST(HandShapes, LeftHandIsTheMirrorImageOfTheRight) {
  for (const auto& def : builtin::vocabulary().hand_shapes().shapes()) {
    const Tips r = tips(shape(def.name, spec::Arm::kRight), spec::Arm::kRight);
    const Tips l = tips(shape(def.name, spec::Arm::kLeft), spec::Arm::kLeft);
    for (int f = 0; f < 5; ++f) {
      const Vec3 mirrored(-r.tip[f].x(), r.tip[f].y(), r.tip[f].z());
      EXPECT_LT((mirrored - l.tip[f]).norm(), 1e-4f) << def.name << " finger " << f;
    }
  }
}

TEST(HandShapes, GeometryMatchesTheirNames) {
  const HandPosture flat = shape("BSflat");
  const HandPosture fist = shape("BSfist");
  const HandPosture index = shape("BSifinger");
  for (int f = 1; f < 5; ++f) {
    // Flat: straight fingers (as long as at rest); fist: curled in (the fingertips at most half as far).
    const float rest = tips(rest_hand(), spec::Arm::kRight).tip[f].norm();
    EXPECT_NEAR(reach(flat, f), rest, 1e-4f);
    EXPECT_LT(reach(fist, f), 0.6f * rest) << f;
    // Index finger out: the index straight, the others curled.
    if (f == 1) {
      EXPECT_NEAR(reach(index, f), rest, 1e-4f);
    } else {
      EXPECT_LT(reach(index, f), 0.6f * rest) << f;
    }
  }
  // Spread fingers: the index and little fingertips farther apart than on the flat hand.
  const auto spread = [](const HandPosture& h) {
    const Tips t = tips(h, spec::Arm::kRight);
    return (t.tip[1] - t.tip[4]).norm();
  };
  EXPECT_GT(spread(shape("ASL5")), spread(flat) + 0.02f);
  EXPECT_GT(spread(shape("BSffinger")), spread(flat) + 0.02f);
  // The thumb-index gap: closed for O, and a C opens from small to large.
  const auto gap = [](const HandPosture& h) {
    const Tips t = tips(h, spec::Arm::kRight);
    return (t.tip[0] - t.tip[1]).norm();
  };
  EXPECT_LT(gap(shape("ASLo")), 0.035f);
  EXPECT_LT(gap(shape("ASLcsmall")), gap(shape("ASLc")));
  EXPECT_LT(gap(shape("ASLc")), gap(shape("ASLclarge")));
  // The thumb folded into the palm (ASLb) lies on the palm; extended (ThExt) it stands away from it.
  const auto palm = [](const HandPosture& h) {
    const Tips t = tips(h, spec::Arm::kRight);
    return (t.tip[0] - t.palm).norm();
  };
  EXPECT_LT(palm(shape("ASLb")), 0.05f);
  EXPECT_GT(palm(shape("ASLb (ThExt)")), 0.09f);
  EXPECT_GT(palm(shape("ASL5")), 0.09f);
  // In a fist the thumb lies over the bent fingers: closer to the palm than when extended.
  EXPECT_LT(palm(shape("BSfist")), palm(shape("BSdfisto")) - 0.02f);
}

TEST(HandShapes, ModifiersAndOpenings) {
  const auto& s = skeleton();
  const auto flex = [&](const HandPosture& h, int k) { return h.joints[k].angles[0] * body::kRadToDeg; };
  // index1 (joint 3) bends 60 degrees closed in FBround: scaled by the opening.
  EXPECT_NEAR(flex(shape("BSflat (FBround all c)"), 3), 60.0f, 0.01f);
  EXPECT_NEAR(flex(shape("BSflat (FBround all no)"), 3), 45.0f, 0.01f);
  EXPECT_NEAR(flex(shape("BSflat (FBround all o)"), 3), 30.0f, 0.01f);
  EXPECT_NEAR(flex(shape("BSflat (FBround all wo)"), 3), 15.0f, 0.01f);
  EXPECT_NEAR(flex(shape("BSflat(FBround all o)(ThCpart o)"), 3), 30.0f, 0.01f);  // Figure 2, no spaces
  // Per finger by number (HamNoSys: 2 index ... 5 little finger) and by selector.
  const HandPosture angled = shape("BSflat (FB2angle)");
  EXPECT_NEAR(flex(angled, 3), 90.0f, 0.01f);
  EXPECT_NEAR(flex(angled, 4), 0.0f, 0.01f);
  EXPECT_NEAR(flex(angled, 6), 0.0f, 0.01f);  // the middle finger stays straight
  const HandPosture pointing = shape("BSfist (ThExt) (FBstr p)");
  EXPECT_NEAR(flex(pointing, 3), 0.0f, 0.01f);
  EXPECT_NEAR(flex(pointing, 6), 90.0f, 0.01f);
  // Two modifiers on two fingers: ring and little finger rolled.
  const HandPosture two = shape("BSffinger (ThExt) (FBroll r) (FBroll l)");
  EXPECT_NEAR(flex(two, 9), 90.0f, 0.01f);
  EXPECT_NEAR(flex(two, 12), 90.0f, 0.01f);
  EXPECT_NEAR(flex(two, 6), 0.0f, 0.01f);
  // The thumb form changes the thumb only.
  const HandPosture a = shape("BSfist");
  const HandPosture b = shape("BSfist (ThExt)");
  EXPECT_GT(body::rotation_distance(a.joints[0].rotation, b.joints[0].rotation), 0.3f);
  for (int k = 3; k < kHandJointCount; ++k)
    EXPECT_LT(body::rotation_distance(a.joints[k].rotation, b.joints[k].rotation), 1e-6f);
  // Left hand: the same bend is a negative angle about z (the left hand's flexion).
  EXPECT_NEAR(flex(shape("BSflat (FBround all c)", spec::Arm::kLeft), 3), -60.0f, 0.01f);
  EXPECT_EQ(s.name(shape("ASL5", spec::Arm::kLeft).joints[14].joint), "l_pinky3");
}

TEST(HandShapes, ErrorsPointIntoTheExpression) {
  const auto problem = [](const std::string& text) {
    SymbolProblems problems;
    EXPECT_FALSE(bv().hand_shape(text, spec::Arm::kRight, problems).has_value()) << text;
    return problems.empty() ? SymbolProblem{} : problems[0];
  };
  auto p = problem("BSfalt");
  EXPECT_EQ(p.offset, 0u);
  EXPECT_NE(p.message.find("did you mean BSflat"), std::string::npos) << p.message;
  p = problem("BSflat (FBround all x)");
  EXPECT_EQ(p.offset, 20u);
  EXPECT_NE(p.message.find("unknown finger or opening 'x'"), std::string::npos) << p.message;
  p = problem("BSflat (FBround)");
  EXPECT_NE(p.message.find("needs the fingers it bends"), std::string::npos) << p.message;
  p = problem("BSflat (FBround all");
  EXPECT_EQ(p.offset, 7u);
  EXPECT_NE(p.message.find("unclosed '('"), std::string::npos);
  p = problem("BSflat ThExt");
  EXPECT_EQ(p.offset, 7u);
  p = problem("BSflat (ThExt wide)");
  EXPECT_NE(p.message.find("unknown opening 'wide'"), std::string::npos) << p.message;
  p = problem("BSflat (FB7round)");
  EXPECT_NE(p.message.find("no finger numbered 7"), std::string::npos) << p.message;
  p = problem("BSflat (FB2angle p)");
  EXPECT_NE(p.message.find("names its finger already"), std::string::npos) << p.message;
  p = problem("BSflat (over)");  // a thumb form of the table's shapes, not a MURML modifier
  EXPECT_NE(p.message.find("unknown hand shape modifier 'over'"), std::string::npos) << p.message;
}

// data/murml/handshapes.json loads; unknown keys at every level of it are errors, wrong types and numbers
// out of range are refused with their path.
TEST(HandShapes, EveryMistakeInTheTableIsNamed) {
  EXPECT_EQ(HandShapeTable::from_json(data::file("murml/handshapes.json")).shapes().size(), 25u);
  coverbal::testing::expect_every_mistake_refused(
      data::file("murml/handshapes.json"), "murml/handshapes.json", {},
      [](const std::string& text) { HandShapeTable::from_json(text); });
}

TEST(HandShapes, ABadModifierOfAShapeIsNamedByItsPath) {
  std::string text(data::file("murml/handshapes.json"));
  const std::string from = R"("FBroll r l", "FAbd p m")";
  text.replace(text.find(from), from.size(), R"("FBroll r l", "FAbd p x")");
  try {
    HandShapeTable::from_json(text);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith(
                              "murml/handshapes.json: shapes[4].modifiers[1]: modifier 'FAbd p x': "));
  }
}

}  // namespace
}  // namespace coverbal::murml
