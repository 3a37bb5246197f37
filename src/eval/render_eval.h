// Objective statistics of a render, measured from what `coverbal render` wrote (animation.bvh and
// timeline.json) as a user checking the output would: the wrists' speed, acceleration and jerk, the frames
// in which the body is frozen, how much the head moves while the agent speaks, and how strokes meet their
// affiliates and the wrists' speed peaks the pitch accents. What is measured is data/eval/measures.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "io/bvh.h"

namespace coverbal::eval {

struct Distribution {
  int count = 0;
  double mean = 0.0, median = 0.0, p95 = 0.0, max = 0.0;
};

struct WristMotion {
  std::string joint;
  Distribution speed, acceleration, jerk;  // m/s, m/s^2, m/s^3
};

// A stroke and what it is timed to: its onset against its affiliate's, and the wrists' speed peak within it
// against the first pitch accent it spans (none: accent_start is NaN).
struct StrokeTiming {
  std::string gesture;
  double stroke_start = 0.0, stroke_end = 0.0;
  double affiliate_start = 0.0;
  double onset_to_affiliate = 0.0;  // stroke_start - affiliate_start, seconds
  double speed_peak = 0.0;          // time of the faster wrist's speed peak within the stroke
  double accent_start = 0.0, accent_end = 0.0;
  double peak_to_accent = 0.0;  // speed_peak - accent_start (NaN without an accent)
  bool peak_on_accent = false;  // the peak falls within the accent
};

struct RenderEvaluation {
  double fps = 0.0;
  int frames = 0;
  double duration = 0.0;  // seconds of motion
  std::vector<WristMotion> wrists;
  int frozen_frames = 0;  // of frames - 1 frame-to-frame steps
  double frozen_fraction = 0.0;
  double speech_seconds = 0.0;
  double head_degrees_per_speech_second = 0.0;
  std::vector<StrokeTiming> strokes;
};

// Measures a render. `timeline_json` is its timeline.json (named `timeline_source` in errors). Throws
// coverbal::Error naming the file and the value when the timeline lacks what is measured, when the BVH lacks
// a joint data/eval/measures.json names, or has fewer than four frames.
RenderEvaluation evaluate_render(const io::BvhFile& bvh, std::string_view timeline_json,
                                 std::string_view timeline_source = "timeline.json");

// As eval.json: every number above (seconds, metres, degrees).
nlohmann::ordered_json to_json(const RenderEvaluation& e);
// As the command prints it: a line per measure.
std::string to_text(const RenderEvaluation& e);

}  // namespace coverbal::eval
