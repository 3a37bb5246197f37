#include "serve/stream.h"

#include <bit>
#include <cstring>
#include <nlohmann/json.hpp>

namespace coverbal::serve {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the /stream layout is written as the CPU holds it");

template <class T>
void put(std::string& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.append(bytes, sizeof(T));
}

void header(std::string& out, StreamMessage type) {
  out.push_back(static_cast<char>(type));
  out.append(3, '\0');
}

}  // namespace

std::string stream_hello(int agent, double fps, std::span<const std::string> joints,
                         std::span<const std::string> face) {
  nlohmann::json j = {{"type", "hello"},
                      {"agent", agent},
                      {"fps", fps},
                      {"joints", std::vector<std::string>(joints.begin(), joints.end())},
                      {"face", std::vector<std::string>(face.begin(), face.end())}};
  return j.dump();
}

void encode_frame(double time, std::span<const JointRotation> joints, const std::array<float, 3>& root,
                  std::span<const float> face, std::string& out) {
  out.clear();
  header(out, StreamMessage::kFrame);
  put(out, time);
  put(out, static_cast<std::uint32_t>(joints.size()));
  put(out, static_cast<std::uint32_t>(face.size()));
  for (const JointRotation& q : joints) {
    put(out, q.w);
    put(out, q.x);
    put(out, q.y);
    put(out, q.z);
  }
  for (const float r : root) put(out, r);
  for (const float w : face) put(out, w);
}

std::string encode_audio(const SpeechClip& clip, std::size_t first, std::size_t count) {
  std::string out;
  out.reserve(kStreamHeader + 16 + count * 2);
  header(out, StreamMessage::kAudio);
  put(out, clip.start + static_cast<double>(first) / clip.sample_rate);
  put(out, static_cast<std::uint32_t>(clip.sample_rate));
  put(out, static_cast<std::uint32_t>(count));
  out.append(reinterpret_cast<const char*>(clip.samples.data() + first), count * sizeof(std::int16_t));
  return out;
}

std::string encode_stop(double time) {
  std::string out;
  header(out, StreamMessage::kStop);
  put(out, time);
  return out;
}

}  // namespace coverbal::serve
