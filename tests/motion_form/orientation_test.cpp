// Hand orientation as asked, measured on the rendered BVH (the palm's normal from the index and little
// finger's knuckles, the fingers' direction from the wrist to the middle finger's knuckle): postures a person
// makes easily are within 15 degrees of the asked; where the arm's limits forbid it, the render says so
// with FILE:LINE:COLUMN, in its output and in timeline.json, and the angles it gives are the performed ones.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "motion.h"

namespace coverbal {
namespace {

namespace fs = std::filesystem;
using test::Rendered;

const fs::path& scratch() { return test::scratch("coverbal-orientation-test"); }

// A right-hand gesture holding `location` with the palm and fingers given, the orientation on line 3.
std::string posture(const std::string& location, const std::string& palm, const std::string& fingers) {
  return "<definition><utterance><specification>Look, <time id=\"t1\"/> this is how it goes, <time "
         "id=\"t2\"/> "
         "you see.</specification>\n<behaviorspec id=\"g\"><gesture><affiliate onset=\"t1\" end=\"t2\"/>"
         "<constraints><parallel><static scope=\"right_arm\" slot=\"HandShape\" value=\"BSflat\"/>\n"
         "  <static scope=\"right_arm\" slot=\"PalmOrientation\" value=\"" +
         palm + "\"/><static scope=\"right_arm\" slot=\"ExtFingerOrientation\" value=\"" + fingers +
         "\"/>\n<static scope=\"right_arm\" slot=\"HandLocation\" value=\"" + location +
         "\"/></parallel></constraints></gesture></behaviorspec></utterance></definition>\n";
}

Eigen::Vector3d direction(const std::string& symbol) {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (const char c : symbol.substr(3)) {
    if (c == 'A') d.z() += 1;
    if (c == 'T') d.z() -= 1;
    if (c == 'L') d.x() += 1;
    if (c == 'R') d.x() -= 1;
    if (c == 'U') d.y() += 1;
    if (c == 'D') d.y() -= 1;
  }
  return d.normalized();
}

double degrees_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / 3.14159265358979;
}

struct Measured {
  double palm = 0.0, fingers = 0.0;  // degrees off the asked, in the middle of the stroke's hold
};

// The right hand's palm and finger directions in the middle of the render's first gesture's stroke.
Measured measure(const Rendered& r, const std::string& palm, const std::string& fingers) {
  const auto& s = builtin::skeleton();
  double from = 0.0, to = 0.0;
  for (const auto& p : r.timeline["gestures"][0]["phases"]) {
    if (p["type"] == "stroke" || p["type"] == "hold") {
      if (from == 0.0) from = p["start"].get<double>();
      to = p["end"].get<double>();
    }
  }
  const auto& m = r.model[r.frame_at(0.5 * (from + to))];
  const Eigen::Vector3d wrist = m[s.require("r_wrist")].translation.cast<double>();
  const Eigen::Vector3d index = m[s.require("r_index1")].translation.cast<double>() - wrist;
  const Eigen::Vector3d little = m[s.require("r_pinky1")].translation.cast<double>() - wrist;
  const Eigen::Vector3d middle = m[s.require("r_middle1")].translation.cast<double>() - wrist;
  Measured out;
  out.palm = degrees_between(index.cross(little).normalized(), direction(palm));
  out.fingers = degrees_between(middle.normalized(), direction(fingers));
  return out;
}

Rendered render(const std::string& name, const std::string& murml) {
  return test::render_text(scratch(), name, murml);
}

// Postures a person makes without effort, at the chest, the stomach and out to the side: palm to the
// left, down or up with the fingers forward, the palm towards the body with the fingers up.
// A posture: where the right hand is held, and its palm and finger directions.
struct Posture {
  const char* location;
  const char* palm;
  const char* fingers;

