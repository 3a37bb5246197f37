#include "bml/block.h"

#include <algorithm>

#include "bml/behaviors.h"

namespace coverbal::bml {

std::span<const std::string_view> default_sync_points(BehaviorKind kind) {
  return behavior_spec(kind).sync_points;
}

std::string_view to_string(BehaviorKind kind) {
  const std::string_view element = behavior_spec(kind).element;
  return element.empty() ? "extension" : element;
}

std::vector<std::string> Behavior::sync_points() const {
  const auto defaults = default_sync_points(kind);
  std::vector<std::string> out(defaults.begin(), defaults.end());
  if (kind == BehaviorKind::kSpeech) {
    // The marks lie between start and end.
    std::vector<std::string> marks;
    for (const TextItem& t : text) {
      if (t.kind == TextItem::Kind::kSync) marks.push_back(t.text);
    }
    out.insert(out.end() - 1, marks.begin(), marks.end());
  }
  return out;
}

const Attribute* Behavior::attribute(std::string_view name) const {
  const auto it =
      std::find_if(attributes.begin(), attributes.end(), [&](const Attribute& a) { return a.name == name; });
  return it == attributes.end() ? nullptr : &*it;
}

const Behavior* Block::behavior(std::string_view behavior_id) const {
  const auto it = std::find_if(behaviors.begin(), behaviors.end(),
                               [&](const Behavior& b) { return b.id == behavior_id; });
  return it == behaviors.end() ? nullptr : &*it;
}

std::string_view to_string(WarningType type) {
  switch (type) {
    case WarningType::kParsingFailure:
      return "PARSING_FAILURE";
    case WarningType::kCannotCreateBehavior:
      return "CANNOT_CREATE_BEHAVIOR";
    case WarningType::kNoSuchTarget:
      return "NO_SUCH_TARGET";
    case WarningType::kImpossibleToSchedule:
      return "IMPOSSIBLE_TO_SCHEDULE";
    case WarningType::kBehaviorInterrupted:
      return "BEHAVIOR_INTERRUPTED";
  }
  return "CUSTOM_FAILURE";
}

std::vector<std::string> id_list(std::string_view s) {
  std::vector<std::string> out;
  std::string current;
  for (const char c : s) {
    if (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (!current.empty()) out.push_back(std::move(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) out.push_back(std::move(current));
  return out;
}

}  // namespace coverbal::bml
