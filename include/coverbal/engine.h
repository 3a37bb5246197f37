// The coverbal engine: performs MURML utterances — speech, gesture and face in sync — chunk after chunk, as
// Kopp & Wachsmuth's incremental production model does (2004, "The Production Process"). Submit utterances
// at any time, also while one runs (their chunks queue behind); advance the clock; read the body's pose
// and the face's weights at any time; collect feedback events. The same engine runs on a simulated clock
// (offline rendering: deterministic, planning never costs simulated time) or the wall clock (live use:
// planning runs on its own thread and the frame loop never waits for it).
//
// Typical live loop:
//   auto model = coverbal::Model::builtin();              // one model, shared by every engine
//   coverbal::Engine engine(model, {.clock = coverbal::Clock::kWall});
//   engine.submit_murml(text, "greeting.xml");
//   while (running) {
//     engine.update();                                     // the wall clock's now
//     for (const auto& e : engine.poll_events())           // speech starts: play *e.speech
//       if (e.kind == coverbal::Event::Kind::kSpeechStart) play(e.speech);
//     apply(engine.joint_rotations(), engine.face_weights());
//   }
//
// Threads. An engine belongs to one thread at a time: call it from one thread, or guard it with a mutex of
// your own; no call of one engine may run while another call of the same engine does. Different engines may
// run on different threads at once, sharing one Model (immutable). Each engine plans on a thread of its own,
// started by its first submit; speech synthesis is serialized across the process (espeak-ng holds global
// state), so engines on many threads wait for each other's synthesis, never for each other's frames. A
// SpeechClip is immutable and may be read on any thread (an audio thread) for as long as it is held.
//
// Lifetime and memory. An engine that keeps talking stays the same size: an utterance is retired once it is
// over (its chunks Done, its gestures' movements ended, its face relaxed), and with it everything the
// engine kept of it. What a caller holds stays valid: speech clips are shared, events and timelines are
// copies. Unpolled events are bounded (EngineOptions::max_events). The process keeps the phrases it
// synthesized last (at most 64 or 8 MiB of audio, shared by every engine), so that a BML speech
// synthesized for its timing at submit_bml() is not synthesized again when it is planned. Only with
// EngineOptions::record_timeline does the engine keep the timeline of everything it performed, which grows
// with the performance.
//
// Errors. Bad input never throws: submit() returns diagnostics and queues nothing. A chunk whose planning
// fails (the voice cannot be loaded, the synthesizer fails) gives a kError event; the rest of its utterance
// is dropped, what already plays ends, and the engine goes on with the next utterance. The constructors throw
// coverbal::Error on a null model or invalid options (an unknown voice, a rate outside 80..450).
#pragma once

#include <coverbal/model.h>
#include <coverbal/spec.h>
#include <coverbal/timeline.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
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
  int rate = 160;            // words per minute, 80..450
  // Keep the timeline of everything performed for timeline() (coverbal render does); off, timeline() shows
  // only the utterances not yet retired and the engine's memory stays flat however long it runs.
  bool record_timeline = false;
  // Events waiting for poll_events(): past this many the oldest are dropped, and the next poll begins with a
  // kWarning saying how many.
  std::size_t max_events = 4096;
  // Called on the engine's planning thread each time it has planned a chunk (or failed to): the chunk can
  // begin at the next update(). A live loop that runs frames at a fixed rate can run one at once instead
  // (coverbal serve does: a block's start then waits for no tick). It must return quickly and call nothing
  // of this engine itself (another thread may be in a call of it): hand the work to a thread of your own.
  std::function<void()> on_planned = nullptr;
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
  int utterance = -1;
  int chunk = -1;
  // When the last sample has played.
  double end() const {
    return sample_rate > 0 ? start + static_cast<double>(samples.size()) / sample_rate : start;
  }
};

