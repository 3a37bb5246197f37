// UTF-8 as coverbal reads it (RFC 3629): the one definition of a valid sequence that the MURML reader and
// the speech module both decode by. Valid: U+0000..U+10FFFF in the shortest form, surrogates excluded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace coverbal::utf8 {

// Why the bytes at some offset are not UTF-8.
enum class Problem : std::uint8_t {
  kNone,
  kBadLead,          // a byte that starts no sequence: a lone continuation byte (0x80-0xBF) or 0xF8-0xFF
  kTruncated,        // the text ends inside a sequence
  kBadContinuation,  // a byte after the lead is not a continuation byte
  kOverlong,         // a code point in more bytes than it needs (0xC0 and 0xC1 lead nothing else)
  kSurrogate,        // U+D800..U+DFFF, UTF-16's halves of a pair
  kTooLarge,         // beyond U+10FFFF (0xF5-0xF7 lead nothing else)
};
// "invalid lead byte", "truncated sequence", ...: how messages name a problem.
std::string_view to_string(Problem problem);

// The sequence starting at `offset` (< s.size()): its code point and length in bytes, or its problem
// (length 0 then).
struct Sequence {
  char32_t code_point = 0;
  std::size_t length = 0;
  Problem problem = Problem::kNone;
};
Sequence decode_at(std::string_view s, std::size_t offset);

// The first sequence of `s` that is not valid: where it starts and why; problem kNone (offset s.size())
// when all of `s` is valid.
struct Invalid {
  std::size_t offset = 0;
  Problem problem = Problem::kNone;
};
Invalid first_invalid(std::string_view s);
inline bool valid(std::string_view s) { return first_invalid(s).problem == Problem::kNone; }

// A byte that continues a sequence (10xxxxxx). Every other byte starts a character: columns count those.
inline bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }
// The characters of `s` counted as columns are: every byte but continuation bytes.
std::size_t count_characters(std::string_view s);

// The UTF-8 form of a Unicode scalar value appended to `out`, and its length.
void append(std::string& out, char32_t code_point);
std::size_t encoded_length(char32_t code_point);

// "0xE4": how messages name a byte (never the byte itself, which may not be UTF-8).
std::string byte_name(unsigned char byte);
// `s` fit for a message: its valid sequences as they are, every byte of an invalid one as "\xE4".
std::string escaped(std::string_view s);

}  // namespace coverbal::utf8
