#include "murml/text.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "common/utf8.h"

namespace coverbal::murml {
namespace {

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = lower(c);
  return out;
}

std::string latin1_to_utf8(std::string_view s) {
  std::string out;
  out.reserve(s.size() + s.size() / 8);
  for (const char ch : s) utf8::append(out, static_cast<unsigned char>(ch));  // ISO-8859-1 is U+0000..U+00FF
  return out;
}

// Line and column of a byte offset in undecoded input, as the decoded text's LineIndex would count them.
spec::SourceLocation raw_location(std::string_view bytes, std::size_t offset, const std::string& file) {
  return advance({file, 1, 1}, bytes, offset);
}

// The encoding named by an XML declaration at the start of the input, lowercased; "" when none.
std::string declared_encoding(std::string_view s) {
  if (s.substr(0, 5) != "<?xml") return "";
  const std::size_t close = s.find("?>");
  if (close == std::string_view::npos) return "";
  const std::string_view decl = s.substr(0, close);
  const std::size_t at = decl.find("encoding");
  if (at == std::string_view::npos) return "";
  std::size_t i = at + 8;
  while (i < decl.size() && (decl[i] == ' ' || decl[i] == '\t' || decl[i] == '=')) ++i;
  if (i >= decl.size() || (decl[i] != '"' && decl[i] != '\'')) return "";
  const char quote = decl[i];
  const std::size_t end = decl.find(quote, i + 1);
  if (end == std::string_view::npos) return "";
  return lowercase(decl.substr(i + 1, end - i - 1));
}

}  // namespace

void Diagnostics::add(spec::Severity severity, const spec::SourceLocation& where, std::string message) {
  if (stopped_) return;
  if (severity == spec::Severity::kError) {
    // Past the cap one last error marks that reading stopped.
    if (++errors_ > kMaxErrors) {
      out_.push_back({spec::Severity::kError, where, "too many errors; stopping here"});
      stopped_ = true;
      return;
    }
  } else if (++remarks_ > kMaxRemarks) {
    // Warnings and notes past their cap are dropped (reading goes on); one note says so.
    if (remarks_ == kMaxRemarks + 1) {
      out_.push_back({spec::Severity::kNote, where, "more warnings follow; they are not shown"});
    }
    return;
  }
  // Messages quote the input; a megabyte-long name must not make a megabyte-long message.
  constexpr std::size_t kMaxMessage = 1000;
  if (message.size() > kMaxMessage) {
    std::size_t cut = kMaxMessage;
    while (cut > 0 && utf8::is_continuation(message[cut])) --cut;  // not inside a character
    message.resize(cut);
    message += "...";
  }
  out_.push_back({severity, where, std::move(message)});
}

Decoded decode(std::string_view bytes, const std::string& file, Diagnostics& diagnostics) {
  Decoded d;
  if (trim(bytes).empty()) {
    diagnostics.error({file, 1, 1}, bytes.empty() ? "empty file: expected a MURML document"
                                                  : "file holds only white space: expected a MURML document");
    return d;
  }
  const auto u = [&](std::size_t i) { return i < bytes.size() ? static_cast<unsigned char>(bytes[i]) : 0u; };
  if ((u(0) == 0xFE && u(1) == 0xFF) || (u(0) == 0xFF && u(1) == 0xFE)) {
    diagnostics.error({file, 1, 1}, "the file is UTF-16 (byte order mark): save it as UTF-8 or ISO-8859-1");
    return d;
  }
  if (u(0) == 0xEF && u(1) == 0xBB && u(2) == 0xBF) bytes.remove_prefix(3);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
      diagnostics.error(raw_location(bytes, i, file),
                        "binary data (byte " + utf8::byte_name(c) + "): expected a MURML text document");
      return d;
    }
  }
  const std::string encoding = declared_encoding(bytes);
  const bool latin1 = encoding == "iso-8859-1" || encoding == "iso8859-1" || encoding == "iso_8859-1" ||
                      encoding == "latin1" || encoding == "latin-1" || encoding == "l1";
  const bool utf8 = encoding.empty() || encoding == "utf-8" || encoding == "utf8" || encoding == "us-ascii" ||
                    encoding == "ascii";
  if (!latin1 && !utf8) {
    // The name is read before the bytes are known to be text: quoted with any non-UTF-8 byte in hex.
    diagnostics.error({file, 1, 1}, "unsupported encoding '" + utf8::escaped(encoding) +
                                        "': coverbal reads UTF-8 and ISO-8859-1");
    return d;
  }
  if (latin1) {
    d.utf8 = latin1_to_utf8(bytes);
    d.converted = true;
    d.ok = true;
    return d;
  }
  const std::size_t bad = utf8::first_invalid(bytes).offset;
  if (bad == bytes.size()) {
    d.utf8 = std::string(bytes);
  } else if (encoding.empty()) {
    diagnostics.warning(raw_location(bytes, bad, file),
                        "byte " + utf8::byte_name(static_cast<unsigned char>(bytes[bad])) +
                            " is not UTF-8 and no encoding is declared: the file "
                            "is read as ISO-8859-1");
    d.utf8 = latin1_to_utf8(bytes);
    d.converted = true;
  } else {
    diagnostics.error(raw_location(bytes, bad, file),
                      "byte " + utf8::byte_name(static_cast<unsigned char>(bytes[bad])) +
                          " is not valid UTF-8, but the file declares encoding '" + encoding +
                          "' (declare encoding=\"ISO-8859-1\" if that is what it is)");
    return d;
  }
  d.ok = true;
  return d;
}

