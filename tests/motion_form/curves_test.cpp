// Curves and lines as docs/murml.md documents them, measured on the wrist's path in the rendered BVH: three
// arcs of extent 1/sqrt(3) through points a third of a circle apart make a circle, an arc of extent 1 a half
// circle, examples/circle.xml a circle.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <tuple>

#include "motion.h"

namespace coverbal {
namespace {

namespace fs = std::filesystem;
using test::Rendered;

const fs::path& scratch() { return test::scratch("coverbal-motion-form-test"); }

Rendered render_text(const std::string& name, const std::string& murml) {
  return test::render_text(scratch(), name, murml);
}

std::string cm(const Eigen::Vector3d& p) {
  return std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z());
}

std::string curve(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const std::string& shape,
                  double extent) {
  return "<dynamicElement type=\"curve\"><value type=\"start\" name=\"" + cm(from) +
         "\"/><value type=\"end\" "
         "name=\"" +
         cm(to) + "\"/><value type=\"normal\" name=\"DirA\"/><value type=\"shape\" name=\"" + shape +
         "\"/><value type=\"extent\" name=\"" + std::to_string(extent) + "\"/></dynamicElement>";
}

const std::string kHand =
    "<static scope=\"right_arm\" slot=\"HandShape\" value=\"BSifinger\"/>"
    "<static scope=\"right_arm\" slot=\"PalmOrientation\" value=\"DirD\"/>"
    "<static scope=\"right_arm\" slot=\"ExtFingerOrientation\" value=\"DirA\"/>";

// The points of a circle of radius 10 cm about (x, y) at `z` cm in front, at the given angles (degrees).
Eigen::Vector3d on_circle(double x, double y, double z, double degrees) {
  const double a = degrees * 3.14159265358979 / 180.0;
  return {x + 10.0 * std::cos(a), y + 10.0 * std::sin(a), z};
}

TEST(MotionForm, ThreeArcsOfExtentOneOverRootThreeMakeACircle) {
  const Eigen::Vector3d a = on_circle(-15, -18, 35, 90), b = on_circle(-15, -18, 35, 210),
                        c = on_circle(-15, -18, 35, 330);
  const double e = 1.0 / std::sqrt(3.0);
  // Counterclockwise in (x, y), x to the agent's left: the mover's right (the normal DirA up) is outwards.
  const std::string dynamic = "<dynamic scope=\"right_arm\" slot=\"HandLocation\">" +
                              curve(a, b, "RightC", e) + curve(b, c, "RightC", e) + curve(c, a, "RightC", e) +
                              "</dynamic>";
  const Rendered r = render_text("circle3", test::one_gesture(kHand + dynamic));
  const auto path = test::stroke_path(r);
  ASSERT_GT(path.size(), 20u);
  EXPECT_GE(test::path_roundness(path, Eigen::Vector3d::UnitZ()), 0.95);
}

TEST(MotionForm, TheCircleExampleIsACircle) {
  const Rendered r =
      test::render(fs::path(COVERBAL_SOURCE_DIR) / "examples" / "circle.xml", scratch() / "circle_example");
  ASSERT_EQ(r.run.status, 0) << r.run.out;
  const auto path = test::stroke_path(r);
  ASSERT_GT(path.size(), 20u);
  EXPECT_GE(test::path_roundness(path, Eigen::Vector3d::UnitZ()), 0.95);
}

// An arc of extent 1 is a half circle: its height over the chord half the chord, its path on one circle.
TEST(MotionForm, AnArcOfExtentOneIsAHalfCircle) {
  const Eigen::Vector3d a(-5, -15, 35), b(-25, -15, 35);  // 20 cm to the right, at the chest
  const std::string dynamic =
      "<dynamic scope=\"right_arm\" slot=\"HandLocation\">" + curve(a, b, "LeftC", 1.0) + "</dynamic>";
  const Rendered r = render_text("half", test::one_gesture(kHand + dynamic));
  const auto path = test::stroke_path(r);
  ASSERT_GT(path.size(), 10u);
  // The chord from the path's first to its last point; the height of every point over it.
  const Eigen::Vector3d from = path.front(), to = path.back(), along = (to - from).normalized();
  double height = 0.0;
  for (const auto& p : path) height = std::max(height, ((p - from) - (p - from).dot(along) * along).norm());
  EXPECT_NEAR(height / (0.5 * (to - from).norm()), 1.0, 0.1);
  EXPECT_GE(test::path_roundness(path, Eigen::Vector3d::UnitZ()), 0.9);
}

// A linear stroke after its preparation is straight: within 5% of its length of its line, and after its
// first tenth moving within 15 degrees of the line's direction.
TEST(MotionForm, ALinearStrokeIsStraight) {
  for (const auto& [name, a, b] :
       {std::tuple{"across", Eigen::Vector3d(5, -10, 30), Eigen::Vector3d(-30, -10, 30)},
        std::tuple{"down", Eigen::Vector3d(-20, 5, 35), Eigen::Vector3d(-20, -25, 35)},
        std::tuple{"out", Eigen::Vector3d(-15, -15, 20), Eigen::Vector3d(-25, -5, 50)}}) {
    const std::string dynamic = std::string("<dynamic scope=\"right_arm\" slot=\"HandLocation\">") +
                                "<dynamicElement type=\"linear\"><value type=\"start\" name=\"" + cm(a) +
                                "\"/><value type=\"end\" name=\"" + cm(b) + "\"/></dynamicElement></dynamic>";
    const Rendered r = render_text(std::string("line_") + name, test::one_gesture(kHand + dynamic));
    auto path = test::stroke_path(r);
    ASSERT_GT(path.size(), 5u) << name;
    // A stroke repeated to fill its affiliate goes back and forth: the first pass.
    std::size_t end = 1;
    while (end + 1 < path.size() && (path[end + 1] - path[0]).norm() >= (path[end] - path[0]).norm() - 1e-4)
      ++end;
    path.resize(end + 1);
    const Eigen::Vector3d from = path.front(), to = path.back(), along = (to - from).normalized();
    const double length = (to - from).norm();
    EXPECT_GT(length, 0.2) << name;
    double deviation = 0.0, worst_angle = 0.0;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const Eigen::Vector3d d = path[k] - from;
      deviation = std::max(deviation, (d - d.dot(along) * along).norm());
      if (k > 0 && d.dot(along) > 0.1 * length) {
        const Eigen::Vector3d step = path[k] - path[k - 1];
        if (step.norm() > 1e-4)
          worst_angle = std::max(worst_angle, std::acos(std::clamp(step.normalized().dot(along), -1.0, 1.0)));
      }
    }
    EXPECT_LE(deviation, 0.05 * length) << name;
    EXPECT_LE(worst_angle * 180.0 / 3.14159265358979, 15.0) << name;
  }
}

}  // namespace
}  // namespace coverbal
