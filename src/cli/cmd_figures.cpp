// coverbal figures -o DIR [--data FILE]: draws the wrist paths and speed profiles of guiding-stroke sequences
// (data/motor/figures.json by default) as SVG, after Kopp & Wachsmuth's Figures 5, 7 and 8: figure5.svg with
// one column per single sequence, figure7.svg for the sequence named "figure7" (front and top views with the
// torso box, and the speed profile with its phases). Writes docs/figures/ of the repository.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "common/embedded_data.h"
#include "common/error.h"
#include "common/json_reader.h"
#include "common/read_input.h"
#include "io/svg.h"
#include "motor/stroke_json.h"
#include "motor/trajectory.h"
#include "production/model_parts.h"

namespace coverbal::cli {
namespace {

using io::SvgAxesSpec;
using io::SvgDocument;
using io::SvgMarker;
using io::SvgStyle;
using motor::Vec3d;

constexpr double kRate = 240.0;  // samples per second, as the motor tests
const char* const kPathColor = "#1f5fa8";
const char* const kBreakColor = "#888888";

struct Formed {
  const motor::StrokeSequence* sequence = nullptr;
  motor::Trajectory trajectory{256};
  std::vector<double> t, x, y, z, speed;
};

void form(const motor::StrokeSequence& seq, Formed& f) {
  f.sequence = &seq;
  const auto status = motor::form_trajectory(coverbal::Model::builtin()->parts().trajectory, seq.start,
                                             seq.strokes, f.trajectory);
  if (status != motor::FormStatus::kOk) {
    throw Error("sequence '" + seq.name + "': " + motor::to_string(status));
  }
  const auto& tr = f.trajectory;
  const int n = static_cast<int>(std::floor((tr.end_time() - tr.start_time()) * kRate)) + 1;
  for (int k = 0; k < n; ++k) {
    const double t = tr.start_time() + k / kRate;
    Vec3d p, v;
    tr.evaluate(t, &p, &v);
    f.t.push_back(t);
    f.x.push_back(p.x());
    f.y.push_back(p.y());
    f.z.push_back(p.z());
    f.speed.push_back(v.norm());
  }
}

// Data range of values with a margin, at least `min_span` wide.
std::pair<double, double> range(std::initializer_list<const std::vector<double>*> values, double margin,
                                double min_span) {
  double lo = 1e30, hi = -1e30;
  for (const auto* v : values) {
    for (double x : *v) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  const double c = 0.5 * (lo + hi), span = std::max(hi - lo + 2 * margin, min_span);
  return {c - 0.5 * span, c + 0.5 * span};
}

// The path seen from the front (x horizontal: the agent's left on the viewer's right; y up), with its
// breakpoints (filled), inner points of curvilinear strokes (open) and circumventing via points (triangles).
void draw_path(SvgDocument& doc, const Formed& f, double left, double top, double size,
               const std::string& title, bool top_view) {
  const std::vector<double>& vertical = top_view ? f.z : f.y;
  SvgAxesSpec s;
  s.left = left;
  s.top = top;
  s.width = s.height = size;
  const auto [x0, x1] = range({&f.x}, 0.03, 0.1);
  const auto [y0, y1] = range({&vertical}, 0.03, 0.1);
  s.x_min = x0;
  s.x_max = x1;
  s.y_min = y0;
  s.y_max = y1;
  s.equal_aspect = true;
  s.title = title;
  s.x_label = "x (m)";
  s.y_label = top_view ? "z (m), forward" : "y (m)";
  s.target_ticks = 4;
  if (top_view) {
    // Include the torso box's front part.
    const auto& box = coverbal::Model::builtin()->parts().trajectory.torso;
    s.y_min = std::min(s.y_min, box.max.z() - 0.05);
  }
  const int a = doc.add_axes(s);
  if (top_view) {
    const auto& box = coverbal::Model::builtin()->parts().trajectory.torso;
    doc.band(a, box.min.x(), box.max.x(), box.min.z(), box.max.z(), SvgStyle::area("#e8d8c8"), "torso");
  }
  doc.polyline(a, f.x, vertical, SvgStyle::line(kPathColor, 2.0));
  const auto& tr = f.trajectory;
  for (const auto& p : tr.position_constraints()) {
    const double v = top_view ? p.position.z() : p.position.y();
    doc.marker(a, p.position.x(), v, SvgMarker::kCircle, 7,
               p.breakpoint ? SvgStyle::area("#000000") : SvgStyle::line("#000000", 1.2));
  }
  for (std::size_t i = 0; i < tr.strokes().size(); ++i) {
    if (tr.origins()[i] != motor::StrokeOrigin::kCircumvention) continue;
    const Vec3d& q = tr.strokes()[i].end_position;
    doc.marker(a, q.x(), top_view ? q.z() : q.y(), SvgMarker::kTriangle, 9, SvgStyle::area("#c03020"));
  }
}

// The speed profile with the breakpoints as rules and, when the sequence labels its strokes, phase bands.
void draw_speed(SvgDocument& doc, const Formed& f, double left, double top, double width, double height,
                const std::string& title) {
  SvgAxesSpec s;
  s.left = left;
  s.top = top;
  s.width = width;
  s.height = height;
  s.x_min = f.t.front();
  s.x_max = f.t.back();
  s.y_min = 0.0;
  s.y_max = *std::max_element(f.speed.begin(), f.speed.end()) * 1.15 + 1e-6;
  s.title = title;
  s.x_label = "time (s)";
  s.y_label = "speed (m/s)";
  s.target_ticks = 5;
  const int a = doc.add_axes(s);
  const auto& seq = *f.sequence;
  double from = seq.start.time;
  for (std::size_t i = 0; i < seq.strokes.size(); ++i) {
    const double to = seq.strokes[i].end_time;
    if (i < seq.labels.size() && !seq.labels[i].empty()) {
      doc.band(a, from, to, 0.0, s.y_max * 0.06, SvgStyle::area(i % 2 ? "#dfe8f3" : "#c9d7ea"),
               seq.labels[i]);
    }
    from = to;
  }
  for (double b : f.trajectory.breakpoints())
    doc.vertical_rule(a, b, SvgStyle::line(kBreakColor, 1.0, "3 3"));
  doc.polyline(a, f.t, f.speed, SvgStyle::line(kPathColor, 2.0));
}

SvgDocument figure5(const std::vector<const motor::StrokeSequence*>& seqs) {
  const double column = 260, size = 200;
  SvgDocument doc(std::max(1.0, column * seqs.size()) + 40, 560);
  doc.text(
      20, 22,
      "Wrist paths (front view) and speed profiles formed from guiding strokes (after Kopp & "
      "Wachsmuth 2004, Fig. 5); filled dots: breakpoints, open dots: inner points of curvilinear strokes",
      12);
  std::vector<Formed> formed(seqs.size());
  for (std::size_t i = 0; i < seqs.size(); ++i) {
    form(*seqs[i], formed[i]);
    const double left = 70 + column * i;
    draw_path(doc, formed[i], left, 60, size, seqs[i]->title.empty() ? seqs[i]->name : seqs[i]->title, false);
    draw_speed(doc, formed[i], left, 340, size, 160, "");
  }
  return doc;
}

SvgDocument figure7(const motor::StrokeSequence& seq) {
  Formed f;
  form(seq, f);
  SvgDocument doc(900, 650);
  doc.text(20, 22, seq.title, 13);
  doc.text(20, 40,
           "Three curvilinear strokes form a circle (Fig. 7); the speed drops at each breakpoint (Fig. 8).",
           10);
  doc.text(20, 54,
           "The retraction would cross the torso box: a circumventing linear stroke (red triangle) takes it "
           "round, "
           "with the small final peak.",
           10);
  draw_path(doc, f, 80, 90, 260, "front view", false);
  draw_path(doc, f, 470, 90, 260, "top view (torso box shaded)", true);
  draw_speed(doc, f, 80, 430, 760, 160, "wrist speed");
  return doc;
}

std::string out_dir, data_file;

int run() {
  std::string text;
  std::string source = "motor/figures.json";
  if (data_file.empty()) {
    text = std::string(data::file("motor/figures.json"));
  } else {
    Input in = read_input(data_file, data::kMaxDataFileBytes);
    if (!in.ok()) {
      std::cerr << in.name << ": error: " << in.message << "\n";
      return kInvalidInput;
    }
    text = std::move(in.bytes);
    source = in.name;
  }
  std::vector<motor::StrokeSequence> seqs;
  try {
    seqs = motor::parse_stroke_sequences(text, source);
  } catch (const Error& e) {
    std::cerr << e.what() << "\n";
    return kInvalidInput;
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::cerr << "coverbal figures: cannot create '" << out_dir << "': " << ec.message() << "\n";
    return kEnvironment;
  }
  std::vector<const motor::StrokeSequence*> singles;
  const motor::StrokeSequence* circle = nullptr;
  for (const auto& s : seqs) {
    if (s.name == "figure7") {
      circle = &s;
    } else {
      singles.push_back(&s);
    }
  }
  // Every figure is formed before any is written; each file is written atomically.
  try {
    const auto out = std::filesystem::path(out_dir);
    std::vector<std::pair<SvgDocument, std::string>> figures;
    if (!singles.empty()) figures.emplace_back(figure5(singles), (out / "figure5.svg").string());
    if (circle) figures.emplace_back(figure7(*circle), (out / "figure7.svg").string());
    for (const auto& [doc, path] : figures) {
      doc.save(path);
      std::cout << path << "\n";
    }
  } catch (const Error& e) {
    std::cerr << "coverbal figures: " << e.what() << "\n";
    const bool bad_data = std::string(e.what()).rfind("sequence '", 0) == 0;
    return bad_data ? kInvalidInput : kEnvironment;
  }
  return kOk;
}

const Register reg{{
    .setup =
        [](CLI::App& app) {
          auto* sub =
              app.add_subcommand("figures", "Draw wrist paths and speed profiles of guiding strokes (SVG)");
          sub->add_option("-o,--output", out_dir, "Directory to write figure5.svg and figure7.svg into")
              ->required()
              ->check(non_empty());
          sub->add_option("--data", data_file,
                          "Stroke sequences (JSON, src/motor/stroke_json.h); default: built in")
              ->check(non_empty());
          return sub;
        },
    .run = run,
    .order = 80,
}};

}  // namespace
}  // namespace coverbal::cli
