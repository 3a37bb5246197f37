#include "production/gesture_planner.h"

#include <gtest/gtest.h>

#include "../support/builtin.h"
#include "../support/json_mutations.h"
#include "common/embedded_data.h"
#include "murml/reader.h"
#include "murml/resolver.h"

namespace coverbal::production {
namespace {

murml::ResolvedGesture resolve_one(const std::string& xml) {
  auto r = murml::parse(xml, "test.xml", builtin::vocabulary());
  for (const auto& d : r.diagnostics) ADD_FAILURE() << spec::to_string(d);
  auto res = murml::resolve(r.utterance, builtin::body_vocabulary());
  for (const auto& d : res.diagnostics) {
    if (d.severity == spec::Severity::kError) ADD_FAILURE() << spec::to_string(d);
  }
  EXPECT_EQ(res.gestures.size(), 1u);
  return res.gestures.empty() ? murml::ResolvedGesture{} : res.gestures.front();
}

std::string description(const std::string& body) {
  return R"(<murml-description scope="hand">)" + body + "</murml-description>";
}

TEST(GesturePlanner, Figure2IsAStaticTwoHandedStroke) {
  const auto g = resolve_one(description(R"xml(
    <symmetrical dominant="right_arm" symmetry="SymMS"><parallel>
      <static slot="HandShape" value="BSflat(FBround all o)(ThCpart o)"/>
      <static slot="PalmOrientation" value="DirL"/>
      <static slot="ExtFingerOrientation" value="DirA"/>
      <static slot="HandLocation" value="LocChest LocCenterRight LocNorm"/>
    </parallel></symmetrical>)xml"));
  const GesturePlan plan = plan_gesture(g, 0, builtin::production_params(), builtin::body_vocabulary());
  ASSERT_EQ(plan.arms.size(), 2u);
  const ArmStroke* r = plan.arm(spec::Arm::kRight);
  const ArmStroke* l = plan.arm(spec::Arm::kLeft);
  ASSERT_TRUE(r && l);
  EXPECT_FALSE(r->dynamic);
  EXPECT_FALSE(r->start_from_current);
  EXPECT_NEAR(plan.stroke_duration, builtin::production_params().static_duration, 1e-9);
  // Mirror images: x negated.
  EXPECT_NEAR(r->start.x(), -l->start.x(), 1e-6);
  EXPECT_NEAR(r->start.y(), l->start.y(), 1e-6);
  EXPECT_LT(r->start.x(), 0.0);  // right of centre
  ASSERT_EQ(r->orientation.size(), 1u);
  // The palms face each other.
  const body::Vec3 rp = r->orientation[0].hand * body::Vec3(1, 0, 0);
  const body::Vec3 lp = l->orientation[0].hand * body::Vec3(-1, 0, 0);
  EXPECT_GT(rp.x(), 0.99f);
  EXPECT_LT(lp.x(), -0.99f);
  ASSERT_EQ(r->hand_shape.size(), 1u);
}

TEST(GesturePlanner, ALinearMovementBecomesGuidingStrokesInTime) {
  const auto g = resolve_one(description(R"xml(
    <parallel>
      <static scope="right_arm" slot="HandShape" value="BSflat"/>
      <dynamic scope="right_arm" slot="HandLocation">
        <dynamicElement type="linear">
          <value type="start" name="LocChest LocCenterRight LocNorm"/>
          <value type="end" name="LocShoulder LocCenterRight LocNorm"/>
        </dynamicElement>
        <dynamicElement type="linear">
          <value type="start" name="LocShoulder LocCenterRight LocNorm"/>
          <value type="end" name="LocShoulder LocRight LocNorm"/>
        </dynamicElement>
      </dynamic>
    </parallel>)xml"));
  const GesturePlan plan = plan_gesture(g, 0, builtin::production_params(), builtin::body_vocabulary());
  ASSERT_EQ(plan.arms.size(), 1u);
  const ArmStroke& a = plan.arms[0];
  EXPECT_TRUE(a.dynamic);
  ASSERT_EQ(a.strokes.size(), 2u);
  EXPECT_GT(a.strokes[0].end_time, 0.1);
  EXPECT_GT(a.strokes[1].end_time, a.strokes[0].end_time + 0.1);
  EXPECT_GT(a.strokes[0].end_position.y(), a.start.y() + 0.05);                    // up
  EXPECT_LT(a.strokes[1].end_position.x(), a.strokes[0].end_position.x() - 0.03);  // then to the right
  EXPECT_NEAR(plan.stroke_duration, a.strokes[1].end_time, 1e-9);
  EXPECT_EQ(plan.breakpoints.size(), 2u);
  EXPECT_FALSE(a.repeatable);
}

// A MURML curve reaches the motor layer with its shape and plane: LeftC moving to the agent's left (+x)
// with the normal forward (+z) bulges up (normal x direction = z x x = +y), its mirror image on the left
// arm (SymMS reflects once) is a RightC moving to the right that bulges up too.
TEST(GesturePlanner, CurvesKeepTheirShapeAndPlaneOnBothArms) {
  const auto g = resolve_one(description(R"xml(
    <symmetrical dominant="right_arm" symmetry="SymMS">
      <dynamic slot="HandLocation">
        <dynamicElement type="curve">
          <value type="start" name="LocChest LocCenterRight LocNorm"/>
          <value type="end" name="LocChest LocCCenter LocNorm"/>
          <value type="normal" name="DirA"/><value type="shape" name="LeftC"/>
        </dynamicElement>
      </dynamic>
    </symmetrical>)xml"));
  const GesturePlan plan = plan_gesture(g, 0, builtin::production_params(), builtin::body_vocabulary());
  for (const spec::Arm arm : {spec::Arm::kRight, spec::Arm::kLeft}) {
    const ArmStroke* a = plan.arm(arm);
    ASSERT_NE(a, nullptr);
    ASSERT_EQ(a->strokes.size(), 1u);
    const motor::GuidingStroke& s = a->strokes[0];
    ASSERT_EQ(s.kind, motor::StrokeKind::kCurvilinear);
    EXPECT_EQ(s.form, arm == spec::Arm::kRight ? CurveShape::kLeftC : CurveShape::kRightC);
    EXPECT_TRUE(s.normal.isApprox(Vec3d::UnitZ(), 1e-6)) << s.normal.transpose();
    const Vec3d chord = s.end_position - a->start;
    EXPECT_GT(arm == spec::Arm::kRight ? chord.x() : -chord.x(), 0.05);  // towards the middle
    for (const Vec3d& p : motor::curve_inner_points(a->start, s, s.curvature)) {
      EXPECT_GT(p.y() - a->start.y(), 0.01) << p.transpose();  // above the chord
    }
  }
}

// data/production/production.json loads; unknown keys at every level of it are errors, wrong types and
// numbers out of range are refused with their path.
TEST(ProductionParams, EveryMistakeInTheParametersIsNamed) {
  const ProductionParams p =
      ProductionParams::from_json(data::file("production/production.json"), "production/production.json");
  EXPECT_EQ(p.stroke_offset, 0.3);
  EXPECT_EQ(p.max_repetitions, 8);
  coverbal::testing::expect_every_mistake_refused(
      data::file("production/production.json"), "production/production.json", {},
      [](const std::string& text) { ProductionParams::from_json(text, "production/production.json"); });
}

}  // namespace
}  // namespace coverbal::production
