// The gesture planner of the InPrep stage: a resolved gesture (its MURML form features placed on the body)
// becomes the movement constraints of its expressive phase, per arm, on a clock that starts at the stroke's
// onset — the guiding strokes of the wrist, the hand's orientation and shape over the stroke, and the gaze.
// The scheduler later places that clock on the utterance's; the motor layer adds the preparation (from
// wherever the hand is then) and the retraction.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "motor/guiding_stroke.h"
#include "murml/body_vocabulary.h"
#include "murml/resolved.h"
#include "production/params.h"

namespace coverbal::production {

using motor::Vec3d;

struct OrientationKey {
  double time = 0.0;  // seconds from the stroke's onset
  body::Quat hand = body::Quat::Identity();
};

struct PostureKey {
  double time = 0.0;
  murml::HandPosture posture;
};

// One arm's expressive phase.
struct ArmStroke {
  spec::Arm arm = spec::Arm::kRight;
  // Where the wrist is at the stroke's onset: the preparation's goal. When the MURML places the movement
  // relative to the hand (no start, no location), the stroke starts wherever the hand is.
  Vec3d start = Vec3d::Zero();
  bool start_from_current = false;
  bool dynamic = false;  // the wrist moves during the stroke (strokes is not empty)
  // The wrist's guiding strokes; end times from the stroke's onset. For a start_from_current stroke the
  // positions are offsets from the start.
  std::vector<motor::GuidingStroke> strokes;
  std::vector<OrientationKey> orientation;  // empty: no orientation constraint (the wrist stays straight)
  std::vector<PostureKey> hand_shape;       // empty: the hand keeps its shape
  bool repeatable = false;  // the movement ends where it starts: repetitions may fill a long affiliate
  double duration = 0.0;    // of the stroke on this arm
};

// Gaze (head) direction over the stroke: unit body-frame directions, or points when point_to.
struct GazeKey {
  double time = 0.0;
  body::Vec3 direction = body::Vec3::UnitZ();
};

// A keyframed posture (MURML <keyframing>): joint rotations and face channel weights at frame times from the
// stroke's onset, its phases one after the other. Every frame gives every joint and channel of the track (a
// frame that leaves one out keeps its previous value; before the first that names it, its rest: identity,
// weight 0).
struct KeyframeTrack {
  spec::KeyframeMode mode = spec::KeyframeMode::kSpline;
  std::vector<int> joints;            // skeleton indices
  std::vector<std::string> channels;  // face channels (brow_up, blink, ...)
  std::vector<double> times;          // per frame, increasing
  std::vector<body::Quat> rotations;  // frame-major: times.size() x joints.size()
  std::vector<float> weights;         // frame-major: times.size() x channels.size()
  double end() const { return times.empty() ? 0.0 : times.back(); }
};

struct GesturePlan {
  std::string id;
  int gesture = -1;  // index into the utterance's gestures
  std::vector<ArmStroke> arms;
  std::vector<GazeKey> gaze;
  bool gaze_point_to = false;
  std::vector<KeyframeTrack> keyframes;
  double stroke_duration = 0.0;     // the longest arm's
  std::vector<double> breakpoints;  // stroke-relative times of the movement's segmentation points
  bool uses(spec::Arm arm) const;
  const ArmStroke* arm(spec::Arm arm) const;
};

// Plays a planned stroke `factor` times as long (< 1: faster): every time of its strokes and keys.
void scale_stroke(GesturePlan& plan, double factor);

// Plans a resolved gesture on the vocabulary's body. Never throws: a gesture with nothing for the arms gives
// a plan without arms.
GesturePlan plan_gesture(const murml::ResolvedGesture& gesture, int index, const ProductionParams& params,
                         const murml::BodyVocabulary& vocabulary);

}  // namespace coverbal::production
