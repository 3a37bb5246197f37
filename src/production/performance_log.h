// The engine's feedback and its record: the events a caller polls and, when the engine records, the Timeline
// of everything performed. Feedback is bounded: past `max_events` unpolled events the oldest are dropped,
// and the next poll begins with a warning that says how many, so an engine nobody polls does not grow.
#pragma once

#include <coverbal/engine.h>
#include <coverbal/timeline.h>

#include <cstddef>
#include <deque>
#include <string>
#include <vector>

namespace coverbal::production {

class PerformanceLog {
 public:
  PerformanceLog(std::size_t max_events, bool record);

  void push(Event e);
  // A warning about `utterance` (and its chunk and gesture, when known) at time t.
  void warn(double t, int utterance, int chunk, std::string gesture, std::string text);
  // Every event since the last poll, in time order (a frame's events are sorted stably by time).
  std::vector<Event> poll();
  // While observed, every event pushed is also kept for take_observed() (the BML feedback reads the
  // frame's events before the caller polls them); off, nothing is kept.
  void observe(bool on) { observe_ = on; }
  // The events pushed since the last call (swapped into `out`, whose old contents are cleared).
  void take_observed(std::vector<Event>& out);

  // Whether the whole performance is recorded, and the record of what is over (the engine adds the chunks
  // and gestures it retires, and words, marks, visemes and accents as phrases are placed on the clock).
  bool recording() const { return record_; }
  Timeline& record() { return timeline_; }
  const Timeline& record() const { return timeline_; }

 private:
  std::size_t max_events_;
  bool record_;
  std::deque<Event> events_;
  std::size_t dropped_ = 0;
  bool observe_ = false;
  std::vector<Event> observed_;
  Timeline timeline_;
};

}  // namespace coverbal::production
