// The coverbal engine: performs MURML utterances — speech, gesture and face in sync — chunk after chunk, as
// Kopp & Wachsmuth's incremental production model does (2004, "The Production Process"). Submit utterances
// at any time, also while one runs (their chunks queue behind); advance the clock; read the body's pose
// and the face's weights at any time; collect feedback events. The same engine runs on a simulated clock
// (offline rendering: deterministic, planning never costs simulated time) or the wall clock (live use:
// planning runs on its own thread and the frame loop never waits for it).
//
// Typical live loop:
//   coverbal::Engine engine({.clock = coverbal::Clock::kWall});
//   engine.submit_murml(text, "greeting.xml");
//   while (running) {
//     engine.update();                      // the wall clock's now
//     for (const auto& e : engine.poll_events()) ...   // speech starts: play engine.speech(e.clip)
//     apply(engine.joint_rotations(), engine.face_weights());
//   }
#pragma once

#include <coverbal/model.h>
#include <coverbal/spec.h>
#include <coverbal/timeline.h>

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace coverbal {

enum class Clock : std::uint8_t { kSimulated, kWall };

struct EngineOptions {
  Clock clock = Clock::kSimulated;
  std::string voice = "en";  // "en" or "de"
  int rate = 160;            // words per minute
};

// A joint's local rotation (unit quaternion) in its parent's frame; identity is the rest pose.
struct JointRotation {
  float w = 1.0f, x = 0.0f, y = 0.0f, z = 0.0f;
};

// One phrase of speech as scheduled: play `samples` (mono, 16 bit) from `start` on the engine's clock.
struct SpeechClip {
  double start = 0.0;
  int sample_rate = 0;
  std::vector<std::int16_t> samples;
};

struct Event {
  enum class Kind : std::uint8_t {
    kChunkState,  // chunk changed to `state`
    kPhaseStart,  // gesture `gesture` began `phase` on `arm`
    kPhaseEnd,
    kSpeechStart,    // chunk's phrase begins: speech(clip)
    kWord,           // word `text` begins
    kMark,           // time tag `text` reached
    kUtteranceDone,  // every chunk of utterance `utterance` is Done
    kError,          // planning failed (text says why); the utterance is dropped
    kWarning,        // something was resolved as documented, not as asked (text says what)
  };
  Kind kind = Kind::kChunkState;
  double time = 0.0;
  int utterance = -1;
  int chunk = -1;
  ChunkState state = ChunkState::kInPrep;
  GesturePhase phase = GesturePhase::kPreparation;
  std::string gesture;
  std::string arm;
  std::string text;
  int clip = -1;
};

struct SubmitResult {
  int utterance = -1;  // its id, -1 when it was not queued
  std::vector<spec::Diagnostic> diagnostics;
  bool ok() const { return utterance >= 0; }
};

class Engine {
 public:
  // An engine performing with `model` (shared: any number of engines may use one model at once).
  explicit Engine(std::shared_ptr<const Model> model, const EngineOptions& options = {});
  // An engine performing with Model::builtin().
  explicit Engine(const EngineOptions& options = {});
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // Reads (MURML text) and checks an utterance and queues it behind those submitted before; with errors
  // nothing is queued and the diagnostics say why (`FILE:LINE:COLUMN: error: ...`).
  SubmitResult submit_murml(std::string_view text, std::string_view file_name);
  SubmitResult submit(const spec::Utterance& utterance);

  // Simulated clock: moves time forward by dt seconds, running every frame's work at the new time.
  void advance(double dt);
  // Wall clock: moves time to now (seconds since the engine was made).
  void update();
  double time() const;

  // Nothing is queued, planned or moving any more.
  bool idle() const;

  // The body's pose after the last advance/update: every joint's local rotation (H-Anim joints, in the
  // order of joint_names()), and the root's translation from its rest position (metres).
  std::span<const JointRotation> joint_rotations() const;
  std::span<const std::string> joint_names() const;
  std::array<float, 3> root_translation() const;
  // The face's channel weights in [0, 1] (names in face_channels()).
  std::span<const float> face_weights() const;
  std::span<const std::string> face_channels() const;

  // Events since the last call, in time order.
  std::vector<Event> poll_events();
  // A scheduled phrase of speech (the clip of a kSpeechStart event).
  const SpeechClip& speech(int clip) const;
  int speech_count() const;

  // What has been planned and performed so far (wrist speeds are not recorded here: see Recorder).
  Timeline timeline() const;

  const Model& model() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace coverbal
