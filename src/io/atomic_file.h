// Writing output files so that a failed run leaves nothing behind: the bytes go to a temporary file beside
// the target, which is renamed over it only when complete.
#pragma once

#include <filesystem>
#include <string_view>

namespace coverbal::io {

// Writes `bytes` to `path` atomically (temporary file in the same directory, flushed, then renamed).
// Throws coverbal::Error, naming the path and the system's reason, when the file cannot be written; the
// temporary file is removed then.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace coverbal::io
