// Text handling shared by the MURML reader and resolver: decoding the input to UTF-8, mapping byte offsets
// to line:column, strict number parsing, whitespace tokens, and "did you mean" suggestions.
#pragma once

#include <coverbal/spec.h>

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace coverbal::murml {

// Collects diagnostics with a cap, so that hostile input cannot grow the list without bound.
class Diagnostics {
 public:
  static constexpr std::size_t kMaxErrors = 100;
  static constexpr std::size_t kMaxRemarks = 300;  // warnings and notes

  explicit Diagnostics(std::vector<spec::Diagnostic>& out) : out_(out) {}

  void error(const spec::SourceLocation& where, std::string message) {
    add(spec::Severity::kError, where, std::move(message));
  }
  void warning(const spec::SourceLocation& where, std::string message) {
    add(spec::Severity::kWarning, where, std::move(message));
  }
  void note(const spec::SourceLocation& where, std::string message) {
    add(spec::Severity::kNote, where, std::move(message));
  }
  void add(spec::Severity severity, const spec::SourceLocation& where, std::string message);

  std::size_t error_count() const { return errors_; }
  // True once kMaxErrors errors were reported: callers stop reading.
  bool saturated() const { return stopped_; }
  // True once warnings are no longer kept: callers may skip composing them.
  bool remarks_full() const { return remarks_ >= kMaxRemarks; }

 private:
  std::vector<spec::Diagnostic>& out_;
  std::size_t errors_ = 0;
  std::size_t remarks_ = 0;
  bool stopped_ = false;
};

// The input as UTF-8. ISO-8859-1 input (declared, or not valid UTF-8 and undeclared) is converted; UTF-16/32,
// other encodings, NUL and control bytes (a binary file) and empty input are errors.
struct Decoded {
  std::string utf8;
  bool ok = false;
  bool converted = false;  // converted from ISO-8859-1
};
Decoded decode(std::string_view bytes, const std::string& file, Diagnostics& diagnostics);

// Maps byte offsets of a UTF-8 text to 1-based line and column (columns count characters). Not thread-safe
// (it remembers its last answer to count on from there).
class LineIndex {
 public:
  LineIndex(std::string_view text, std::string file);
  spec::SourceLocation at(std::size_t offset) const;
  const std::string& file() const { return file_; }

 private:
  std::string_view text_;
  std::string file_;
  std::vector<std::size_t> line_starts_;
  mutable std::size_t cached_line_ = 0;
  mutable std::size_t cached_offset_ = 0;
  mutable int cached_column_ = 1;
};

// `from` moved over the first `offset` bytes of `text`: the location of text[offset] when text starts at
// `from` (a line feed starts a line; columns count characters, every byte but UTF-8 continuation bytes).
spec::SourceLocation advance(spec::SourceLocation from, std::string_view text, std::size_t offset);

// A whole token as a finite number (no trailing characters, no hex, no inf/nan); false otherwise.
bool parse_number(std::string_view token, double& out);

struct Word {
  std::string_view text;
  std::size_t offset = 0;  // from the start of the split string
};
// The whitespace-separated words of s.
std::vector<Word> split_words(std::string_view s);

std::string_view trim(std::string_view s);

// Levenshtein distance, case-insensitive.
int edit_distance(std::string_view a, std::string_view b);

// Up to `count` candidates closest to `name` (only plausible ones: few edits relative to the length),
// formatted "; did you mean A, B or C?" or "" when none is close.
std::string suggest(std::string_view name, std::span<const std::string_view> candidates, int count = 3);
std::string suggest(std::string_view name, const std::vector<std::string>& candidates, int count = 3);

// "a, b, c" (or "a, b, ... (N more)" past `max`).
std::string join(std::span<const std::string_view> items, std::size_t max = 12);
// "a, b or c": the choices an error message expects.
std::string alternatives(std::span<const std::string_view> items);

}  // namespace coverbal::murml
