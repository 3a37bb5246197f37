#include "motor/stroke_json.h"

#include "common/error.h"
#include "common/json_reader.h"

namespace coverbal::motor {

std::vector<StrokeSequence> parse_stroke_sequences(std::string_view text, std::string_view source) {
  return data::read_json(text, source, [](const data::JsonObject& root) {
    // Positions and velocities in the body frame (metres, m/s), times in seconds: far beyond any gesture.
    constexpr double kMaxCoordinate = 1e6;
    auto vec3 = [](const data::JsonValue& v) {
      const auto x = v.numbers<3>(-kMaxCoordinate, kMaxCoordinate);
      return Vec3d(x[0], x[1], x[2]);
    };
    root.comment("description");
    const data::JsonArray sequences = root.array("sequences");
    root.finish();
    std::vector<StrokeSequence> out;
    for (const data::JsonValue q_value : sequences) {
      const data::JsonObject q = q_value.object();
      StrokeSequence seq;
      seq.name = q.string("name");
      seq.title = q.string_or("title", "");
      const data::JsonObject start = q.object("start");
      seq.start.time = start.number("time", -kMaxCoordinate, kMaxCoordinate);
      seq.start.position = vec3(start.at("position"));
      if (const auto v = start.find("velocity")) seq.start.velocity = vec3(*v);
      start.finish();
      const data::JsonArray strokes = q.array("strokes");
      q.finish();
      for (const data::JsonValue s_value : strokes) {
        const data::JsonObject s = s_value.object();
        const data::JsonValue type_value = s.at("type");
        const std::string type = type_value.string();
        GuidingStroke g;
        if (type == "curve") {
          g.kind = StrokeKind::kCurvilinear;
          g.normal = vec3(s.at("normal"));
          const data::JsonValue shape_value = s.at("shape");
          const std::string shape = shape_value.string();
          const auto form = curve_shape_from_string(shape);
          if (!form) shape_value.fail("'" + shape + "' is none of " + curve_shape_choices());
          g.form = *form;
          g.curvature = s.number_or("curvature", -1e9, 1e9, kNaN);
          g.roundness = s.number_or("roundness", -1e9, 1e9, 0.0);
          g.skewness = s.number_or("skewness", -1e9, 1e9, 0.0);
        } else if (type != "linear") {
          type_value.fail("'" + type + "' is neither linear nor curve");
        }
        g.end_position = vec3(s.at("end"));
        g.end_time = s.number("time", -kMaxCoordinate, kMaxCoordinate);
        g.gain = s.number_or("gain", -1e9, 1e9, kNaN);
        if (const auto v = s.find("velocity")) g.end_velocity = vec3(*v);
        const std::string label = s.string_or("label", "");
        s.finish();
        seq.strokes.push_back(g);
        seq.labels.push_back(label);
      }
      const std::string where = "sequence '" + seq.name + "'";
      if (seq.strokes.empty()) strokes.fail(where + ": no stroke");
      const std::string problem = validate_strokes(seq.start, seq.strokes);
      // Named by the sequence's name, as the figures' own messages name it.
      if (!problem.empty()) root.fail(std::string(where).append(": ").append(problem));
      out.push_back(std::move(seq));
    }
    return out;
  });
}

}  // namespace coverbal::motor
