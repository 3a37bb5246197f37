// The resolver: gestures placed on the body, symmetry, movements, curves, keyframes, timing structure.
#include <gtest/gtest.h>

#include "../support/builtin.h"
#include "body/pose.h"
#include "test_util.h"

namespace coverbal::murml {
namespace {

using body::Vec3;
using test::description;
using test::find;

const BodyVocabulary& bv() { return builtin::body_vocabulary(); }

ResolvedGesture resolve_one(const std::string& text, const ResolveOptions& options = {},
                            std::vector<spec::Diagnostic>* diagnostics = nullptr) {
  const auto r = parse(text, "test.xml", builtin::vocabulary());
  EXPECT_TRUE(r.ok()) << test::dump(r.diagnostics);
  std::vector<spec::Diagnostic> ds;
  std::optional<ResolvedGesture> g;
  if (!r.utterance.gestures.empty()) g = resolve_gesture(r.utterance.gestures[0], bv(), ds, options);
  EXPECT_TRUE(g.has_value()) << test::dump(ds);
  EXPECT_FALSE(spec::has_errors(ds)) << test::dump(ds);
  if (diagnostics != nullptr) *diagnostics = ds;
  return g.value_or(ResolvedGesture{});
}

const ResolvedConstraint& constraint(const ResolvedGesture& g, Part part, spec::Slot slot, int nth = 0) {
  for (const auto& c : g.constraints) {
    if (c.part == part && c.slot == slot && nth-- == 0) return c;
  }
  ADD_FAILURE() << "no constraint " << part_name(part) << " " << static_cast<int>(slot);
  static const ResolvedConstraint none;
  return none;
}

Vec3 location(const std::string& text, spec::Arm arm = spec::Arm::kRight) {
  SymbolProblems p;
  return *bv().location(text, arm, p);
}

Vec3 mirror_x(const Vec3& v) { return Vec3(2.0f * bv().origin().x() - v.x(), v.y(), v.z()); }

TEST(Resolver, Figure2MirrorsTheRightArmOntoTheLeft) {
  const auto r = parse_file(test::test_dir() / "data" / "figure2.xml", builtin::vocabulary());
  ASSERT_TRUE(r.ok());
  const auto res = resolve(r.utterance, builtin::body_vocabulary());
  ASSERT_TRUE(res.ok()) << test::dump(res.diagnostics);
  EXPECT_TRUE(res.diagnostics.empty()) << test::dump(res.diagnostics);
  ASSERT_EQ(res.gestures.size(), 1u);
  const ResolvedGesture& g = res.gestures[0];
  EXPECT_TRUE(g.uses(Part::kRightArm));
  EXPECT_TRUE(g.uses(Part::kLeftArm));
  EXPECT_EQ(g.constraints.size(), 8u);
  for (const spec::Slot slot : {spec::Slot::kHandShape, spec::Slot::kPalmOrientation,
                                spec::Slot::kExtFingerOrientation, spec::Slot::kHandLocation}) {
    EXPECT_EQ(g.count(Part::kRightArm, slot), 1);
    EXPECT_EQ(g.count(Part::kLeftArm, slot), 1);
    EXPECT_GE(constraint(g, Part::kLeftArm, slot).mirrored_from, 0);
  }
  // Hands at chest height right of centre and, mirrored, left of centre.
  const Vec3 right = constraint(g, Part::kRightArm, spec::Slot::kHandLocation).locations[0].end;
  const Vec3 left = constraint(g, Part::kLeftArm, spec::Slot::kHandLocation).locations[0].end;
  EXPECT_TRUE(right.isApprox(location("LocChest LocCenterRight LocNorm")));
  EXPECT_LT(right.x(), 0.0f);
  EXPECT_TRUE(left.isApprox(mirror_x(right)));
  // Both targets are within reach: the mirrored one is not flagged as clamped.
  EXPECT_FALSE(constraint(g, Part::kRightArm, spec::Slot::kHandLocation).locations[0].reach_clamped);
  EXPECT_FALSE(constraint(g, Part::kLeftArm, spec::Slot::kHandLocation).locations[0].reach_clamped);
  // Palms face each other: the right palm faces left (+x), the left palm right (-x).
  const Vec3 right_palm = constraint(g, Part::kRightArm, spec::Slot::kPalmOrientation).directions[0].end;
  const Vec3 left_palm = constraint(g, Part::kLeftArm, spec::Slot::kPalmOrientation).directions[0].end;
  EXPECT_TRUE(right_palm.isApprox(Vec3::UnitX()));
  EXPECT_TRUE(left_palm.isApprox(-Vec3::UnitX()));
  EXPECT_GT((right_palm).dot(left - right), 0.0f);
  // Extended fingers away from the body on both hands.
  EXPECT_TRUE(constraint(g, Part::kLeftArm, spec::Slot::kExtFingerOrientation)
                  .directions[0]
                  .end.isApprox(Vec3::UnitZ()));
  // The hand shape is the same shape on each hand's own joints.
  const HandPosture& rh = constraint(g, Part::kRightArm, spec::Slot::kHandShape).hand_shapes[0].end;
  const HandPosture& lh = constraint(g, Part::kLeftArm, spec::Slot::kHandShape).hand_shapes[0].end;
  EXPECT_EQ(builtin::skeleton().name(rh.joints[3].joint), "r_index1");
  EXPECT_EQ(builtin::skeleton().name(lh.joints[3].joint), "l_index1");
  EXPECT_NEAR(rh.joints[3].angles[0], -lh.joints[3].angles[0], 1e-6f);
  // Timing: the symmetry is a parallel of the dominant subtree and its mirror, each a parallel of 4.
  ASSERT_FALSE(g.timing_tree.empty());
  const TimingNode& root = g.timing_tree[0];
  EXPECT_TRUE(root.symmetric);
  ASSERT_EQ(root.children.size(), 2u);
  for (int child : root.children) {
    EXPECT_EQ(g.timing_tree[child].kind, TimingNode::Kind::kParallel);
    EXPECT_EQ(g.timing_tree[child].children.size(), 4u);
  }
  EXPECT_EQ(g.affiliate->focus, "this");
}

std::string symmetric(const std::string& symmetry, const std::string& center = "") {
  return description("<symmetrical dominant=\"right_arm\" symmetry=\"" + symmetry + "\"" +
                     (center.empty() ? "" : " center=\"" + center + "\"") +
                     R"(><parallel>
<static slot="HandLocation" value="LocChest LocCenterRight LocNorm"/>
<static slot="PalmOrientation" value="DirLUA"/>
<dynamic slot="HandLocation"><dynamicElement type="curve"><value type="start" name="LocChest LocCenterRight LocNear"/>
<value type="end" name="LocShoulder LocCenterRight LocNear"/><value type="shape" name="LeftC"/>
<value type="normal" name="DirA"/></dynamicElement></dynamic></parallel></symmetrical>)");
}

TEST(Resolver, SymmetriesMirrorTheirAxesAndCompose) {
  const Vec3 c = bv().origin();
  const Vec3 p = location("LocChest LocCenterRight LocNorm");
  const Vec3 d = Vec3(1, 1, 1).normalized();
  struct Case {
    std::string symmetry;
    Vec3 position;
    Vec3 direction;
  };
  const Case cases[] = {
      {"Sym", p, d},
      // S mirrors at the sagittal plane (x), T at the transversal plane (y), F at the frontal plane (z).
      // Locations are also mirrored left/right by every mirror symmetry (as ASAP does): the other hand stays
      // on its own side of the body. Directions are mirrored as written.
      {"SymMS", Vec3(2 * c.x() - p.x(), p.y(), p.z()), Vec3(-d.x(), d.y(), d.z())},
      {"SymMT", Vec3(2 * c.x() - p.x(), 2 * c.y() - p.y(), p.z()), Vec3(d.x(), -d.y(), d.z())},
      {"SymMF", Vec3(2 * c.x() - p.x(), p.y(), 2 * c.z() - p.z()), Vec3(d.x(), d.y(), -d.z())},
      {"SymMST", Vec3(2 * c.x() - p.x(), 2 * c.y() - p.y(), p.z()), Vec3(-d.x(), -d.y(), d.z())},
      {"SymMSF", Vec3(2 * c.x() - p.x(), p.y(), 2 * c.z() - p.z()), Vec3(-d.x(), d.y(), -d.z())},
      {"SymMTF", 2 * c - p, Vec3(d.x(), -d.y(), -d.z())},
      {"SymMSTF", 2 * c - p, -d},
  };
  ResolveOptions options;
  options.clamp_to_reach = false;  // compare the mirror images themselves
  for (const auto& k : cases) {
    const ResolvedGesture g = resolve_one(symmetric(k.symmetry), options);
    const auto& loc = constraint(g, Part::kLeftArm, spec::Slot::kHandLocation).locations[0];
    EXPECT_TRUE(loc.end.isApprox(k.position, 1e-5f)) << k.symmetry << ": " << loc.end.transpose();
    const auto& palm = constraint(g, Part::kLeftArm, spec::Slot::kPalmOrientation).directions[0];
    EXPECT_TRUE(palm.end.isApprox(k.direction, 1e-5f)) << k.symmetry;
    // Never both wrists at the same lateral position: a mirrored location is on the other side.
    if (k.symmetry != "Sym") {
      const float right_x = constraint(g, Part::kRightArm, spec::Slot::kHandLocation).locations[0].end.x();
      EXPECT_LT((loc.end.x() - c.x()) * (right_x - c.x()), 0.0f) << k.symmetry;
    }
    // A curve (a location path) keeps its handedness under an even number of reflections, counting the
    // left/right reflection every mirror symmetry applies to locations.
    const auto& curve = constraint(g, Part::kLeftArm, spec::Slot::kHandLocation, 1).locations[0].curve;
    const bool mirrored = k.symmetry != "Sym";
    const int flips = mirrored + (k.symmetry.find('T', 3) != std::string::npos) +
                      (k.symmetry.find('F', 3) != std::string::npos);
    EXPECT_EQ(curve.shape, flips % 2 == 1 ? CurveShape::kRightC : CurveShape::kLeftC) << k.symmetry;
  }
}

TEST(Resolver, MirroredTargetsWithoutAStartAreNotClamped) {
  // A target (no start) within reach: its mirror is within reach too, and its unset start stays unset.
  for (const std::string symmetry : {"Sym", "SymMS"}) {
    const ResolvedGesture g = resolve_one(symmetric(symmetry));
    const auto& right = constraint(g, Part::kRightArm, spec::Slot::kHandLocation).locations[0];
    const auto& left = constraint(g, Part::kLeftArm, spec::Slot::kHandLocation).locations[0];
    ASSERT_FALSE(left.has_start);
    EXPECT_FALSE(right.reach_clamped) << symmetry;
    EXPECT_FALSE(left.reach_clamped) << symmetry;
    EXPECT_TRUE(left.start.isApprox(right.start)) << symmetry << ": " << left.start.transpose();
  }
}

TEST(Resolver, SymmetryCenterMovesTheMirrorAndOffsetsTheCopy) {
  ResolveOptions options;
  options.clamp_to_reach = false;
  const Vec3 p = location("LocChest LocCenterRight LocNorm");
  // The mirror plane 10 cm to the left of the midline.
  const ResolvedGesture moved = resolve_one(symmetric("SymMS", "10 0 0"), options);
  const Vec3 l = constraint(moved, Part::kLeftArm, spec::Slot::kHandLocation).locations[0].end;
  EXPECT_NEAR(l.x(), 2 * (bv().origin().x() + 0.10f) - p.x(), 1e-5f);
  // Sym with an offset: the left hand does the same 25 cm lower (the corpus's shelf and bridge gestures).
  const ResolvedGesture shifted = resolve_one(symmetric("Sym", "0 0 0 0 -25 0"), options);
  const Vec3 s = constraint(shifted, Part::kLeftArm, spec::Slot::kHandLocation).locations[0].end;
  EXPECT_TRUE(s.isApprox(p + Vec3(0, -0.25f, 0), 1e-5f));
}

TEST(Resolver, ExplicitNonDominantConstraintsWin) {
  std::vector<spec::Diagnostic> ds;
  const ResolvedGesture g =
      resolve_one(description(R"(<symmetrical dominant="right_arm" symmetry="SymMSF"><parallel>
<static scope="right_arm" slot="PalmOrientation" value="DirA"/>
<static scope="left_arm" slot="PalmOrientation" value="DirT"/>
<static scope="right_arm" slot="ExtFingerOrientation" value="DirU"/>
<static scope="left_arm" slot="ExtFingerOrientation" value="DirL"/>
</parallel></symmetrical>)"),
                  {}, &ds);
  EXPECT_EQ(g.count(Part::kLeftArm, spec::Slot::kPalmOrientation), 1);
  EXPECT_TRUE(
      constraint(g, Part::kLeftArm, spec::Slot::kPalmOrientation).directions[0].end.isApprox(-Vec3::UnitZ()));
  EXPECT_EQ(constraint(g, Part::kLeftArm, spec::Slot::kPalmOrientation).mirrored_from, -1);
  // DirT agrees with DirA mirrored front/back: no warning. DirL disagrees with DirU mirrored: a warning.
  const spec::Diagnostic* w = find(ds, "is given inside the symmetry and differs", spec::Severity::kWarning);
  ASSERT_NE(w, nullptr) << test::dump(ds);
  EXPECT_EQ(w->where.line, 6);
  EXPECT_NE(w->message.find("left_arm ExtFingerOrientation DirL"), std::string::npos) << w->message;
  EXPECT_EQ(std::count_if(ds.begin(), ds.end(),
                          [](const auto& d) { return d.severity == spec::Severity::kWarning; }),
            1);
}

TEST(Resolver, LinearMovementsFromDirectionAndDistance) {
  ResolveOptions exact;
  exact.clamp_to_reach = false;  // the arithmetic itself (the top of this stroke lies beyond the reach)
  const ResolvedGesture g = resolve_one(description(R"(<dynamic slot="HandLocation" scope="right_arm">
<dynamicElement type="linear"><value type="start" name="LocHip LocCCenter LocNear"/>
<value type="direction" name="DirU"/><value type="distance" name="40"/></dynamicElement>
<dynamicElement type="linear"><value type="end" name="LocStomach LocCCenter LocNear"/></dynamicElement>
<dynamicElement type="linear"><value type="direction" name="DirA"/><value type="distance" name="DistShort"/></dynamicElement>
</dynamic>)"),
                                        exact);
  const auto& c = constraint(g, Part::kRightArm, spec::Slot::kHandLocation);
  ASSERT_EQ(c.locations.size(), 3u);
  EXPECT_TRUE(c.dynamic);
  const Vec3 start = location("LocHip LocCCenter LocNear");
  EXPECT_TRUE(c.locations[0].start.isApprox(start));
  EXPECT_TRUE(c.locations[0].end.isApprox(start + Vec3(0, 0.40f, 0)));  // 40 cm up
  // The second continues from the first's end.
  EXPECT_TRUE(c.locations[1].has_start);
  EXPECT_TRUE(c.locations[1].start.isApprox(c.locations[0].end));
  // Direction and distance without a start: relative to wherever the wrist is.
  EXPECT_TRUE(c.locations[2].relative);
  EXPECT_TRUE(c.locations[2].end.isApprox(Vec3(0, 0, 0.18f * bv().arm_length(spec::Arm::kRight))));
  EXPECT_EQ(g.stroke_count(Part::kRightArm), 3);
}

TEST(Resolver, CurvesGetTheirPlaneAndShape) {
  const ResolvedGesture g = resolve_one(description(R"(<dynamic slot="HandLocation">
<dynamicElement type="curve"><value type="start" name="LocChest LocCenterRight LocNorm"/>
<value type="end" name="LocChest LocCenterLeft LocNorm"/><value type="normal" name="DirAU"/>
<value type="shape" name="LeftC"/><value type="extent" name="1.0"/></dynamicElement>
<dynamicElement type="curve"><value type="end" name="LocChest LocCenterRight LocNorm"/>
<value type="shape" name="RightS"/><value type="roundness" name="Sharp"/></dynamicElement>
<dynamicElement type="curve"><value type="end" name="LocChest LocCenterRight LocFar"/>
<value type="shape" name="LeftS"/></dynamicElement>
</dynamic>)"));
  const auto& c = constraint(g, Part::kRightArm, spec::Slot::kHandLocation);
  ASSERT_EQ(c.locations.size(), 3u);
  const LocationSegment& s = c.locations[0];
  EXPECT_EQ(s.kind, SegmentKind::kCurve);
  EXPECT_EQ(s.curve.shape, CurveShape::kLeftC);
  EXPECT_FLOAT_EQ(s.curve.extent, 1.0f);
  // The given normal (forward and up) made perpendicular to the chord (to the agent's left, +x), and unit.
  const Vec3 u = (s.end - s.start).normalized();
  EXPECT_NEAR(s.curve.normal.dot(u), 0.0f, 1e-5f);
  EXPECT_NEAR(s.curve.normal.norm(), 1.0f, 1e-5f);
  EXPECT_GT(s.curve.normal.z(), 0.5f);
  EXPECT_GT(s.curve.normal.y(), 0.5f);
  // The S continues from the C's end; without a normal its plane faces forward (the frontal plane).
  const LocationSegment& t = c.locations[1];
  EXPECT_TRUE(t.start.isApprox(s.end));
  EXPECT_EQ(t.curve.shape, CurveShape::kRightS);
  EXPECT_TRUE(t.curve.normal.isApprox(Vec3::UnitZ(), 1e-5f)) << t.curve.normal.transpose();
  EXPECT_FLOAT_EQ(t.curve.roundness, 0.9f);
  EXPECT_FLOAT_EQ(t.curve.extent, 0.5f);  // the default
  // A chord running forward has no frontal plane: the horizontal one.
  const LocationSegment& f = c.locations[2];
  EXPECT_EQ(f.curve.shape, CurveShape::kLeftS);
  EXPECT_NEAR(std::abs(f.curve.normal.y()), 1.0f, 1e-3f) << f.curve.normal.transpose();
  EXPECT_NEAR(f.curve.normal.dot((f.end - f.start).normalized()), 0.0f, 1e-5f);
}

TEST(Resolver, PartsAreNamedAsTheirScopes) {
  for (int i = 0; i < kPartCount; ++i) {
    const Part p = static_cast<Part>(i);
    EXPECT_TRUE(spec::from_string<spec::Scope>(part_name(p)).has_value()) << i;
    const auto arm = arm_of(p);
    EXPECT_EQ(arm.has_value(), p == Part::kRightArm || p == Part::kLeftArm) << part_name(p);
    if (arm) {
      EXPECT_EQ(part_of(*arm), p);
      EXPECT_EQ(part_name(p), spec::to_string(*arm));
    }
  }
  EXPECT_EQ(part_name(Part::kNeck), "neck");
}

TEST(Resolver, FindsRepetitions) {
  // The corpus's perfume gesture: the hand opens and closes three times; the zipper goes up and down twice.
  const ResolvedGesture g = resolve_one(description(R"(<parallel><sequence>
<static slot="HandShape" value="ASL5"/><static slot="HandShape" value="ASLcsmall"/>
<static slot="HandShape" value="ASL5"/><static slot="HandShape" value="ASLcsmall"/>
<static slot="HandShape" value="ASL5"/><static slot="HandShape" value="ASLcsmall"/></sequence>
<dynamic slot="HandLocation"><dynamicElement><value type="start" name="LocHip LocCCenter LocNear"/>
<value type="direction" name="DirU"/><value type="distance" name="40"/></dynamicElement>
<dynamicElement><value type="start" name="LocNeck LocCCenter LocNear"/><value type="direction" name="DirD"/>
<value type="distance" name="40"/></dynamicElement><dynamicElement><value type="start" name="LocHip LocCCenter LocNear"/>
<value type="direction" name="DirU"/><value type="distance" name="40"/></dynamicElement>
<dynamicElement><value type="start" name="LocNeck LocCCenter LocNear"/><value type="direction" name="DirD"/>
<value type="distance" name="40"/></dynamicElement></dynamic></parallel>)"));
  const TimingNode& root = g.timing_tree[0];
  ASSERT_EQ(root.children.size(), 2u);
  const TimingNode& seq = g.timing_tree[root.children[0]];
  EXPECT_EQ(seq.kind, TimingNode::Kind::kSequence);
  EXPECT_EQ(seq.period, 2);
  EXPECT_EQ(seq.repetitions, 3);
  const TimingNode& movement = g.timing_tree[root.children[1]];
  EXPECT_EQ(movement.kind, TimingNode::Kind::kConstraint);
  EXPECT_EQ(movement.period, 2);
  EXPECT_EQ(movement.repetitions, 2);
  EXPECT_EQ(g.stroke_count(Part::kRightArm), 4);
}

std::string symmetric_keyframes(const std::string& symmetry) {
  return description("<symmetrical dominant=\"right_arm\" symmetry=\"" + symmetry + "\">" +
                     R"(<dynamic><keyframing scope="right_arm"><phase>
<frame ftime="1"><posture>(r_shoulder 3 -60 20 10) (r_elbow 3 0 80 0)</posture></frame>
</phase></keyframing></dynamic></symmetrical>)");
}

TEST(Resolver, SagittalSymmetryMirrorsKeyframesOntoTheOtherArm) {
  const body::Skeleton& s = builtin::skeleton();
  const ResolvedGesture g = resolve_one(symmetric_keyframes("SymMS"));
  ASSERT_EQ(g.constraints.size(), 2u);
  const ResolvedConstraint& right = g.constraints[0];
  const ResolvedConstraint& left = g.constraints[1];
  EXPECT_EQ(right.part, Part::kRightArm);
  EXPECT_EQ(left.part, Part::kLeftArm);
  EXPECT_EQ(left.mirrored_from, 0);
  const Keyframe& rf = right.keyframes.at(0).phases.at(0).frames.at(0);
  const Keyframe& lf = left.keyframes.at(0).phases.at(0).frames.at(0);
  ASSERT_EQ(lf.joints.size(), rf.joints.size());
  for (const auto& j : lf.joints) EXPECT_EQ(s.name(j.joint).rfind("l_", 0), 0u) << s.name(j.joint);
  // The left arm's pose is the right arm's mirror image: every left joint at the mirrored right position.
  body::Pose pose(s);
  for (const auto* f : {&rf, &lf}) {
    for (const auto& j : f->joints) pose.local[j.joint] = j.rotation;
  }
  std::vector<body::Transform> model(s.size());
  ASSERT_TRUE(body::local_to_model(s, pose, model));
  const float mid = 0.5f * (s.rest_positions()[s.require("r_shoulder")].x() +
                            s.rest_positions()[s.require("l_shoulder")].x());
  for (const char* side : {"shoulder", "elbow", "wrist"}) {
    const Vec3 r = model[s.require(std::string("r_") + side)].translation;
    const Vec3 l = model[s.require(std::string("l_") + side)].translation;
    EXPECT_TRUE(l.isApprox(Vec3(2 * mid - r.x(), r.y(), r.z()), 1e-3f))
        << side << ": " << l.transpose() << " vs " << r.transpose();
  }
  // The elbow is actually moved (not the rest pose mirrored onto itself).
  const Vec3 rest_elbow = s.rest_positions()[s.require("r_elbow")];
  EXPECT_GT((model[s.require("r_elbow")].translation - rest_elbow).norm(), 0.05f);
}

TEST(Resolver, KeyframesInOtherSymmetriesAreLeftOutWithAWarning) {
  for (const std::string symmetry : {"Sym", "SymMT", "SymMSF"}) {
    std::vector<spec::Diagnostic> ds;
    const ResolvedGesture g = resolve_one(symmetric_keyframes(symmetry), {}, &ds);
    EXPECT_EQ(g.uses(Part::kLeftArm), false) << symmetry;
    EXPECT_TRUE(g.uses(Part::kRightArm)) << symmetry;
    EXPECT_NE(
        find(ds, "keyframes inside a symmetry other than SymMS are not mirrored", spec::Severity::kWarning),
        nullptr)
        << symmetry << "\n"
        << test::dump(ds);
  }
}

TEST(Resolver, KeyframesDriveJointsWithinLimitsAndFaceChannels) {
  std::vector<spec::Diagnostic> ds;
  const ResolvedGesture g = resolve_one(description(R"(<parallel><dynamic><keyframing scope="body"><phase>
<frame ftime="1"><posture>(r_shoulder 3 -82 0 0) (r_elbow 3 0 103 0) (vc2 3 0 10 0) (vc4 3 0 10 0)</posture></frame>
</phase></keyframing></dynamic>
<dynamic><keyframing scope="face"><phase><frame ftime="0.2"><posture>(MUSCLE_BRAUE_LINKS 0.7) (MUSCLE_BRAUE_RECHTS 0.9)
(MUSCLE_AUGE_LINKS_LID 1) (MUSCLE_KIEFER_AUF 0.5) (MUSCLE_MUND_BREIT 0.3)</posture></frame></phase></keyframing></dynamic>
</parallel>)"),
                                        {}, &ds);
  const body::Skeleton& s = builtin::skeleton();
  ASSERT_EQ(g.constraints.size(), 2u);
  EXPECT_EQ(g.constraints[0].part, Part::kBody);
  EXPECT_EQ(g.constraints[1].part, Part::kFace);
  const Keyframe& f = g.constraints[0].keyframes[0].phases[0].frames[0];
  body::Pose pose(s);
  for (const auto& j : f.joints) {
    EXPECT_TRUE(s.within_limits(j.joint, j.rotation)) << s.name(j.joint);
    pose.local[j.joint] = j.rotation;
  }
  EXPECT_EQ(f.joints.size(), 3u);  // vc2 drives vc4, composed with vc4's own rotation
  std::vector<body::Transform> model(s.size());
  ASSERT_TRUE(body::local_to_model(s, pose, model));
  const auto rest = s.rest_positions();
  const int shoulder = s.require("r_shoulder"), elbow = s.require("r_elbow"), wrist = s.require("r_wrist");
  // -82 degrees about z in the arm's frame lifts the right arm sideways (towards -x) ...
  const Vec3 upper = (model[elbow].translation - model[shoulder].translation).normalized();
  EXPECT_LT(upper.x(), -0.9f);
  // ... 103 degrees about -x bends the elbow (the forearm comes forward, +z, of the upper arm's line) ...
  const Vec3 fore = (model[wrist].translation - model[elbow].translation).normalized();
  EXPECT_LT(std::abs(fore.dot(upper)), 0.35f);
  // ... and the neck's +x rotation nods the head forward.
  const int top = s.require("skullbase");
  EXPECT_GT(model[top].translation.z(), rest[top].z() + 0.01f);
  // Face: brows up by the larger of the two, the lid closes, the jaw opens half of its 28 degrees.
  const Keyframe& face = g.constraints[1].keyframes[0].phases[0].frames[0];
  const auto weight = [&](const std::string& channel) {
    for (const auto& w : face.face) {
      if (w.channel == channel) return w.weight;
    }
    return -1.0f;
  };
  EXPECT_FLOAT_EQ(weight("brow_up"), 0.9f);
  EXPECT_FLOAT_EQ(weight("blink"), 1.0f);
  ASSERT_EQ(face.joints.size(), 1u);
  EXPECT_EQ(s.name(face.joints[0].joint), "temporomandibular");
  EXPECT_NEAR(s.hinge(face.joints[0].joint).angle(face.joints[0].rotation) * body::kRadToDeg, 14.0f, 1e-3f);
  EXPECT_NE(find(ds, "ignored: MUSCLE_MUND_BREIT", spec::Severity::kWarning), nullptr) << test::dump(ds);
}

TEST(Resolver, ParametersBoundOrPlaceholders) {
  const std::string text = description(R"(<parallel><static slot="HandShape" value="BSifinger"/>
<static slot="ExtFingerOrientation" value="$refloc" mode="pointTo"/>
<static slot="GazeDirection" value="$refloc" mode="pointTo" scope="head"/></parallel>)");
  ResolveOptions options;
  options.parameters = {{"refloc", Vec3(0.5f, 1.2f, 1.0f)}};
  const ResolvedGesture bound = resolve_one(text, options);
  const auto& finger = constraint(bound, Part::kRightArm, spec::Slot::kExtFingerOrientation);
  EXPECT_TRUE(finger.point_to);
  EXPECT_TRUE(finger.parameter_bound);
  EXPECT_EQ(finger.parameter, "$refloc");
  EXPECT_TRUE(finger.directions[0].end.isApprox(Vec3(0.5f, 1.2f, 1.0f)));
  EXPECT_TRUE(constraint(bound, Part::kHead, spec::Slot::kGazeDirection)
                  .directions[0]
                  .end.isApprox(Vec3(0.5f, 1.2f, 1.0f)));
  const ResolvedGesture unbound = resolve_one(text);
  EXPECT_FALSE(constraint(unbound, Part::kRightArm, spec::Slot::kExtFingerOrientation).parameter_bound);
}

TEST(Resolver, ChopsByDirectionAreRelative) {
  const ResolvedGesture g =
      resolve_one(description(R"(<dynamic slot="HandLocation"><dynamicElement type="chop">
<value type="start" name="DirU"/><value type="end" name="DirR"/></dynamicElement></dynamic>)"));
  const auto& s = constraint(g, Part::kRightArm, spec::Slot::kHandLocation).locations[0];
  EXPECT_EQ(s.kind, SegmentKind::kChop);
  EXPECT_TRUE(s.relative);
  const float d = 0.15f * bv().arm_length(spec::Arm::kRight);
  EXPECT_TRUE(s.start.isApprox(Vec3(0, d, 0)));
  EXPECT_TRUE(s.end.isApprox(Vec3(-d, 0, 0)));
}

TEST(Resolver, ScopesAndDefaults) {
  ResolveOptions left;
  left.default_arm = spec::Arm::kLeft;
  const std::string text = description(R"(<parallel><static slot="HandShape" value="ASL5"/>
<static slot="HandShape" value="ASLa" scope="right_arm"/><static slot="GazeDirection" value="DirA"/>
<static slot="Neck" value="DirAU"/></parallel>)");
  const ResolvedGesture g = resolve_one(text, left);
  EXPECT_EQ(g.count(Part::kLeftArm, spec::Slot::kHandShape), 1);
  EXPECT_EQ(g.count(Part::kRightArm, spec::Slot::kHandShape), 1);
  EXPECT_EQ(g.count(Part::kHead, spec::Slot::kGazeDirection), 1);
  EXPECT_EQ(g.count(Part::kNeck, spec::Slot::kNeck), 1);
  // Reach: an unreachable stretched location is pulled onto the reach sphere and marked.
  const ResolvedGesture far =
      resolve_one(description(R"(<static slot="HandLocation" value="LocStomach LocLeft LocStreched"/>)"));
  const auto& s = constraint(far, Part::kRightArm, spec::Slot::kHandLocation).locations[0];
  EXPECT_TRUE(s.reach_clamped);
  EXPECT_NEAR((s.end - bv().shoulder(spec::Arm::kRight)).norm(),
              builtin::vocabulary().reach() * bv().arm_length(spec::Arm::kRight), 1e-5f);
}

}  // namespace
}  // namespace coverbal::murml

namespace coverbal::murml {
namespace {

spec::Constraint make_static(spec::Slot slot, const std::string& value,
                             spec::Scope scope = spec::Scope::kNone) {
  spec::Constraint c;
  c.kind = spec::NodeKind::kStatic;
  c.slot = slot;
  c.value = value;
  c.scope = scope;
  return c;
}

spec::Constraint make_node(spec::NodeKind kind, std::vector<spec::Constraint> children) {
  spec::Constraint c;
  c.kind = kind;
  c.children = std::move(children);
  return c;
}

TEST(Resolver, SpecsBuiltInCode) {
  // The spec types are plain data: a gesture written in code resolves like one read from MURML.
  spec::Gesture g;
  g.id = "wave";
  g.constraints = make_node(
      spec::NodeKind::kParallel,
      {make_static(spec::Slot::kHandShape, "ASL5"),
       make_static(spec::Slot::kHandLocation, "LocChest LocCenterLeft LocNorm", spec::Scope::kLeftArm)});
  std::vector<spec::Diagnostic> ds;
  const auto r = resolve_gesture(g, bv(), ds);
  ASSERT_TRUE(r.has_value()) << test::dump(ds);
  EXPECT_EQ(r->count(Part::kRightArm, spec::Slot::kHandShape), 1);
  EXPECT_EQ(r->count(Part::kLeftArm, spec::Slot::kHandLocation), 1);
  // An unknown symbol in code is reported without a line (0 = unknown) rather than thrown.
  spec::Gesture bad;
  bad.constraints = make_static(spec::Slot::kHandShape, "NoSuchShape");
  ds.clear();
  EXPECT_FALSE(resolve_gesture(bad, bv(), ds).has_value());
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(spec::to_string(ds[0]).rfind("<input>: error: HandShape: unknown hand shape 'NoSuchShape'", 0),
            0u)
      << spec::to_string(ds[0]);
  // A spec nested deeper than any file may be is an error, not a stack overflow.
  spec::Constraint deep = make_static(spec::Slot::kHandShape, "ASL5");
  for (int i = 0; i < 2000; ++i) deep = make_node(spec::NodeKind::kSequence, {deep});
  spec::Gesture nested;
  nested.constraints = deep;
  ds.clear();
  EXPECT_FALSE(resolve_gesture(nested, bv(), ds).has_value());
  EXPECT_NE(find(ds, "nested deeper than 256 levels"), nullptr);
}

}  // namespace
}  // namespace coverbal::murml
