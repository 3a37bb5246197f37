#include "production/performance_log.h"

#include <algorithm>
#include <utility>

namespace coverbal::production {

PerformanceLog::PerformanceLog(std::size_t max_events, bool record)
    : max_events_(std::max<std::size_t>(max_events, 1)), record_(record) {}

void PerformanceLog::push(Event e) {
  if (events_.size() >= max_events_) {
    events_.pop_front();
    ++dropped_;
  }
  if (observe_) observed_.push_back(e);
  events_.push_back(std::move(e));
}

void PerformanceLog::take_observed(std::vector<Event>& out) {
  out.clear();
  out.swap(observed_);
}

void PerformanceLog::warn(double t, int utterance, int chunk, std::string gesture, std::string text) {
  Event w;
  w.kind = Event::Kind::kWarning;
  w.time = t;
  w.utterance = utterance;
  w.chunk = chunk;
  w.gesture = std::move(gesture);
  w.text = std::move(text);
  push(std::move(w));
}

std::vector<Event> PerformanceLog::poll() {
  std::vector<Event> out;
  out.reserve(events_.size() + (dropped_ > 0 ? 1 : 0));
  if (dropped_ > 0) {
    Event w;
    w.kind = Event::Kind::kWarning;
    // The earliest kept event's time, so that the warning stays first after the sort below.
    w.time = events_.empty()
                 ? 0.0
                 : std::min_element(events_.begin(), events_.end(), [](const Event& a, const Event& b) {
                     return a.time < b.time;
                   })->time;
    w.text = std::to_string(dropped_) + " events were dropped: more than " + std::to_string(max_events_) +
             " were waiting for poll_events()";
    out.push_back(std::move(w));
    dropped_ = 0;
  }
  for (auto& e : events_) out.push_back(std::move(e));
  events_.clear();
  std::stable_sort(out.begin(), out.end(), [](const Event& a, const Event& b) { return a.time < b.time; });
  return out;
}

}  // namespace coverbal::production
