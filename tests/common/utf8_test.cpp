#include "common/utf8.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/error.h"
#include "murml/text.h"
#include "speech/text.h"

namespace coverbal {
namespace {

using utf8::Problem;

struct Case {
  std::string bytes;
  Problem problem;  // of the first bad sequence; kNone for valid text
  std::size_t offset = 0;
};

// Every class of valid and invalid sequence, at the edges of each class.
std::vector<Case> cases() {
  return {
      {"plain ASCII", Problem::kNone},
      {std::string("\x00\x7F", 2), Problem::kNone},
      {"\xC2\x80 \xDF\xBF", Problem::kNone},                       // U+0080, U+07FF
      {"\xE0\xA0\x80 \xED\x9F\xBF \xEE\x80\x80", Problem::kNone},  // U+0800, U+D7FF, U+E000
      {"\xEF\xBF\xBE \xEF\xBF\xBF", Problem::kNone},               // U+FFFE, U+FFFF: scalar values
      {"\xF0\x90\x80\x80 \xF4\x8F\xBF\xBF", Problem::kNone},       // U+10000, U+10FFFF
      {"Gr\xC3\xBC\xC3\x9F"
       "e \xE2\x82\xAC \xF0\x9F\x98\x80",
       Problem::kNone},
      {"a\x80", Problem::kBadLead, 1},  // a lone continuation byte
      {"\xBF", Problem::kBadLead, 0},
      {"\xF8\x88\x80\x80\x80", Problem::kBadLead, 0},  // 5-byte forms are not UTF-8
      {"\xFE", Problem::kBadLead, 0},
      {"\xFF", Problem::kBadLead, 0},
      {"bad\xC3", Problem::kTruncated, 3},
      {"\xE2\x82", Problem::kTruncated, 0},
      {"\xF0\x9F\x98", Problem::kTruncated, 0},
      {"\xC3\x41", Problem::kBadContinuation, 0},
      {"x\xE2\x28\xA1", Problem::kBadContinuation, 1},
      {"\xF0\x9F\x41\x80", Problem::kBadContinuation, 0},
      {"over\xC0\xAFlong", Problem::kOverlong, 4},  // '/' in two bytes
      {"\xC1\xBF", Problem::kOverlong, 0},
      {"\xE0\x80\xAF", Problem::kOverlong, 0},
      {"\xE0\x9F\xBF", Problem::kOverlong, 0},  // U+07FF in three bytes
      {"\xF0\x80\x80\xAF", Problem::kOverlong, 0},
      {"\xF0\x8F\xBF\xBF", Problem::kOverlong, 0},           // U+FFFF in four bytes
      {"\xED\xA0\x80", Problem::kSurrogate, 0},              // U+D800
      {"ok \xED\xBF\xBF", Problem::kSurrogate, 3},           // U+DFFF
      {"\xED\xA0\xBD\xED\xB8\x80", Problem::kSurrogate, 0},  // a UTF-16 pair written as two
      {"\xF4\x90\x80\x80", Problem::kTooLarge, 0},           // U+110000
      {"\xF5\x80\x80\x80", Problem::kTooLarge, 0},
      {"\xF7\xBF\xBF\xBF", Problem::kTooLarge, 0},
  };
}

std::string hex(const std::string& s) {
  std::string out;
  for (const unsigned char c : s) out += utf8::byte_name(c) + " ";
  return out;
}

TEST(Utf8, EveryClassOfSequence) {
  for (const Case& c : cases()) {
    const utf8::Invalid bad = utf8::first_invalid(c.bytes);
    EXPECT_EQ(bad.problem, c.problem) << hex(c.bytes);
    EXPECT_EQ(bad.offset, c.problem == Problem::kNone ? c.bytes.size() : c.offset) << hex(c.bytes);
    EXPECT_EQ(utf8::valid(c.bytes), c.problem == Problem::kNone) << hex(c.bytes);
  }
}

TEST(Utf8, DecodesCodePointsAndEncodesThemBack) {
  for (const char32_t cp : {0x0u, 0x41u, 0x7Fu, 0x80u, 0xE4u, 0x7FFu, 0x800u, 0x20ACu, 0xD7FFu, 0xE000u,
                            0xFFFFu, 0x10000u, 0x1F600u, 0x10FFFFu}) {
    std::string s;
    utf8::append(s, cp);
    EXPECT_EQ(s.size(), utf8::encoded_length(cp));
    const utf8::Sequence q = utf8::decode_at(s, 0);
    EXPECT_EQ(q.problem, Problem::kNone) << hex(s);
    EXPECT_EQ(q.code_point, cp);
    EXPECT_EQ(q.length, s.size());
    EXPECT_EQ(utf8::count_characters(s), 1u);
  }
}

TEST(Utf8, MessagesNameBadBytesInHex) {
  EXPECT_EQ(utf8::byte_name(0xE4), "0xE4");
  EXPECT_EQ(utf8::byte_name(0x07), "0x07");
  EXPECT_EQ(utf8::escaped("Gr\xC3\xBC\xC3\x9F"
                          "e"),
            "Gr\xC3\xBC\xC3\x9F"
            "e");  // valid text as it is
  EXPECT_EQ(utf8::escaped("K\xF6ln"), "K\\xF6ln");
  // Each byte of a bad sequence on its own: a valid sequence after a bad lead is kept.
  EXPECT_EQ(utf8::escaped("\xE2\x28\xA1"), "\\xE2(\\xA1");
  EXPECT_EQ(utf8::escaped("\xC3"), "\\xC3");
  for (const Case& c : cases()) EXPECT_TRUE(utf8::valid(utf8::escaped(c.bytes))) << hex(c.bytes);
  for (const Problem p : {Problem::kBadLead, Problem::kTruncated, Problem::kBadContinuation,
                          Problem::kOverlong, Problem::kSurrogate, Problem::kTooLarge}) {
    EXPECT_FALSE(utf8::to_string(p).empty());
  }
}

// The MURML reader's verdict on a file declared UTF-8, and its one error when it refuses it.
std::optional<spec::Diagnostic> murml_verdict(const std::string& bytes) {
  std::vector<spec::Diagnostic> out;
  murml::Diagnostics diagnostics(out);
  const murml::Decoded d =
      murml::decode("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<a>" + bytes + "</a>", "u.xml", diagnostics);
  if (d.ok) {
    EXPECT_TRUE(out.empty());
    return std::nullopt;
  }
  EXPECT_EQ(out.size(), 1u);
  return out.empty() ? spec::Diagnostic{} : out.front();
}

// The speech module's verdict on a word, and its message when it refuses it.
std::optional<std::string> speech_verdict(const std::string& bytes) {
  try {
    speech::decode_utf8(bytes, "word '" + bytes + "'");
  } catch (const Error& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

TEST(Utf8, TheMurmlReaderAndTheSpeechModuleGiveTheSameVerdict) {
  for (const Case& c : cases()) {
    // NUL and DEL are control bytes to the reader (a binary file), whatever their encoding.
    if (c.bytes.find('\0') != std::string::npos) continue;
    const bool valid = c.problem == Problem::kNone;
    const auto m = murml_verdict(c.bytes);
    const auto s = speech_verdict(c.bytes);
    EXPECT_EQ(!m, valid) << hex(c.bytes);
    EXPECT_EQ(!s, valid) << hex(c.bytes);
    if (valid) continue;
    // Both name the first bad byte in hex, at the same place, and echo no invalid byte.
    const std::string byte = utf8::byte_name(static_cast<unsigned char>(c.bytes[c.offset]));
    const int column = static_cast<int>(utf8::count_characters(c.bytes.substr(0, c.offset))) + 1;
    EXPECT_THAT(m->message, ::testing::HasSubstr("byte " + byte + " is not valid UTF-8"));
    EXPECT_EQ(m->where.line, 2);
    EXPECT_EQ(m->where.column, 3 + column);  // after "<a>"
    EXPECT_THAT(*s, ::testing::HasSubstr("not valid UTF-8 (" + std::string(utf8::to_string(c.problem)) +
                                         ": byte " + byte + " at column " + std::to_string(column) + ")"));
    EXPECT_TRUE(utf8::valid(m->message)) << m->message;
    EXPECT_TRUE(utf8::valid(*s)) << *s;
  }
}

TEST(Utf8, SpeechDecodesTheCodePoints) {
  const std::vector<char32_t> cps = speech::decode_utf8("a\xC3\xA4\xE2\x82\xAC\xF0\x9F\x98\x80", "word");
  EXPECT_EQ(cps, (std::vector<char32_t>{'a', 0xE4, 0x20AC, 0x1F600}));
}

TEST(Utf8, AnUnsupportedEncodingNameIsNotEchoed) {
  std::vector<spec::Diagnostic> out;
  murml::Diagnostics diagnostics(out);
  EXPECT_FALSE(murml::decode("<?xml version=\"1.0\" encoding=\"x\xFF\"?><a/>", "e.xml", diagnostics).ok);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_THAT(out[0].message, ::testing::HasSubstr("unsupported encoding 'x\\xFF'"));
  EXPECT_TRUE(utf8::valid(out[0].message));
}

}  // namespace
}  // namespace coverbal
