// The feedback of one BML block while the engine performs it (../shared/BML.md): as it begins, its
// predictionFeedback (every sync point as scheduled, on the engine's clock) and its blockProgress start;
// then the engine's own events
// — the utterance's start and end, the phrase's start, marks and last sample, each gesture's motor phases —
// become blockProgress and syncPointProgress as they happen, so that what runs late reports late. A
// behaviour's sync points are sent in their order: one reached before an earlier one was (a movement that
// went straight into the next, without retraction) sends the earlier ones with it, at the same time.
// Behaviours followed by the clock (Tracking::kClock) report their scheduled times as they pass.
//
// Movement phases to sync points: start = the preparation's start, ready = its end, strokeStart = the
// stroke's start, stroke = `stroke_offset` later (the paper's stroke anticipates its affiliate by that much;
// at the latest the stroke's end), strokeEnd = the first phase after the strokes (hold or retraction) begins,
// relax = the hold's end or the retraction's start (the last arm's, for two hands: one may hold on into the
// next gesture), end = the retraction's end (the last arm's; without one: as the next gesture's preparation
// takes the arm over, or when the utterance is over). The other sync points are the first arm's.
#pragma once

#include <coverbal/engine.h>

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bml/block.h"
#include "bml/feedback.h"
#include "bml/schedule.h"
#include "bml/translate.h"

namespace coverbal::bml {

class BlockFeedback {
 public:
  BlockFeedback(Block block, Schedule schedule, std::vector<Tracking> tracking, double stroke_offset);

  // An event of the block's utterance (kUtteranceStart, kSpeechStart, kMark, kPhaseStart, kPhaseEnd,
  // kUtteranceDone); others are ignored. Appends what it sends to `out`.
  void on_event(const Event& e, std::vector<Feedback>& out);
  // The clock reached t: what is due by then is sent (and the block's end, once its utterance is done and
  // every sync point has been sent).
  void on_time(double t, std::vector<Feedback>& out);
  // Behaviours stopped at t by `by` (BMLA interrupt, REPLACE): each one `selected` (by its id) that has not
  // reached its end gets a BEHAVIOR_INTERRUPTED warning and sends no more sync points; `whole`: the block is
  // over (it ends now; one not yet begun begins and ends now).
  template <class Selected>
  void interrupt(const Selected& selected, bool whole, const std::string& by, double t,
                 std::vector<Feedback>& out) {
    if (ended_) return;
    if (!started_) {
      Event e;
      e.kind = Event::Kind::kUtteranceStart;
      e.time = t;
      on_event(e, out);
    }
    for (std::size_t i = 0; i < progress_.size(); ++i) {
      if (!selected(block_.behaviors[i].id)) continue;
      stop(i, by, t, out);
    }
    if (whole) {
      performed_ = true;
      performed_at_ = std::max(performed_at_, t);
      on_time(t, out);
    }
  }
  // When `behavior`'s sync point `sync` was reached, or is planned to be, on the engine's clock; nullopt for
  // a block not begun, a behaviour or sync point it has not, or one stopped before it.
  std::optional<double> time_of(std::string_view behavior, std::string_view sync) const;
  bool started() const { return started_; }
  double origin() const { return origin_; }  // when it began, on the engine's clock
  const Schedule& schedule() const { return schedule_; }
  // The speeches spoken, by their index in the block, in the order of the utterance's phrases.
  std::span<const std::size_t> speeches() const { return speeches_; }
  bool ended() const { return ended_; }
  const Block& block() const { return block_; }

 private:
  struct Progress {
    std::vector<std::string> points;
    std::size_t next = 0;  // the first sync point not sent
    double last = 0.0;     // when the last one was
    double due = -1.0;     // a sync point to send at this time (the stroke, the speech's end), < 0: none
    std::size_t due_point = 0;
    bool stroke_seen = false;
    std::vector<std::string> arms;  // a movement's arms, as its phase events name them
    std::size_t retracted = 0;      // arms whose retraction has ended
    unsigned relaxed = 0;           // arms (bits, by their index in `arms`) that left their hold
    bool stopped = false;           // interrupted: what it did not reach is not sent
    std::vector<double> reached;    // when each sync point sent was
  };
  // `behavior`'s preparation begins on `arm` at t: a movement of that arm still relaxed ends there (it went
  // straight on into this one, without a retraction).
  void went_on(std::size_t behavior, const std::string& arm, double t, std::vector<Feedback>& out);
  void reach(std::size_t behavior, std::size_t point, double t, std::vector<Feedback>& out);
  void stop(std::size_t behavior, const std::string& by, double t, std::vector<Feedback>& out);
  // `arm` of movement `behavior` leaves its hold at t: once every arm has, the movement relaxes.
  void relaxed(std::size_t behavior, const std::string& arm, double t, std::vector<Feedback>& out);
  void reach(std::size_t behavior, std::string_view point, double t, std::vector<Feedback>& out);
  int movement(const std::string& gesture) const;
  // The index of `behavior`'s sync point `point`; the number of its points when it has none of that name.
  std::size_t index(std::size_t behavior, std::string_view point) const;

  Block block_;
  Schedule schedule_;
  std::vector<Tracking> tracking_;
  double stroke_offset_;
  std::vector<Progress> progress_;
  std::vector<std::size_t> speeches_;  // the spoken speeches, in the order of the utterance's phrases
  std::size_t phrases_ = 0;            // phrases begun so far
  double origin_ = 0.0;
  bool started_ = false;
  bool performed_ = false;  // the utterance is done: the block ends once the clock has passed the rest
  double performed_at_ = 0.0;
  bool ended_ = false;
};

}  // namespace coverbal::bml
