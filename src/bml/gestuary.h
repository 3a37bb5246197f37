// The BML gestuary: the lexemes of <gesture lexeme>, <head lexeme> and <faceLexeme lexeme> (BML 1.0) as
// MURML gesture templates, read from a gesture lexicon (data/bml/gestuary.xml). instantiate() turns one BML
// behaviour into the MURML gesture the existing pipeline (murml resolver -> production -> motor) plans and
// performs: the template with the behaviour's id, mirrored to the left arm or made symmetrical by `mode`,
// its head stroke repeated by `repetition` and its head or face amplitude scaled by `amount`. Timing is not
// the gestuary's: the instance has neither affiliate nor timing (the BML scheduler gives them).
#pragma once

#include <coverbal/spec.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bml/block.h"

namespace coverbal::murml {
class Vocabulary;
}

namespace coverbal::bml {

// The gestuary shipped in data/ (embedded in the library).
inline constexpr std::string_view kGestuaryPath = "bml/gestuary.xml";

// The BML behaviour a template serves, from its scope: hand, head or face.
enum class LexemeKind : std::uint8_t {
  kGesture,  // scope="hand": <gesture lexeme>
  kHead,     // scope="head": <head lexeme>
  kFace,     // scope="face": <faceLexeme lexeme>, <faceShift lexeme>
};
std::string_view to_string(LexemeKind kind);  // "gesture", "head", "faceLexeme"

// BML's hands of a gesture (mode="...").
enum class HandMode : std::uint8_t { kRightHand, kLeftHand, kBothHands };
std::string_view to_string(HandMode mode);  // "RIGHT_HAND", ...

struct Lexeme {
  std::string name;  // the lexeme as BML writes it: "BEAT"
  LexemeKind kind = LexemeKind::kGesture;
  spec::Gesture form;  // the template as read (form kLexicon), right-handed or symmetrical
  // kGesture: the mode used when the behaviour gives none (BOTH_HANDS for a symmetrical template).
  HandMode default_mode = HandMode::kRightHand;
};

// Nominal amplitudes and ranges of the parameters (docs/bml.md).
inline constexpr int kMaxRepetition = 10;  // head repetition: 1..10, default 1
inline constexpr double kDefaultAmount =
    1.0;  // head and face amount: 0..1, default 1 (the template as written)

struct Instance {
  std::optional<spec::Gesture> gesture;  // the instance; empty when the behaviour cannot be made
  std::vector<spec::Diagnostic> diagnostics;
  bool ok() const { return gesture.has_value(); }
};

class Gestuary {
 public:
  // Reads a gesture lexicon (MURML <gestures>): each <gesture> needs an id (the lexeme, unique) and a scope
  // of hand, head or face; a head template needs a dynamic Neck or GazeDirection of numeric directions.
  // Throws coverbal::Error "FILE:LINE:COLUMN: error: message" at the first problem.
  static Gestuary from_xml(std::string_view text, std::string_view file, const murml::Vocabulary& vocabulary);
  // The embedded data/bml/gestuary.xml.
  static Gestuary builtin(const murml::Vocabulary& vocabulary);

  std::span<const Lexeme> lexemes() const { return lexemes_; }
  // The lexeme of that kind and name (exactly as written), or nullptr.
  const Lexeme* find(LexemeKind kind, std::string_view name) const;
  // The names of one kind's lexemes, in file order.
  std::vector<std::string> names(LexemeKind kind) const;

  // The MURML gesture performing a <gesture>, <head>, <faceLexeme> or <faceShift> behaviour: id and
  // behavior_id the behaviour's id, form kBml, no affiliate or timing. An unknown lexeme (or a behaviour
  // kind without lexemes) is a warning at the lexeme attribute listing the known ones, and no gesture; a
  // mode, repetition or amount out of its range is a warning and the nearest value (an unknown mode the
  // template's default).
  Instance instantiate(const Behavior& behavior) const;

  // The lexemes as a Markdown table (docs/bml.md, between `<!-- lexemes:begin -->` and `<!-- lexemes:end
  // -->`).
  std::string markdown() const;

 private:
  std::vector<Lexeme> lexemes_;
};

// The mirror image of a right-arm form on the left arm (SymMS, as the resolver mirrors a symmetry): scopes
// and dominant arms swapped, lateral location symbols (LocCenterRight <-> LocCenterLeft), the letters L and
// R of Dir and Palm symbols, the x of numeric vectors, curve shapes (LeftC <-> RightC), keyframed r_/l_
// joints (angles a1, a3 negated) and left/right face controls. Hand shapes stay (the hand mirrors them).
spec::Constraint mirrored(const spec::Constraint& c);

}  // namespace coverbal::bml