LineIndex::LineIndex(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') line_starts_.push_back(i + 1);
  }
}

spec::SourceLocation LineIndex::at(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const std::size_t line = static_cast<std::size_t>(it - line_starts_.begin());
  const std::size_t start = line_starts_[line - 1];
  // Columns count characters from the line's start; the reader asks in document order, so counting resumes
  // from the previous answer on the same line (linear time even for a file on one long line).
  const auto characters = [&](std::size_t from, std::size_t to) {
    return static_cast<int>(utf8::count_characters(text_.substr(from, to - from)));
  };
  int column = 0;
  if (cached_line_ == line && cached_offset_ <= offset) {
    column = cached_column_ + characters(cached_offset_, offset);
  } else if (cached_line_ == line && cached_offset_ - offset < offset - start) {
    column = cached_column_ - characters(offset, cached_offset_);  // a little way back on the same line
  } else {
    column = 1 + characters(start, offset);
  }
  cached_line_ = line;
  cached_offset_ = offset;
  cached_column_ = column;
  return {file_, static_cast<int>(line), column};
}

spec::SourceLocation advance(spec::SourceLocation from, std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++from.line;
      from.column = 1;
    } else if (!utf8::is_continuation(text[i])) {
      ++from.column;
    }
  }
  return from;
}

bool parse_number(std::string_view token, double& out) {
  token = trim(token);
  if (token.empty()) return false;
  if (token.front() == '+') {
    token.remove_prefix(1);
    // One sign only: "+-1" and "++1" are not numbers.
    if (token.empty() || token.front() == '+' || token.front() == '-') return false;
  }
  // Only decimal notation: digits, one point, an exponent (no hex, inf or nan).
  for (char c : token) {
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == 'e' || c == 'E')) {
      return false;
    }
  }
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

std::vector<Word> split_words(std::string_view s) {
  std::vector<Word> words;
  std::size_t i = 0;
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (i < s.size()) {
    while (i < s.size() && space(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !space(s[i])) ++i;
    if (i > start) words.push_back({s.substr(start, i - start), start});
  }
  return words;
}

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

int edit_distance(std::string_view a, std::string_view b) {
  // Names longer than this are not worth comparing (and would cost quadratic time on hostile input).
  constexpr std::size_t kMax = 64;
  if (a.size() > kMax || b.size() > kMax) return 1000;
  // Optimal string alignment: insertions, deletions, substitutions and swaps of neighbours cost 1.
  const std::size_t n = a.size(), m = b.size();
  std::vector<int> d((n + 1) * (m + 1));
  const auto at = [&](std::size_t i, std::size_t j) -> int& { return d[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) at(0, j) = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1])) {
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
      }
    }
  }
  return at(n, m);
}

std::string suggest(std::string_view name, std::span<const std::string_view> candidates, int count) {
  if (name.size() > 64) return "";  // no symbol is that long
  std::vector<std::pair<int, std::string_view>> scored;
  const int limit = std::max(1, static_cast<int>(name.size()) / 3);
  for (std::string_view c : candidates) {
    const int d = edit_distance(name, c);
    // A candidate containing the name (or contained in it) is a likely intent too.
    const bool contains = name.size() >= 3 && (lowercase(c).find(lowercase(name)) != std::string::npos ||
                                               lowercase(name).find(lowercase(c)) != std::string::npos);
    if (d <= limit || contains) scored.emplace_back(contains ? std::min(d, limit) : d, c);
  }
  std::sort(scored.begin(), scored.end());
  scored.erase(std::unique(scored.begin(), scored.end()), scored.end());
  if (scored.empty()) return "";
  std::string out = "; did you mean ";
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(count), scored.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) out += (i + 1 == n) ? " or " : ", ";
    out += scored[i].second;
  }
  return out + "?";
}

std::string suggest(std::string_view name, const std::vector<std::string>& candidates, int count) {
  std::vector<std::string_view> views(candidates.begin(), candidates.end());
  return suggest(name, views, count);
}

std::string join(std::span<const std::string_view> items, std::size_t max) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < max; ++i) {
    if (i > 0) out += ", ";
    out += items[i];
  }
  if (items.size() > max) out += ", ... (" + std::to_string(items.size() - max) + " more)";
  return out;
}

std::string alternatives(std::span<const std::string_view> items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += i + 1 == items.size() ? " or " : ", ";
    out += items[i];
  }
  return out;
}

}  // namespace coverbal::murml
