#include "bml/block_feedback.h"

#include <algorithm>
#include <utility>

namespace coverbal::bml {

BlockFeedback::BlockFeedback(Block block, Schedule schedule, std::vector<Tracking> tracking,
                             double stroke_offset)
    : block_(std::move(block)),
      schedule_(std::move(schedule)),
      tracking_(std::move(tracking)),
      stroke_offset_(stroke_offset) {
  progress_.resize(block_.behaviors.size());
  for (std::size_t i = 0; i < progress_.size(); ++i) {
    progress_[i].points = block_.behaviors[i].sync_points();
    progress_[i].reached.reserve(progress_[i].points.size());
  }
  for (const std::size_t i : speech_order(block_, schedule_)) {
    if (tracking_[i] == Tracking::kSpeech) speeches_.push_back(i);
  }
}

int BlockFeedback::movement(const std::string& gesture) const {
  for (std::size_t i = 0; i < block_.behaviors.size(); ++i) {
    if (tracking_[i] == Tracking::kMovement && block_.behaviors[i].id == gesture) return static_cast<int>(i);
  }
  return -1;
}

void BlockFeedback::reach(std::size_t behavior, std::size_t point, double t, std::vector<Feedback>& out) {
  Progress& p = progress_[behavior];
  if (point >= p.points.size() || point < p.next) return;
  t = std::max(t, p.last);
  for (; p.next <= point; ++p.next) {
    p.reached.push_back(t);
    Feedback f;
    f.kind = Feedback::Kind::kSyncPointProgress;
    f.id = block_.id + ":" + block_.behaviors[behavior].id + ":" + p.points[p.next];
    f.time = t - origin_;
    f.global_time = t;
    f.character = block_.character;
    out.push_back(std::move(f));
  }
  p.last = t;
  if (p.due >= 0.0 && p.due_point < p.next) p.due = -1.0;
}

void BlockFeedback::stop(std::size_t behavior, const std::string& by, double t, std::vector<Feedback>& out) {
  Progress& p = progress_[behavior];
  if (p.stopped || p.next >= p.points.size()) return;
  p.stopped = true;
  Feedback f;
  f.kind = Feedback::Kind::kWarning;
  f.id = block_.id + ":" + block_.behaviors[behavior].id;
  f.warning = WarningType::kBehaviorInterrupted;
  f.text = "interrupted by " + by + (p.next == 0 ? " before it began" : " after its " + p.points[p.next - 1]);
  f.time = t - origin_;
  f.global_time = std::max(t, p.last);
  f.character = block_.character;
  out.push_back(std::move(f));
  p.next = p.points.size();
  p.due = -1.0;
}

std::optional<double> BlockFeedback::time_of(std::string_view behavior, std::string_view sync) const {
  if (!started_) return std::nullopt;
  for (std::size_t i = 0; i < progress_.size(); ++i) {
    if (block_.behaviors[i].id != behavior) continue;
    const Progress& p = progress_[i];
    const std::size_t k = index(i, sync);
    if (k >= p.points.size()) return std::nullopt;
    if (k < p.reached.size()) return p.reached[k];
    if (p.stopped) return std::nullopt;
    return origin_ + schedule_.behaviors[i].times[k];
  }
  return std::nullopt;
}

std::size_t BlockFeedback::index(std::size_t behavior, std::string_view point) const {
  const auto& points = progress_[behavior].points;
  return static_cast<std::size_t>(std::find(points.begin(), points.end(), point) - points.begin());
}

void BlockFeedback::reach(std::size_t behavior, std::string_view point, double t,
                          std::vector<Feedback>& out) {
  reach(behavior, index(behavior, point), t, out);  // one past the end (no such point) is ignored
}

void BlockFeedback::went_on(std::size_t behavior, const std::string& arm, double t,
                            std::vector<Feedback>& out) {
  for (std::size_t i = 0; i < progress_.size(); ++i) {
    Progress& p = progress_[i];
    if (i == behavior || tracking_[i] != Tracking::kMovement || p.points.empty()) continue;
    // Relaxed, not retracting, and its arm begins the next gesture's preparation: it went on into it.
    const bool relaxed = p.next > 0 && p.next + 1 == p.points.size() && p.points[p.next - 1] == "relax";
    if (relaxed && std::find(p.arms.begin(), p.arms.end(), arm) != p.arms.end()) reach(i, p.next, t, out);
  }
}

void BlockFeedback::relaxed(std::size_t behavior, const std::string& arm, double t,
                            std::vector<Feedback>& out) {
  Progress& p = progress_[behavior];
  const auto k = static_cast<std::size_t>(std::find(p.arms.begin(), p.arms.end(), arm) - p.arms.begin());
  if (k < 8) p.relaxed |= 1u << k;
  // The movement relaxes once every hand has left its hold (one of two may still hold, going on into the
  // next gesture).
  std::size_t count = 0;
  for (std::size_t a = 0; a < p.arms.size() && a < 8; ++a) count += (p.relaxed >> a) & 1u;
  if (count >= p.arms.size()) reach(behavior, "relax", t, out);
}

void BlockFeedback::on_event(const Event& e, std::vector<Feedback>& out) {
  if (ended_) return;
  switch (e.kind) {
    case Event::Kind::kUtteranceStart: {
      if (started_) return;
      started_ = true;
      origin_ = e.time;
      // The plan first, with the block's start now known, then the start itself.
      out.push_back(prediction(block_, schedule_, e.time));
      Feedback f;
      f.kind = Feedback::Kind::kBlockProgress;
      f.id = block_.id + ":start";
      f.global_time = e.time;
      f.character = block_.character;
      out.push_back(std::move(f));
      on_time(e.time, out);
      return;
    }
    case Event::Kind::kSpeechStart: {
      // The utterance's phrases are its speeches, in the order they are spoken.
      if (phrases_ >= speeches_.size()) return;
      const std::size_t i = speeches_[phrases_++];
      reach(i, std::size_t{0}, e.time, out);
      if (e.speech && e.speech->sample_rate > 0) {
        progress_[i].due = e.speech->end();
        progress_[i].due_point = progress_[i].points.size() - 1;
      }
      return;
    }
    case Event::Kind::kMark: {
      const std::optional<SpeechMark> mark = speech_mark_of(e.text);
      if (!mark) return;
      for (const std::size_t i : speeches_) {
        if (block_.behaviors[i].id == mark->speech) reach(i, mark->sync, e.time, out);
      }
      return;
    }
    case Event::Kind::kPhaseStart:
    case Event::Kind::kPhaseEnd: {
      const int b = movement(e.gesture);
      if (b < 0) return;
      const auto i = static_cast<std::size_t>(b);
      Progress& p = progress_[i];
      const bool start = e.kind == Event::Kind::kPhaseStart;
      if (!e.arm.empty() && std::find(p.arms.begin(), p.arms.end(), e.arm) == p.arms.end())
        p.arms.push_back(e.arm);
      switch (e.phase) {
        case GesturePhase::kPreparation:
          if (start) went_on(i, e.arm, e.time, out);
          reach(i, start ? "start" : "ready", e.time, out);
          break;
        case GesturePhase::kStroke:
          if (start && !p.stroke_seen) {
            p.stroke_seen = true;
            reach(i, "strokeStart", e.time, out);
            p.due = e.time + stroke_offset_;
            p.due_point = index(i, "stroke");
          } else if (!start && p.due >= 0.0 && e.time < p.due) {
            reach(i, "stroke", e.time, out);  // a stroke shorter than the offset peaks at its end
          }
          break;
        case GesturePhase::kHold:
          // The hold's end is the relax: a retraction follows, or the movement goes on into the next.
          if (start) {
            reach(i, "strokeEnd", e.time, out);
          } else {
            relaxed(i, e.arm, e.time, out);
          }
          break;
        case GesturePhase::kRetraction:
          if (start) {
            relaxed(i, e.arm, e.time, out);
          } else if (++p.retracted >= p.arms.size()) {
            reach(i, "end", e.time, out);  // a two-handed movement ends with its last arm
          }
          break;
      }
      return;
    }
    case Event::Kind::kUtteranceDone: {
      // What the movements did not say (a movement that went straight into the next: no retraction), at the
      // last time each said something; what the clock follows is sent as the clock passes it, then the end.
      for (std::size_t i = 0; i < progress_.size(); ++i) {
        Progress& p = progress_[i];
        if (tracking_[i] == Tracking::kClock || p.next >= p.points.size()) continue;
        if (p.due >= 0.0 && p.due <= e.time) reach(i, p.due_point, p.due, out);
        // Sent now, so that the stream stays in time order.
        if (p.next < p.points.size()) reach(i, p.points.size() - 1, e.time, out);
      }
      performed_ = true;
      performed_at_ = e.time;
      on_time(e.time, out);
      return;
    }
    default:
      return;
  }
}

void BlockFeedback::on_time(double t, std::vector<Feedback>& out) {
  if (!started_ || ended_) return;
  bool complete = true;
  for (std::size_t i = 0; i < progress_.size(); ++i) {
    Progress& p = progress_[i];
    if (p.due >= 0.0 && p.due <= t) {
      const double due = p.due;
      p.due = -1.0;
      reach(i, p.due_point, due, out);
    }
    if (tracking_[i] == Tracking::kClock) {
      const std::vector<double>& times = schedule_.behaviors[i].times;
      while (p.next < p.points.size() && origin_ + times[p.next] <= t)
        reach(i, p.next, origin_ + times[p.next], out);
    }
    complete = complete && p.next >= p.points.size();
  }
  if (!performed_ || !complete) return;
  Feedback f;
  f.kind = Feedback::Kind::kBlockProgress;
  f.id = block_.id + ":end";
  f.global_time = performed_at_;
  for (const Progress& p : progress_) f.global_time = std::max(f.global_time, p.last);
  f.character = block_.character;
  out.push_back(std::move(f));
  ended_ = true;
}

}  // namespace coverbal::bml
