// Running an engine on BML in tests: to idle or to a time, keeping its events, and its feedback by id.
#pragma once

#include <coverbal/engine.h>

#include <string>
#include <vector>

namespace coverbal::test {

inline std::vector<Event> run_to_idle(Engine& e, double limit = 60.0) {
  std::vector<Event> all;
  for (auto& ev : e.poll_events()) all.push_back(ev);
  while (!e.idle() && e.time() < limit) {
    e.advance(1.0 / 60.0);
    for (auto& ev : e.poll_events()) all.push_back(ev);
  }
  e.advance(1.0 / 60.0);
  for (auto& ev : e.poll_events()) all.push_back(ev);
  return all;
}

// Runs to `t` on the simulated clock, keeping the events.
inline void run_until(Engine& e, double t, std::vector<Event>& events) {
  while (e.time() < t - 1e-9) {
    e.advance(1.0 / 60.0);
    for (auto& ev : e.poll_events()) events.push_back(ev);
  }
}

inline std::vector<const Event*> feedback(const std::vector<Event>& events) {
  std::vector<const Event*> out;
  for (const Event& e : events) {
    if (e.kind == Event::Kind::kBmlFeedback) out.push_back(&e);
  }
  return out;
}

inline const Event* find(const std::vector<const Event*>& f, const std::string& id) {
  for (const Event* e : f) {
    if (e->bml_id == id) return e;
  }
  return nullptr;
}

// The warnings among the feedback, by their id ("block:behaviour").
inline std::vector<const Event*> warnings(const std::vector<const Event*>& f) {
  std::vector<const Event*> out;
  for (const Event* e : f) {
    if (e->text.rfind("<warningFeedback", 0) == 0) out.push_back(e);
  }
  return out;
}

}  // namespace coverbal::test
