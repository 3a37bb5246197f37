// A BMLRealizerTester case file as the judge reads it: its <bml> block(s) and the expectations written in its
// leading comment.
//
// Timing sections. A comment line "Required timing:" or "Expected timing:" opens a section; it holds the
// lines that follow, up to a blank line, the next header (a line ending in ':') or a line of prose (a line
// with no relation sign '=', '<', '>' and no ':' — so a sentence after the last relation, as in
// core/testshortbeh.xml, ends the section, while any line that names a sync point or a relation must parse).
// "none" says the case has no timing. A line holds one chain or several separated by commas ("nod1:start = 0,
// nod1:end = 10"). A chain is terms joined by '=', '<', '>'; a term is a number (seconds in the file's block)
// or [block:]behaviour:sync with an optional +/- offset in seconds. A line that does not parse is a CaseError
// naming file:line; nothing is skipped silently. Other sections (Constraints:, "tested in" lines, prose)
// are not timing.
//
// Required vs Expected: BML.md judges both alike ("must hold within 0.1 s"), so both are failures when they
// do not hold; Chain::required only keeps the word for the verdict's messages.
//
// Warnings. A case expects a warning when one of its <bml> elements has no id attribute (BML.md: an error,
// warning feedback, block dropped), or when a sentence of its comment speaks of a warning or an exception
// ("should generate an exception", "Exception feedback") without negating it; when that sentence only allows
// it ("could", "may", "might": "Could send warning, but ..."), a warning is permitted but not required.
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace coverbal::bml_judge {

inline constexpr double kTolerance = 0.1;  // seconds: '=' holds within it (BML.md)

inline constexpr std::string_view kBmlNamespace = "http://www.bml-initiative.org/bml/bml-1.0";
inline constexpr std::string_view kBmlaNamespace = "http://www.asap-project.org/bmla";
inline constexpr std::string_view kMurmlNamespace = "http://www.techfak.uni-bielefeld.de/ags/soa/murml";

// A case file or a relation that cannot be read; what() starts with "file:line: ".
class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Behaviour {
  std::string ns;    // namespace URI of the element (prefixes resolved)
  std::string name;  // local name: speech, gesture, murmlgesture, activate, audiofile, ...
  std::string id;
  std::vector<std::string> speech_syncs;  // speech only: ids of the <sync> marks inside <text>, in order
  // BML sync attributes as written (start="g1:end+0.5"): attribute name, value.
  std::vector<std::pair<std::string, std::string>> sync_attributes;
  int line = 0;
};

struct Block {
  std::string id;  // empty when the <bml> element has no id attribute
  bool has_id = false;
  std::string composition;  // as written; empty means MERGE
  bool preplan = false;     // bmla:preplan="true"
  // Ids of other blocks this block names (bmla:chunkAfter/appendAfter/onStart/interrupt, APPEND-AFTER(...),
  // activate/interrupt/parametervaluechange targets, bmlX:beh:sync references), in order of appearance.
  std::vector<std::string> refers_to;
  std::vector<std::string> interrupts;  // bmla:interrupt attribute and <bmla:interrupt target="...">
  std::string chunk_after;              // bmla:chunkAfter
  std::vector<Behaviour> behaviours;    // in document order (children of <bml> and of <required>)
  int line = 0;
};

struct SyncRef {
  std::string block;  // the file's own block id when the reference is unqualified
  std::string behaviour;
  std::string sync;
  bool qualified = false;  // written as block:behaviour:sync
};

struct Term {
  bool is_number = false;
  double number = 0;  // is_number: seconds in the file's block
  SyncRef ref;        // otherwise
  double offset = 0;  // ref + offset
  std::string text;   // as written, trimmed
};

enum class Relation { kEqual, kLess, kGreater };

struct Chain {
  std::vector<Term> terms;
  std::vector<Relation> relations;  // relations[i] joins terms[i] and terms[i + 1]
  bool required = true;             // "Required timing:" (true) or "Expected timing:" (false)
  std::string source;               // "file:line" or where a derived chain comes from
  std::string text;                 // the chain as written
};

enum class WarningExpectation { kNone, kPermitted, kExpected };

struct Case {
  std::filesystem::path path;
  std::vector<Block> blocks;
  std::vector<Chain> comment_timing;  // the comment's timing lines as written
  std::vector<Chain> timing;          // what the judge checks: comment_timing, except for the named case
  std::string timing_correction;      // why timing differs from comment_timing; empty when it does not
  bool has_timing_section = false;
  bool timing_none = false;  // a timing section says "none"
  WarningExpectation warnings = WarningExpectation::kNone;
  std::string warning_reason;  // what in the case makes it expect or permit a warning

  // The id of the file's (first) block, which unqualified references and numbers refer to.
  const std::string& own_block() const;
};

// Reads a case file; throws CaseError (file:line) for bad XML, no <bml> block, or a timing line that does not
// parse.
Case read_case(const std::filesystem::path& path);

// One timing line (one or more comma-separated chains); unqualified references get own_block. Throws
// CaseError prefixed with source.
std::vector<Chain> parse_timing_line(std::string_view line, const std::string& own_block, bool required,
                                     const std::string& source);

std::string to_string(const Term& term);
std::string to_string(const Chain& chain);

// The chains a block's own sync attributes state (start="g1:end+0.5" gives "relaxleft:start = g1:end+0.5 =
// N"), each ending in the number the attributes imply for it once the block is shifted so that nothing
// starts before 0 (points tied to no number). Used for the one case whose comment contradicts its block.
std::vector<Chain> chains_from_block(const Block& block, const std::string& source);

// The times a block's own sync attributes give its sync points ("behaviour:sync", seconds in the block):
// those tied through references to a number of the block are `anchored`; the others are placed so that
// nothing starts before 0. `statements`: each attribute as written ("g1:start", "speech1:end+2").
struct BlockTimes {
  std::map<std::string, double> time;
  std::set<std::string> anchored;
  std::vector<std::pair<std::string, std::string>> statements;
};
BlockTimes block_times(const Block& block, const std::string& source);

}  // namespace coverbal::bml_judge
