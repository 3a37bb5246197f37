// A small SVG plot builder: a document of plot panels (axes with ticks, labels and a title), each mapping
// data coordinates onto its rectangle, with polylines, markers, bands, vertical rules and text drawn in
// data coordinates; plus free text and paths in document coordinates. Used for the motor figures (paths and
// speed profiles after Kopp & Wachsmuth's Figure 5) and for timeline.svg (after their Figure 10).
//
// Set-up code, not the frame path: it allocates freely and throws coverbal::Error on bad input (an empty
// data range, a non-finite size, a file that cannot be written).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace coverbal::io {

struct SvgStyle {
  std::string stroke = "#000000";
  double stroke_width = 1.0;
  std::string fill = "none";
  double opacity = 1.0;
  std::string dash;  // SVG stroke-dasharray, e.g. "4 2"; empty: solid

  // A line of a colour ("#rrggbb"), width and dash pattern.
  static SvgStyle line(std::string color, double width = 1.0, std::string dash = {}) {
    SvgStyle s;
    s.stroke = std::move(color);
    s.stroke_width = width;
    s.dash = std::move(dash);
    return s;
  }
  // A filled area without outline.
  static SvgStyle area(std::string fill, double opacity = 1.0) {
    SvgStyle s;
    s.stroke = "none";
    s.fill = std::move(fill);
    s.opacity = opacity;
    return s;
  }
};

enum class SvgAnchor { kStart, kMiddle, kEnd };
enum class SvgMarker { kCircle, kSquare, kCross, kTriangle };

// A plot panel: the data rectangle [x_min, x_max] x [y_min, y_max] drawn into the document rectangle
// (left, top, width, height); y grows upwards.
struct SvgAxesSpec {
  double left = 60, top = 30, width = 400, height = 250;  // document units (px)
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  std::string title, x_label, y_label;
  bool grid = true;
  // Widen one data range so that a unit is as long on both axes (for paths in space).
  bool equal_aspect = false;
  int target_ticks = 6;  // about this many ticks per axis, at 1-2-5 steps
};

class SvgDocument {
 public:
  // A document of width x height px with a white background.
  SvgDocument(double width, double height);

  // Adds a panel, draws its frame, ticks, tick labels, grid, labels and title; returns its index.
  int add_axes(const SvgAxesSpec& spec);
  // The data ranges of a panel (after equal_aspect adjustment).
  const SvgAxesSpec& axes(int index) const;
  // Document coordinates of a data point of panel `axes`.
  double to_x(int axes, double x) const;
  double to_y(int axes, double y) const;

  // A line through the data points, clipped to the panel; non-finite points break it into pieces.
  void polyline(int axes, std::span<const double> xs, std::span<const double> ys, const SvgStyle& style);
  // A marker of `size` px at a data point (skipped when not finite or outside the panel).
  void marker(int axes, double x, double y, SvgMarker shape, double size, const SvgStyle& style);
  // A vertical rule across the panel at data x (e.g. a breakpoint), optionally labelled at its top.
  void vertical_rule(int axes, double x, const SvgStyle& style, std::string_view label = {});
  // A filled band over data [x0, x1] and [y0, y1] (e.g. a movement phase), optionally labelled inside.
  void band(int axes, double x0, double x1, double y0, double y1, const SvgStyle& style,
            std::string_view label = {});
  // A legend entry: a short line in `style` and its label, stacked in the panel's top right corner.
  void legend(int axes, std::string_view label, const SvgStyle& style);
  // Text at a data point of a panel, or at document coordinates.
  void text(int axes, double x, double y, std::string_view text, double size = 11,
            SvgAnchor anchor = SvgAnchor::kStart);
  void text(double x, double y, std::string_view text, double size = 11, SvgAnchor anchor = SvgAnchor::kStart,
            std::string_view color = "#000000");
  // A raw SVG path (its d attribute in document coordinates).
  void path(std::string_view d, const SvgStyle& style);

  // The document as SVG text.
  std::string str() const;
  // Writes it to `path` atomically (io::write_file_atomically: nothing is left behind when it fails; throws
  // coverbal::Error then).
  void save(const std::string& path) const;

 private:
  struct Panel {
    SvgAxesSpec spec;
    int legend_entries = 0;
  };
  const Panel& panel(int axes) const;
  std::string style_attributes(const SvgStyle& style) const;

  double width_, height_;
  std::vector<Panel> panels_;
  std::string body_;
};

// "Nice" tick positions (multiples of 1, 2 or 5 times a power of ten) covering [lo, hi], about `target`.
std::vector<double> nice_ticks(double lo, double hi, int target);
// Escapes &, <, >, " and ' for SVG text and attributes.
std::string svg_escape(std::string_view text);

}  // namespace coverbal::io
