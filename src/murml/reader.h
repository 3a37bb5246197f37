// The MURML reader: XML text (an utterance definition, a murml-description, BML holding MURML, or a gesture
// lexicon) to the plain spec types of <coverbal/spec.h>. It never throws on bad input: every problem becomes
// a diagnostic `FILE:LINE:COLUMN: error: message`, and the result is usable only when there is no error.
// No XML type leaves this module.
#pragma once

#include <coverbal/spec.h>

#include <cstddef>
#include <filesystem>
#include <string_view>
#include <vector>

namespace coverbal::murml {

struct ReadOptions {
  std::size_t max_bytes = std::size_t{4} << 20;  // larger inputs are rejected (memory stays bounded)
  int max_depth = 64;                            // constraint nesting deeper than this is rejected
};

struct ReadResult {
  spec::Utterance utterance;
  std::vector<spec::Diagnostic> diagnostics;
  bool ok() const { return !spec::has_errors(diagnostics); }
};

class Vocabulary;

// Reads MURML from memory; `file_name` names the input in diagnostics. The vocabulary gives the accepted
// alternative spellings and the numeric limits.
ReadResult parse(std::string_view text, std::string_view file_name, const Vocabulary& vocabulary,
                 const ReadOptions& options = {});

// Reads a file; a file that cannot be read is reported as a diagnostic too.
ReadResult parse_file(const std::filesystem::path& path, const Vocabulary& vocabulary,
                      const ReadOptions& options = {});

}  // namespace coverbal::murml
