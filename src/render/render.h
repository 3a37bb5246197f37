// `coverbal render`: MURML or BML files performed offline on the simulated clock and written as the files of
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
  bool bml = false;                // an input was BML: feedback.xml is written
};

// Reads, performs and records MURML utterances and BML blocks (no files): each input is read (a <bml> root
// is BML, anything else MURML) and submitted in order at time 0, as a client sending them one after another
// does. `input` "-" is standard input. Errors in any input: nothing is performed (status 1), and
// recording.feedback holds the warningFeedback of a BML block refused. Otherwise recording.feedback holds
// every BML feedback element sent, on the render's clock (0 = the first sample of speech.wav).
RenderResult perform(const std::vector<std::filesystem::path>& inputs, const RenderOptions& options);
RenderResult perform(const std::filesystem::path& input, const RenderOptions& options);
// perform(), then writes the outputs into `outdir` (created if need be); with a BML input, feedback.xml too:
// every feedback element in the order it was sent, in one <feedback> root.
RenderResult render(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& outdir,
                    const RenderOptions& options);
RenderResult render(const std::filesystem::path& input, const std::filesystem::path& outdir,
                    const RenderOptions& options);

}  // namespace coverbal::render
