#include "io/svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "io/atomic_file.h"

namespace coverbal::io {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  // Trim trailing zeros ("12.50" -> "12.5", "3.00" -> "3").
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

// A tick label with as many decimals as the step needs.
std::string tick_label(double v, double step) {
  int decimals = 0;
  while (decimals < 6 &&
         std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) > 1e-6) {
    ++decimals;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return buf;
}

const char* anchor_name(SvgAnchor a) {
  switch (a) {
    case SvgAnchor::kStart:
      return "start";
    case SvgAnchor::kMiddle:
      return "middle";
    case SvgAnchor::kEnd:
      return "end";
  }
  return "start";
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

std::string svg_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!finite(lo) || !finite(hi) || !(hi > lo) || target < 1) return {};
  // The 1-2-5 step nearest to the raw step on a log scale.
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {2.0, 5.0, 10.0}) {
    if (std::abs(std::log(m * magnitude / raw)) < std::abs(std::log(step / raw))) step = m * magnitude;
  }
  std::vector<double> ticks;
  // Multiples of the step, each computed rather than accumulated.
  for (long k = static_cast<long>(std::ceil(lo / step - 1e-9)); k * step <= hi + step * 1e-9; ++k) {
    ticks.push_back(k * step + 0.0);
  }
  return ticks;
}

SvgDocument::SvgDocument(double width, double height) : width_(width), height_(height) {
  if (!(finite(width) && finite(height) && width > 0 && height > 0)) {
    throw Error("svg: the document size must be positive and finite");
  }
  body_ += "<rect x=\"0\" y=\"0\" width=\"" + num(width) + "\" height=\"" + num(height) +
           "\" fill=\"#ffffff\"/>\n";
}

const SvgDocument::Panel& SvgDocument::panel(int axes) const {
  if (axes < 0 || axes >= static_cast<int>(panels_.size()))
    throw Error("svg: no axes " + std::to_string(axes));
  return panels_[axes];
}

const SvgAxesSpec& SvgDocument::axes(int index) const { return panel(index).spec; }

double SvgDocument::to_x(int axes, double x) const {
  const auto& s = panel(axes).spec;
  return s.left + (x - s.x_min) / (s.x_max - s.x_min) * s.width;
}

double SvgDocument::to_y(int axes, double y) const {
  const auto& s = panel(axes).spec;
  return s.top + s.height - (y - s.y_min) / (s.y_max - s.y_min) * s.height;
}

std::string SvgDocument::style_attributes(const SvgStyle& style) const {
  std::string a = " stroke=\"" + svg_escape(style.stroke) + "\" stroke-width=\"" + num(style.stroke_width) +
                  "\" fill=\"" + svg_escape(style.fill) + "\"";
  if (style.opacity < 1.0) a += " opacity=\"" + num(style.opacity) + "\"";
  if (!style.dash.empty()) a += " stroke-dasharray=\"" + svg_escape(style.dash) + "\"";
  return a;
}

