// The vocabulary on the body: locations from the skeleton's landmarks (they scale with it), directions,
// distances, curve parameters, aliases.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../support/builtin.h"
#include "../support/json_mutations.h"
#include "common/embedded_data.h"
#include "common/error.h"
#include "murml/body_vocabulary.h"
#include "test_util.h"

namespace coverbal::murml {
namespace {

using body::Vec3;

const BodyVocabulary& bv() { return builtin::body_vocabulary(); }

Vec3 location(const std::string& text, spec::Arm arm = spec::Arm::kRight) {
  SymbolProblems problems;
  const auto p = bv().location(text, arm, problems);
  EXPECT_TRUE(p.has_value()) << text << ": " << (problems.empty() ? "" : problems[0].message);
  return p.value_or(Vec3::Zero());
}

Vec3 direction(const std::string& text) {
  SymbolProblems problems;
  const auto d = bv().direction(text, problems);
  EXPECT_TRUE(d.has_value()) << text << ": " << (problems.empty() ? "" : problems[0].message);
  return d.value_or(Vec3::Zero());
}

TEST(Vocabulary, StandardTablesLoad) {
  const Vocabulary& v = builtin::vocabulary();
  EXPECT_EQ(v.heights().size(), 19u);
  EXPECT_EQ(v.laterals().size(), 14u);
  EXPECT_EQ(v.distances().size(), 6u);
  EXPECT_EQ(v.hand_shapes().shapes().size(), 25u);
  EXPECT_THROW(Vocabulary::from_json("{}", data::file("murml/handshapes.json")), Error);
  EXPECT_THROW(Vocabulary::from_json(data::file("murml/vocabulary.json"), "[1]"), Error);
}

TEST(Vocabulary, HeightsFollowTheSkeletonsLandmarks) {
  const body::Skeleton& s = builtin::skeleton();
  const auto rest = s.rest_positions();
  const float shoulder = 0.5f * (rest[s.require("l_shoulder")].y() + rest[s.require("r_shoulder")].y());
  const float hip = 0.5f * (rest[s.require("l_hip")].y() + rest[s.require("r_hip")].y());
  const float eyes = 0.5f * (rest[s.require("l_eyeball_joint")].y() + rest[s.require("r_eyeball_joint")].y());
  const float top = rest[s.require("skullbase")].y() + s.head_top().y();
  EXPECT_FLOAT_EQ(*bv().height("LocShoulder"), shoulder);
  EXPECT_FLOAT_EQ(*bv().height("LocEyes"), eyes);
  // LocHip is the belt line, a little above the hip joints; LocBelowHip below them.
  EXPECT_GT(*bv().height("LocHip"), hip);
  EXPECT_LT(*bv().height("LocHip"), hip + 0.1f * (shoulder - hip) + 0.03f);
  // The chest lies between the hips and the shoulders; the table lists the heights from the top down.
  EXPECT_GT(*bv().height("LocChest"), hip);
  EXPECT_LT(*bv().height("LocChest"), shoulder);
  EXPECT_GT(*bv().height("LocAboveHead"), top);
  EXPECT_LT(*bv().height("LocHead"), top);
  EXPECT_LT(*bv().height("LocBelowHip"), hip);
  const auto& heights = builtin::vocabulary().heights();
  for (std::size_t i = 1; i < heights.size(); ++i) {
    EXPECT_GT(*bv().height(heights[i - 1].name), *bv().height(heights[i].name)) << heights[i].name;
  }
}

TEST(Vocabulary, LocationsAreBodyFramePositionsInFrontOfTheBody) {
  const Vec3 origin = bv().origin();
  const float w = bv().half_shoulder_width();
  const float arm = bv().arm_length(spec::Arm::kRight);
  EXPECT_NEAR(w, 0.19f, 1e-4f);     // the standard body's shoulders are 0.38 m apart
  EXPECT_NEAR(arm, 0.555f, 1e-4f);  // upper arm 0.30 + forearm 0.255
  // Figure 2's location: chest height, right of centre (x < 0: x is the agent's left), normal distance.
  const Vec3 p = location("LocChest LocCenterRight LocNorm");
  EXPECT_FLOAT_EQ(p.y(), *bv().height("LocChest"));
  EXPECT_NEAR(p.x(), origin.x() - 0.8f * w, 1e-6f);
  EXPECT_NEAR(p.z(), origin.z() + 0.5f * arm, 1e-6f);
  // Any order reads the same.
  EXPECT_TRUE(location("LocNorm LocChest LocCenterRight").isApprox(p));
  // Left and right mirror each other; distances grow forward.
  EXPECT_NEAR(location("LocChest LocPeripheryLeft LocNorm").x(),
              -location("LocChest LocPeripheryRight LocNorm").x(), 1e-6f);
  const auto& distances = builtin::vocabulary().distances();
  for (std::size_t i = 1; i < distances.size(); ++i) {
    EXPECT_GT(location("LocChest LocCCenter " + distances[i].name).z(),
              location("LocChest LocCCenter " + distances[i - 1].name).z());
  }
  EXPECT_GT(location("LocChest LocCCenter LocContact").z(), origin.z());
  // Numbers are centimetres from the midpoint between the shoulders.
  EXPECT_TRUE(location("10 -20 30").isApprox(origin + Vec3(0.1f, -0.2f, 0.3f)));
}

TEST(Vocabulary, GestureSpaceIsWithinReach) {
  // The ordinary gesture space lies within the arm's reach without clamping: from the upper stomach to the
  // head, on the arm's own side up to the periphery, from contact to far; at hip and stomach height (the
  // hands low) up to near. Only the extremes (stretched, far across the body, far ahead at the hips) are
  // pulled in.
  const Vocabulary& v = builtin::vocabulary();
  const std::vector<std::string> low = {"LocHip", "LocLowerStomach", "LocStomach"};
  int inside = 0, total = 0;
  for (const auto& h : v.heights()) {
    if (h.name == "LocAboveHead" || h.name == "LocBelowHip") continue;
    const bool is_low = std::find(low.begin(), low.end(), h.name) != low.end();
    for (const auto& l : v.laterals()) {
      if (l.value > 0.0f || l.value < -1.3f) continue;  // the right arm's side, up to LocPeripheryRight
      for (const auto& d : v.distances()) {
        if (d.value > (is_low ? 0.35f : 0.65f)) continue;  // up to LocNear / LocFar
        const Vec3 p = location(h.name + " " + l.name + " " + d.name);
        bool clamped = true;
        bv().within_reach(p, spec::Arm::kRight, &clamped);
        inside += clamped ? 0 : 1;
        ++total;
      }
    }
  }
  EXPECT_EQ(total, 14 * 6 * 4 + 3 * 6 * 2);
  EXPECT_EQ(inside, total);
  bool clamped = false;
  const Vec3 far = location("LocStomach LocLeft LocStreched");
  const Vec3 reached = bv().within_reach(far, spec::Arm::kRight, &clamped);
  EXPECT_TRUE(clamped);
  EXPECT_NEAR((reached - bv().shoulder(spec::Arm::kRight)).norm(),
              v.reach() * bv().arm_length(spec::Arm::kRight), 1e-5f);
}

TEST(Vocabulary, LocationsScaleWithTheBody) {
  // The same skeleton 1.2 times larger: every location is 1.2 times farther from the ground origin.
  nlohmann::json j = nlohmann::json::parse(data::file("skeleton.json"));
  const auto scale = [](nlohmann::json& v) {
    for (auto& x : v) x = x.get<double>() * 1.2;
  };
  scale(j["head_top"]);
  j["height"] = j["height"].get<double>() * 1.2;
  for (auto& joint : j["joints"]) {
    scale(joint["offset"]);
    if (joint.contains("end_site")) scale(joint["end_site"]);
  }
  const body::Skeleton big = body::Skeleton::from_json(j.dump());
  const BodyVocabulary scaled = BodyVocabulary::build(big, builtin::vocabulary());
  for (const char* text : {"LocChest LocCenterRight LocNorm", "LocAboveHead LocLeft LocFar",
                           "LocHip LocCCenter LocContact", "LocMouth LocPeripheryRight LocNear"}) {
    SymbolProblems problems;
    const Vec3 p = *scaled.location(text, spec::Arm::kRight, problems);
    EXPECT_TRUE(p.isApprox(1.2f * location(text), 1e-5f)) << text;
  }
  EXPECT_NEAR(scaled.arm_length(spec::Arm::kLeft), 1.2f * bv().arm_length(spec::Arm::kLeft), 1e-5f);
}

TEST(Vocabulary, DirectionsFromLetters) {
  EXPECT_TRUE(direction("DirA").isApprox(Vec3::UnitZ()));
  EXPECT_TRUE(direction("DirT").isApprox(-Vec3::UnitZ()));
  EXPECT_TRUE(direction("DirL").isApprox(Vec3::UnitX()));
  EXPECT_TRUE(direction("DirR").isApprox(-Vec3::UnitX()));
  EXPECT_TRUE(direction("DirU").isApprox(Vec3::UnitY()));
  EXPECT_TRUE(direction("DirD").isApprox(-Vec3::UnitY()));
  EXPECT_TRUE(direction("DirAL").isApprox(Vec3(1, 0, 1).normalized()));
  EXPECT_TRUE(direction("DirARAA").isApprox(Vec3(-1, 0, 3).normalized()));  // any sequence of letters
  EXPECT_TRUE(direction("DirTUULL").isApprox(Vec3(2, 2, -1).normalized()));
  EXPECT_TRUE(direction("PalmU").isApprox(Vec3::UnitY()));
  EXPECT_TRUE(direction("PalmLU").isApprox(Vec3(1, 1, 0).normalized()));
  EXPECT_TRUE(direction("0 0 -5").isApprox(-Vec3::UnitZ()));
  SymbolProblems problems;
  EXPECT_FALSE(bv().direction("DirLR", problems).has_value());
  EXPECT_FALSE(bv().direction("0 0 0", problems).has_value());
  EXPECT_FALSE(bv().direction("Up", problems).has_value());
  EXPECT_EQ(problems.size(), 3u);
}

TEST(Vocabulary, DistancesAndCurveParameters) {
  SymbolProblems problems;
  EXPECT_FLOAT_EQ(*bv().movement_distance("40", spec::Arm::kRight, problems), 0.40f);  // bare numbers are cm
  EXPECT_FLOAT_EQ(*bv().movement_distance("DistNorm", spec::Arm::kRight, problems),
                  0.36f * bv().arm_length(spec::Arm::kRight));
  EXPECT_FALSE(bv().movement_distance("-5", spec::Arm::kRight, problems).has_value());
  using P = BodyVocabulary::CurveParameter;
  EXPECT_FLOAT_EQ(*bv().curve_parameter(P::kExtent, "Large", problems), 0.75f);
  EXPECT_FLOAT_EQ(*bv().curve_parameter(P::kExtent, "0.6", problems), 0.6f);
  EXPECT_FLOAT_EQ(*bv().curve_parameter(P::kRoundness, "Broad", problems), -0.9f);
  EXPECT_FLOAT_EQ(*bv().curve_parameter(P::kSkewedness, "FunnelE", problems), 0.6f);
  EXPECT_FALSE(bv().curve_parameter(P::kExtent, "Huge", problems).has_value());
  EXPECT_NE(bv().curve_shape("RightS", problems), nullptr);
  EXPECT_EQ(problems.size(), 2u);  // -5 and Huge
}

TEST(Vocabulary, CurveShapeSymbolsAreCoverbalsShapes) {
  // Every shape has its symbol, by its own name.
  std::vector<CurveShape> seen;
  for (const CurveShapeSymbol& c : builtin::vocabulary().curve_shapes()) {
    EXPECT_EQ(c.name, to_string(c.shape));
    seen.push_back(c.shape);
  }
  EXPECT_EQ(seen, std::vector<CurveShape>(curve_shapes().begin(), curve_shapes().end()));
  SymbolProblems problems;
  ASSERT_NE(bv().curve_shape("RightS", problems), nullptr);
  EXPECT_EQ(bv().curve_shape("RightS", problems)->shape, CurveShape::kRightS);
  // A table whose side or halves disagree with the shape, or that names no shape, is refused.
  const std::string table(data::file("murml/vocabulary.json"));
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{R"("name": "LeftC", "side": 1)",
                                            R"("name": "LeftC", "side": -1)"},
        {R"("name": "LeftS", "side": 1, "halves": 2)", R"("name": "LeftS", "side": 1, "halves": 1)"},
        {R"("name": "RightC")", R"("name": "RightU")"}}) {
    std::string bad = table;
    const std::size_t at = bad.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    bad.replace(at, from.size(), to);
    EXPECT_THROW(Vocabulary::from_json(bad, data::file("murml/handshapes.json")), Error) << to;
  }
}

