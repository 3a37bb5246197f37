// The BML 1.0 reader: a <bml> block (../shared/BML.md) as XML text to the plain Block of bml/block.h. It
// never throws on bad input: every problem is a diagnostic `FILE:LINE:COLUMN: error: message` (the column of
// an attribute's value where the value is wrong), and the block is usable only when there is no error. It
// reads with the MURML reader's machinery (decoding, limits, locations, the <murml-description> of a
// <murmlgesture>), so both readers say the same things the same way. No XML type leaves this module.
#pragma once

#include <coverbal/spec.h>

#include <filesystem>
#include <string_view>
#include <vector>

#include "bml/block.h"
#include "murml/reader.h"

namespace coverbal::bml {

// The MURML reader's limits: the input's size, the nesting of a <murml-description>, the wait on a pipe.
using ReadOptions = murml::ReadOptions;

struct ReadResult {
  Block block;
  std::vector<spec::Diagnostic> diagnostics;
  bool ok() const { return !spec::has_errors(diagnostics); }
};

// Whether `text` is a BML document: its root element is <bml> (in any namespace, with any prefix). Cheap
// enough to decide between the BML and the MURML reader; says nothing of the block's validity.
bool is_bml(std::string_view text);
// The root element of `text`: its name without a prefix ("bml", "definition") and its id attribute; both
// empty for what does not parse. As cheap as is_bml.
struct Root {
  std::string name;
  std::string id;
};
Root root_of(std::string_view text);

// Reads one block from memory; `file_name` names the input in diagnostics. The vocabulary is the MURML
// reader's (for the MURML inside <murmlgesture> and <murmlface>).
ReadResult read(std::string_view text, std::string_view file_name, const murml::Vocabulary& vocabulary,
                const ReadOptions& options = {});

// Reads a file, pipe, FIFO or device ("-": standard input) as murml::parse_file does, with its size limit and
// its wait on a silent pipe; an input that cannot be read is a diagnostic too.
ReadResult read_file(const std::filesystem::path& path, const murml::Vocabulary& vocabulary,
                     const ReadOptions& options = {});

}  // namespace coverbal::bml
