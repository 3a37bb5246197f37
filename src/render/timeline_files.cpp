#include "render/timeline_files.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "io/svg.h"

namespace coverbal::render {

namespace {

using json = nlohmann::ordered_json;

double us(double t) { return std::round(t * 1e6) / 1e6; }

}  // namespace

std::string timeline_json(const Timeline& tl, std::span<const spec::Diagnostic> diagnostics) {
  json doc;
  doc["fps"] = tl.fps;
  doc["duration"] = us(tl.duration);
  json words = json::array();
  for (const auto& w : tl.words)
    words.push_back({{"text", w.text}, {"start", us(w.start)}, {"end", us(w.end)}, {"chunk", w.chunk}});
  doc["words"] = words;
  json marks = json::object();
  for (const auto& m : tl.marks) marks[m.id] = us(m.time);
  doc["marks"] = marks;
  json chunks = json::array();
  for (const auto& c : tl.chunks) {
    json states = json::array();
    for (const auto& [s, t] : c.states) states.push_back({{"state", to_string(s)}, {"t", us(t)}});
    chunks.push_back({{"index", c.index},
                      {"utterance", c.utterance},
                      {"speech", {{"start", us(c.speech_start)}, {"end", us(c.speech_end)}}},
                      {"nucleus", c.nucleus ? json(us(*c.nucleus)) : json(nullptr)},
                      {"pause_before", us(c.pause_before)},
                      {"pause_stretch", us(c.pause_stretch)},
                      {"states", states}});
  }
  doc["chunks"] = chunks;
  json gestures = json::array();
  for (const auto& g : tl.gestures) {
    json phases = json::array();
    for (const auto& p : g.phases)
      phases.push_back({{"type", to_string(p.type)}, {"start", us(p.start)}, {"end", us(p.end)}});
    json breakpoints = json::array();
    for (double b : g.breakpoints) breakpoints.push_back(us(b));
    gestures.push_back({{"id", g.id},
                        {"chunk", g.chunk >= 0 ? json(g.chunk) : json(nullptr)},
                        {"arms", g.arms},
                        {"affiliate",
                         {{"start", us(g.affiliate_start)},
                          {"end", us(g.affiliate_end)},
                          {"focus", g.focus.empty() ? json(nullptr) : json(g.focus)}}},
                        {"phases", phases},
                        {"breakpoints", breakpoints},
                        {"transition", to_string(g.transition)},
                        {"repetitions", g.repetitions},
                        {"stroke_delay", us(g.stroke_delay)}});
  }
  doc["gestures"] = gestures;
  json visemes = json::array();
  for (const auto& v : tl.visemes)
    visemes.push_back({{"viseme", v.viseme}, {"start", us(v.start)}, {"end", us(v.end)}});
  doc["visemes"] = visemes;
  json accents = json::array();
  for (const auto& a : tl.accents) {
    accents.push_back(
        {{"start", us(a.time)}, {"end", us(a.end)}, {"nucleus", a.nucleus}, {"chunk", a.chunk}});
  }
  doc["accents"] = accents;
  auto speeds = [](const std::vector<float>& v) {
    json a = json::array();
    for (float x : v) a.push_back(std::round(static_cast<double>(x) * 1e4) / 1e4);
    return a;
  };
  doc["wrist_speed"] = {
      {"fps", tl.fps}, {"right", speeds(tl.right_wrist_speed)}, {"left", speeds(tl.left_wrist_speed)}};
  json warnings = json::array();
  for (const spec::Diagnostic& d : diagnostics) {
    if (d.severity != spec::Severity::kWarning) continue;
    warnings.push_back(
        {{"file", d.where.file}, {"line", d.where.line}, {"column", d.where.column}, {"message", d.message}});
  }
  doc["warnings"] = warnings;
  return doc.dump(1) + "\n";
}

std::string timeline_svg(const Timeline& tl) {
  const double duration = std::max(tl.duration, 1e-3);
  const double width = std::clamp(120.0 * duration + 120.0, 640.0, 4000.0);
  io::SvgDocument doc(width, 420);
  float top = 0.2f;
  for (float v : tl.right_wrist_speed) top = std::max(top, v);
  for (float v : tl.left_wrist_speed) top = std::max(top, v);
  io::SvgAxesSpec speed;
  speed.left = 60;
  speed.top = 40;
  speed.width = width - 90;
  speed.height = 230;
  speed.x_min = 0;
  speed.x_max = duration;
  speed.y_min = 0;
  speed.y_max = top * 1.15;
  speed.title = "Wrist speed, gesture phases and chunks (after Kopp & Wachsmuth 2004, Figure 10)";
  speed.x_label = "time (s)";
  speed.y_label = "wrist speed (m/s)";
  const int panel = doc.add_axes(speed);
  // Gesture phases as bands, strokes darkest.
  for (const auto& g : tl.gestures) {
    for (const auto& p : g.phases) {
      const char* color = p.type == GesturePhase::kStroke        ? "#f4a261"
                          : p.type == GesturePhase::kPreparation ? "#a8dadc"
                          : p.type == GesturePhase::kHold        ? "#e9c46a"
                                                                 : "#d8d8d8";
      doc.band(panel, p.start, p.end, 0, speed.y_max * 0.08, io::SvgStyle::area(color, 0.9),
               p.type == GesturePhase::kStroke ? g.id : std::string_view{});
    }
    for (double b : g.breakpoints) {
      doc.marker(panel, b, speed.y_max * 0.1, io::SvgMarker::kTriangle, 5, io::SvgStyle::area("#555555"));
    }
  }
  // Chunk borders: where each phrase starts.
  for (const auto& c : tl.chunks) {
    doc.vertical_rule(panel, c.speech_start, io::SvgStyle::line("#888888", 1.0, "4 3"),
                      "chunk " + std::to_string(c.index + 1));
  }
  std::vector<double> xs;
  const std::size_t n = std::max(tl.right_wrist_speed.size(), tl.left_wrist_speed.size());
  for (std::size_t f = 0; f < n; ++f) xs.push_back(static_cast<double>(f) / tl.fps);
  auto plot = [&](const std::vector<float>& v, const char* color, const char* label) {
    if (v.empty()) return;
    std::vector<double> ys(v.begin(), v.end());
    doc.polyline(panel, std::span<const double>(xs).first(ys.size()), ys, io::SvgStyle::line(color, 1.6));
    doc.legend(panel, label, io::SvgStyle::line(color, 1.6));
  };
  plot(tl.right_wrist_speed, "#1d3557", "right wrist");
  plot(tl.left_wrist_speed, "#e63946", "left wrist");
  // The verbal channel: words at their times, affiliates in parentheses, the nucleus underlined.
  const double base = 350;
  doc.text(10, base, "speech", 11, io::SvgAnchor::kStart, "#555555");
  for (std::size_t k = 0; k < tl.words.size(); ++k) {
    const auto& w = tl.words[k];
    std::string text = w.text;
    for (const auto& g : tl.gestures) {
      if (g.chunk != w.chunk) continue;
      if (std::abs(g.affiliate_start - w.start) < 1e-6) text.insert(0, "(");
      if (std::abs(g.affiliate_end - w.end) < 1e-6) text += ")";
    }
    const double x = doc.to_x(panel, w.start);
    doc.text(x, base + (k % 2) * 16, text, 12, io::SvgAnchor::kStart);
    doc.path("M " + std::to_string(x) + " " + std::to_string(base - 14) + " L " +
                 std::to_string(doc.to_x(panel, w.end)) + " " + std::to_string(base - 14),
             io::SvgStyle::line("#457b9d", 3.0));
  }
  for (const auto& a : tl.accents) {
    if (!a.nucleus) continue;
    const double x = doc.to_x(panel, a.time);
    doc.text(x, base - 20, "nucleus", 9, io::SvgAnchor::kStart, "#e63946");
  }
  return doc.str();
}

}  // namespace coverbal::render