  std::string what() const { return std::string(location) + ", palm " + palm + ", fingers " + fingers; }
  // Rendered as `name` (a failed render fails the test).
  Rendered render_as(const std::string& name) const {
    Rendered r = render(name, posture(location, palm, fingers));
    EXPECT_EQ(r.run.status, 0) << what();
    return r;
  }
};

TEST(Orientation, EasyPosturesAreWithinFifteenDegreesUnwarned) {
  const Posture cases[] = {
      {"LocChest LocCenterRight LocNorm", "DirL", "DirA"},
      {"LocChest LocCenterRight LocNorm", "DirD", "DirA"},
      {"LocChest LocCenterRight LocNorm", "DirU", "DirA"},
      {"LocChest LocCenterRight LocNorm", "DirD", "DirAL"},
      {"LocChest LocCCenter LocNorm", "DirL", "DirA"},
      {"LocStomach LocCenterRight LocNorm", "DirD", "DirA"},
      {"LocStomach LocCenterRight LocNorm", "DirU", "DirA"},
      {"LocAbdomen LocPeripheryRight LocNorm", "DirL", "DirA"},
      {"LocShoulder LocPeripheryRight LocFar", "DirA", "DirU"},
      {"LocShoulder LocPeripheryRight LocFar", "DirL", "DirU"},
  };
  int k = 0;
  for (const Posture& c : cases) {
    const std::string what = c.what();
    const Rendered r = c.render_as("easy" + std::to_string(k++));
    ASSERT_EQ(r.run.status, 0);
    EXPECT_EQ(r.run.out.find("warning"), std::string::npos) << what << ": " << r.run.out;
    EXPECT_TRUE(r.timeline["warnings"].empty()) << what;
    const Measured m = measure(r, c.palm, c.fingers);
    EXPECT_LE(m.palm, 15.0) << what;
    EXPECT_LE(m.fingers, 15.0) << what;
  }
}

// Two postures the joint limits allow only with the elbow in the chest (10 cm deep for the palm turned to the
// body): with the arm kept out of the torso they are warned as such, and are within 30 degrees.
TEST(Orientation, WhatTheTorsoForbidsIsWarnedAsSuch) {
  const Posture cases[] = {
      {"LocChest LocCenterRight LocNorm", "DirT", "DirU"},
      {"LocChest LocCCenter LocNorm", "DirU", "DirA"},
  };
  int k = 0;
  for (const Posture& c : cases) {
    const std::string what = c.what();
    const Rendered r = c.render_as("torso" + std::to_string(k++));
    ASSERT_EQ(r.run.status, 0);
    EXPECT_NE(r.run.out.find(std::string("orientation asked (palm ") + c.palm + ", fingers " + c.fingers +
                             ") where its wrist is: with the arm kept out of the torso, its joint limits"),
              std::string::npos)
        << what << ": " << r.run.out;
    ASSERT_EQ(r.timeline["warnings"].size(), 1u) << what;
    const Measured m = measure(r, c.palm, c.fingers);
    EXPECT_LE(std::max(m.palm, m.fingers), 30.0) << what;
  }
}

// The "stop" hand at the chest (palm forward, fingers up) is beyond the wrist's and forearm's ranges there:
// the warning points at the orientation, names the gesture and what was asked, and its angles are those the
// BVH shows.
TEST(Orientation, WhatTheLimitsForbidIsAWarningWithThePerformedAngles) {
  const Rendered r = render("stop", posture("LocChest LocCenterRight LocNorm", "DirA", "DirU"));
  ASSERT_EQ(r.run.status, 0);
  const std::regex line(
      R"re(stop\.xml:3:3: warning: gesture 'g': the right hand cannot take the orientation )re"
      R"re(asked \(palm DirA, fingers DirU\)[^\n]* palm (\d+)° and the fingers (\d+)° off)re");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(r.run.out, match, line)) << r.run.out;
  const double palm = std::stod(match[1]), fingers = std::stod(match[2]);
  EXPECT_GT(std::max(palm, fingers), 15.0);
  const Measured m = measure(r, "DirA", "DirU");
  EXPECT_NEAR(m.palm, palm, 4.0);
  EXPECT_NEAR(m.fingers, fingers, 4.0);
  // The same warning in timeline.json, with its place.
  ASSERT_EQ(r.timeline["warnings"].size(), 1u) << r.timeline["warnings"].dump();
  const auto& w = r.timeline["warnings"][0];
  EXPECT_EQ(fs::path(w["file"].get<std::string>()).filename(), "stop.xml");
  EXPECT_EQ(w["line"], 3);
  EXPECT_EQ(w["column"], 3);
  EXPECT_NE(w["message"].get<std::string>().find("gesture 'g'"), std::string::npos);
}