int SvgDocument::add_axes(const SvgAxesSpec& in) {
  SvgAxesSpec s = in;
  for (double v : {s.left, s.top, s.width, s.height, s.x_min, s.x_max, s.y_min, s.y_max}) {
    if (!finite(v)) throw Error("svg: axes '" + s.title + "': coordinates and ranges must be finite");
  }
  if (!(s.width > 0 && s.height > 0)) throw Error("svg: axes '" + s.title + "': the panel must have a size");
  if (!(s.x_max > s.x_min && s.y_max > s.y_min)) throw Error("svg: axes '" + s.title + "': empty data range");
  if (s.equal_aspect) {
    const double scale = std::max((s.x_max - s.x_min) / s.width, (s.y_max - s.y_min) / s.height);
    const double cx = 0.5 * (s.x_min + s.x_max), cy = 0.5 * (s.y_min + s.y_max);
    s.x_min = cx - 0.5 * scale * s.width;
    s.x_max = cx + 0.5 * scale * s.width;
    s.y_min = cy - 0.5 * scale * s.height;
    s.y_max = cy + 0.5 * scale * s.height;
  }
  const int index = static_cast<int>(panels_.size());
  panels_.push_back({s, 0});

  const double l = s.left, t = s.top, w = s.width, h = s.height;
  body_ += "<defs><clipPath id=\"clip" + std::to_string(index) + "\"><rect x=\"" + num(l) + "\" y=\"" +
           num(t) + "\" width=\"" + num(w) + "\" height=\"" + num(h) + "\"/></clipPath></defs>\n";
  const auto xt = nice_ticks(s.x_min, s.x_max, s.target_ticks);
  const auto yt = nice_ticks(s.y_min, s.y_max, s.target_ticks);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double v : xt) {
    const double x = to_x(index, v);
    if (s.grid) {
      body_ += "<line x1=\"" + num(x) + "\" y1=\"" + num(t) + "\" x2=\"" + num(x) + "\" y2=\"" + num(t + h) +
               "\" stroke=\"#e4e4e4\" stroke-width=\"1\"/>\n";
    }
    body_ += "<line x1=\"" + num(x) + "\" y1=\"" + num(t + h) + "\" x2=\"" + num(x) + "\" y2=\"" +
             num(t + h + 4) + "\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
    text(x, t + h + 15, tick_label(v, xstep), 10, SvgAnchor::kMiddle);
  }
  for (double v : yt) {
    const double y = to_y(index, v);
    if (s.grid) {
      body_ += "<line x1=\"" + num(l) + "\" y1=\"" + num(y) + "\" x2=\"" + num(l + w) + "\" y2=\"" + num(y) +
               "\" stroke=\"#e4e4e4\" stroke-width=\"1\"/>\n";
    }
    body_ += "<line x1=\"" + num(l - 4) + "\" y1=\"" + num(y) + "\" x2=\"" + num(l) + "\" y2=\"" + num(y) +
             "\" stroke=\"#000000\" stroke-width=\"1\"/>\n";
    text(l - 6, y + 3.5, tick_label(v, ystep), 10, SvgAnchor::kEnd);
  }
  body_ += "<rect x=\"" + num(l) + "\" y=\"" + num(t) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
           "\" stroke=\"#000000\" stroke-width=\"1\" fill=\"none\"/>\n";
  if (!s.title.empty()) text(l + 0.5 * w, t - 8, s.title, 12, SvgAnchor::kMiddle);
  if (!s.x_label.empty()) text(l + 0.5 * w, t + h + 30, s.x_label, 11, SvgAnchor::kMiddle);
  if (!s.y_label.empty()) {
    body_ +=
        "<text x=\"0\" y=\"0\" font-family=\"sans-serif\" font-size=\"11\" text-anchor=\"middle\" "
        "transform=\"translate(" +
        num(l - 42) + "," + num(t + 0.5 * h) + ") rotate(-90)\">" + svg_escape(s.y_label) + "</text>\n";
  }
  return index;
}

void SvgDocument::polyline(int axes, std::span<const double> xs, std::span<const double> ys,
                           const SvgStyle& style) {
  if (xs.size() != ys.size())
    throw Error("svg: polyline with " + std::to_string(xs.size()) + " x and " + std::to_string(ys.size()) +
                " y values");
  panel(axes);
  std::string points;
  auto flush = [&] {
    if (points.empty()) return;
    body_ += "<polyline points=\"" + points + "\"" + style_attributes(style) + " clip-path=\"url(#clip" +
             std::to_string(axes) + ")\" stroke-linejoin=\"round\"/>\n";
    points.clear();
  };
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (!finite(xs[i]) || !finite(ys[i])) {
      flush();
      continue;
    }
    if (!points.empty()) points += ' ';
    points += num(to_x(axes, xs[i])) + "," + num(to_y(axes, ys[i]));
  }
  flush();
}

void SvgDocument::marker(int axes, double x, double y, SvgMarker shape, double size, const SvgStyle& style) {
  const auto& s = panel(axes).spec;
  if (!finite(x) || !finite(y) || x < s.x_min || x > s.x_max || y < s.y_min || y > s.y_max) return;
  const double px = to_x(axes, x), py = to_y(axes, y), r = 0.5 * size;
  switch (shape) {
    case SvgMarker::kCircle:
      body_ += "<circle cx=\"" + num(px) + "\" cy=\"" + num(py) + "\" r=\"" + num(r) + "\"" +
               style_attributes(style) + "/>\n";
      break;
    case SvgMarker::kSquare:
      body_ += "<rect x=\"" + num(px - r) + "\" y=\"" + num(py - r) + "\" width=\"" + num(size) +
               "\" height=\"" + num(size) + "\"" + style_attributes(style) + "/>\n";
      break;
    case SvgMarker::kCross:
      path("M" + num(px - r) + " " + num(py - r) + " L" + num(px + r) + " " + num(py + r) + " M" +
               num(px - r) + " " + num(py + r) + " L" + num(px + r) + " " + num(py - r),
           style);
      break;
    case SvgMarker::kTriangle:
      path("M" + num(px) + " " + num(py - r) + " L" + num(px + r) + " " + num(py + r) + " L" + num(px - r) +
               " " + num(py + r) + " Z",
           style);
      break;
  }
}

