#include "production/params.h"

#include "common/embedded_data.h"
#include "common/error.h"
#include "common/json_reader.h"

namespace coverbal::production {

ProductionParams ProductionParams::from_json(std::string_view text, std::string_view source) {
  const JsonReader r(text, source);
  const auto& root = r.root();
  ProductionParams p;
  const auto& sync = r.object(root, "synchrony");
  const auto& pauses = r.object(root, "pauses");
  const auto& strokes = r.object(root, "strokes");
  const auto& transitions = r.object(root, "transitions");
  p.stroke_offset = r.number(sync, "stroke_offset", 0.0, 2.0);
  p.pause = r.number(pauses, "between_phrases", 0.0, 5.0);
  p.lead_in = r.number(pauses, "lead_in", 0.0, 5.0);
  p.stroke_c = r.number(strokes, "c", 0.01, 10.0);
  p.min_segment = r.number(strokes, "min_segment", 0.01, 5.0);
  p.chop_factor = r.number(strokes, "chop_factor", 0.05, 1.0);
  p.via_gain = r.number(strokes, "via_gain", 0.1, 5.0);
  p.static_duration = r.number(strokes, "static_duration", 0.01, 5.0);
  p.repeat_closure = r.number(strokes, "repeat_closure", 0.0, 1.0);
  p.max_repetitions = static_cast<int>(r.number(strokes, "max_repetitions", 1, 100));
  p.direct_threshold = r.number(transitions, "direct_threshold", 0.0, 10.0);
  return p;
}

}  // namespace coverbal::production
