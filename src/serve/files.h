// What `coverbal serve` and `coverbal view` answer a GET or HEAD with (docs/serve.md, "HTTP"): the viewer's
// files compiled into the library, or the files of a render's folder — never a dotfile, a folder, or a path
// out of the folder (no "..", no symbolic link leading out) — with one byte range for media (the audio
// element seeks with them).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace coverbal::serve {

// The file of `folder` a request target names ("/" is index.html), or none for anything else.
std::optional<std::filesystem::path> resolve_in(const std::filesystem::path& folder, std::string_view target);

// The media type of a file name.
std::string_view content_type(std::string_view name);

// One byte range of a Range header ("bytes=a-b", "bytes=a-", "bytes=-n") of a file of `size` bytes:
// [first, last]; the whole file for a header this ignores (another unit, several ranges, one that does not
// parse); unsatisfiable for a range past the end.
struct ByteRange {
  std::uint64_t first = 0, last = 0;
};
enum class RangeAnswer { kWhole, kRange, kUnsatisfiable };
RangeAnswer parse_range(std::string_view header, std::uint64_t size, ByteRange& range);

}  // namespace coverbal::serve