TEST(Vocabulary, AliasesAreReadWithAWarning) {
  SymbolProblems problems;
  const auto stretched = bv().location("LocNeck LocCCenterRight LocStretched", spec::Arm::kRight, problems);
  ASSERT_TRUE(stretched.has_value());
  EXPECT_TRUE(stretched->isApprox(location("LocNeck LocCCenterRight LocStreched")));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(problems[0].warning);
  EXPECT_EQ(problems[0].offset, std::string("LocNeck LocCCenterRight ").size());
  EXPECT_NE(problems[0].message.find("LocStretched is read as LocStreched"), std::string::npos);
  problems.clear();
  EXPECT_FLOAT_EQ(*bv().curve_parameter(BodyVocabulary::CurveParameter::kRoundness, "Sharpe", problems),
                  0.9f);
  EXPECT_TRUE(problems.at(0).warning);
  // Every alias of the table names something that exists.
  for (const auto& a : builtin::vocabulary().aliases()) {
    if (a.kind != "symbol") continue;
    bool known = false;
    for (const auto& l : builtin::vocabulary().distances()) known = known || l.name == a.canonical;
    for (const auto& l : builtin::vocabulary().curve_roundness()) known = known || l.name == a.canonical;
    EXPECT_TRUE(known) << a.alias;
  }
}

