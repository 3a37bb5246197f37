// Every hand shape of data/murml/handshapes.json checked against its HamNoSys or ASL description: each
// finger's flexion, the spreading and the thumb's place, measured by forward kinematics in the hand's own
// frame (from the wrist and the knuckles, as a viewer sees the hand), on the right hand (the left is its
// mirror image, handshape_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "../support/builtin.h"
#include "body/pose.h"
#include "murml/body_vocabulary.h"

namespace coverbal::murml {
namespace {

using body::Vec3;

constexpr float kDeg = 180.0f / 3.14159265f;

// The hand as measured: per finger (index, middle, ring, little) its flexion in degrees (knuckle, middle and
// end joint together, 0 straight, about 270 rolled into the palm) and its proximal phalanx's direction in
// the palm's plane; the thumb tip relative to the index knuckle in centimetres along the hand (towards the
// fingertips), radially (towards the thumb's side) and palmwards; the thumb's splay (its last phalanx's angle
// from the hand's axis in the palm's plane, degrees, positive away from the index finger) and its tip's
// distance from the index fingertip.
struct Measured {
  std::array<float, 4> flexion{};
  std::array<float, 4> direction{};  // degrees in the palm's plane, from the hand's axis towards the thumb
  float along = 0, radial = 0, palmward = 0, splay = 0, to_index_tip = 0;
};

Measured measure(const std::string& shape) {
  const body::Skeleton& s = builtin::skeleton();
  SymbolProblems problems;
  const auto h = builtin::body_vocabulary().hand_shape(shape, spec::Arm::kRight, problems);
  EXPECT_TRUE(h.has_value()) << shape;
  body::Pose pose(s);
  if (h) {
    for (const auto& j : h->joints) pose.local[j.joint] = j.rotation;
  }
  std::vector<body::Transform> model(s.size());
  EXPECT_TRUE(body::local_to_model(s, pose, model));
  const auto at = [&](int j) { return model[j].translation; };
  const auto tip = [&](int j) { return Vec3(at(j) + model[j].rotation * *s.end_site(j)); };
  const auto& joints = h->joints;
  const Vec3 wrist = at(s.require("r_wrist"));
  const Vec3 index = at(joints[3].joint), middle = at(joints[6].joint), little = at(joints[12].joint);
  // The hand's frame from the wrist and the knuckles: along the middle finger's metacarpal, the palm's normal
  // and the radial direction (towards the thumb).
  const Vec3 along = (middle - wrist).normalized();
  const Vec3 normal = (index - wrist).cross(little - wrist).normalized();
  const Vec3 radial = along.cross(normal).normalized();
  Measured m;
  for (int f = 0; f < 4; ++f) {
    const int j1 = joints[3 + 3 * f].joint, j2 = joints[4 + 3 * f].joint, j3 = joints[5 + 3 * f].joint;
    const Vec3 points[4] = {at(j1), at(j2), at(j3), tip(j3)};
    // Each bone's angle towards the palm in the plane of the hand's axis and the palm's normal, unwrapped.
    float previous = 0.0f, total = 0.0f;
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = points[k + 1] - points[k];
      const float pitch = std::atan2(d.dot(normal), d.dot(along)) * kDeg;
      float step = pitch - previous;
      while (step < -180.0f) step += 360.0f;
      while (step > 180.0f) step -= 360.0f;
      total += step;
      previous = pitch;
    }
    m.flexion[f] = total;
    const Vec3 d = points[1] - points[0];
    m.direction[f] = std::atan2(d.dot(radial), d.dot(along)) * kDeg;
  }
  const int thumb3 = joints[2].joint;
  const Vec3 t = tip(thumb3) - index;
  m.along = 100.0f * t.dot(along);
  m.radial = 100.0f * t.dot(radial);
  m.palmward = 100.0f * t.dot(normal);
  const Vec3 last = tip(thumb3) - at(thumb3);
  m.splay = std::atan2(last.dot(radial), last.dot(along)) * kDeg;
  m.to_index_tip = 100.0f * (tip(thumb3) - tip(joints[5].joint)).norm();
  return m;
}

// A finger: straight (HamNoSys's extended finger), rounded (bent at its joints, its tip out of the palm) or
// rolled into the palm (a fist's finger).
enum class Finger { kStraight, kRounded, kRolled };
// The thumb: beside the index finger (flat hand, ASL A and G), extended away from the hand (ASL 5, Y), over
// the bent fingers (a fist), folded into the palm (ASL B), opposing the fingers (a C, a grasp), its tip at
// the index fingertip (ASL O), relaxed beside the hand.
enum class Thumb { kBeside, kOut, kOver, kPalm, kOpposed, kTip, kRelaxed };

struct Expected {
  std::array<Finger, 4> fingers;
  bool spread;  // the index and middle finger apart
  Thumb thumb;
};

constexpr Finger S = Finger::kStraight, R = Finger::kRounded, C = Finger::kRolled;

// The descriptions of the shapes (HamNoSys 4 and the ASL manual alphabet), as fingers and thumb.
const std::map<std::string, Expected>& descriptions() {
  static const std::map<std::string, Expected> table = {
      {"BSfist", {{C, C, C, C}, false, Thumb::kOver}},
      {"BSflat", {{S, S, S, S}, false, Thumb::kBeside}},
      {"BSffinger", {{S, S, S, S}, true, Thumb::kRelaxed}},
      {"BSneutral", {{R, R, R, R}, false, Thumb::kRelaxed}},
      {"ASL2", {{S, S, C, C}, true, Thumb::kOver}},
      {"ASL5", {{S, S, S, S}, true, Thumb::kOut}},
      {"ASLa", {{C, C, C, C}, false, Thumb::kBeside}},
      {"ASLb", {{S, S, S, S}, false, Thumb::kPalm}},
      {"ASLc", {{R, R, R, R}, false, Thumb::kOpposed}},
      {"ASLcsmall", {{R, R, R, R}, false, Thumb::kOpposed}},
      {"ASLclarge", {{R, R, R, R}, false, Thumb::kOpposed}},
      {"ASLg", {{S, C, C, C}, false, Thumb::kBeside}},
      {"ASLo", {{R, R, R, R}, false, Thumb::kTip}},
      {"ASLy", {{C, C, C, S}, false, Thumb::kOut}},
      {"ASLgrasp", {{R, R, R, R}, false, Thumb::kOpposed}},
      {"BSifinger", {{S, C, C, C}, false, Thumb::kOver}},
      {"BSimcfinger", {{S, S, C, C}, false, Thumb::kOver}},
      {"BSimofinger", {{S, S, C, C}, true, Thumb::kOver}},
      {"BSdfistc", {{C, C, C, C}, false, Thumb::kOver}},
      {"BSdfisto", {{C, C, C, C}, false, Thumb::kOut}},
      {"BSdflatc", {{S, S, S, S}, false, Thumb::kPalm}},
      {"BSdflato", {{S, S, S, S}, false, Thumb::kOut}},
      {"BSdifingerc", {{S, C, C, C}, false, Thumb::kOver}},
      {"BSdifingero", {{S, C, C, C}, false, Thumb::kOut}},
      {"BSpoint", {{S, R, R, R}, false, Thumb::kOver}},
  };
  return table;
}

void expect_finger(const std::string& shape, int f, Finger expected, float flexion) {
  const char* names[4] = {"index", "middle", "ring", "little"};
  switch (expected) {
    case Finger::kStraight:
      EXPECT_LT(std::abs(flexion), 15.0f) << shape << ": the " << names[f] << " finger is not straight";
      break;
    case Finger::kRounded:
      EXPECT_TRUE(flexion > 30.0f && flexion < 215.0f)
          << shape << ": the " << names[f] << " finger is not rounded: " << flexion << " degrees";
      break;
    case Finger::kRolled:
      EXPECT_GT(flexion, 230.0f) << shape << ": the " << names[f] << " finger is not rolled into the palm";
      break;
  }
}

void expect_thumb(const std::string& shape, Thumb expected, const Measured& m) {
  const std::string at = shape + ": thumb tip " + std::to_string(m.along) + " along, " +
                         std::to_string(m.radial) + " radial, " + std::to_string(m.palmward) +
                         " palmward (cm), splay " + std::to_string(m.splay) + ", " +
                         std::to_string(m.to_index_tip) + " cm from the index tip";
  switch (expected) {
    case Thumb::kBeside:
      // Against the index finger's side: a thumb's width from it, at most a finger's thickness out of the
      // palm's plane, along the hand (not splayed), reaching past the knuckle.
      EXPECT_TRUE(m.radial > 1.2f && m.radial < 3.2f) << at;
      EXPECT_TRUE(m.palmward > -1.0f && m.palmward < 2.0f) << at;
      EXPECT_LT(std::abs(m.splay), 25.0f) << at;
      EXPECT_GT(m.along, 0.5f) << at;
      break;
    case Thumb::kOut:
      EXPECT_GT(m.splay, 45.0f) << at;
      EXPECT_GT(m.radial, 5.0f) << at;
      EXPECT_TRUE(m.palmward > -1.5f && m.palmward < 3.0f) << at;
      break;
    case Thumb::kOver:
      // In front of the bent fingers, between the index finger's side and the ring finger.
      EXPECT_GT(m.palmward, 3.0f) << at;
      EXPECT_TRUE(m.radial > -3.0f && m.radial < 2.0f) << at;
      EXPECT_LT(m.along, 1.5f) << at;
      break;
    case Thumb::kPalm:
      // Across the palm: past the index knuckle towards the little finger, before the knuckles, palmwards.
      EXPECT_LT(m.radial, 0.0f) << at;
      EXPECT_LT(m.along, 0.0f) << at;
      EXPECT_GT(m.palmward, 1.0f) << at;
      break;
    case Thumb::kOpposed:
      EXPECT_GT(m.palmward, 2.0f) << at;
      EXPECT_TRUE(m.to_index_tip > 2.0f && m.to_index_tip < 10.0f) << at;
      break;
    case Thumb::kTip:
      EXPECT_LT(m.to_index_tip, 2.0f) << at;
      break;
    case Thumb::kRelaxed:
      EXPECT_TRUE(m.splay > 10.0f && m.splay < 60.0f) << at;
      EXPECT_GT(m.palmward, 0.0f) << at;
      break;
  }
}

TEST(HandForms, EveryShapeOfTheTableIsDescribedHere) {
  for (const auto& def : builtin::vocabulary().hand_shapes().shapes())
    EXPECT_TRUE(descriptions().count(def.name)) << def.name << " has no description in this test";
}

TEST(HandForms, EveryShapeHasTheFingersAndTheThumbItsDescriptionSays) {
  const Measured rest = measure("BSflat");  // straight fingers together: the spreading's reference
  for (const auto& [shape, expected] : descriptions()) {
    const Measured m = measure(shape);
    for (int f = 0; f < 4; ++f) expect_finger(shape, f, expected.fingers[f], m.flexion[f]);
    // Spread: the index finger turned at least 8 degrees further from the middle finger than on a flat hand.
    const float apart = (m.direction[0] - m.direction[1]) - (rest.direction[0] - rest.direction[1]);
    if (expected.spread) {
      EXPECT_GT(apart, 8.0f) << shape << ": the index and middle finger are not spread";
    } else if (expected.fingers[0] == S && expected.fingers[1] == S) {
      EXPECT_LT(std::abs(apart), 3.0f) << shape << ": the index and middle finger are not together";
    }
    expect_thumb(shape, expected.thumb, m);
  }
}

// Two shapes a viewer must tell apart: ASL A's thumb lies against the index finger, BSdfisto's stands out.
TEST(HandForms, ASLaIsNotAFistWithTheThumbOut) {
  const Measured a = measure("ASLa"), open = measure("BSdfisto");
  EXPECT_GT(open.splay - a.splay, 35.0f);
  EXPECT_GT(open.radial - a.radial, 3.0f);
  // A flat hand's thumb no wider than the fingers' own fan (about 15 degrees), far narrower than ASL 5's.
  EXPECT_LT(measure("BSflat").splay, 20.0f);
  EXPECT_GT(measure("ASL5").splay, 45.0f);
}

}  // namespace
}  // namespace coverbal::murml
