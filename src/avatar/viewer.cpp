#include "avatar/viewer.h"

#include <string>

#include "common/error.h"
#include "io/atomic_file.h"

namespace coverbal::avatar {

void write_viewer(const std::filesystem::path& outdir) {
  const auto files = viewer_files();
  if (files.empty()) {
    throw Error(
        "the browser viewer was not built into this coverbal: run scripts/setup-web.sh (it installs the npm "
        "packages and builds web/), then build coverbal again");
  }
  if (!std::filesystem::is_directory(outdir))
    throw Error("cannot write the viewer: " + outdir.string() + " is not a folder");
  for (const ViewerFile& f : files) io::write_file_atomically(outdir / std::string(f.name), f.bytes);
}

}  // namespace coverbal::avatar
