#include "production/params.h"

#include <nlohmann/json.hpp>

#include "common/embedded_data.h"
#include "common/error.h"

namespace coverbal::production {

namespace {

double number(const nlohmann::json& doc, const char* group, const char* key, std::string_view source, double lo,
              double hi) {
  const auto& g = doc.value(group, nlohmann::json::object());
  if (!g.contains(key) || !g[key].is_number()) {
    throw Error(std::string(source) + ": expected a number " + group + "." + key);
  }
  const double v = g[key].get<double>();
  if (!(v >= lo && v <= hi)) {
    throw Error(std::string(source) + ": " + group + "." + key + " must lie in [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "]");
  }
  return v;
}

}  // namespace

ProductionParams ProductionParams::from_json(std::string_view text, std::string_view source) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string(source) + ": not valid JSON: " + e.what());
  }
  ProductionParams p;
  p.stroke_offset = number(doc, "synchrony", "stroke_offset", source, 0.0, 2.0);
  p.pause = number(doc, "pauses", "between_phrases", source, 0.0, 5.0);
  p.lead_in = number(doc, "pauses", "lead_in", source, 0.0, 5.0);
  p.stroke_c = number(doc, "strokes", "c", source, 0.01, 10.0);
  p.min_segment = number(doc, "strokes", "min_segment", source, 0.01, 5.0);
  p.chop_factor = number(doc, "strokes", "chop_factor", source, 0.05, 1.0);
  p.via_gain = number(doc, "strokes", "via_gain", source, 0.1, 5.0);
  p.static_duration = number(doc, "strokes", "static_duration", source, 0.01, 5.0);
  p.repeat_closure = number(doc, "strokes", "repeat_closure", source, 0.0, 1.0);
  p.max_repetitions = static_cast<int>(number(doc, "strokes", "max_repetitions", source, 1, 100));
  p.direct_threshold = number(doc, "transitions", "direct_threshold", source, 0.0, 10.0);
  const auto& t = doc.value("transitions", nlohmann::json::object());
  const auto& v = t.value("interim_rest_from_shoulder", nlohmann::json());
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number()) {
    throw Error(std::string(source) + ": expected transitions.interim_rest_from_shoulder as [x, y, z]");
  }
  p.interim_rest_from_shoulder = body::Vec3(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
  return p;
}

const ProductionParams& ProductionParams::standard() {
  static const ProductionParams p = from_json(data::file("production/production.json"), "data/production/production.json");
  return p;
}

}  // namespace coverbal::production
