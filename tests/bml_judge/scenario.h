// Scenarios: what the judge runs as one case. BML.md runs the multi-block cases "in the order their names
// imply"; these are the rules that give that order.
//
// Which files form a scenario: below the corpus root (testcases/bml-1/) the top-level folders are kinds
// (core/, asap/, bmlis/, bmlt/, murml/). A file directly in a kind folder is a scenario of its own; every
// folder below a kind folder is one multi-block scenario holding all the .xml files in it (and below it).
//
// Order of a scenario's files: a file whose block refers to another file's block (bmla:chunkAfter,
// appendAfter, onStart, interrupt; composition="APPEND-AFTER(a,b)"; activate/interrupt/parametervaluechange
// targets; a bmlX:behaviour:sync reference in any attribute) comes after that file. Among the files free to
// go next, the one whose block id comes first in natural order goes first (bml1 < bml2 < bml3 < bml10), then
// by natural order of the file names (firstchunk < secondchunk, testspeech1 < testspeech2). Block ids decide
// before file names because the ids are what the blocks call each other and number them in the order they
// are meant to be sent: core/replace's replace.xml is bml3 and must follow bml1, whatever its name. A cycle
// of references is an error.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "bml_judge/case.h"

namespace coverbal::bml_judge {

struct Scenario {
  std::string name;                          // path relative to the corpus root, e.g. "asap/chunking"
  std::vector<std::filesystem::path> files;  // in submission order
  std::vector<Case> cases;                   // read from files, same order
};

// Natural order: digit runs compare as numbers ("bml2" < "bml10").
bool natural_less(std::string_view a, std::string_view b);

// Puts cases in submission order (the rule above). Throws CaseError on a cycle of references.
std::vector<Case> submission_order(std::vector<Case> cases);

// Every scenario below the corpus root (testcases/bml-1), sorted by name; each file in exactly one.
std::vector<Scenario> scenarios(const std::filesystem::path& root);

// One scenario from a case file (single) or a folder (multi-block); name is the path as given.
Scenario scenario_of(const std::filesystem::path& file_or_folder);

}  // namespace coverbal::bml_judge
