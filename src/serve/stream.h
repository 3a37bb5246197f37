// The binary layout of /stream (docs/serve.md, "/stream"): what a viewer receives of one agent's live
// performance. Little-endian throughout; every message begins with a type byte and three zero bytes.
//   kFrame (1): f64 time (the agent's clock), u32 J joints, u32 F face channels, J x (f32 w, x, y, z) local
//               rotations in the order of the hello's joints, 3 x f32 the root's translation (metres), F x
//               f32 face weights in [0, 1]. One per frame.
//   kAudio (2): f64 start (the agent's clock: when its first sample plays), u32 sample rate, u32 N, N x i16
//               mono samples. A phrase is sent in chunks of kAudioChunk samples as it begins.
//   kStop (3):  f64 time: speech stops here (an interrupt cut the phrase off); play none of it after.
// The first message is text, a JSON hello: {"type":"hello","agent":N,"fps":60,"joints":[...],"face":[...]}.
#pragma once

#include <coverbal/engine.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace coverbal::serve {

enum class StreamMessage : std::uint8_t { kFrame = 1, kAudio = 2, kStop = 3 };
inline constexpr std::size_t kStreamHeader = 4;   // type byte and padding
inline constexpr std::size_t kAudioChunk = 4096;  // samples per kAudio message

std::string stream_hello(int agent, double fps, std::span<const std::string> joints,
                         std::span<const std::string> face);
// Writes a kFrame message into `out` (its capacity reused).
void encode_frame(double time, std::span<const JointRotation> joints, const std::array<float, 3>& root,
                  std::span<const float> face, std::string& out);
// The kAudio messages of a phrase: samples [first, first + count) of `clip`.
std::string encode_audio(const SpeechClip& clip, std::size_t first, std::size_t count);
std::string encode_stop(double time);

}  // namespace coverbal::serve
