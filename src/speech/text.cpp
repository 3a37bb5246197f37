#include "speech/text.h"

#include <cstdio>

#include "common/error.h"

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
  std::size_t i = 0;
  auto fail = [&](const char* why) {
    throw Error(std::string(what) + ": not valid UTF-8 (" + why + " at byte " + std::to_string(i) + ")");
  };
  while (i < s.size()) {
    const auto b = static_cast<unsigned char>(s[i]);
    int n = 0;
    char32_t c = 0;
    if (b < 0x80) {
      n = 1, c = b;
    } else if ((b & 0xE0) == 0xC0) {
      n = 2, c = b & 0x1F;
    } else if ((b & 0xF0) == 0xE0) {
      n = 3, c = b & 0x0F;
    } else if ((b & 0xF8) == 0xF0) {
      n = 4, c = b & 0x07;
    } else {
      fail("invalid lead byte");
    }
    if (i + n > s.size()) fail("truncated sequence");
    for (int k = 1; k < n; ++k) {
      const auto t = static_cast<unsigned char>(s[i + k]);
      if ((t & 0xC0) != 0x80) fail("invalid continuation byte");
      c = (c << 6) | (t & 0x3F);
    }
    static constexpr char32_t kMinForLength[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (c < kMinForLength[n]) fail("overlong form");
    if (c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) fail("not a Unicode scalar value");
    out.push_back(c);
    i += n;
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
