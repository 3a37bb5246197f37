#include "production/params.h"

#include "common/embedded_data.h"
#include "common/error.h"
#include "common/json_reader.h"

namespace coverbal::production {

ProductionParams ProductionParams::from_json(std::string_view text, std::string_view source) {
  return data::read_json(text, source, [](const data::JsonObject& root) {
    auto section = [&](const char* key) {
      data::JsonObject o = root.object(key);
      o.comment("description");
      return o;
    };
    root.comment("description");
    ProductionParams p;
    const auto sync = section("synchrony");
    const auto pauses = section("pauses");
    const auto strokes = section("strokes");
    const auto transitions = section("transitions");
    const auto orientation = section("orientation");
    p.stroke_offset = sync.number("stroke_offset", 0.0, 2.0);
    p.pause = pauses.number("between_phrases", 0.0, 5.0);
    p.lead_in = pauses.number("lead_in", 0.0, 5.0);
    p.max_hold = pauses.number("max_hold", 0.0, 60.0);
    p.stroke_c = strokes.number("c", 0.01, 10.0);
    p.min_segment = strokes.number("min_segment", 0.01, 5.0);
    p.chop_factor = strokes.number("chop_factor", 0.05, 1.0);
    p.via_gain = strokes.number("via_gain", 0.1, 5.0);
    p.static_duration = strokes.number("static_duration", 0.01, 5.0);
    p.repeat_closure = strokes.number("repeat_closure", 0.0, 1.0);
    p.max_repetitions = strokes.integer("max_repetitions", 1, 100);
    p.direct_threshold = transitions.number("direct_threshold", 0.0, 10.0);
    p.orientation_tolerance = orientation.number("tolerance", 0.0, 180.0);
    return p;
  });
}

}  // namespace coverbal::production
