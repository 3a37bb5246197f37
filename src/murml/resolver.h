// The resolver: a spec::Utterance's gestures placed on a body (murml/resolved.h). Symbols are looked up in
// the BodyVocabulary; symmetrical constraints get the non-dominant arm's mirror image (SymMS mirrors x, SymMT
// y, SymMF z, locations always x too; about the shoulder midpoint or the center attribute; constraints given
// explicitly for the non-dominant arm inside the symmetry win over the mirrored ones). Unknown or malformed
// values become diagnostics at the value's line and column; nothing throws on bad input.
#pragma once

#include <coverbal/spec.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "murml/body_vocabulary.h"
#include "murml/resolved.h"

namespace coverbal::murml {

struct ResolveOptions {
  // The arm of arm constraints that name no arm (scope hand or none) outside a symmetry.
  spec::Arm default_arm = spec::Arm::kRight;
  // Pull wrist positions beyond the arm's reach onto its reach sphere (marking them reach_clamped).
  bool clamp_to_reach = true;
  // Values of gesture parameters such as $refloc (with or without the $): body-frame metres for locations and
  // points, any non-zero vector for directions. An unbound parameter resolves to a neutral placeholder (the
  // wrist half an arm ahead of the shoulders, direction forward, a point 2 m ahead) with parameter_bound
  // false.
  std::vector<std::pair<std::string, body::Vec3>> parameters;
};

struct ResolveResult {
  std::vector<ResolvedGesture> gestures;
  std::vector<spec::Diagnostic> diagnostics;
  bool ok() const { return !spec::has_errors(diagnostics); }
};

// Resolves every gesture of the utterance; gestures with errors are left out (their diagnostics say why).
ResolveResult resolve(const spec::Utterance& utterance, const BodyVocabulary& vocabulary,
                      const ResolveOptions& options = {});

// Resolves one gesture, appending its diagnostics; nullopt when it has errors.
std::optional<ResolvedGesture> resolve_gesture(const spec::Gesture& gesture, const BodyVocabulary& vocabulary,
                                               std::vector<spec::Diagnostic>& diagnostics,
                                               const ResolveOptions& options = {});

}  // namespace coverbal::murml
