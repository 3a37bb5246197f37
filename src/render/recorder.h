// Recording an engine's performance offline: the simulated clock advanced one frame at a time from 0 until
// the engine is idle, every frame's pose and face weights kept, the speech clips mixed into one track on the
// same clock, and the timeline completed with both wrists' speed.
#pragma once

#include <coverbal/engine.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "body/skeleton.h"
#include "common/error.h"
#include "io/clip.h"
#include "production/validation.h"

namespace coverbal::render {

struct Recording {
  io::MotionClip motion;
  io::FaceClip face;
  int sample_rate = 22050;
  std::vector<std::int16_t> audio;  // mono; exactly duration * sample_rate samples
  Timeline timeline;
  std::vector<std::string> warnings;   // the engine's kWarning events
  std::vector<std::string> feedback;   // the engine's kBmlFeedback elements, in the order sent
  std::shared_ptr<const Model> model;  // the engine's: the skeleton of the motion
  double duration() const {
    return motion.fps > 0 ? motion.frame_count() / static_cast<double>(motion.fps) : 0.0;
  }
};

struct RecordOptions {
  double fps = 60.0;
  double tail = 0.25;  // s recorded after the engine is idle, the body at rest
  // s: a performance still running then is stopped (PerformanceFailed). Twice the longest performance
  // validation accepts (production::kMaxPerformance, estimated from the words at the rate), so that what
  // `check` accepts is recorded whole; the limit only bounds memory.
  double max_duration = 2.0 * production::kMaxPerformance;
  // Called now and then with the simulated time (for progress on long inputs).
  std::function<void(double)> progress;
  // Asked once a frame: true stops the recording (Cancelled is thrown).
  std::function<bool()> cancelled;
};

// What record() throws when its `cancelled` said so.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

// What record() throws when the engine could not perform what it was given: a chunk's planning failed (the
// synthesizer), or the performance ran past RecordOptions::max_duration. Not the input's fault (it was
// validated): coverbal render exits 3.
class PerformanceFailed : public Error {
 public:
  using Error::Error;
};

Recording record(Engine& engine, const RecordOptions& options = {});

// The speed (m/s) of a joint's position over the recorded frames (central differences; one-sided at the
// ends), by forward kinematics of the clip on `skeleton`.
std::vector<float> joint_speed(const body::Skeleton& skeleton, const io::MotionClip& motion, int joint);

}  // namespace coverbal::render
