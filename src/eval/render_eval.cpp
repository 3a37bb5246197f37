#include "eval/render_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "body/math.h"
#include "common/embedded_data.h"
#include "common/error.h"
#include "common/json_reader.h"

namespace coverbal::eval {
namespace {

using body::Quat;
using body::Vec3;

struct Measures {
  std::vector<std::string> moving;
  double frozen_below = 0.0;  // radians
  std::string head;
  std::string right_wrist, left_wrist;
};

const Measures& measures() {
  static const Measures m = data::read_json(
      data::file("eval/measures.json"), "eval/measures.json", [](const data::JsonObject& root) {
        Measures r;
        root.comment("description");
        for (const data::JsonValue v : root.array("moving")) r.moving.push_back(v.string());
        r.frozen_below = root.number("frozen_below", 0.0, 10.0) * body::kDegToRad;
        r.head = root.string("head");
        const data::JsonObject w = root.object("wrists");
        r.right_wrist = w.string("right");
        r.left_wrist = w.string("left");
        w.finish();
        root.finish();
        return r;
      });
  return m;
}

struct Interval {
  double start = 0.0, end = 0.0;
};

struct Gesture {
  std::string id;
  double affiliate_start = 0.0;
  std::vector<Interval> strokes;
};

struct Timeline {
  std::vector<Interval> speech, accents;
  std::vector<Gesture> gestures;
};

Interval interval(const data::JsonObject& o) {
  Interval i{o.number("start", -1e6, 1e6), o.number("end", -1e6, 1e6)};
  if (i.end < i.start) o.fail("ends before it starts");
  return i;
}

Timeline read_timeline(std::string_view text, std::string_view source) {
  return data::read_json(text, source, [](const data::JsonObject& root) {
    Timeline t;
    for (const data::JsonValue c : root.array("chunks")) {
      const data::JsonObject chunk = c.object();
      const data::JsonObject speech = chunk.object("speech");
      t.speech.push_back(interval(speech));
      chunk.leave_rest();
    }
    for (const data::JsonValue a : root.array("accents")) {
      const data::JsonObject accent = a.object();
      t.accents.push_back(interval(accent));
      accent.leave_rest();
    }
    for (const data::JsonValue g : root.array("gestures")) {
      const data::JsonObject o = g.object();
      Gesture gesture;
      gesture.id = o.string("id");
      const data::JsonObject affiliate = o.object("affiliate");
      gesture.affiliate_start = affiliate.number("start", -1e6, 1e6);
      affiliate.leave_rest();
      for (const data::JsonValue p : o.array("phases")) {
        const data::JsonObject phase = p.object();
        if (phase.string("type") == "stroke") gesture.strokes.push_back(interval(phase));
        phase.leave_rest();
      }
      o.leave_rest();
      t.gestures.push_back(std::move(gesture));
    }
    root.leave_rest();
    return t;
  });
}

int joint_of(const io::BvhFile& bvh, const std::string& name) {
  for (int j = 0; j < static_cast<int>(bvh.joints.size()); ++j) {
    if (bvh.joints[j].name == name) return j;
  }
  throw Error("eval: the BVH has no joint '" + name + "' (data/eval/measures.json names it)");
}

Distribution distribution(std::vector<double> v) {
  Distribution d;
  d.count = static_cast<int>(v.size());
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (const double x : v) sum += x;
  d.mean = sum / static_cast<double>(v.size());
  const auto at = [&](double q) {
    const double k = q * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(k));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (k - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  d.median = at(0.5);
  d.p95 = at(0.95);
  d.max = v.back();
  return d;
}

// Norms of the successive differences of `x`, times fps; the differences themselves into `next`.
std::vector<double> rates(const std::vector<Vec3>& x, double fps, std::vector<Vec3>* next) {
  std::vector<double> norms;
  next->clear();
  for (std::size_t i = 1; i < x.size(); ++i) {
    const Vec3 d = (x[i] - x[i - 1]) * static_cast<float>(fps);
    next->push_back(d);
    norms.push_back(static_cast<double>(d.norm()));
  }
  return norms;
}

}  // namespace

RenderEvaluation evaluate_render(const io::BvhFile& bvh, std::string_view timeline_json,
                                 std::string_view timeline_source) {
  const Measures& m = measures();
  const Timeline timeline = read_timeline(timeline_json, timeline_source);
  const io::MotionClip& clip = bvh.motion;
  const int n = static_cast<int>(bvh.joints.size());
  const int frames = clip.frame_count();
  if (frames < 4)
    throw Error("eval: the BVH has " + std::to_string(frames) + " frames (four or more needed)");
  if (!(bvh.frame_time > 0.0f)) throw Error("eval: the BVH's frame time is not positive");

  RenderEvaluation e;
  // A BVH's frame time is written to a few digits (0.0166667): a rate that close to a whole number is it.
  e.fps = 1.0 / static_cast<double>(bvh.frame_time);
  if (std::abs(e.fps - std::round(e.fps)) < 1e-4 * e.fps) e.fps = std::round(e.fps);
  e.frames = frames;
  e.duration = static_cast<double>(frames - 1) / e.fps;

  std::vector<int> moving;
  for (const std::string& name : m.moving) moving.push_back(joint_of(bvh, name));
  const int head = joint_of(bvh, m.head);
  const std::array<int, 2> wrist = {joint_of(bvh, m.right_wrist), joint_of(bvh, m.left_wrist)};

  // Forward kinematics of the BVH's own hierarchy (parents come first), frame by frame.
  std::vector<Quat> rotation(static_cast<std::size_t>(n)), previous(static_cast<std::size_t>(n));
  std::vector<Vec3> position(static_cast<std::size_t>(n));
  std::array<std::vector<Vec3>, 2> wrist_path;
  std::vector<double> head_step(static_cast<std::size_t>(frames), 0.0);  // degrees from the frame before
  for (int f = 0; f < frames; ++f) {
    const auto local = clip.frame(f);
    for (int j = 0; j < n; ++j) {
      const int p = bvh.joints[j].parent;
      if (p < 0) {
        rotation[j] = local[j];
        position[j] = clip.root_translations[f];
      } else {
        rotation[j] = (rotation[p] * local[j]).normalized();
        position[j] = position[p] + rotation[p] * bvh.joints[j].offset;
      }
    }
    for (int s = 0; s < 2; ++s) wrist_path[s].push_back(position[wrist[s]]);
    if (f > 0) {
      bool frozen = true;
      for (const int j : moving)
        frozen = frozen && body::rotation_distance(rotation[j], previous[j]) <= m.frozen_below;
      e.frozen_frames += frozen ? 1 : 0;
      head_step[f] = body::rotation_distance(rotation[head], previous[head]) * body::kRadToDeg;
    }
    previous = rotation;
  }
  e.frozen_fraction = static_cast<double>(e.frozen_frames) / static_cast<double>(frames - 1);

  // Wrists: speed from positions, acceleration from velocities, jerk from accelerations.
  std::array<std::vector<double>, 2> speed;
  for (int s = 0; s < 2; ++s) {
    std::vector<Vec3> velocity, acceleration, jerk;
    WristMotion w;
    w.joint = bvh.joints[wrist[s]].name;
    speed[s] = rates(wrist_path[s], e.fps, &velocity);
    w.speed = distribution(speed[s]);
    w.acceleration = distribution(rates(velocity, e.fps, &acceleration));
    w.jerk = distribution(rates(acceleration, e.fps, &jerk));
    e.wrists.push_back(std::move(w));
  }

  // Head motion while speaking: the step into frame f counts when f's time lies in a chunk's speech.
  for (const Interval& s : timeline.speech) e.speech_seconds += s.end - s.start;
  double head_degrees = 0.0;
  for (int f = 1; f < frames; ++f) {
    const double t = static_cast<double>(f) / e.fps;
    for (const Interval& s : timeline.speech) {
      if (t > s.start && t <= s.end) {
        head_degrees += head_step[f];
        break;
      }
    }
  }
  e.head_degrees_per_speech_second = e.speech_seconds > 0.0 ? head_degrees / e.speech_seconds : 0.0;

  // Strokes: the speed of step i is at the middle of frames i and i + 1.
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (const Gesture& g : timeline.gestures) {
    for (const Interval& stroke : g.strokes) {
      StrokeTiming st;
      st.gesture = g.id;
      st.stroke_start = stroke.start;
      st.stroke_end = stroke.end;
      st.affiliate_start = g.affiliate_start;
      st.onset_to_affiliate = stroke.start - g.affiliate_start;
      double fastest = -1.0;
      st.speed_peak = stroke.start;
      for (std::size_t i = 0; i < speed[0].size(); ++i) {
        const double t = (static_cast<double>(i) + 0.5) / e.fps;
        if (t < stroke.start || t > stroke.end) continue;
        const double v = std::max(speed[0][i], speed[1][i]);
        if (v > fastest) {
          fastest = v;
          st.speed_peak = t;
        }
      }
      st.accent_start = st.accent_end = st.peak_to_accent = kNaN;
      for (const Interval& a : timeline.accents) {
        if (a.end > stroke.start && a.start < stroke.end) {
          st.accent_start = a.start;
          st.accent_end = a.end;
          st.peak_to_accent = st.speed_peak - a.start;
          st.peak_on_accent = st.speed_peak >= a.start && st.speed_peak <= a.end;
          break;
        }
      }
      e.strokes.push_back(st);
    }
  }
  return e;
}

namespace {

// Six decimals, NaN as null.
nlohmann::ordered_json number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return std::round(v * 1e6) / 1e6;
}

nlohmann::ordered_json distribution_json(const Distribution& d) {
  return {{"count", d.count},
          {"mean", number(d.mean)},
          {"median", number(d.median)},
          {"p95", number(d.p95)},
          {"max", number(d.max)}};
}

}  // namespace

nlohmann::ordered_json to_json(const RenderEvaluation& e) {
  nlohmann::ordered_json j;
  j["fps"] = number(e.fps);
  j["frames"] = e.frames;
  j["duration"] = number(e.duration);
  nlohmann::ordered_json wrists = nlohmann::ordered_json::object();
  for (const WristMotion& w : e.wrists) {
    wrists[w.joint] = {{"speed", distribution_json(w.speed)},
                       {"acceleration", distribution_json(w.acceleration)},
                       {"jerk", distribution_json(w.jerk)}};
  }
  j["wrists"] = wrists;
  j["frozen"] = {{"frames", e.frozen_frames}, {"fraction", number(e.frozen_fraction)}};
  j["head"] = {{"speech_seconds", number(e.speech_seconds)},
               {"degrees_per_speech_second", number(e.head_degrees_per_speech_second)}};
  nlohmann::ordered_json strokes = nlohmann::ordered_json::array();
  for (const StrokeTiming& s : e.strokes) {
    strokes.push_back({{"gesture", s.gesture},
                       {"start", number(s.stroke_start)},
                       {"end", number(s.stroke_end)},
                       {"affiliate_start", number(s.affiliate_start)},
                       {"onset_to_affiliate", number(s.onset_to_affiliate)},
                       {"speed_peak", number(s.speed_peak)},
                       {"accent", {{"start", number(s.accent_start)}, {"end", number(s.accent_end)}}},
                       {"peak_to_accent", number(s.peak_to_accent)},
                       {"peak_on_accent", s.peak_on_accent}});
  }
  j["strokes"] = strokes;
  return j;
}

std::string to_text(const RenderEvaluation& e) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%d frames at %.0f fps, %.2f s\n", e.frames, e.fps, e.duration);
  out << line;
  for (const WristMotion& w : e.wrists) {
    const auto row = [&](const char* what, const char* unit, const Distribution& d) {
      std::snprintf(line, sizeof line, "%-8s %-13s mean %8.3f  median %8.3f  p95 %8.3f  max %8.3f %s\n",
                    w.joint.c_str(), what, d.mean, d.median, d.p95, d.max, unit);
      out << line;
    };
    row("speed", "m/s", w.speed);
    row("acceleration", "m/s^2", w.acceleration);
    row("jerk", "m/s^3", w.jerk);
  }
  std::snprintf(line, sizeof line, "frozen frames: %d (%.1f %%)\n", e.frozen_frames,
                100.0 * e.frozen_fraction);
  out << line;
  std::snprintf(line, sizeof line, "head motion: %.2f deg per second of speech (%.2f s of speech)\n",
                e.head_degrees_per_speech_second, e.speech_seconds);
  out << line;
  for (const StrokeTiming& s : e.strokes) {
    std::snprintf(line, sizeof line, "stroke of %s at %.3f s: onset %+.3f s from its affiliate",
                  s.gesture.c_str(), s.stroke_start, s.onset_to_affiliate);
    out << line;
    if (std::isfinite(s.peak_to_accent)) {
      std::snprintf(line, sizeof line, ", speed peak %+.3f s from the accent (%s it)\n", s.peak_to_accent,
                    s.peak_on_accent ? "on" : "off");
    } else {
      std::snprintf(line, sizeof line, ", no accent within it\n");
    }
    out << line;
  }
  return out.str();
}

}  // namespace coverbal::eval
