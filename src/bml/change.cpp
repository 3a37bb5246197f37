#include "bml/change.h"

#include <algorithm>
#include <charconv>

namespace coverbal::bml {

namespace {

std::optional<double> number(const Behavior& b, std::string_view name) {
  const Attribute* a = b.attribute(name);
  if (a == nullptr) return std::nullopt;
  double v = 0.0;
  const char* end = a->value.data() + a->value.size();
  const auto [ptr, ec] = std::from_chars(a->value.data(), end, v);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

}  // namespace

std::optional<double> ParameterChange::value(double t) const {
  if (t < start) return std::nullopt;
  if (instant || t >= end || end <= start) return target;
  return initial + (target - initial) * (t - start) / (end - start);
}

std::optional<ParameterChange> parameter_change(const Block& block, std::size_t i,
                                                std::vector<ScheduleWarning>& warnings,
                                                const Schedule* schedule) {
  const Behavior& b = block.behaviors[i];
  const std::string id = block.id + ":" + b.id;
  const auto refuse = [&](std::string why,
                          const spec::SourceLocation& where) -> std::optional<ParameterChange> {
    warnings.push_back({WarningType::kCannotCreateBehavior, id, std::move(why), where});
    return std::nullopt;
  };
  ParameterChange c;
  c.behavior = i;
  const Attribute* param = b.attribute("paramId");
  const Attribute* target = b.attribute("target");
  if (param == nullptr || target == nullptr) return refuse("it names no target or paramId", b.where);
  if (param->value == "volume") {
    c.parameter = ParameterChange::Parameter::kVolume;
  } else if (param->value == "rate") {
    c.parameter = ParameterChange::Parameter::kRate;
  } else {
    return refuse("coverbal changes a speech's volume and rate; '" + param->value +
                      "' is not changed (its sync points follow its schedule)",
                  param->where);
  }
  // block:behaviour, or a behaviour of this block.
  const std::size_t colon = target->value.find(':');
  c.block = colon == std::string::npos ? block.id : target->value.substr(0, colon);
  c.speech = colon == std::string::npos ? target->value : target->value.substr(colon + 1);
  if (c.block == block.id) {
    const Behavior* speech = block.behavior(c.speech);
    if (speech == nullptr || speech->kind != BehaviorKind::kSpeech) {
      return refuse("its target '" + target->value + "' is no speech of this block: nothing is changed",
                    target->where);
    }
  }
  // A value not given is the other one (a constant change); without either there is nothing to change to.
  const std::optional<double> initial = number(b, "trajectory.initialValue");
  const std::optional<double> to = number(b, "trajectory.targetValue");
  if (!initial && !to) return refuse("its <bmla:trajectory> gives no initialValue or targetValue", b.where);
  c.initial = initial.value_or(*to);
  c.target = to.value_or(*initial);
  if (const Attribute* type = b.attribute("trajectory.type")) {
    if (type->value == "instant") {
      c.instant = true;
    } else if (type->value != "linear") {
      warnings.push_back(
          {WarningType::kCannotCreateBehavior, id,
           "coverbal knows the trajectory types linear and instant; '" + type->value + "' is taken as linear",
           type->where});
    }
  }
  if (schedule != nullptr && i < schedule->behaviors.size()) {
    c.start = schedule->behaviors[i].times.front();
    c.end = schedule->behaviors[i].times.back();
  }
  return c;
}

}  // namespace coverbal::bml
