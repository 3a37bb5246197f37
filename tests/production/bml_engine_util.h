// Running an engine on BML in tests: to idle or to a time, keeping its events, and its feedback by id.
#pragma once

#include <coverbal/engine.h>
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <string_view>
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

// A block `id` of a murmlgesture g1 (the left shoulder, linear, keyframes at `times` raising it by
// `shoulder` degrees) and a murmlface f1 (the left brow at `brow`), both from 0.
inline std::string keyframed_block(const std::string& id, const std::array<double, 3>& times,
                                   const std::array<double, 3>& shoulder, const std::array<double, 3>& brow) {
  std::string body, face;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string at = R"(<frame ftime=")" + std::to_string(times[k]) + R"("><posture>Humanoid ()";
    body += at + "l_shoulder 3 " + std::to_string(shoulder[k]) + " 0 0)</posture></frame>";
    face += at + "MUSCLE_BRAUE_LINKS " + std::to_string(brow[k]) + ")</posture></frame>";
  }
  return R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id=")" + id + R"(">
<murmlgesture xmlns="http://www.techfak.uni-bielefeld.de/ags/soa/murml" id="g1" start="0">
<murml-description><dynamic><keyframing mode="linear"><phase>)" +
         body + R"(</phase></keyframing></dynamic></murml-description></murmlgesture>
<murmlface xmlns="http://www.techfak.uni-bielefeld.de/ags/soa/murml" id="f1" start="0">
<murml-description><dynamic><keyframing><phase>)" +
         face + "</phase></keyframing></dynamic></murml-description></murmlface></bml>";
}

// A face channel's weight now.
inline float channel(const Engine& e, std::string_view name) {
  const auto names = e.face_channels();
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] == name) return e.face_weights()[k];
  }
  ADD_FAILURE() << "no face channel " << name;
  return 0.0f;
}

}  // namespace coverbal::test
