// The production layer's parameters (data/production/production.json).
#pragma once

#include <string_view>

#include "body/math.h"

namespace coverbal::production {

struct ProductionParams {
  double stroke_offset = 0.3;  // s the stroke starts before the affiliate (no focus)
  double pause = 0.25;         // s of silence between intonation phrases, unless stretched
  double lead_in = 0.0;        // s before the first phrase may start
  double max_hold = 2.0;       // s of silence a BML speech may hold before a timed sync point (or its end)
  double stroke_c = 1.3;       // s: a guiding stroke of length L takes stroke_c * ln(1 + L)
  double min_segment = 0.15;   // s
  double chop_factor = 0.6;
  double via_gain = 1.5;
  double static_duration = 0.25;  // s
  double repeat_closure = 0.04;   // m
  int max_repetitions = 8;
  double direct_threshold = 0.6;        // s
  double orientation_tolerance = 15.0;  // degrees a reached palm or finger direction may be off unwarned

  // Reads the JSON of data/production/production.json; throws coverbal::Error naming the path of a missing,
  // mistyped or out-of-range value and of any unknown key.
  static ProductionParams from_json(std::string_view json,
                                    std::string_view source = "production/production.json");
};

}  // namespace coverbal::production
