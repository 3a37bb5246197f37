// The browser viewer (web/, built by esbuild into index.html and viewer.js with three.js inside) compiled
// into the library, so `coverbal render` can put it beside the files it plays: OUTDIR/index.html loads
// animation.glb, speech.wav and timeline.json from its own folder, with no network.
#pragma once

#include <filesystem>
#include <span>
#include <string_view>

namespace coverbal::avatar {

struct ViewerFile {
  std::string_view name;  // "index.html", "viewer.js"
  std::string_view bytes;
};

// The viewer's files as built; empty when the build found no built viewer (npm was not run).
std::span<const ViewerFile> viewer_files();

// Writes the viewer's files into `outdir` (which must exist), each atomically. Throws coverbal::Error when
// the viewer was not built (saying how to build it) or a file cannot be written.
void write_viewer(const std::filesystem::path& outdir);

}  // namespace coverbal::avatar
