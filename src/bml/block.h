// A BML 1.0 block as read: its behaviours with their sync points and timing attributes, its constraints and
// composition, and the BMLA extensions (../shared/BML.md). Plain data with source locations, no XML type;
// the reader (bml/reader.h) makes it, the scheduler (bml/schedule.h) times it.
#pragma once

#include <coverbal/spec.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace coverbal::bml {

inline constexpr std::string_view kBmlNamespace = "http://www.bml-initiative.org/bml/bml-1.0";
inline constexpr std::string_view kBmlaNamespace = "http://www.asap-project.org/bmla";
// MURML inside BML: <murmlgesture>/<murmlface> are written in this namespace (or in the BML one).
inline constexpr std::string_view kBmltNamespace = "http://hmi.ewi.utwente.nl/bmlt";
inline constexpr std::string_view kMurmlNamespace = "http://www.techfak.uni-bielefeld.de/ags/soa/murml";

enum class Composition : std::uint8_t { kMerge, kAppend, kReplace };

// Every behaviour element of core BML 1.0, and MURML inside BML.
enum class BehaviorKind : std::uint8_t {
  kSpeech,
  kGesture,
  kPointing,
  kHead,
  kHeadDirectionShift,
  kGaze,
  kGazeShift,
  kFaceLexeme,
  kFaceFacs,
  kFaceShift,
  kPosture,
  kPostureShift,
  kLocomotion,
  kWait,
  kMurmlGesture,
  kMurmlFace,
  // BMLA control behaviours (attribute `target` names a block, or "block:behaviour" for a change).
  kActivate,              // <bmla:activate target="b1" start="..."/>: starts a preplanned block
  kInterrupt,             // <bmla:interrupt target="b1" start="..."/>: stops a block
  kParameterValueChange,  // <bmla:parametervaluechange target="bml1:speech1" paramId="volume">
  // BMLT (the Elckerlyc/ASAP extensions).
  kTransition,  // <bmlt:transition start end><bmlt:parameter name="joints" value="skullbase vc4"/>
  // A behaviour of a namespace coverbal does not know (bmlt:transition, ...): start and end only.
  kExtension,
};

// The default sync points of a behaviour kind, in the order they must occur (start first, end last).
std::span<const std::string_view> default_sync_points(BehaviorKind kind);
std::string_view to_string(BehaviorKind kind);  // the element's name, e.g. "faceLexeme"

// A time as a BML attribute writes it: a number of seconds from the block's start ("2"), or a sync point of
// a behaviour with an optional offset ("g1:end+0.5", "speech1:here", "bml2:g1:start-1").
struct SyncRef {
  std::string block;     // empty: the block the reference is written in
  std::string behavior;  // empty: `offset` is a time from the block's start
  std::string sync;      // the sync point's name (a default one, or a speech <sync> id)
  double offset = 0.0;   // seconds
  spec::SourceLocation where;
  bool is_time() const { return behavior.empty(); }
};

// A timing attribute of a behaviour: its sync point `sync` is at `ref`.
struct SyncAttribute {
  std::string sync;
  SyncRef ref;
};

// An attribute the reader did not interpret (lexeme, mode, amount, target, ...), kept as written.
struct Attribute {
  std::string name;
  std::string value;
  spec::SourceLocation where;  // the value's first character
};

// A speech text: words and <sync id> marks, in order.
struct TextItem {
  enum class Kind : std::uint8_t { kWord, kSync };
  Kind kind = Kind::kWord;
  std::string text;  // the word as written (UTF-8), or the sync's id
  spec::SourceLocation where;
};

struct Behavior {
  BehaviorKind kind = BehaviorKind::kSpeech;
  std::string id;
  std::vector<SyncAttribute> timing;   // start="...", stroke="...", in the order written
  std::vector<Attribute> attributes;   // the others; a child element's as "child.name" (stance.type,
                                       // trajectory.targetValue)
  std::string element;                 // kExtension: the element's qualified name as written
  std::vector<TextItem> text;          // kSpeech
  std::optional<spec::Gesture> murml;  // kMurmlGesture, kMurmlFace: the MURML description as read
  spec::SourceLocation where;

  // Its sync points in the order they must occur: the kind's defaults, with a speech's <sync> marks between
  // start and end.
  std::vector<std::string> sync_points() const;
  const Attribute* attribute(std::string_view name) const;
};

// <constraint><synchronize ref="a:b"><sync ref="c:d"/>...</synchronize>: every reference at one time.
struct Synchronize {
  std::vector<SyncRef> refs;
  spec::SourceLocation where;
};

// <constraint><before ref="a:b"><sync ref="c:d"/>...</before>: every c:d is at or before a:b (kAfter: at or
// after it).
struct Order {
  enum class Kind : std::uint8_t { kBefore, kAfter };
  Kind kind = Kind::kBefore;
  SyncRef ref;
  std::vector<SyncRef> refs;
  spec::SourceLocation where;
};

struct Block {
  std::string id;
  std::string character;  // characterId, may be empty
  Composition composition = Composition::kMerge;
  // BMLA (../shared/BML.md).
  std::string chunk_after;                // bmla:chunkAfter: the block this one follows as the next chunk
  std::vector<std::string> append_after;  // bmla:appendAfter: starts when all of these have ended
  std::vector<std::string> on_start;      // bmla:onStart: the preplanned blocks it starts as it begins
  std::vector<std::string> interrupt;     // bmla:interrupt: the blocks it stops as it begins
  bool preplan = false;                   // bmla:preplan="true": planned, started by an activate

  std::vector<Behavior> behaviors;
  std::vector<Synchronize> constraints;
  std::vector<Order> orders;  // <before> and <after> constraints
  std::string file;
  spec::SourceLocation where;

  const Behavior* behavior(std::string_view id) const;
};

// The warning types of BML feedback (<warningFeedback type="...">), as peers name them.
enum class WarningType : std::uint8_t {
  kParsingFailure,
  kCannotCreateBehavior,
  kNoSuchTarget,
  kImpossibleToSchedule,
  kBehaviorInterrupted,
};
std::string_view to_string(WarningType type);  // "PARSING_FAILURE", ...

// Ids (or names) separated by white space or commas, as id-list attributes write them.
std::vector<std::string> id_list(std::string_view s);

}  // namespace coverbal::bml
