#include "io/svg.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <pugixml.hpp>
#include <sstream>
#include <vector>

#include "common/error.h"

namespace coverbal::io {
namespace {

pugi::xml_document parse(const SvgDocument& doc) {
  pugi::xml_document x;
  const auto r = x.load_string(doc.str().c_str());
  EXPECT_TRUE(r) << r.description();
  return x;
}

std::vector<std::pair<double, double>> points(const pugi::xml_node& polyline) {
  std::vector<std::pair<double, double>> out;
  std::istringstream in(polyline.attribute("points").value());
  std::string pair;
  while (in >> pair) {
    const auto comma = pair.find(',');
    out.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
  }
  return out;
}

TEST(Svg, RejectsBadInput) {
  EXPECT_THROW(SvgDocument(0, 100), Error);
  EXPECT_THROW(SvgDocument(100, NAN), Error);
  SvgDocument doc(400, 300);
  SvgAxesSpec spec;
  spec.x_min = spec.x_max = 1.0;
  EXPECT_THROW(doc.add_axes(spec), Error);
  spec = {};
  spec.y_max = INFINITY;
  EXPECT_THROW(doc.add_axes(spec), Error);
  spec = {};
  spec.width = -5;
  EXPECT_THROW(doc.add_axes(spec), Error);
  EXPECT_THROW(doc.polyline(0, std::vector<double>{1}, std::vector<double>{1}, {}), Error);  // no axes yet
  const int a = doc.add_axes({});
  EXPECT_THROW(doc.polyline(a, std::vector<double>{1, 2}, std::vector<double>{1}, {}), Error);
  EXPECT_THROW(doc.band(a, 0, NAN, 0, 1, {}), Error);
  EXPECT_THROW(doc.to_x(7, 0.0), Error);
  EXPECT_THROW(doc.save("/nonexistent-dir/x.svg"), Error);
}

TEST(Svg, NiceTicksAtOneTwoFiveSteps) {
  const auto unit = nice_ticks(0, 1, 5);
  const std::vector<double> expected = {0, 0.2, 0.4, 0.6, 0.8, 1.0};
  ASSERT_EQ(unit.size(), expected.size());
  for (std::size_t i = 0; i < unit.size(); ++i) EXPECT_NEAR(unit[i], expected[i], 1e-12);
  const auto t = nice_ticks(-0.37, 1.42, 6);
  ASSERT_GE(t.size(), 4u);
  const double step = t[1] - t[0];
  EXPECT_NEAR(step, 0.2, 1e-12);  // 0.2 lies nearer the raw step 0.3 than 0.5 does (on a log scale)
  EXPECT_GE(t.front(), -0.37);
  EXPECT_LE(t.back(), 1.42);
  for (double v : t) EXPECT_NEAR(std::remainder(v, step), 0.0, 1e-9);
  EXPECT_TRUE(nice_ticks(1, 1, 5).empty());
  EXPECT_TRUE(nice_ticks(0, NAN, 5).empty());
}

// A panel of 400 x 200 px at (50, 20) showing [x0, x1] x [y0, y1].
SvgAxesSpec panel(double x0, double x1, double y0, double y1) {
  SvgAxesSpec spec;
  spec.left = 50;
  spec.top = 20;
  spec.width = 400;
  spec.height = 200;
  spec.x_min = x0;
  spec.x_max = x1;
  spec.y_min = y0;
  spec.y_max = y1;
  return spec;
}

TEST(Svg, MapsDataOntoThePanel) {
  SvgDocument doc(500, 400);
  const int a = doc.add_axes(panel(0, 2, -1, 1));
  EXPECT_DOUBLE_EQ(doc.to_x(a, 0), 50);
  EXPECT_DOUBLE_EQ(doc.to_x(a, 2), 450);
  EXPECT_DOUBLE_EQ(doc.to_y(a, -1), 220);  // y grows upwards
  EXPECT_DOUBLE_EQ(doc.to_y(a, 1), 20);
  doc.polyline(a, std::vector<double>{0, 1, 2}, std::vector<double>{-1, 0, 1}, SvgStyle::line("#ff0000"));
  const auto x = parse(doc);
  const auto line = x.child("svg").find_child_by_attribute("polyline", "stroke", "#ff0000");
  ASSERT_TRUE(line);
  const auto p = points(line);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[1].first, 250, 0.01);
  EXPECT_NEAR(p[1].second, 120, 0.01);
  EXPECT_STREQ(line.attribute("clip-path").value(), "url(#clip0)");
}

TEST(Svg, EqualAspectKeepsUnitsEqual) {
  SvgDocument doc(500, 400);
  SvgAxesSpec spec = panel(0, 1, 0, 1);
  spec.equal_aspect = true;
  const int a = doc.add_axes(spec);
  const double sx = (doc.to_x(a, 1) - doc.to_x(a, 0)), sy = (doc.to_y(a, 0) - doc.to_y(a, 1));
  EXPECT_NEAR(sx, sy, 1e-9);
  // The data still fits.
  EXPECT_LE(doc.axes(a).x_min, 0.0);
  EXPECT_GE(doc.axes(a).x_max, 1.0);
  EXPECT_LE(doc.axes(a).y_min, 0.0);
  EXPECT_GE(doc.axes(a).y_max, 1.0);
}

TEST(Svg, GapsMarkersRulesBandsAndEscapedText) {
  SvgDocument doc(500, 400);
  SvgAxesSpec spec;
  spec.title = "speed <m/s> & \"time\"";
  const int a = doc.add_axes(spec);
  doc.polyline(a, std::vector<double>{0, 0.1, NAN, 0.5, 0.6}, std::vector<double>{0, 0.1, 0.2, 0.5, 0.6},
               SvgStyle::line("#00ff00"));
  doc.marker(a, 0.5, 0.5, SvgMarker::kCircle, 6, SvgStyle::area("#0000ff"));
  doc.marker(a, 5.0, 0.5, SvgMarker::kCircle, 6, SvgStyle::area("#0000ff"));  // outside: skipped
  doc.marker(a, 0.2, 0.2, SvgMarker::kCross, 6, SvgStyle::line("#123456"));
  doc.vertical_rule(a, 0.25, SvgStyle::line("#999999", 1.0, "3 2"), "u1");
  doc.band(a, 0.1, 0.4, 0.0, 0.2, SvgStyle::area("#cccccc"), "stroke");
  doc.band(a, 0.4, 0.1, 0.2, 0.0, SvgStyle::area("#abcdef"));
  doc.legend(a, "wrist speed", SvgStyle::line("#00ff00"));
  const auto x = parse(doc);
  const auto svg = x.child("svg");
  int green = 0;
  for (auto n : svg.children("polyline")) green += std::string(n.attribute("stroke").value()) == "#00ff00";
  EXPECT_EQ(green, 2);  // broken at the NaN
  int circles = 0;
  for (auto n : svg.children("circle")) circles += std::string(n.attribute("fill").value()) == "#0000ff";
  EXPECT_EQ(circles, 1);
  EXPECT_TRUE(svg.find_child_by_attribute("line", "stroke-dasharray", "3 2"));
  EXPECT_TRUE(svg.find_child_by_attribute("rect", "fill", "#cccccc"));
  // A band given right to left is the same band.
  EXPECT_TRUE(svg.find_child_by_attribute("rect", "fill", "#abcdef"));
  EXPECT_EQ(std::string(svg.find_child_by_attribute("rect", "fill", "#abcdef").attribute("width").value()),
            std::string(svg.find_child_by_attribute("rect", "fill", "#cccccc").attribute("width").value()));
  bool title = false, label = false, legend = false;
  for (auto t : svg.children("text")) {
    title |= std::string(t.child_value()) == "speed <m/s> & \"time\"";
    label |= std::string(t.child_value()) == "stroke";
    legend |= std::string(t.child_value()) == "wrist speed";
  }
  EXPECT_TRUE(title);
  EXPECT_TRUE(label);
  EXPECT_TRUE(legend);
  EXPECT_EQ(svg_escape("a<b>&'\""), "a&lt;b&gt;&amp;&apos;&quot;");
}

TEST(Svg, SavesTheDocument) {
  SvgDocument doc(100, 100);
  doc.text(10, 20, "hello", 12, SvgAnchor::kMiddle);
  doc.path("M0 0 L10 10", {});
  const auto path = std::filesystem::path(COVERBAL_BINARY_DIR) / "svg_test_output.svg";
  doc.save(path.string());
  std::ifstream f(path);
  std::stringstream content;
  content << f.rdbuf();
  EXPECT_EQ(content.str(), doc.str());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace coverbal::io