// A BML realizer tells it as warningFeedback of the behaviour, and performs the gesture.
TEST(Orientation, ABmlBlockGetsTheWarningAsFeedback) {
  const Rendered r = render("stop_bml", R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1">
  <speech id="s1"><text>Stop <sync id="w"/> right there.</text></speech>
  <murmlgesture id="g1" stroke="s1:w" xmlns="http://www.techfak.uni-bielefeld.de/ags/soa/murml">
    <murml-description><parallel><static scope="right_arm" slot="HandShape" value="BSflat"/>
      <static scope="right_arm" slot="PalmOrientation" value="DirA"/>
      <static scope="right_arm" slot="ExtFingerOrientation" value="DirU"/>
      <static scope="right_arm" slot="HandLocation" value="LocChest LocCenterRight LocNorm"/>
    </parallel></murml-description>
  </murmlgesture>
</bml>)");
  ASSERT_EQ(r.run.status, 0);
  const std::string feedback = test::slurp(r.dir / "feedback.xml");
  EXPECT_NE(feedback.find(R"(<warningFeedback id="bml1:g1" type="CANNOT_CREATE_BEHAVIOR")"),
            std::string::npos)
      << feedback;
  EXPECT_NE(r.run.out.find("stop_bml.xml:5:7: warning: gesture 'g1': the right hand cannot take"),
            std::string::npos)
      << r.run.out;
  ASSERT_EQ(r.timeline["gestures"].size(), 1u);
}

// A lexeme's orientation is written in the gestuary: its warning is at the behaviour that asked for it, and
// the other hand's, mirrored, says so.
TEST(Orientation, ALexemesWarningIsAtItsBehaviour) {
  const fs::path input = scratch() / "lexeme.xml";
  std::ofstream(input) << R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1">
  <speech id="s1"><text>This is <sync id="w"/> how it is.</text></speech>
  <gesture id="g1" lexeme="POINT" mode="BOTH_HANDS" stroke="s1:w"/>
</bml>)";
  const test::Run c = test::run_coverbal("check " + input.string());
  EXPECT_EQ(c.status, 0) << c.out;
  // (POINT, the arm half stretched forward at shoulder height, is still 14-16 degrees off: docs/motor.md.)
  for (const std::string hand : {"right hand", "left hand"}) {
    EXPECT_NE(c.out.find("lexeme.xml:3:3: warning: gesture 'g1': the " + hand + " cannot take"),
              std::string::npos)
        << c.out;
  }
  EXPECT_NE(c.out.find("(palm PalmL mirrored, fingers DirA mirrored)"), std::string::npos) << c.out;
  EXPECT_EQ(c.out.find("gestuary.xml"), std::string::npos) << c.out;
}

// `coverbal check` says the same before anything is performed (one rule for both).
TEST(Orientation, CheckWarnsAsRenderDoes) {
  const fs::path input = scratch() / "stop_check.xml";
  std::ofstream(input) << posture("LocChest LocCenterRight LocNorm", "DirA", "DirU");
  const test::Run c = test::run_coverbal("check " + input.string());
  EXPECT_EQ(c.status, 0) << c.out;
  EXPECT_NE(c.out.find("stop_check.xml:3:3: warning: gesture 'g': the right hand cannot take"),
            std::string::npos)
      << c.out;
}

}  // namespace
}  // namespace coverbal
