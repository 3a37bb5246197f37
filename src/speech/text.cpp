#include "speech/text.h"

#include <cstdio>

#include "common/error.h"
#include "common/utf8.h"

namespace coverbal::speech {
namespace {

bool latin_letter(char32_t c) {
  // Latin-1 letters (without the signs x and / at U+00D7, U+00F7) and Latin Extended-A and -B.
  return (c >= 0xC0 && c <= 0x24F && c != 0xD7 && c != 0xF7);
}

}  // namespace

std::vector<char32_t> decode_utf8(std::string_view s, std::string_view what) {
  std::vector<char32_t> out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const utf8::Sequence q = utf8::decode_at(s, i);
    if (q.problem != utf8::Problem::kNone) {
      // `what` may quote `s`: its bad bytes are named in hex, never echoed.
      throw Error(utf8::escaped(what) + ": not valid UTF-8 (" + std::string(utf8::to_string(q.problem)) +
                  ": byte " + utf8::byte_name(static_cast<unsigned char>(s[i])) + " at column " +
                  std::to_string(out.size() + 1) + ")");
    }
    out.push_back(q.code_point);
    i += q.length;
  }
  return out;
}

bool speakable(char32_t c) {
  if (c >= 0x20 && c < 0x7F) return true;
  if (c >= 0xA0 && c <= 0x24F) return true;  // Latin-1 signs and letters, Latin Extended-A, -B
  // General punctuation: dashes, quotes, ellipsis (not the invisible formatting characters).
  if (c >= 0x2010 && c <= 0x2027) return true;
  if (c >= 0x2030 && c <= 0x205E) return true;
  return c == 0x20AC;  // the euro sign
}

bool trailing_punctuation(char32_t c) {
  switch (c) {
    case '.':
    case ',':
    case ';':
    case ':':
    case '!':
    case '?':
    case ')':
    case ']':
    case '"':
    case '\'':
    case 0xBB:
    case 0xAB:
    case 0x2019:
    case 0x201D:
    case 0x201C:
    case 0x2026:
      return true;
    default:
      return false;
  }
}

bool has_letters(std::string_view word) {
  for (char32_t c : decode_utf8(word, "word")) {
    if ((c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || latin_letter(c))
      return true;
  }
  return false;
}

std::string code_point_name(char32_t c) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "U+%04X", static_cast<unsigned>(c));
  return buf;
}

std::optional<Unspeakable> unspeakable_word(std::string_view word) {
  if (word.empty()) return Unspeakable{0, "is empty", true};
  std::vector<char32_t> text;
  try {
    text = decode_utf8(word, "the word");
  } catch (const Error&) {
    return Unspeakable{0, "is not valid UTF-8", false};
  }
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char32_t c = text[k];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') return Unspeakable{k, "contains whitespace", true};
    if (!speakable(c)) {
      return Unspeakable{k, "holds " + code_point_name(c) + ", a character the en and de voices cannot speak",
                         true};
    }
  }
  return std::nullopt;
}

}  // namespace coverbal::speech
