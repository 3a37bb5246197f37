#include "bml/block.h"

#include <algorithm>
#include <array>

namespace coverbal::bml {
namespace {
constexpr std::array<std::string_view, 7> kMotion = {"start",     "ready", "strokeStart", "stroke",
                                                     "strokeEnd", "relax", "end"};
constexpr std::array<std::string_view, 4> kGaze = {"start", "ready", "relax", "end"};
constexpr std::array<std::string_view, 4> kFace = {"start", "attackPeak", "relax", "end"};
constexpr std::array<std::string_view, 2> kSpan = {"start", "end"};
}  // namespace

std::span<const std::string_view> default_sync_points(BehaviorKind kind) {
  switch (kind) {
    case BehaviorKind::kGesture:
    case BehaviorKind::kPointing:
    case BehaviorKind::kHead:
    case BehaviorKind::kMurmlGesture:
      return kMotion;
    case BehaviorKind::kGaze:
    case BehaviorKind::kPosture:
      return kGaze;
    case BehaviorKind::kFaceLexeme:
    case BehaviorKind::kFaceFacs:
    case BehaviorKind::kMurmlFace:
      return kFace;
    default:
      return kSpan;
  }
}

std::string_view to_string(BehaviorKind kind) {
  switch (kind) {
    case BehaviorKind::kSpeech:
      return "speech";
    case BehaviorKind::kGesture:
      return "gesture";
    case BehaviorKind::kHead:
      return "head";
    case BehaviorKind::kGaze:
      return "gaze";
    default:
      return "behaviour";
  }
}

std::vector<std::string> Behavior::sync_points() const {
  std::vector<std::string> out;
  const auto defaults = default_sync_points(kind);
  out.emplace_back(defaults.front());
  for (const TextItem& t : text) {
    if (t.kind == TextItem::Kind::kSync) out.push_back(t.text);
  }
  for (std::size_t i = 1; i < defaults.size(); ++i) out.emplace_back(defaults[i]);
  return out;
}

const Attribute* Behavior::attribute(std::string_view name) const {
  for (const Attribute& a : attributes) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

const Behavior* Block::behavior(std::string_view id) const {
  for (const Behavior& b : behaviors) {
    if (b.id == id) return &b;
  }
  return nullptr;
}

}  // namespace coverbal::bml
