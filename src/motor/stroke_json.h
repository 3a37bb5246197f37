// Guiding-stroke sequences as JSON, our own format (data/motor/figures.json uses it): plain data the
// figures, tools and tests can write without code.
//
//   {"sequences": [{"name": "figure5a", "title": "(a) ...",
//                   "start": {"time": 0, "position": [x, y, z], "velocity": [vx, vy, vz]},
//                   "strokes": [{"type": "linear", "end": [x, y, z], "time": 0.6, "gain": 1,
//                                "velocity": [vx, vy, vz]},
//                               {"type": "curve", "end": [...], "time": 1.2, "normal": [0, 0, 1],
//                                "shape": "LeftC", "curvature": 0.6, "roundness": 0, "skewness": 0,
//                                "label": "stroke 1"}]}]}
//
// Metres in the body frame and seconds; "velocity", "gain", "curvature", "roundness", "skewness" and
// "label" are optional (the defaults of guiding_stroke.h). Set-up code: throws coverbal::Error naming the
// source, the sequence and the problem.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "motor/guiding_stroke.h"

namespace coverbal::motor {

struct StrokeSequence {
  std::string name;
  std::string title;
  HandState start;
  std::vector<GuidingStroke> strokes;
  std::vector<std::string> labels;  // per stroke, "" when none (e.g. "preparation", "stroke 1")
};

// Parses and validates (validate_strokes) every sequence. Unknown keys are errors; every error names `source`
// and the path of the value (sequences[2].strokes[0].shape).
std::vector<StrokeSequence> parse_stroke_sequences(std::string_view json, std::string_view source);

}  // namespace coverbal::motor
