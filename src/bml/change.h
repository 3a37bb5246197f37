// A BMLA parametervaluechange as coverbal performs it: a change of a speech's `volume` (percent of the
// voice's own level: 100 as synthesized, 0 silent) or `rate` (words per minute) over the change's time,
// following its <bmla:trajectory> (linear from initialValue to targetValue; `instant`: the target value
// from the start). The target may be a speech of the same block or of another one that runs. A volume
// changes the samples of the target's phrase from the change's start on (the target value stays after its
// end); espeak-ng says a phrase at one rate, so a rate is the trajectory's mean, for a speech of the same
// block (its timing is planned with it). Anything else is a warning: another parameter, a target that is no
// speech, a trajectory type coverbal does not know (taken as linear).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bml/block.h"
#include "bml/schedule.h"

namespace coverbal::bml {

struct ParameterChange {
  enum class Parameter : std::uint8_t { kVolume, kRate };
  std::size_t behavior = 0;  // its index in Block::behaviors
  std::string block;         // the target's block (this block's id when it names none)
  std::string speech;        // the target speech's id
  Parameter parameter = Parameter::kVolume;
  double initial = 100.0, target = 100.0;  // the trajectory's values (percent, words per minute)
  bool instant = false;
  double start = 0.0, end = 0.0;  // s after its block's start
  // The value at time t (s after the block's start): unchanged (nullopt) before the start.
  std::optional<double> value(double t) const;
  double mean() const { return instant ? target : 0.5 * (initial + target); }
};

// The change of behaviour `i` (a parametervaluechange), or nullopt with a warning; its start and end as
// `schedule` times it (none: 0).
std::optional<ParameterChange> parameter_change(const Block& block, std::size_t i,
                                                std::vector<ScheduleWarning>& warnings,
                                                const Schedule* schedule = nullptr);

}  // namespace coverbal::bml
