// MURML's names of the spec enumerations (include/coverbal/spec.h): the one table per enumeration.
#include <coverbal/spec.h>

namespace coverbal::spec {
namespace {

// An arm is named as the scope of that arm: written once for both tables.
constexpr std::string_view kRightArmName = "right_arm";
constexpr std::string_view kLeftArmName = "left_arm";

constexpr Spelling<Scope> kScopes[] = {{kRightArmName, Scope::kRightArm},
                                       {kLeftArmName, Scope::kLeftArm},
                                       {"hand", Scope::kHand},
                                       {"head", Scope::kHead},
                                       {"neck", Scope::kNeck},
                                       {"face", Scope::kFace},
                                       {"body", Scope::kBody},
                                       {"undef", Scope::kUndef}};
constexpr Spelling<Slot> kSlots[] = {{"HandShape", Slot::kHandShape},
                                     {"HandLocation", Slot::kHandLocation},
                                     {"PalmOrientation", Slot::kPalmOrientation},
                                     {"ExtFingerOrientation", Slot::kExtFingerOrientation},
                                     {"GazeDirection", Slot::kGazeDirection},
                                     {"Neck", Slot::kNeck}};
constexpr Spelling<Arm> kArms[] = {{kRightArmName, Arm::kRight}, {kLeftArmName, Arm::kLeft}};
constexpr Spelling<Symmetry> kSymmetries[] = {{"Sym", Symmetry::kSym},       {"SymMS", Symmetry::kSymMS},
                                              {"SymMT", Symmetry::kSymMT},   {"SymMF", Symmetry::kSymMF},
                                              {"SymMST", Symmetry::kSymMST}, {"SymMSF", Symmetry::kSymMSF},
                                              {"SymMTF", Symmetry::kSymMTF}, {"SymMSTF", Symmetry::kSymMSTF}};
constexpr Spelling<ElementType> kElementTypes[] = {{"linear", ElementType::kLinear},
                                                   {"curve", ElementType::kCurve},
                                                   {"chop", ElementType::kChop},
                                                   {"via", ElementType::kVia}};
constexpr Spelling<ValueType> kValueTypes[] = {{"start", ValueType::kStart},
                                               {"end", ValueType::kEnd},
                                               {"via", ValueType::kVia},
                                               {"direction", ValueType::kDirection},
                                               {"distance", ValueType::kDistance},
                                               {"normal", ValueType::kNormal},
                                               {"shape", ValueType::kShape},
                                               {"extent", ValueType::kExtent},
                                               {"roundness", ValueType::kRoundness},
                                               {"skewedness", ValueType::kSkewedness}};
constexpr Spelling<StaticMode> kStaticModes[] = {{"pointTo", StaticMode::kPointTo}};
constexpr Spelling<KeyframeMode> kKeyframeModes[] = {{"spline", KeyframeMode::kSpline},
                                                     {"linear", KeyframeMode::kLinear}};
constexpr Spelling<NodeKind> kNodeKinds[] = {{"parallel", NodeKind::kParallel},
                                             {"sequence", NodeKind::kSequence},
                                             {"symmetrical", NodeKind::kSymmetrical},
                                             {"static", NodeKind::kStatic},
                                             {"dynamic", NodeKind::kDynamic}};

// The table of each enumeration, chosen by overloading on a value of it.
std::span<const Spelling<Scope>> table(Scope) { return kScopes; }
std::span<const Spelling<Slot>> table(Slot) { return kSlots; }
std::span<const Spelling<Arm>> table(Arm) { return kArms; }
std::span<const Spelling<Symmetry>> table(Symmetry) { return kSymmetries; }
std::span<const Spelling<ElementType>> table(ElementType) { return kElementTypes; }
std::span<const Spelling<ValueType>> table(ValueType) { return kValueTypes; }
std::span<const Spelling<StaticMode>> table(StaticMode) { return kStaticModes; }
std::span<const Spelling<KeyframeMode>> table(KeyframeMode) { return kKeyframeModes; }
std::span<const Spelling<NodeKind>> table(NodeKind) { return kNodeKinds; }

template <class E>
std::string_view name_of(E value) {
  for (const Spelling<E>& s : table(value)) {
    if (s.value == value) return s.name;
  }
  return {};
}

}  // namespace

template <class E>
std::span<const Spelling<E>> spellings() {
  return table(E{});
}

template <class E>
std::optional<E> from_string(std::string_view name) {
  for (const Spelling<E>& s : table(E{})) {
    if (s.name == name) return s.value;
  }
  return std::nullopt;
}

template std::span<const Spelling<Scope>> spellings<Scope>();
template std::span<const Spelling<Slot>> spellings<Slot>();
template std::span<const Spelling<Arm>> spellings<Arm>();
template std::span<const Spelling<Symmetry>> spellings<Symmetry>();
template std::span<const Spelling<ElementType>> spellings<ElementType>();
template std::span<const Spelling<ValueType>> spellings<ValueType>();
template std::span<const Spelling<StaticMode>> spellings<StaticMode>();
template std::span<const Spelling<KeyframeMode>> spellings<KeyframeMode>();
template std::span<const Spelling<NodeKind>> spellings<NodeKind>();

template std::optional<Scope> from_string<Scope>(std::string_view);
template std::optional<Slot> from_string<Slot>(std::string_view);
template std::optional<Arm> from_string<Arm>(std::string_view);
template std::optional<Symmetry> from_string<Symmetry>(std::string_view);
template std::optional<ElementType> from_string<ElementType>(std::string_view);
template std::optional<ValueType> from_string<ValueType>(std::string_view);
template std::optional<StaticMode> from_string<StaticMode>(std::string_view);
template std::optional<KeyframeMode> from_string<KeyframeMode>(std::string_view);
template std::optional<NodeKind> from_string<NodeKind>(std::string_view);

std::string_view to_string(Scope scope) { return name_of(scope); }
std::string_view to_string(Slot slot) { return name_of(slot); }
std::string_view to_string(Arm arm) { return name_of(arm); }
std::string_view to_string(Symmetry symmetry) { return name_of(symmetry); }
std::string_view to_string(ElementType type) { return name_of(type); }
std::string_view to_string(ValueType type) { return name_of(type); }
std::string_view to_string(StaticMode mode) { return name_of(mode); }
std::string_view to_string(KeyframeMode mode) { return name_of(mode); }
std::string_view to_string(NodeKind kind) { return name_of(kind); }

}  // namespace coverbal::spec
