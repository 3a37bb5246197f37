// Feedback from the motor layer to the production layer (Kopp & Wachsmuth 2004: the chunk states switch on
// "feedback information from behaviour executions"): the start and end of every movement phase, as events in
// a fixed-size queue the MCPs fill during their frames and the scheduler drains.
#pragma once

#include <coverbal/spec.h>
#include <coverbal/timeline.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace coverbal::motor {

enum class Limb : std::uint8_t { kRightArm, kLeftArm, kHead };
// The movement phases are the public timeline's (coverbal::to_string names them).
using Phase = GesturePhase;

// The limb's MURML scope: "right_arm", "left_arm", "head".
std::string_view to_string(Limb limb);
Limb limb_of(spec::Arm arm);
// The arm a limb is; nullopt for the head.
std::optional<spec::Arm> arm_of(Limb limb);

struct MotorEvent {
  double time = 0.0;  // when the phase starts or ends (seconds on the MCP's clock; exact, not the frame time)
  int gesture = 0;    // the id the gesture was added with
  Limb limb = Limb::kRightArm;
  Phase phase = Phase::kPreparation;
  bool start = true;         // false: the phase ends
  bool interrupted = false;  // an end before the planned one: another LMP took over (a cut-off retraction)
  bool failed = false;       // a preparation that could not be formed: the gesture is dropped
  double delay = 0.0;  // preparation start: how much later than planned the gesture runs (activated late)
};

inline MotorEvent motor_event(double time, int gesture, Limb limb, Phase phase, bool start,
                              bool interrupted = false) {
  MotorEvent e;
  e.time = time;
  e.gesture = gesture;
  e.limb = limb;
  e.phase = phase;
  e.start = start;
  e.interrupted = interrupted;
  return e;
}

// A ring of the latest events; when full, the oldest is dropped (and counted).
class EventQueue {
 public:
  static constexpr std::size_t kCapacity = 256;

  void push(const MotorEvent& e) {
    if (size_ == kCapacity) {
      head_ = (head_ + 1) % kCapacity;
      --size_;
      ++dropped_;
    }
    events_[(head_ + size_) % kCapacity] = e;
    ++size_;
  }
  // The oldest event, removed; false when empty.
  bool pop(MotorEvent* e) {
    if (size_ == 0) return false;
    *e = events_[head_];
    head_ = (head_ + 1) % kCapacity;
    --size_;
    return true;
  }
  std::size_t size() const { return size_; }
  std::size_t dropped() const { return dropped_; }
  void clear() { head_ = size_ = 0; }

 private:
  std::array<MotorEvent, kCapacity> events_{};
  std::size_t head_ = 0, size_ = 0, dropped_ = 0;
};

}  // namespace coverbal::motor