struct Event {
  enum class Kind : std::uint8_t {
    kChunkState,  // chunk changed to `state`
    kPhaseStart,  // gesture `gesture` began `phase` on `arm`
    kPhaseEnd,
    kSpeechStart,     // chunk's phrase begins: play `speech`
    kWord,            // word `text` begins
    kMark,            // time tag `text` reached
    kUtteranceDone,   // every chunk of utterance `utterance` is Done
    kError,           // planning failed (text says why); the rest of the utterance is dropped
    kWarning,         // something was resolved as documented, not as asked (text says what)
    kUtteranceStart,  // utterance `utterance` begins (the one before it is over)
    // BML feedback of a block submitted with submit_bml(): `text` is the element, ready to send
    // (<blockProgress .../>, <syncPointProgress .../>, <warningFeedback ...>), `bml_id` its id
    // ("bml1:start", "bml1:g1:stroke", "bml1:g1"), `time` its globalTime.
    kBmlFeedback,
    // The phrase of chunk `chunk` stops at `time` (a BML interrupt or REPLACE cut it off): play no more of
    // the `speech` its kSpeechStart gave.
    kSpeechStop,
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
  std::string bml_id;                        // kBmlFeedback
  std::shared_ptr<const SpeechClip> speech;  // kSpeechStart: the phrase's audio
};

struct SubmitResult {
  int utterance = -1;  // its id, -1 when it was not queued
  std::vector<spec::Diagnostic> diagnostics;
  bool ok() const;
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
  // nothing is queued and the diagnostics say why (`FILE:LINE:COLUMN: error: ...`). The checks are those of
  // `coverbal check`: the words must be speakable, the time tags markable, the affiliates and foci within
  // their chunks, every symbol known on the model's body, and the speech no longer than an hour at the rate.
  SubmitResult submit_murml(std::string_view text, std::string_view file_name);
  SubmitResult submit(const spec::Utterance& utterance);
  // Reads a BML 1.0 block (../shared/BML.md, docs/bml.md) and queues it like an utterance, begun as its
  // composition says (MERGE: at once, alongside what runs, its speech waiting for the voice; APPEND,
  // appendAfter, chunkAfter: after those before it; REPLACE: at once, everything else stopped; preplan:
  // held until an activate), ending once its last sync point has passed (an interrupted one at once); its
  // feedback comes as kBmlFeedback events: its predictionFeedback and start as it begins, every sync point
  // as it is passed, its end, and warnings (a behaviour coverbal does not perform yet, a reference to
  // nothing, an impossible constraint). A block that cannot be read (no id, bad XML, an unknown behaviour)
  // gives the errors and one warningFeedback PARSING_FAILURE; one that can be read but not performed (its
  // MURML does not resolve, its schedule runs past an hour) the errors, its warnings and one
  // CANNOT_CREATE_BEHAVIOR; neither is queued. The feedback shares the bounded queue of poll_events() (see
  // EngineOptions::max_events): a client that polls less often than the queue fills loses elements, and is
  // told so by a kWarning. The block's speech is synthesized once on the calling thread for its timing.
  SubmitResult submit_bml(std::string_view text, std::string_view file_name);

  // The scene's targets that BML gaze, gazeShift and pointing name (target="bluebox"): the model's table
  // (data/bml/targets.json: `listener`, straight ahead at eye height, and `bluebox`), which this adds to or
  // moves a target of: a position in the body frame (metres; y up, z forward, x to the agent's left). A
  // block names the targets as they are when it is submitted. False, changing nothing, for an empty name or
  // a non-finite position.
  bool set_target(std::string_view name, const std::array<float, 3>& position);

  // Stops everything now, as a BML REPLACE would (a service shutting down, a user's "stop"): every BML block
  // not yet over gets a BEHAVIOR_INTERRUPTED warning ("interrupted by BY") and its end, a preplanned one too;
  // every utterance has its speech cut off (kSpeechStop) and its arms and head go back to rest. The
  // feedback comes with the next frame's events; what is submitted after it performs as usual.
  void interrupt_all(std::string_view by);

  // The latest time an engine's clock may reach (seconds, about 31 years).
  static constexpr double kMaxClock = 1e9;

  // Simulated clock: moves time forward by dt seconds and runs the frame at the new time. Refuses (returns
  // false, changing nothing) a negative or non-finite dt, one that would take the clock past kMaxClock, and
  // on a wall-clock engine.
  bool advance(double dt);
  // Wall clock: moves time to now (seconds since the engine was made) and runs the frame. Returns false,
  // changing nothing, on a simulated-clock engine.
  bool update();
  double time() const;

  // Nothing is queued, planned or moving any more.
  bool idle() const;

  // The body's pose after the last frame: every joint's local rotation (H-Anim joints, in the order of
  // joint_names()), and the root's translation from its rest position (metres). The spans stay valid for
  // the engine's life; their values change with each frame.
  std::span<const JointRotation> joint_rotations() const;
  std::span<const std::string> joint_names() const;
  std::array<float, 3> root_translation() const;
  // The face's channel weights in [0, 1] (names in face_channels()).
  std::span<const float> face_weights() const;
  std::span<const std::string> face_channels() const;

  // Events since the last call, in time order.
  std::vector<Event> poll_events();

  // What was planned and performed: with EngineOptions::record_timeline, everything since the engine was
  // made; without, the utterances not yet retired. (Wrist speeds are not recorded here: see the recorder.)
  Timeline timeline() const;

  // The model the engine performs with.
  const std::shared_ptr<const Model>& model() const;

  struct Impl;

 private:
  friend struct EngineAccess;  // coverbal's own tests of failures (src/production/engine_access.h)
  std::unique_ptr<Impl> impl_;
};

}  // namespace coverbal
