// The utterance spec: plain data describing what the agent says and gestures, as MURML states it (Kopp &
// Wachsmuth 2004, Figure 2). The MURML reader (src/murml) produces it; a program may also build it in code.
// Every node keeps where it was written (file, line, column) so later stages can report problems there.
//
// Symbols (hand shapes, locations, directions, ...) stay as written: the resolver interprets them against the
// vocabulary on a particular body. Structural choices (slots, element and value types, symmetries) are enums.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace coverbal::spec {

// Where a node was written: 1-based line and column (in characters); 0 when unknown (built in code).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

enum class Severity : std::uint8_t { kNote, kWarning, kError };

// One problem found in the input, reported as `FILE:LINE:COLUMN: error: message`.
struct Diagnostic {
  Severity severity = Severity::kError;
  SourceLocation where;
  std::string message;
};

// "error", "warning" or "note".
std::string_view severity_name(Severity s);

// "FILE:LINE:COLUMN: severity: message"; the line and column are left out when unknown.
std::string to_string(const Diagnostic& d);

bool has_errors(const std::vector<Diagnostic>& diagnostics);

// The body part a constraint or gesture addresses (MURML `scope`).
enum class Scope : std::uint8_t {
  kNone,      // not given: inherited from the enclosing node, or chosen by the slot
  kRightArm,  // right_arm
  kLeftArm,   // left_arm
  kHand,      // hand: the arms (a gesture's scope)
  kHead,      // head
  kNeck,      // neck
  kFace,      // face
  kBody,      // body
  kUndef,     // undef (written on symmetrical nodes of the corpus)
};

// The form feature a static or dynamic constraint sets (MURML `slot`).
enum class Slot : std::uint8_t {
  kNone,  // a keyframed dynamic without a slot: the keyframes name their joints or face controls
  kHandShape,
  kHandLocation,
  kPalmOrientation,
  kExtFingerOrientation,
  kGazeDirection,
  kNeck,
};

enum class Arm : std::uint8_t { kRight, kLeft };

// MURML's symmetries: the non-dominant arm's constraints are the dominant arm's mirrored at the sagittal
// plane (S: left/right, x), the transversal plane (T: up/down, y) and/or the frontal plane (F: front/back,
// z); Sym alone copies them without mirroring (translated by the center's offset, if one is given).
enum class Symmetry : std::uint8_t { kSym, kSymMS, kSymMT, kSymMF, kSymMST, kSymMSF, kSymMTF, kSymMSTF };
bool mirrors_left_right(Symmetry s);
// The transversal (horizontal) plane: SymMT.
bool mirrors_up_down(Symmetry s);
// The frontal plane: SymMF.
bool mirrors_front_back(Symmetry s);

enum class ElementType : std::uint8_t { kLinear, kCurve, kChop, kVia };

// The role of a <value> inside a dynamicElement.
enum class ValueType : std::uint8_t {
  kStart,
  kEnd,
  kVia,        // a point the movement passes through
  kDirection,  // with kDistance: the end is start + direction * distance
  kDistance,
  kNormal,  // curves: the normal of the movement plane
  kShape,   // curves: LeftC, RightC, LeftS, RightS
  kExtent,  // curves: degree of curvature, from nearly straight (0) to a semicircle (1)
  kRoundness,
  kSkewedness,
};

enum class StaticMode : std::uint8_t { kDefault, kPointTo };
enum class KeyframeMode : std::uint8_t { kSpline, kLinear };

// MURML's names of the enumerations' values: one table per enumeration (defined in
// src/common/spec_names.cpp), which the reader parses by and every message prints by. Scope (scope=
// "right_arm"), Slot (slot="HandShape"), Arm (dominant="left_arm"), Symmetry (symmetry="SymMS"),
// ElementType (<dynamicElement type="curve">), ValueType (<value type="end">), StaticMode (mode="pointTo"),
// KeyframeMode (<keyframing mode="spline">) and NodeKind (the elements <parallel> ... <dynamic>).
template <class E>
struct Spelling {
  std::string_view name;
  E value;
};
// Every named value of E in MURML's order; Scope::kNone, Slot::kNone and StaticMode::kDefault stand for an
// attribute left out and have no name. Instantiated for the nine enumerations above only.
template <class E>
std::span<const Spelling<E>> spellings();
// The value named `name` (exactly: MURML's names are case-sensitive), or nullopt.
template <class E>
std::optional<E> from_string(std::string_view name);
// A value's MURML name; "" for one that has none.
std::string_view to_string(Scope scope);
std::string_view to_string(Slot slot);
std::string_view to_string(Arm arm);
std::string_view to_string(Symmetry symmetry);
std::string_view to_string(ElementType type);
std::string_view to_string(ValueType type);
std::string_view to_string(StaticMode mode);
std::string_view to_string(KeyframeMode mode);

struct Value {
  ValueType type = ValueType::kStart;
  std::string name;  // the symbol(s) or number(s) as written, e.g. "LocChest LocCenterRight LocNorm"
  SourceLocation where;
  SourceLocation name_where;  // the first character of the name attribute's value
};

