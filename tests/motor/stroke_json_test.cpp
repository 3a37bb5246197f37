#include "motor/stroke_json.h"

#include <gtest/gtest.h>

#include <string>

#include "../support/builtin.h"
#include "../support/json_mutations.h"
#include "common/embedded_data.h"
#include "common/error.h"
#include "motor/trajectory.h"

namespace coverbal::motor {
namespace {

std::string error_of(const std::string& json) {
  try {
    parse_stroke_sequences(json, "t.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const std::string kOne =
    R"({"sequences": [{"name": "a", "title": "A", "start": {"time": 0, "position": [0, 1.2, 0.3]},
  "strokes": [{"type": "linear", "end": [0.1, 1.2, 0.3], "time": 0.5, "gain": 1.5, "velocity": [0, 0, 0], "label": "p"},
              {"type": "curve", "end": [0.2, 1.3, 0.3], "time": 1.0, "normal": [0, 0, 1], "shape": "RightS",
               "curvature": 0.7, "roundness": -0.5, "skewness": 0.25}]}]})";

TEST(StrokeJson, ReadsEveryField) {
  const auto seqs = parse_stroke_sequences(kOne, "t.json");
  ASSERT_EQ(seqs.size(), 1u);
  const auto& s = seqs[0];
  EXPECT_EQ(s.name, "a");
  EXPECT_EQ(s.title, "A");
  EXPECT_EQ(s.start.position, Vec3d(0, 1.2, 0.3));
  ASSERT_EQ(s.strokes.size(), 2u);
  EXPECT_EQ(s.labels, (std::vector<std::string>{"p", ""}));
  EXPECT_EQ(s.strokes[0].kind, StrokeKind::kLinear);
  EXPECT_EQ(s.strokes[0].gain, 1.5);
  EXPECT_TRUE(s.strokes[0].has_end_velocity());
  EXPECT_EQ(s.strokes[1].kind, StrokeKind::kCurvilinear);
  EXPECT_EQ(s.strokes[1].form, CurveForm::kRightS);
  EXPECT_EQ(s.strokes[1].curvature, 0.7);
  EXPECT_EQ(s.strokes[1].roundness, -0.5);
  EXPECT_EQ(s.strokes[1].skewness, 0.25);
  EXPECT_FALSE(s.strokes[1].has_end_velocity());
  EXPECT_TRUE(std::isnan(s.strokes[1].gain));
}

TEST(StrokeJson, TheBuiltInFiguresFormTrajectories) {
  const auto seqs = parse_stroke_sequences(data::file("motor/figures.json"), "motor/figures.json");
  EXPECT_GE(seqs.size(), 5u);
  bool circle = false;
  for (const auto& s : seqs) {
    Trajectory t;
    EXPECT_EQ(form_trajectory(builtin::trajectory_params(), s.start, s.strokes, t), FormStatus::kOk)
        << s.name;
    EXPECT_TRUE(t.collision_free()) << s.name;
    circle |= s.name == "figure7";
  }
  EXPECT_TRUE(circle);
}

TEST(StrokeJson, NamesEveryProblem) {
  auto replaced = [](const std::string& from, const std::string& to) {
    std::string j = kOne;
    const auto at = j.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return j.replace(at, from.size(), to);
  };
  EXPECT_NE(error_of("{").find("t.json"), std::string::npos);
  EXPECT_NE(error_of("[]").find("top level"), std::string::npos);
  EXPECT_NE(error_of("{}").find("sequences: missing"), std::string::npos);
  EXPECT_NE(error_of(R"({"sequences": [1]})").find("must be an object"), std::string::npos);
  EXPECT_NE(error_of(R"({"sequences": [], "extra": 1})").find("extra: unknown key"), std::string::npos);
  EXPECT_NE(error_of(replaced(R"("title": "A")", R"("titel": "A")"))
                .find("t.json: sequences[0].titel: unknown key (expected name, title, start, strokes)"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(R"("type": "linear")", R"("type": "line")")).find("neither linear nor curve"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(R"("shape": "RightS")", R"("shape": "RightZ")")).find("'RightZ' is none of"),
            std::string::npos);
  EXPECT_NE(
      error_of(replaced(R"("normal": [0, 0, 1])", R"("normal": [0, 0])")).find("normal: must be an array"),
      std::string::npos);
  EXPECT_NE(error_of(replaced(R"("time": 0.5,)", R"("time": "soon",)")).find("time: must be a number"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(R"("gain": 1.5,)", R"("gain": 1.5, "colour": 2,)")).find("unknown key"),
            std::string::npos);
  // Validation of the strokes themselves, with the sequence's name.
  EXPECT_NE(
      error_of(replaced(R"("normal": [0, 0, 1])", R"("normal": [1, 1, 0])")).find("sequence 'a': stroke 2:"),
      std::string::npos);
  EXPECT_NE(error_of(replaced(R"("time": 1.0)", R"("time": 0.2)")).find("stroke 2: end time"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(R"("curvature": 0.7)", R"("curvature": 7)")).find("curvature"),
            std::string::npos);
  EXPECT_NE(
      error_of(
          R"({"sequences": [{"name": "e", "start": {"time": 0, "position": [0, 1, 0]}, "strokes": []}]})")
          .find("no stroke"),
      std::string::npos);
}

// Unknown keys are errors at every level of data/motor/figures.json; wrong types and numbers out of range
// are refused with their path.
TEST(StrokeJson, EveryMistakeInTheBuiltInFiguresIsNamed) {
  coverbal::testing::expect_every_mistake_refused(
      data::file("motor/figures.json"), "motor/figures.json", {},
      [](const std::string& text) { parse_stroke_sequences(text, "motor/figures.json"); });
}

}  // namespace
}  // namespace coverbal::motor
