// The motor program of keyframed postures (MURML <keyframing>; Kopp & Wachsmuth 2004: "parametric
// keyframing"): each posture gives the local rotations of its joints at its frames' times, and the program
// plays them on the engine's clock — through the frames by spherical interpolation (linear mode) or a
// monotone cubic curve (spline mode: C1 through every frame, no overshoot between frames), each rotation
// within its joint's limits. It runs last in the agent's frame, over what the arms' IK and the head wrote:
// a posture blends in over `blend_in` seconds before its first frame (from wherever its joints are then),
// holds its frames, and blends out over `blend_out` seconds after its last, back to what the other programs
// write (docs/motor.md). The same sampling serves the face's keyframed weights (production/face_mixer.h).
#pragma once

#include <coverbal/spec.h>

#include <array>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "body/skeleton.h"

namespace coverbal::motor {

// Where time t falls among increasing frame times: between frames a and b (b = a + 1) at parameter u in
// [0, 1], with their neighbours before a and after b (clamped to the ends) for the spline. Before the first
// frame: a = b = 0; after the last: a = b = the last.
struct KeyframeSample {
  int before = 0, a = 0, b = 0, after = 0;
  float u = 0.0f;
  float h_before = 0.0f, h = 0.0f, h_after = 0.0f;  // the spans before-a, a-b, b-after (s; 0 at the ends)
};
KeyframeSample sample_keyframes(std::span<const double> times, double t);
// A value at the sample: linear between frames a and b, or the monotone cubic through the four (tangents the
// harmonic mean of the neighbouring slopes, zero at a turning point: Fritsch and Carlson's).
float keyframe_value(spec::KeyframeMode mode, const KeyframeSample& s, float before, float a, float b,
                     float after);
body::Quat keyframe_rotation(spec::KeyframeMode mode, const KeyframeSample& s, const body::Quat& before,
                             const body::Quat& a, const body::Quat& b, const body::Quat& after);

struct KeyframedPosture {
  int id = 0;
  spec::KeyframeMode mode = spec::KeyframeMode::kSpline;
  std::span<const int> joints;             // skeleton indices
  std::span<const double> times;           // the frames' times on the engine's clock, increasing
  std::span<const body::Quat> rotations;   // frame-major: times x joints
  double blend_in = 0.0, blend_out = 0.0;  // s before the first frame and after the last
  // A posture that holds (a stance): after its last frame it stays, until a later holding posture is in
  // full (reached its first frame); blend_out is not used.
  bool hold = false;
  std::optional<body::Vec3> root;  // the root's translation it holds the body at (metres), if it moves it
  // A transition (BMLT): its one frame is the joints' pose as it begins (what `rotations` holds is not
  // used), which it blends out of over blend_out into what the other programs make of them.
  bool from_current = false;
};

class KeyframeMcp {
 public:
  static constexpr int kMaxPostures = 4;

  explicit KeyframeMcp(const body::Skeleton& skeleton) : skeleton_(skeleton) {}

  // Set-up: throws coverbal::Error for a posture without frames or joints, unknown joints, times that do
  // not increase, sizes that do not match, or when kMaxPostures postures are still to come or running.
  void add(const KeyframedPosture& posture);
  // One frame: every posture from its blend-in to the end of its blend-out (a holding one: until a later
  // holding one is in full) writes its joints of `local` and its root translation over what is there (a
  // later-added one over an earlier one); one past its blend-out is done. Returns the lowest joint index
  // written (0 when the root moved; skeleton.size() when nothing), from which the pose's forward kinematics
  // must run again.
  int update(double t, std::span<body::Quat> local, body::Vec3& root_translation);
  // Stops posture `id` at t (BML interrupt): one not yet blending in is dropped; one that shows blends out
  // over `blend` from what it shows then.
  void stop(int id, double t, double blend);
  bool active() const;

 private:
  struct Slot {
    bool used = false;
    int id = 0;
    spec::KeyframeMode mode = spec::KeyframeMode::kSpline;
    std::vector<int> joints;
    std::vector<double> times;
    std::vector<body::Quat> rotations;
    double blend_in = 0.0, blend_out = 0.0;
    bool hold = false;
    std::optional<body::Vec3> root;
    bool from_current = false;
    double stop_at = std::numeric_limits<double>::infinity(), stop_blend = 0.0;
    bool began = false;
    body::Vec3 root_from = body::Vec3::Zero();  // the root's translation as the posture began
    // Per joint: what a blend starts from (its rotation as the posture began, or what another program
    // wrote this frame) and what this posture wrote last, to tell the two apart.
    std::vector<body::Quat> from, wrote;
  };
  const body::Skeleton& skeleton_;
  std::array<Slot, kMaxPostures> slots_;
  int order_ = 0;  // slots are played in the order added
  std::array<int, kMaxPostures> added_{};
};

}  // namespace coverbal::motor