// One segment of a dynamic constraint: a guiding stroke (linear, curve, chop) or a via point.
struct DynamicElement {
  ElementType type = ElementType::kLinear;
  Scope scope = Scope::kNone;
  std::vector<Value> values;
  SourceLocation where;
};

// One entry of a keyframe posture: `(r_shoulder 3 10 -5 0)` is name r_shoulder, values {10, -5, 0}
// (degrees); `(MUSCLE_BRAUE_LINKS 0.7)` is a face control with the single value 0.7.
struct PostureEntry {
  std::string name;
  std::vector<double> values;
  SourceLocation where;
};

struct Frame {
  double time = 0.0;  // ftime, seconds from the start of the phase
  std::vector<PostureEntry> posture;
  SourceLocation where;
};

struct Phase {
  std::vector<Frame> frames;
  SourceLocation where;
};

struct Keyframing {
  KeyframeMode mode = KeyframeMode::kSpline;
  std::string applymode;  // as written (empty when not given)
  std::string name;
  Scope scope = Scope::kNone;
  std::optional<double> easescale;
  std::optional<double> easeturningpoint;
  std::optional<int> priority;
  std::vector<Phase> phases;
  SourceLocation where;
};

enum class NodeKind : std::uint8_t { kParallel, kSequence, kSymmetrical, kStatic, kDynamic };
std::string_view to_string(NodeKind kind);  // the element's name: "parallel", ... "dynamic"

// A node of a gesture's constraint tree. Which fields apply depends on `kind`.
struct Constraint {
  NodeKind kind = NodeKind::kParallel;
  Scope scope = Scope::kNone;
  SourceLocation where;

  // kParallel, kSequence, kSymmetrical: the nested constraints, in order.
  std::vector<Constraint> children;
  std::optional<double> start;  // kParallel, kSequence: optional start and end attributes (seconds)
  std::optional<double> end;

  // kSymmetrical.
  Arm dominant = Arm::kRight;
  Symmetry symmetry = Symmetry::kSymMS;
  // The center attribute, centimetres: {x, y, z} (the point the mirror planes pass through, relative to the
  // midpoint between the shoulders) optionally followed by {dx, dy, dz} (the non-dominant arm's offset).
  std::vector<double> center;

  // kStatic, kDynamic.
  Slot slot = Slot::kNone;
  std::string value;  // kStatic: the value attribute as written
  SourceLocation value_where;
  StaticMode mode = StaticMode::kDefault;
  std::vector<DynamicElement> elements;  // kDynamic
  std::optional<Keyframing> keyframing;  // kDynamic
};

// An utterance gesture is bound to its words by an affiliate (time tag ids) or to the clock by a timing.
struct Affiliate {
  std::string onset;  // time tag id
  std::string end;    // time tag id
  std::string focus;  // optional word of narrow focus
  SourceLocation where;
};

struct Timing {
  double onset = 0.0;  // seconds
  double end = 0.0;
  SourceLocation where;
};

// Where a gesture came from.
enum class GestureForm : std::uint8_t {
  kUtterance,    // definition/utterance/behaviorspec/gesture
  kDescription,  // a standalone murml-description
  kBml,          // a murml-description inside BML's <murmlgesture> or <murmlface>
  kLexicon,      // a <gesture> of a gesture lexicon (<gestures>)
};

struct Gesture {
  std::string id;
  std::string behavior_id;  // behaviorspec id, or the BML behaviour's id
  GestureForm form = GestureForm::kUtterance;
  Scope scope = Scope::kNone;
  std::optional<Affiliate> affiliate;
  std::optional<Timing> timing;
  std::string bml_start;      // BML start attribute as written (seconds or a sync reference); empty if none
  bool point_stroke = false;  // murml-description pointStroke
  std::vector<std::string> functions;  // <function name=...> of a gesture lexicon
  std::optional<Constraint> constraints;
  SourceLocation where;
};

// A word of the specification or a time tag between words.
struct Token {
  enum class Kind : std::uint8_t { kWord, kTimeTag };
  Kind kind = Kind::kWord;
  std::string text;          // the word as written (UTF-8, punctuation attached), or the time tag's id
  bool chunkborder = false;  // time tags: chunkborder="true"
  SourceLocation where;
  // A time tag of a BML speech held to its schedule: seconds after its phrase's start when it must come (the
  // phrase pauses before it as needed); none: where the voice says it.
  std::optional<double> at = std::nullopt;
};

enum class DocumentKind : std::uint8_t { kUtterance, kDescription, kBml, kLexicon };

// A whole input: an utterance with words and gestures, or gestures only (murml-description, BML, lexicon).
struct Utterance {
  std::string file;
  DocumentKind kind = DocumentKind::kUtterance;
  std::vector<Token> tokens;
  std::vector<Gesture> gestures;
};

}  // namespace coverbal::spec
