// The judge of BMLRealizerTester scenarios (BML.md "How the test cases are judged"): given a scenario and the
// feedback a realizer sent for it, every rule that does not hold, in words a developer can act on.
//
// Rules (README.md says the same):
//  1. Blocks: exactly one blockProgress start and one end for every block that has an id (a dropped, replaced
//     or interrupted block still ends), start before end in the stream; no blockProgress or syncPointProgress
//     for a block the scenario does not have. A block without id cannot be named, so none is required for it.
//  2. Stream: elements carrying a globalTime come in globalTime order.
//  3. Sync points: for every behaviour, a syncPointProgress for each of its default sync points
//     (default_sync_points), each exactly once, in that order in the stream, their `time`s non-decreasing in
//     that order; every one after its block's start and before its end in the stream, with globalTime inside
//     the block's start..end, time >= 0, and time = globalTime - the block's start globalTime within 0.1 s.
//     Exceptions: a behaviour named by a permitted warning (block:behaviour, or the whole block by id) may be
//     missing entirely (dropped), but not in part; a behaviour of a block that another block of the scenario
//     interrupts (bmla:interrupt) or replaces (a later REPLACE block) may stop early: what arrives must be a
//     prefix of its sync points. What these exceptions excuse is listed in Verdict::notes.
//  4. Timing: every chain of Case::timing holds within 0.1 s: '=' between every pair of a run of '=' terms,
//     '<' and '>' strictly (no tolerance: the cases' orders are far apart, and a tolerance there would pass
//     "speech1:start < 10" at 10.05). Terms are compared as `time` when all references are in the file's own
//     block (numbers are seconds in that block); when a chain names another block, references compare as
//     globalTime and numbers as the own block's start globalTime plus the number. A chain referring to a
//     behaviour its block does not have, or to a sync point that behaviour has not, is a defect of the case
//     that no realizer can satisfy: it is listed in notes, not judged. A chain whose sync point was excused
//     by rule 3 is not judged either (notes); one whose sync point is simply missing fails. For a block with
//     bmla:chunkAfter="A" (the paper's next chunk, co-articulated), the judge adds A:g:relax = B:h:start for
//     A's last and B's first gesture-like behaviour (gesture, pointing, murmlgesture): BML.md's "the second
//     chunk's gesture begins as the first one relaxes".
//  5. Warnings: a warningFeedback is a failure unless the case of its block expects or permits one (see
//     case.h; a warning for a block the scenario has no id for is attributed to a case with an id-less
//     block), or it is BEHAVIOR_INTERRUPTED for a block rule 3 lets stop early. A case that expects a warning
//     must get at least one for its block.
#pragma once

#include <string>
#include <vector>

#include "bml_judge/case.h"
#include "bml_judge/feedback.h"
#include "bml_judge/scenario.h"

namespace coverbal::bml_judge {

// The sync points a behaviour must report, in the order they occur (BML.md; BML 1.0 core):
//   gesture, pointing, head, murmlgesture: start ready strokeStart stroke strokeEnd relax end
//   gaze, posture: start ready relax end
//   faceLexeme, faceFacs, murmlface (a face behaviour, as faceLexeme): start attackPeak relax end
//   speech: start, its <sync> marks in text order, end
//   gazeShift, postureShift, faceShift, headDirectionShift, locomotion, and every other behaviour (BMLA
//   activate/interrupt/parametervaluechange, BMLT, unknown namespaces): start end — every behaviour has a
//   start and an end in BML, and only these two can be asked of a behaviour the standard does not define.
std::vector<std::string> default_sync_points(const Behaviour& behaviour);

struct Verdict {
  std::string scenario;
  std::vector<std::string> failures;  // empty: passed
  std::vector<std::string> notes;     // what was excused or not judged, and why
  bool passed() const { return failures.empty(); }
  std::string to_string() const;  // "PASS name" / "FAIL name" then one line per failure and note
};

Verdict judge(const Scenario& scenario, const Feedback& feedback);

}  // namespace coverbal::bml_judge
