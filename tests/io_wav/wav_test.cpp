// The WAV writer and reader.
#include "io/wav.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.h"

namespace coverbal::io {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("coverbal-wav-test-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// The test's folder goes when the tests are done.
struct RemoveTempDir : ::testing::Environment {
  void TearDown() override { fs::remove_all(temp_dir()); }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new RemoveTempDir);

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(Wav, RoundTripsSamplesAndRate) {
  const fs::path p = temp_dir() / "round.wav";
  std::vector<std::int16_t> s;
  for (int i = 0; i < 22050; ++i) s.push_back(static_cast<std::int16_t>((i * 37) % 65536 - 32768));
  s.push_back(32767);
  s.push_back(-32768);
  write_wav(p, s, 22050);
  const WavData w = read_wav(p);
  EXPECT_EQ(w.sample_rate, 22050);
  EXPECT_EQ(w.channels, 1);
  EXPECT_EQ(w.samples, s);
  EXPECT_EQ(fs::file_size(p), 44 + 2 * s.size());
}

TEST(Wav, HeaderIsCanonicalPcm) {
  const fs::path p = temp_dir() / "header.wav";
  const std::int16_t s[] = {1, -2, 258};
  write_wav(p, s, 16000);
  const std::string b = bytes_of(p);
  ASSERT_EQ(b.size(), 50u);
  EXPECT_EQ(b.substr(0, 4), "RIFF");
  EXPECT_EQ(b.substr(8, 8), "WAVEfmt ");
  EXPECT_EQ(b.substr(36, 4), "data");
  auto u32 = [&](int at) {
    return std::uint32_t(std::uint8_t(b[at])) | std::uint32_t(std::uint8_t(b[at + 1])) << 8 |
           std::uint32_t(std::uint8_t(b[at + 2])) << 16 | std::uint32_t(std::uint8_t(b[at + 3])) << 24;
  };
  EXPECT_EQ(u32(4), 42u);             // RIFF size: file - 8
  EXPECT_EQ(u32(24), 16000u);         // sample rate
  EXPECT_EQ(u32(28), 32000u);         // bytes per second
  EXPECT_EQ(u32(40), 6u);             // data bytes
  EXPECT_EQ(std::uint8_t(b[44]), 1);  // little-endian samples
  EXPECT_EQ(std::uint8_t(b[48]), 2);
  EXPECT_EQ(std::uint8_t(b[49]), 1);
}

TEST(Wav, EmptyAudioIsAValidFile) {
  const fs::path p = temp_dir() / "empty.wav";
  write_wav(p, {}, 22050);
  EXPECT_TRUE(read_wav(p).samples.empty());
}

TEST(Wav, FailedWriteLeavesNothing) {
  const fs::path dir = temp_dir() / "no-such-folder";
  const std::int16_t s[] = {1, 2, 3};
  EXPECT_THROW(write_wav(dir / "x.wav", s, 22050), Error);
  EXPECT_FALSE(fs::exists(dir));
  // An existing file is replaced whole, never half-written: bad rate throws before touching it.
  const fs::path p = temp_dir() / "keep.wav";
  write_wav(p, s, 22050);
  EXPECT_THAT([&] { write_wav(p, s, 0); }, ::testing::ThrowsMessage<Error>(HasSubstr("sample rate 0")));
  EXPECT_EQ(read_wav(p).samples.size(), 3u);
  for (const auto& e : fs::directory_iterator(temp_dir())) {
    EXPECT_EQ(e.path().extension(), ".wav") << "left behind: " << e.path();
  }
}

TEST(Wav, ReaderRefusesWhatIsNotPcmWav) {
  const fs::path d = temp_dir();
  auto write = [&](const char* name, const std::string& bytes) {
    std::ofstream(d / name, std::ios::binary) << bytes;
    return d / name;
  };
  EXPECT_THAT([&] { read_wav(d / "missing.wav"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("cannot open")));
  EXPECT_THAT([&] { read_wav(write("text.wav", "hello world, not audio")); },
              ::testing::ThrowsMessage<Error>(HasSubstr("no RIFF/WAVE header")));
  const std::int16_t s[] = {1, 2, 3, 4};
  write_wav(d / "good.wav", s, 8000);
  std::string good = bytes_of(d / "good.wav");
  EXPECT_THAT([&] { read_wav(write("cut.wav", good.substr(0, good.size() - 3))); },
              ::testing::ThrowsMessage<Error>(HasSubstr("truncated")));
  std::string floaty = good;
  floaty[20] = 3;  // IEEE float format
  EXPECT_THAT([&] { read_wav(write("float.wav", floaty)); },
              ::testing::ThrowsMessage<Error>(HasSubstr("not PCM")));
  std::string eight = good;
  eight[34] = 8;
  EXPECT_THAT([&] { read_wav(write("eight.wav", eight)); },
              ::testing::ThrowsMessage<Error>(HasSubstr("8-bit")));
  EXPECT_THAT([&] { read_wav(write("nodata.wav", good.substr(0, 36))); },
              ::testing::ThrowsMessage<Error>(HasSubstr("no data chunk")));
}

TEST(Wav, ReaderSkipsUnknownChunks) {
  const fs::path d = temp_dir();
  const std::int16_t s[] = {7, -7};
  write_wav(d / "plain.wav", s, 8000);
  std::string b = bytes_of(d / "plain.wav");
  // Insert a LIST chunk of odd size 3 (padded to 4) between fmt and data.
  const std::string list =
      std::string("LIST") + std::string("\x03\x00\x00\x00", 4) + "abc" + std::string(1, '\0');
  b.insert(36, list);
  std::ofstream(d / "list.wav", std::ios::binary) << b;
  EXPECT_THAT(read_wav(d / "list.wav").samples, ::testing::ElementsAre(7, -7));
}

}  // namespace
}  // namespace coverbal::io
