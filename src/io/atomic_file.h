// Writing output files so that a failed run leaves nothing behind: the bytes go to a temporary file beside
// the target, which is renamed over it only when complete.
#pragma once

#include <filesystem>
#include <string_view>

namespace coverbal::io {

// Writes `bytes` to `path` atomically: a temporary file in the same folder (a short name, so `path` may
// have the filesystem's longest name) is flushed, renamed over `path`, and the folder flushed, so the new
// file survives a crash whole or not at all. The file's mode is 0666 less the umask. Throws coverbal::Error,
// naming the path and the system's reason, when the file cannot be written; the temporary file is removed
// then.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace coverbal::io
