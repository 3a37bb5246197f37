#include "common/curve_shape.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace coverbal {
namespace {

TEST(CurveShape, EveryShapeRoundTripsThroughItsName) {
  std::set<std::string_view> names;
  for (const CurveShape s : curve_shapes()) {
    EXPECT_EQ(curve_shape_from_string(to_string(s)), s) << to_string(s);
    EXPECT_TRUE(names.insert(to_string(s)).second);
    EXPECT_NE(curve_shape_choices().find(to_string(s)), std::string::npos);
  }
  EXPECT_EQ(names, (std::set<std::string_view>{"LeftC", "RightC", "LeftS", "RightS"}));
  EXPECT_EQ(curve_shape_from_string("leftc"), std::nullopt);  // MURML's names are case-sensitive
  EXPECT_EQ(curve_shape_from_string(""), std::nullopt);
  EXPECT_EQ(curve_shape_from_string("LeftU"), std::nullopt);
}

TEST(CurveShape, SideAndArcs) {
  EXPECT_EQ(side(CurveShape::kLeftC), 1);
  EXPECT_EQ(side(CurveShape::kLeftS), 1);
  EXPECT_EQ(side(CurveShape::kRightC), -1);
  EXPECT_EQ(side(CurveShape::kRightS), -1);
  EXPECT_EQ(arcs(CurveShape::kLeftC), 1);
  EXPECT_EQ(arcs(CurveShape::kRightC), 1);
  EXPECT_EQ(arcs(CurveShape::kLeftS), 2);
  EXPECT_EQ(arcs(CurveShape::kRightS), 2);
}

TEST(CurveShape, AMirrorSwapsLeftAndRightAndTwoMirrorsNothing) {
  EXPECT_EQ(mirrored(CurveShape::kLeftC), CurveShape::kRightC);
  EXPECT_EQ(mirrored(CurveShape::kRightC), CurveShape::kLeftC);
  EXPECT_EQ(mirrored(CurveShape::kLeftS), CurveShape::kRightS);
  EXPECT_EQ(mirrored(CurveShape::kRightS), CurveShape::kLeftS);
  for (const CurveShape s : curve_shapes()) {
    EXPECT_EQ(side(mirrored(s)), -side(s));
    EXPECT_EQ(arcs(mirrored(s)), arcs(s));
    EXPECT_EQ(mirrored(mirrored(s)), s);
    // SymMS reflects once; SymMST, SymMSF twice; SymMSTF three times.
    EXPECT_EQ(reflected(s, 0), s);
    EXPECT_EQ(reflected(s, 1), mirrored(s));
    EXPECT_EQ(reflected(s, 2), s);
    EXPECT_EQ(reflected(s, 3), mirrored(s));
  }
}

}  // namespace
}  // namespace coverbal
