#include "io/wav.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "common/error.h"
#include "io/atomic_file.h"

namespace coverbal::io {
namespace {

// WAV is little-endian throughout.
void put16(std::string& out, std::uint16_t v) {
  out += static_cast<char>(v & 0xFF);
  out += static_cast<char>(v >> 8);
}
void put32(std::string& out, std::uint32_t v) {
  put16(out, static_cast<std::uint16_t>(v & 0xFFFF));
  put16(out, static_cast<std::uint16_t>(v >> 16));
}
std::uint32_t get32(const unsigned char* p) {
  return p[0] | p[1] << 8 | p[2] << 16 | std::uint32_t(p[3]) << 24;
}
std::uint16_t get16(const unsigned char* p) { return static_cast<std::uint16_t>(p[0] | p[1] << 8); }

constexpr std::uint64_t kMaxData = 0xFFFFFFFFull - 36;

}  // namespace

void write_wav(const std::filesystem::path& path, std::span<const std::int16_t> samples, int sample_rate) {
  if (sample_rate < 1 || sample_rate > 384000) {
    throw Error(path.string() + ": sample rate " + std::to_string(sample_rate) + " Hz is not a WAV rate");
  }
  const std::uint64_t data = std::uint64_t(samples.size()) * 2;
  if (data > kMaxData) throw Error(path.string() + ": audio too long for a WAV file (over 4 GiB)");
  std::string out;
  out.reserve(44 + data);
  out += "RIFF";
  put32(out, static_cast<std::uint32_t>(36 + data));
  out += "WAVEfmt ";
  put32(out, 16);  // PCM format chunk
  put16(out, 1);   // PCM
  put16(out, 1);   // mono
  put32(out, static_cast<std::uint32_t>(sample_rate));
  put32(out, static_cast<std::uint32_t>(sample_rate) * 2);  // bytes per second
  put16(out, 2);                                            // block align
  put16(out, 16);                                           // bits per sample
  out += "data";
  put32(out, static_cast<std::uint32_t>(data));
  for (std::int16_t s : samples) put16(out, static_cast<std::uint16_t>(s));
  write_file_atomically(path, out);
}

WavData read_wav(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open: " + std::strerror(errno));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  auto fail = [&](const std::string& why) -> WavData {
    throw Error(path.string() + ": not a PCM WAV file: " + why);
  };
  if (bytes.size() < 12 || bytes.compare(0, 4, "RIFF") != 0 || bytes.compare(8, 4, "WAVE") != 0) {
    return fail("no RIFF/WAVE header");
  }
  WavData wav;
  bool have_format = false;
  std::size_t at = 12;
  while (at + 8 <= bytes.size()) {
    const std::string id = bytes.substr(at, 4);
    const std::uint64_t size = get32(b + at + 4);
    const std::size_t body = at + 8;
    if (body + size > bytes.size()) return fail("chunk '" + id + "' is truncated");
    if (id == "fmt ") {
      if (size < 16) return fail("format chunk too short");
      if (get16(b + body) != 1) return fail("not PCM (format " + std::to_string(get16(b + body)) + ")");
      wav.channels = get16(b + body + 2);
      wav.sample_rate = static_cast<int>(get32(b + body + 4));
      if (get16(b + body + 14) != 16)
        return fail(std::to_string(get16(b + body + 14)) + "-bit samples, not 16-bit");
      if (wav.channels < 1 || wav.sample_rate < 1) return fail("no channels or no sample rate");
      have_format = true;
    } else if (id == "data") {
      if (!have_format) return fail("data before the format chunk");
      if (size % (2 * wav.channels) != 0) return fail("data does not hold whole frames");
      wav.samples.resize(size / 2);
      for (std::size_t i = 0; i < wav.samples.size(); ++i) {
        wav.samples[i] = static_cast<std::int16_t>(get16(b + body + 2 * i));
      }
      return wav;
    }
    at = body + size + (size & 1);  // chunks are padded to even sizes
  }
  return fail("no data chunk");
}

}  // namespace coverbal::io
