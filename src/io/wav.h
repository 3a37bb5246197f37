// WAV files: mono 16-bit PCM, as coverbal's speech comes out of the TTS (speech.wav of `coverbal render`,
// `coverbal say`), and a reader for tests and tools.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace coverbal::io {

// Writes `samples` (mono, 16-bit) at `sample_rate` Hz as a RIFF/WAVE PCM file, atomically: a failed write
// leaves nothing at `path` (write_file_atomically). Throws coverbal::Error for a sample rate outside
// 1..384000 Hz, audio too long for a WAV file (4 GiB), or a file that cannot be written.
void write_wav(const std::filesystem::path& path, std::span<const std::int16_t> samples, int sample_rate);

struct WavData {
  int sample_rate = 0;
  int channels = 0;
  std::vector<std::int16_t> samples;  // interleaved when channels > 1
};

// Reads a 16-bit PCM RIFF/WAVE file (unknown chunks skipped). Throws coverbal::Error naming the file when
// it cannot be read or is not such a file (bad header, other sample format, truncated data).
WavData read_wav(const std::filesystem::path& path);

}  // namespace coverbal::io
