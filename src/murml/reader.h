// The MURML reader: XML text (an utterance definition, a murml-description, BML holding MURML, or a gesture
// lexicon) to the plain spec types of <coverbal/spec.h>. It never throws on bad input: every problem becomes
// a diagnostic `FILE:LINE:COLUMN: error: message`, and the result is usable only when there is no error.
// No XML type leaves this module.
#pragma once

#include <coverbal/spec.h>

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string_view>
#include <vector>

#include "common/read_input.h"

namespace coverbal::murml {

struct ReadOptions {
  std::size_t max_bytes = kMaxInputBytes;  // larger inputs are rejected (memory stays bounded)
  int max_depth = 64;                      // constraint nesting deeper than this is rejected
  // parse_file: how long a pipe, FIFO or device may stay silent, and what cancels the wait
  // (common/read_input.h).
  std::chrono::milliseconds input_wait = kInputWait;
  std::function<bool()> cancelled;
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

// Reads a file, pipe, FIFO or device ("-": standard input, named <stdin>) with read_input; an input that
// cannot be read is reported as a diagnostic too (`FILE: error: ...`, the size limit at line 1 column 1).
ReadResult parse_file(const std::filesystem::path& path, const Vocabulary& vocabulary,
                      const ReadOptions& options = {});

}  // namespace coverbal::murml
