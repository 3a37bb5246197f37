// The files of data/, compiled into the library (cmake/EmbedData.cmake).
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace coverbal::data {

struct EmbeddedFile {
  std::string_view path;   // relative to data/, e.g. "skeleton.json"
  std::string_view bytes;  // the file's content
};

// Every embedded file, sorted by path.
std::span<const EmbeddedFile> embedded_files();

// The content of data/<path>; throws coverbal::Error when there is no such file.
std::string_view file(std::string_view path);

}  // namespace coverbal::data