TEST(Vocabulary, SkeletonWithoutALandmarkJointIsAnError) {
  nlohmann::json j = nlohmann::json::parse(data::file("skeleton.json"));
  for (auto& joint : j["joints"]) {
    if (joint["name"] == "temporomandibular") joint["name"] = "jaw";
  }
  const body::Skeleton other = body::Skeleton::from_json(j.dump());
  EXPECT_THROW(BodyVocabulary::build(other, builtin::vocabulary()), Error);
}

}  // namespace
}  // namespace coverbal::murml

namespace coverbal::murml {
namespace {

TEST(Vocabulary, HandOrientationFromPalmAndFingers) {
  const BodyVocabulary& b = builtin::body_vocabulary();
  // At rest the right hand's fingers hang down and its palm faces +x (the thigh); the left palm faces -x.
  EXPECT_GT(b.rest_fingers(spec::Arm::kRight).dot(-body::Vec3::UnitY()), 0.99f);
  EXPECT_GT(b.rest_palm(spec::Arm::kRight).dot(body::Vec3::UnitX()), 0.99f);
  EXPECT_GT(b.rest_palm(spec::Arm::kLeft).dot(-body::Vec3::UnitX()), 0.99f);
  // Figure 2's right hand: fingers away from the body, palm to the left.
  for (const spec::Arm arm : {spec::Arm::kRight, spec::Arm::kLeft}) {
    const body::Vec3 fingers = body::Vec3::UnitZ();
    const body::Vec3 palm = arm == spec::Arm::kRight ? body::Vec3(1, 0.3f, 0) : body::Vec3(-1, 0, 0);
    const auto q = b.hand_orientation(arm, fingers, palm);
    ASSERT_TRUE(q.has_value());
    EXPECT_TRUE((*q * b.rest_fingers(arm)).isApprox(fingers, 1e-5f));
    // The palm is made perpendicular to the fingers.
    const body::Vec3 expected = (palm - fingers * palm.dot(fingers)).normalized();
    EXPECT_TRUE((*q * b.rest_palm(arm)).isApprox(expected, 1e-5f));
    EXPECT_NEAR(q->norm(), 1.0f, 1e-6f);
  }
  EXPECT_FALSE(b.hand_orientation(spec::Arm::kRight, body::Vec3::UnitZ(), body::Vec3::UnitZ()).has_value());
}

// Unknown keys at every level of data/murml/vocabulary.json are errors; wrong types and numbers out of
// range are refused with their path.
TEST(Vocabulary, EveryMistakeInTheTableIsNamed) {
  const std::string handshapes(data::file("murml/handshapes.json"));
  coverbal::testing::expect_every_mistake_refused(
      data::file("murml/vocabulary.json"), "murml/vocabulary.json", {},
      [&](const std::string& text) { Vocabulary::from_json(text, handshapes); });
}

TEST(Vocabulary, ACurveDefaultOutsideItsRangeIsRefused) {
  nlohmann::json j = nlohmann::json::parse(data::file("murml/vocabulary.json"));
  j["curve_defaults"]["roundness"] = 1.5;
  try {
    Vocabulary::from_json(j.dump(), data::file("murml/handshapes.json"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "murml/vocabulary.json: curve_defaults.roundness: must lie within curve_ranges.roundness");
  }
}

}  // namespace
}  // namespace coverbal::murml
