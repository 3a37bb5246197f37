// End-to-end: coverbal figures draws the stroke sequences as SVG (and refuses bad input cleanly).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <pugixml.hpp>
#include <string>

#include "../cli/run.h"

namespace coverbal::motor {
namespace {

namespace fs = std::filesystem;
using coverbal::test::run_coverbal;

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::path(COVERBAL_BINARY_DIR) / "figures_test" / name;
  fs::remove_all(dir);
  return dir;
}

int count(const pugi::xml_node& svg, const char* element) {
  int n = 0;
  for (auto e : svg.children(element)) (void)e, ++n;
  return n;
}

TEST(Figures, DrawsFigure5AndFigure7) {
  const fs::path dir = fresh("builtin");
  const auto r = run_coverbal("figures -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* name : {"figure5.svg", "figure7.svg"}) {
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_file((dir / name).c_str())) << name;
    const auto svg = doc.child("svg");
    ASSERT_TRUE(svg) << name;
    // Per sequence a path and a speed profile (plus the grid lines and ticks).
    EXPECT_GE(count(svg, "polyline"), 2) << name;
    EXPECT_GE(count(svg, "circle"), 4) << name;  // breakpoints and inner points
    EXPECT_NE(r.out.find(name), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir / "figure5.svg.tmp"));
}

TEST(Figures, RefusesBadInputAndPlaces) {
  const fs::path dir = fresh("bad");
  fs::create_directories(dir);
  const fs::path data = dir / "strokes.json";
  std::ofstream(data) << R"({"sequences": [{"name": "s", "start": {"time": 0, "position": [0, 1.2, 0.3]},
    "strokes": [{"type": "linear", "end": [0.1, 1.2, 0.3], "time": -1}]}]})";
  auto r = run_coverbal("figures -o " + (dir / "out").string() + " --data " + data.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("strokes.json: sequence 's': stroke 1: end time"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out" / "figure5.svg"));
  r = run_coverbal("figures -o " + (dir / "out").string() + " --data " + (dir / "missing.json").string());
  EXPECT_EQ(r.status, 1) << r.out;
  r = run_coverbal("figures -o /proc/no-such-place");
  EXPECT_EQ(r.status, 3) << r.out;
  r = run_coverbal("figures");
  EXPECT_EQ(r.status, 2) << r.out;
  // A file of single sequences only: figure5.svg alone.
  std::ofstream(data) << R"({"sequences": [{"name": "s", "start": {"time": 0, "position": [0, 1.2, 0.3]},
    "strokes": [{"type": "linear", "end": [0.1, 1.25, 0.3], "time": 0.5}]}]})";
  r = run_coverbal("figures -o " + (dir / "one").string() + " --data " + data.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "one" / "figure5.svg"));
  EXPECT_FALSE(fs::exists(dir / "one" / "figure7.svg"));
}

}  // namespace
}  // namespace coverbal::motor
