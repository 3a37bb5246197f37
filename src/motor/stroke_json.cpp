#include "motor/stroke_json.h"

#include "common/error.h"
#include "common/json_reader.h"

namespace coverbal::motor {

std::vector<StrokeSequence> parse_stroke_sequences(std::string_view text, std::string_view source) {
  const JsonReader r(text, source);
  r.only(r.root(), {"description", "sequences"}, "");
  std::vector<StrokeSequence> out;
  for (const auto& q : r.array(r.root(), "sequences")) {
    if (!q.is_object()) r.fail("sequences", "each sequence must be an object");
    StrokeSequence seq;
    seq.name = r.string(q, "name");
    const std::string where = "sequence '" + seq.name + "'";
    r.only(q, {"name", "title", "start", "strokes"}, where);
    if (r.has(q, "title")) seq.title = r.string(q, "title");
    const auto& start = r.object(q, "start");
    r.only(start, {"time", "position", "velocity"}, where + ".start");
    seq.start.time = r.number(start, "time", -1e6, 1e6);
    seq.start.position = r.vec3(start, "position");
    if (r.has(start, "velocity")) seq.start.velocity = r.vec3(start, "velocity");
    for (const auto& s : r.array(q, "strokes")) {
      if (!s.is_object()) r.fail(where + ".strokes", "each stroke must be an object");
      const std::string type = r.string(s, "type");
      GuidingStroke g;
      if (type == "linear") {
        r.only(s, {"type", "end", "time", "gain", "velocity", "label"}, where + ".strokes");
      } else if (type == "curve") {
        r.only(s,
               {"type", "end", "time", "gain", "velocity", "normal", "shape", "curvature", "roundness",
                "skewness", "label"},
               where + ".strokes");
        g.kind = StrokeKind::kCurvilinear;
        g.normal = r.vec3(s, "normal");
        const std::string shape = r.string(s, "shape");
        const auto form = curve_shape_from_string(shape);
        if (!form) r.fail(where + ".strokes.shape", "'" + shape + "' is none of " + curve_shape_choices());
        g.form = *form;
        g.curvature = r.number_or(s, "curvature", -1e9, 1e9, kNaN);
        g.roundness = r.number_or(s, "roundness", -1e9, 1e9, 0.0);
        g.skewness = r.number_or(s, "skewness", -1e9, 1e9, 0.0);
      } else {
        r.fail(where + ".strokes.type", "'" + type + "' is neither linear nor curve");
      }
      g.end_position = r.vec3(s, "end");
      g.end_time = r.number(s, "time", -1e6, 1e6);
      g.gain = r.number_or(s, "gain", -1e9, 1e9, kNaN);
      if (r.has(s, "velocity")) g.end_velocity = r.vec3(s, "velocity");
      seq.strokes.push_back(g);
      seq.labels.push_back(r.has(s, "label") ? r.string(s, "label") : std::string());
    }
    if (seq.strokes.empty()) r.fail(where + ".strokes", "no stroke");
    const std::string problem = validate_strokes(seq.start, seq.strokes);
    if (!problem.empty()) r.fail(where, problem);
    out.push_back(std::move(seq));
  }
  return out;
}

}  // namespace coverbal::motor
