// `coverbal render`: one MURML file performed offline on the simulated clock and written as the files of
// ../shared/DESIGN.md's contract — speech.wav, animation.bvh, animation.glb, timeline.json, timeline.svg and
// the viewer (index.html, viewer.js). Everything is written into a staging folder first and put into OUTDIR
// only when complete (render/output_folder.h: crash-consistent, beside OUTDIR's real target), so a failed or
// cancelled render leaves nothing behind. Same input, same bytes out (in a fresh process: espeak-ng carries
// state from one phrase to the next within a process).
#pragma once

#include <coverbal/spec.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/output_folder.h"
#include "render/recorder.h"

namespace coverbal::render {

struct RenderOptions {
  std::shared_ptr<const Model> model;  // what the engine performs with; null: Model::builtin()
  double fps = 60.0;
  std::string voice = "en";
  int rate = 160;
  bool viewer = true;  // write index.html and viewer.js
  std::function<void(double)> progress;
  // Asked while the input is read, once a frame while recording, and before each file and the commit: true
  // stops the render (the staging folder is removed, OUTDIR stays as it was).
  std::function<bool()> cancelled;
};

struct RenderResult {
  int status = 0;          // 0 ok, 1 invalid input (diagnostics), 3 environment (message)
  bool cancelled = false;  // stopped by RenderOptions::cancelled (status 3, nothing written)
  std::vector<spec::Diagnostic> diagnostics;
  std::string message;
  Recording recording;
  std::vector<std::string> files;  // written, relative to the output folder
};

// Reads, performs and records an utterance (no files). `input` "-" is standard input.
RenderResult perform(const std::filesystem::path& input, const RenderOptions& options);
// perform(), then writes the outputs into `outdir` (created if need be).
RenderResult render(const std::filesystem::path& input, const std::filesystem::path& outdir,
                    const RenderOptions& options);

}  // namespace coverbal::render