void SvgDocument::vertical_rule(int axes, double x, const SvgStyle& style, std::string_view label) {
  const auto& s = panel(axes).spec;
  if (!finite(x) || x < s.x_min || x > s.x_max) return;
  const double px = to_x(axes, x);
  body_ += "<line x1=\"" + num(px) + "\" y1=\"" + num(s.top) + "\" x2=\"" + num(px) + "\" y2=\"" +
           num(s.top + s.height) + "\"" + style_attributes(style) + "/>\n";
  if (!label.empty()) text(px + 2, s.top + 10, label, 9, SvgAnchor::kStart, style.stroke);
}

void SvgDocument::band(int axes, double x0, double x1, double y0, double y1, const SvgStyle& style,
                       std::string_view label) {
  const auto& s = panel(axes).spec;
  if (!finite(x0) || !finite(x1) || !finite(y0) || !finite(y1))
    throw Error("svg: band coordinates must be finite");
  const double xlo = std::clamp(std::min(x0, x1), s.x_min, s.x_max),
               xhi = std::clamp(std::max(x0, x1), s.x_min, s.x_max);
  x0 = xlo;
  x1 = xhi;
  const double ylo = std::clamp(std::min(y0, y1), s.y_min, s.y_max),
               yhi = std::clamp(std::max(y0, y1), s.y_min, s.y_max);
  if (!(x1 > x0) || !(yhi > ylo)) return;
  const double px = to_x(axes, x0), py = to_y(axes, yhi);
  body_ += "<rect x=\"" + num(px) + "\" y=\"" + num(py) + "\" width=\"" + num(to_x(axes, x1) - px) +
           "\" height=\"" + num(to_y(axes, ylo) - py) + "\"" + style_attributes(style) + "/>\n";
  if (!label.empty())
    text(0.5 * (px + to_x(axes, x1)), 0.5 * (py + to_y(axes, ylo)) + 3.5, label, 9, SvgAnchor::kMiddle);
}

void SvgDocument::legend(int axes, std::string_view label, const SvgStyle& style) {
  panel(axes);  // throws for a bad index
  Panel& p = panels_[static_cast<std::size_t>(axes)];
  const auto& s = p.spec;
  const double y = s.top + 14 + 14 * p.legend_entries++;
  const double x = s.left + s.width - 8;
  body_ += "<line x1=\"" + num(x - 130) + "\" y1=\"" + num(y - 3.5) + "\" x2=\"" + num(x - 110) + "\" y2=\"" +
           num(y - 3.5) + "\"" + style_attributes(style) + "/>\n";
  text(x - 105, y, label, 10, SvgAnchor::kStart);
}

void SvgDocument::text(int axes, double x, double y, std::string_view t, double size, SvgAnchor anchor) {
  if (!finite(x) || !finite(y)) return;
  text(to_x(axes, x), to_y(axes, y), t, size, anchor);
}

void SvgDocument::text(double x, double y, std::string_view t, double size, SvgAnchor anchor,
                       std::string_view color) {
  if (!finite(x) || !finite(y)) return;
  body_ += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-family=\"sans-serif\" font-size=\"" +
           num(size) + "\" text-anchor=\"" + anchor_name(anchor) + "\" fill=\"" + svg_escape(color) + "\">" +
           svg_escape(t) + "</text>\n";
}

void SvgDocument::path(std::string_view d, const SvgStyle& style) {
  body_ += "<path d=\"" + svg_escape(d) + "\"" + style_attributes(style) + "/>\n";
}

std::string SvgDocument::str() const {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
         num(width_) + "\" height=\"" + num(height_) + "\" viewBox=\"0 0 " + num(width_) + " " +
         num(height_) + "\">\n" + body_ + "</svg>\n";
}

void SvgDocument::save(const std::string& path) const { write_file_atomically(path, str()); }

}  // namespace coverbal::io
