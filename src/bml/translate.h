// A scheduled BML block as the utterance coverbal's production model performs (Kopp & Wachsmuth 2004): each
// of the block's speeches becomes one chunk of the utterance (its own intonation phrase, begun where the
// schedule says, in the order they start), its <sync> marks time tags; a movement whose stroke is tied to
// a mark of a speech is bound to the words after the mark by an affiliate (the paper's synchrony, from the
// real synthesized timing), every other movement is timed in seconds from the block's start by the
// schedule; gazes go to the head's motor program with their scheduled times. The eyes look at one target at
// a time: a gaze that starts while another still runs cuts it off (a warning), and of two that start
// together the later in the block is left out. What coverbal cannot perform yet is a warning
// (CANNOT_CREATE_BEHAVIOR) and left out; its sync points are still reported, when the clock passes their
// scheduled times, so that what depends on them holds.
#pragma once

#include <coverbal/spec.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bml/block.h"
#include "bml/change.h"
#include "bml/layout.h"
#include "bml/schedule.h"
#include "bml/targets.h"

namespace coverbal::bml {

// How coverbal performs a behaviour of each kind: translate() acts by it and docs/bml.md's behaviour table
// is generated from it (bml/docs.h), so the two cannot drift.
enum class Performance : std::uint8_t {
  kSpeech,        // spoken: the utterance's words, its marks time tags
  kMovement,      // a MURML gesture for the motor layer: a gestuary lexeme, its own MURML, pointing's form
  kGaze,          // a gaze program of the head at a scene target
  kStance,        // a stance the body takes and holds (postureShift)
  kClock,         // nothing moves: its sync points are the clock's (wait)
  kControl,       // a BMLA control: at its start the engine stops or starts its target block
  kChange,        // a BMLA parametervaluechange of a speech (bml/change.h)
  kTransition,    // a BMLT transition: named joints blend from their pose into what the others make of them
  kNotPerformed,  // a CANNOT_CREATE_BEHAVIOR warning; its sync points follow its schedule
};
Performance performance(BehaviorKind kind);
// What coverbal does for a behaviour performed so, for the docs.
std::string_view describe(Performance p);

// How a behaviour's progress is known while it is performed.
enum class Tracking : std::uint8_t {
  kSpeech,    // the phrase's start, its marks and its last sample
  kMovement,  // the motor layer's phase events of the gesture named by the behaviour's id
  kClock,     // the schedule's times, as the clock passes them (wait; what is not performed)
};

// A gaze or gazeShift as the head's motor program performs it (production/motor_dispatch.h): a gaze turns
// to its target from start to ready, looks at it until relax and is back at the rest gaze by end; a
// gazeShift turns from start to end and looks there from then on (it becomes the rest gaze).
struct GazeBehavior {
  std::size_t behavior = 0;  // its index in Block::behaviors
  std::string target;        // a name of the scene's targets
  std::string influence;     // EYES, HEAD, NECK (when not given), SHOULDER, WAIST, WHOLE
  bool shift = false;
  double start = 0.0, ready = 0.0, relax = 0.0, end = 0.0;  // s after the block's start (a shift: start, end)
};

// A postureShift's stance: the body blends into it from start to end and holds it.
struct StanceBehavior {
  std::size_t behavior = 0;       // its index in Block::behaviors
  std::string stance;             // <stance type>: STANDING, SITTING, ...
  double start = 0.0, end = 0.0;  // s after the block's start
};

// The speeches of a block in the order they are spoken (their scheduled starts; the block's order among
// equal ones): indices into Block::behaviors. The utterance's k-th chunk is the k-th of them.
std::vector<std::size_t> speech_order(const Block& block, const Schedule& schedule);

// The time tag of a speech's <sync id> in the utterance: "speech:sync" (two speeches may both have an s1);
// `speech_mark_of` splits one back (nullopt: not a speech's mark). Each speech's words are followed by its
// tag kSpeechEnd (not a BML id: no <sync> has it), the border to the next speech's phrase.
inline constexpr std::string_view kSpeechEnd = "-end";
std::string speech_mark(std::string_view speech, std::string_view sync);
struct SpeechMark {
  std::string_view speech, sync;
};
std::optional<SpeechMark> speech_mark_of(std::string_view tag);

// A BMLT transition: its joints hold the pose they have at start and blend into what the motor programs
// make of them by end.
struct TransitionBehavior {
  std::size_t behavior = 0;         // its index in Block::behaviors
  std::vector<std::string> joints;  // as named (H-Anim)
  double start = 0.0, end = 0.0;    // s after the block's start
};

struct Translation {
  spec::Utterance utterance;
  std::vector<double> speech_starts;     // per chunk (speech_order): s after the block's start
  std::vector<Tracking> tracking;        // per Block::behaviors
  std::vector<int> gesture;              // per behaviour: its index in utterance.gestures, or -1
  std::vector<GazeBehavior> gazes;       // the gazes and gaze shifts performed, in start order
  std::vector<StanceBehavior> stances;   // the posture shifts' stances, in the block's order
  std::vector<ParameterChange> changes;  // its parameter changes, in the block's order
  std::vector<TransitionBehavior> transitions;
  std::vector<ScheduleWarning> warnings;  // behaviours left out, and why
  std::vector<spec::Diagnostic> notes;    // what the lexicon resolved as documented (a value clamped)
};

// A lexeme behaviour (gesture, head, faceLexeme) as a MURML gesture from a gestuary, or nullopt with a
// warning in the diagnostics. May be empty: then no lexeme behaviour is performed.
using Lexicon = std::function<std::optional<spec::Gesture>(const Behavior&, std::vector<spec::Diagnostic>&)>;

// The MURML gesture a movement behaviour (gesture, head, faceLexeme, murmlgesture, murmlface) is performed
// as: its own MURML, or its lexeme's template; id and behavior_id the behaviour's, no affiliate or timing.
// Nullopt, with `why`, for a behaviour coverbal does not perform this way; the lexicon's warnings on a form
// it could make (a value clamped) are appended to `notes`.
std::optional<spec::Gesture> movement_form(const Behavior& behavior, const Lexicon& lexicon,
                                           std::vector<spec::Diagnostic>& notes, std::string& why);

// With `targets`, a gaze, gazeShift or pointing at a target the scene lacks is a NO_SUCH_TARGET warning
// and left out (its sync points follow its schedule).
Translation translate(const Block& block, const Schedule& schedule, const LayoutParams& params,
                      const Lexicon& lexicon = {}, const Targets* targets = nullptr);

}  // namespace coverbal::bml
