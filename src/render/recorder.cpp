#include "render/recorder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "body/pose.h"
#include "common/error.h"
#include "production/model_parts.h"

namespace coverbal::render {

std::vector<float> joint_speed(const body::Skeleton& s, const io::MotionClip& motion, int joint) {
  const int n = motion.frame_count();
  std::vector<body::Vec3> p(n);
  std::vector<body::Transform> model(s.size());
  for (int f = 0; f < n; ++f) {
    body::local_to_model(s, motion.frame(f), motion.root_translations[f], model);
    p[f] = model[joint].translation;
  }
  std::vector<float> v(n, 0.0f);
  const float fps = motion.fps;
  for (int f = 0; f < n; ++f) {
    const int a = std::max(0, f - 1), b = std::min(n - 1, f + 1);
    if (b > a) v[f] = (p[b] - p[a]).norm() * fps / static_cast<float>(b - a);
  }
  return v;
}

Recording record(Engine& engine, const RecordOptions& options) {
  if (!(options.fps > 0.0) || options.fps > 1000.0) throw Error("record: fps must lie in (0, 1000]");
  Recording r;
  r.motion.fps = static_cast<float>(options.fps);
  r.face.fps = static_cast<float>(options.fps);
  const auto names = engine.joint_names();
  r.motion.joint_count = static_cast<int>(names.size());
  r.face.channels.assign(engine.face_channels().begin(), engine.face_channels().end());
  const double dt = 1.0 / options.fps;
  auto capture = [&] {
    for (const JointRotation& q : engine.joint_rotations())
      r.motion.local_rotations.emplace_back(q.w, q.x, q.y, q.z);
    const auto root = engine.root_translation();
    r.motion.root_translations.emplace_back(root[0], root[1], root[2]);
    const auto w = engine.face_weights();
    r.face.weights.insert(r.face.weights.end(), w.begin(), w.end());
  };
  std::string error;
  std::vector<std::shared_ptr<const SpeechClip>> clips;
  std::vector<double> stops;  // per clip: when it stops playing
  double speech_end = 0.0;
  auto check_errors = [&] {
    for (const Event& e : engine.poll_events()) {
      if (e.kind == Event::Kind::kError && error.empty()) error = e.text;
      if (e.kind == Event::Kind::kWarning) r.warnings.push_back(e.text);
      if (e.kind == Event::Kind::kBmlFeedback) r.feedback.push_back(e.text);
      if (e.kind == Event::Kind::kSpeechStart && e.speech) {
        speech_end = std::max(speech_end, e.speech->end());
        clips.push_back(e.speech);
        stops.push_back(e.speech->end());
      }
      if (e.kind == Event::Kind::kSpeechStop) {
        // Cut off: no more of it plays (and the render need not wait for the rest).
        for (std::size_t k = 0; k < clips.size(); ++k) {
          if (clips[k]->chunk == e.chunk) stops[k] = std::min(stops[k], e.time);
        }
        speech_end = 0.0;
        for (const double s : stops) speech_end = std::max(speech_end, s);
      }
    }
  };
  // Frame f shows the body at time f / fps.
  engine.advance(0.0);
  check_errors();
  capture();
  long frame = 0;
  double idle_since = -1.0;
  for (;;) {
    const double t = static_cast<double>(frame) * dt;
    if (engine.idle() && t + 1e-9 >= speech_end) {
      if (idle_since < 0.0) idle_since = t;
      if (t - idle_since + 1e-9 >= options.tail) break;
    } else {
      idle_since = -1.0;
    }
    if (options.cancelled && options.cancelled()) throw Cancelled();
    if (t > options.max_duration) {
      throw PerformanceFailed("record: the performance runs longer than " +
                              std::to_string(options.max_duration) + " s");
    }
    ++frame;
    engine.advance(static_cast<double>(frame) * dt - engine.time());
    check_errors();
    if (!error.empty()) throw PerformanceFailed(error);
    capture();
    if (options.progress && frame % 600 == 0) options.progress(engine.time());
  }
  // Audio on the same clock, as long as the frames.
  for (const auto& clip : clips) {
    if (clip->sample_rate > 0) r.sample_rate = clip->sample_rate;
  }
  const std::size_t samples = static_cast<std::size_t>(std::llround(r.duration() * r.sample_rate));
  std::vector<std::int32_t> mix(samples, 0);
  for (std::size_t c = 0; c < clips.size(); ++c) {
    const SpeechClip& clip = *clips[c];
    if (clip.sample_rate != r.sample_rate) throw Error("record: speech clips of different sample rates");
    const long long at = std::llround(clip.start * r.sample_rate);
    const auto played =
        static_cast<std::size_t>(std::clamp<long long>(std::llround((stops[c] - clip.start) * r.sample_rate),
                                                       0, static_cast<long long>(clip.samples.size())));
    for (std::size_t k = 0; k < played; ++k) {
      const long long i = at + static_cast<long long>(k);
      if (i >= 0 && i < static_cast<long long>(samples)) mix[static_cast<std::size_t>(i)] += clip.samples[k];
    }
  }
  r.audio.resize(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    r.audio[k] = static_cast<std::int16_t>(std::clamp<std::int32_t>(
        mix[k], std::numeric_limits<std::int16_t>::min(), std::numeric_limits<std::int16_t>::max()));
  }
  r.timeline = engine.timeline();
  r.timeline.fps = options.fps;
  r.timeline.duration = r.duration();
  r.model = engine.model();
  const body::Skeleton& s = r.model->parts().skeleton;
  r.timeline.right_wrist_speed = joint_speed(s, r.motion, s.require("r_wrist"));
  r.timeline.left_wrist_speed = joint_speed(s, r.motion, s.require("l_wrist"));
  return r;
}

}  // namespace coverbal::render
