#include "common/embedded_data.h"

#include <algorithm>

#include "common/error.h"

namespace coverbal::data {

std::string_view file(std::string_view path) {
  const auto files = embedded_files();
  const auto it =
      std::find_if(files.begin(), files.end(), [&](const EmbeddedFile& f) { return f.path == path; });
  if (it == files.end()) throw Error("coverbal: no data file '" + std::string(path) + "' is built in");
  return it->bytes;
}

}  // namespace coverbal::data
