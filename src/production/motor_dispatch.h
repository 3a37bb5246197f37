// Between the scheduler and the motor layer: planned gestures handed to the motor control programs of the
// arms, the head, keyframed postures and the face's expressions (absolute times, repetitions laid out, how
// each arm's movement ends), and the motor layer's feedback — the start and end of every movement phase —
// brought back to the blackboard (the gestures' phases, how their movements ended, a chunk's InExec when its
// first preparation begins). Set-up work only: nothing here runs per frame except draining the motor events.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "bml/postures.h"
#include "motor/agent.h"
#include "production/blackboard.h"
#include "production/face_mixer.h"
#include "production/model_parts.h"
#include "production/performance_log.h"

namespace coverbal::production {

// A movement without arms (a head movement, a keyframed posture) begins this long before its stroke (the
// head turns, a posture blends in) and ends this long after its hold (back to the rest gaze, blended out).
inline constexpr double kLead = 0.4;
inline constexpr double kReturn = 0.5;

// A gaze for the head's MCP (a BML gaze or gazeShift, bml/translate.h) on the engine's clock: turning to
// `target` from start to ready, looking at it until relax, back at the rest gaze by end; a shift turns from
// start to end and its target becomes the rest gaze.
struct GazeProgram {
  int utterance = -1;                      // for warnings
  std::string id;                          // the behaviour, for warnings
  body::Vec3 target = body::Vec3::Zero();  // body frame, metres
  motor::GazeInfluence influence = motor::GazeInfluence::kNeck;
  bool shift = false;
  double start = 0.0, ready = 0.0, relax = 0.0, end = 0.0;
};

// A stance to take (a BML postureShift): the body blends into it from start to end and holds it.
struct StanceProgram {
  int utterance = -1;
  std::string id;
  const bml::Stance* stance = nullptr;  // in the model's postures
  double start = 0.0, end = 0.0;
};

// A transition (BMLT): `joints` hold their pose at start and blend by end into what the others make of them.
struct TransitionProgram {
  int utterance = -1;
  std::string id;
  std::vector<int> joints;  // skeleton indices
  double start = 0.0, end = 0.0;
};

class MotorDispatch {
 public:
  MotorDispatch(const Model::Parts& model, motor::Agent& agent, FaceMixer& face);

  // Hands gestures (ids, in stroke order) to the MCPs at time `now`. How each arm's movement ends: straight
  // on when the arm's next gesture in the batch must begin preparing within the direct threshold of this
  // one's hold (co-articulation: the hand holds until that preparation takes over), else a retraction to
  // the interim rest when more is to come, else to the rest position. A next chunk's preparation may still
  // cut a retraction off (it blends into it).
  void queue(const std::vector<int>& batch, bool more_to_come, double now, Blackboard& board,
             PerformanceLog& log);

  // Hands a gaze to the head's MCP at time `now` (its times not before now).
  void queue_gaze(const GazeProgram& gaze, double now, PerformanceLog& log);
  // Hands a stance to the keyframed-posture MCP at time `now`.
  void queue_stance(const StanceProgram& stance, double now, PerformanceLog& log);
  // Hands a transition to the keyframed-posture MCP at time `now` (its times not before now).
  void queue_transition(const TransitionProgram& transition, double now, PerformanceLog& log);

  // Stops what utterance `utterance` moves, of the behaviours (gesture ids, gaze ids) `selected` says (BML
  // interrupt, REPLACE): an arm's gesture not begun is dropped, one that moves retracts to rest from where
  // it is; a head movement or gaze not begun is dropped, one that runs turns back to the rest gaze now;
  // keyframed postures and face expressions blend out from where they are (kReturn). A stance stays.
  void interrupt(int utterance, const std::function<bool(std::string_view)>& selected, double now,
                 Blackboard& board, PerformanceLog& log);

  // The motor layer's events since the last frame, onto the blackboard.
  void drain(Blackboard& board, PerformanceLog& log);
  // When the last head movement handed to the head's MCP is back at the listener (0 before any).
  double head_until() const { return head_until_; }

 private:
  void queue_arm(GestureEntry& g, const ArmStroke& a, const GestureEntry* next, bool more_to_come,
                 bool straight_on, double now, PerformanceLog& log);
  void queue_head(GestureEntry& g, double now, PerformanceLog& log);
  void queue_keyframes(GestureEntry& g, double now, PerformanceLog& log);
  void on_event(const motor::MotorEvent& e, Blackboard& board, PerformanceLog& log);
  void arm_finished(GestureEntry& g, int side, Transition transition);
  // A program handed to the head's MCP: its motor id, utterance and behaviour, and when it is back at rest.
  struct HeadProgram {
    int id = 0;
    int utterance = -1;
    std::string behavior;
    double end = 0.0;
  };
  void add_head_program(const HeadProgram& p, double now);

  const Model::Parts& model_;
  motor::Agent& agent_;
  FaceMixer& face_;
  body::Vec3 eyes_ = body::Vec3::Zero();  // between the eyeballs, at rest
  // Scratch for handing gestures over (set-up path, reused).
  std::vector<motor::GuidingStroke> strokes_;
  std::vector<motor::OrientationKey> orientation_;
  std::vector<motor::HandShapeKey> shapes_;
  std::vector<motor::HeadKey> head_keys_;
  std::vector<double> key_times_;
  std::vector<body::Quat> key_rotations_;
  double head_until_ = 0.0;
  std::vector<HeadProgram> head_programs_;  // those not yet back at rest
  // Where the eyes look when no gesture turns them (straight ahead, at the listener, until a gaze shift),
  // and how much of the body turned to it.
  body::Vec3 rest_gaze_ = body::Vec3::UnitZ();
  motor::GazeInfluence rest_influence_ = motor::GazeInfluence::kNeck;
  int next_gaze_id_ = -1;  // motor programs of gazes and stances count down (gestures count up from 0)
};

}  // namespace coverbal::production
