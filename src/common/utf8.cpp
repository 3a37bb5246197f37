#include "common/utf8.h"

#include <cstdio>

namespace coverbal::utf8 {

std::string_view to_string(Problem problem) {
  switch (problem) {
    case Problem::kNone:
      return "valid";
    case Problem::kBadLead:
      return "invalid lead byte";
    case Problem::kTruncated:
      return "truncated sequence";
    case Problem::kBadContinuation:
      return "invalid continuation byte";
    case Problem::kOverlong:
      return "overlong form";
    case Problem::kSurrogate:
      return "surrogate, not a Unicode scalar value";
    case Problem::kTooLarge:
      return "beyond U+10FFFF, not a Unicode scalar value";
  }
  return "?";
}

Sequence decode_at(std::string_view s, std::size_t offset) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = byte(offset);
  if (lead < 0x80) return {lead, 1, Problem::kNone};
  const auto fail = [](Problem p) { return Sequence{0, 0, p}; };
  if (lead < 0xC0) return fail(Problem::kBadLead);
  if (lead < 0xC2) return fail(Problem::kOverlong);  // would hold at most 7 bits
  std::size_t n = 0;
  char32_t cp = 0;
  if (lead < 0xE0) {
    n = 2, cp = lead & 0x1F;
  } else if (lead < 0xF0) {
    n = 3, cp = lead & 0x0F;
  } else if (lead < 0xF5) {
    n = 4, cp = lead & 0x07;
  } else if (lead < 0xF8) {
    return fail(Problem::kTooLarge);  // 4-byte leads of U+140000 and beyond
  } else {
    return fail(Problem::kBadLead);
  }
  for (std::size_t k = 1; k < n; ++k) {
    if (offset + k >= s.size()) return fail(Problem::kTruncated);
    const unsigned char b = byte(offset + k);
    if ((b & 0xC0) != 0x80) return fail(Problem::kBadContinuation);
    cp = (cp << 6) | (b & 0x3F);
  }
  constexpr char32_t kShortest[5] = {0, 0, 0x80, 0x800, 0x10000};  // the least code point per length
  if (cp < kShortest[n]) return fail(Problem::kOverlong);
  if (cp >= 0xD800 && cp <= 0xDFFF) return fail(Problem::kSurrogate);
  if (cp > 0x10FFFF) return fail(Problem::kTooLarge);
  return {cp, n, Problem::kNone};
}

Invalid first_invalid(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    // ASCII runs need no decoding.
    if (static_cast<unsigned char>(s[i]) < 0x80) {
      ++i;
      continue;
    }
    const Sequence q = decode_at(s, i);
    if (q.problem != Problem::kNone) return {i, q.problem};
    i += q.length;
  }
  return {s.size(), Problem::kNone};
}

std::size_t count_characters(std::string_view s) {
  std::size_t n = 0;
  for (const char c : s) n += is_continuation(c) ? 0 : 1;
  return n;
}

void append(std::string& out, char32_t c) {
  const auto put = [&](char32_t bits) { out.push_back(static_cast<char>(bits)); };
  if (c < 0x80) {
    put(c);
  } else if (c < 0x800) {
    put(0xC0 | (c >> 6));
    put(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    put(0xE0 | (c >> 12));
    put(0x80 | ((c >> 6) & 0x3F));
    put(0x80 | (c & 0x3F));
  } else {
    put(0xF0 | (c >> 18));
    put(0x80 | ((c >> 12) & 0x3F));
    put(0x80 | ((c >> 6) & 0x3F));
    put(0x80 | (c & 0x3F));
  }
}

std::size_t encoded_length(char32_t c) { return c < 0x80 ? 1 : c < 0x800 ? 2 : c < 0x10000 ? 3 : 4; }

std::string byte_name(unsigned char byte) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", byte);
  return buf;
}

std::string escaped(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const Sequence q = decode_at(s, i);
    if (q.problem == Problem::kNone) {
      out.append(s.substr(i, q.length));
      i += q.length;
      continue;
    }
    // One byte at a time: what follows a bad lead may start a valid sequence of its own.
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned char>(s[i]));
    out += buf;
    ++i;
  }
  return out;
}

}  // namespace coverbal::utf8
