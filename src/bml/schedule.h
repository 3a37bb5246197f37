// Times a BML block: every sync point of every behaviour, in seconds from the block's start, from the
// block's timing attributes and <constraint>s and from how each behaviour's planner can space its sync
// points (its Layout). The BML counterpart of the paper's intra-chunk synchrony: the speech, which cannot
// be stretched, anchors; gestures, head and face movements adapt around it.
//
// The rules (docs/bml.md, "Timing"):
// - Every reference of a timing attribute or <synchronize> ties sync points to one time (with offsets). A
//   reference to a behaviour or sync point that does not exist, or to another block's sync point that is not
//   known, is a warning and is left out; a constraint that contradicts the ones before it (two different
//   offsets between the same sync points, two different numbers for one) is a warning and is left out.
// - Behaviours are placed one at a time: first those that some already-timed sync point pins, the least
//   stretchable kind (speech) first, then in the block's order; a behaviour nothing pins starts at 0.
// - A placed behaviour meets each of its pins: between two pins its segments are stretched or squeezed
//   within their ranges (stretched where they can be stretched without limit first: a gesture's hold); before
//   the first pin and after the last they keep their preferred durations. A pin that cannot be met (pins out
//   of order, or farther apart or closer than the segments allow) is a warning, and the behaviour takes the
//   nearest timing it can: the segments at their limit, the earlier pin met — except that two sync points
//   the block's own numbers time (start="0" end="0.1", not references) are both met: closer than the
//   behaviour can be performed, its segments are squeezed in proportion and it is marked too_short (the
//   warning says it is not performed).
// - Last, if any sync point lies before 0, the whole block is shifted later so that the earliest is at 0.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bml/block.h"

namespace coverbal::bml {

// How far apart two successive sync points of a behaviour may be: preferred, and the range the behaviour's
// planner can make it (max infinite: a hold, a gaze kept, as long as asked).
struct Segment {
  double preferred = 0.0;
  double min = 0.0;
  double max = std::numeric_limits<double>::infinity();
};

// A behaviour's spacing: segments[k] lies between sync_points()[k] and [k + 1].
struct Layout {
  std::vector<Segment> segments;
};

struct ScheduleWarning {
  WarningType type = WarningType::kImpossibleToSchedule;
  std::string id;  // "block:behaviour", or the block's id
  std::string text;
  spec::SourceLocation where;
};

struct ScheduledBehavior {
  std::vector<std::string> sync_points;  // Behavior::sync_points()
  std::vector<double> times;             // seconds from the block's start, one per sync point
  // Its sync points are where the block's numbers put them, closer than the behaviour can be performed:
  // it is not performed (a warning said so), its sync points come at those times.
  bool too_short = false;
};

struct Schedule {
  std::vector<ScheduledBehavior> behaviors;  // one per Block::behaviors, in order
  double shift = 0.0;                        // seconds every time was moved later so that none is before 0
  std::vector<ScheduleWarning> warnings;
  // The time of `behavior`'s sync point `sync`, if both exist.
  std::optional<double> time(const Block& block, std::string_view behavior, std::string_view sync) const;
};

// Another block's sync point on the realizer's clock, if it is known.
using ExternalTime = std::function<std::optional<double>(std::string_view block, std::string_view behavior,
                                                         std::string_view sync)>;

struct ScheduleContext {
  double block_start =
      0.0;                // the block's start on the realizer's clock (to place references to other blocks)
  ExternalTime external;  // may be empty: then every reference to another block is unknown
};

// `layouts` holds one Layout per Block::behaviors, each with sync_points().size() - 1 segments (a missing or
// mis-sized layout is taken as rigid, zero-length segments, with a warning).
Schedule schedule(const Block& block, std::span<const Layout> layouts, const ScheduleContext& context = {});

}  // namespace coverbal::bml
