#include "render/render.h"

#include <unistd.h>

#include <system_error>

#include "avatar/glb.h"
#include "avatar/viewer.h"
#include "common/error.h"
#include "io/atomic_file.h"
#include "io/bvh.h"
#include "io/wav.h"
#include "murml/reader.h"
#include "production/model_parts.h"
#include "render/timeline_files.h"
#include "speech/synthesizer.h"

namespace coverbal::render {

namespace fs = std::filesystem;

RenderResult perform(const fs::path& input, const RenderOptions& options) {
  RenderResult r;
  const std::shared_ptr<const Model> model = Model::builtin();
  murml::ReadResult read = murml::parse_file(input, model->parts().vocabulary);
  r.diagnostics = read.diagnostics;
  if (!read.ok()) {
    r.status = 1;
    return r;
  }
  // The voice first: a missing voice is the environment's fault, whatever the input says.
  try {
    speech::PhraseRequest probe;
    probe.tokens = {speech::Token::word("a")};
    probe.voice = options.voice;
    speech::synthesize(probe);
  } catch (const speech::VoiceUnavailable& e) {
    r.status = 3;
    r.message = e.what();
    return r;
  } catch (const Error& e) {
    // One word of the voice's own language failed: espeak-ng itself, not the input.
    r.status = 3;
    r.message = std::string("coverbal: error: the speech synthesizer failed: ") + e.what();
    return r;
  }
  EngineOptions eo;
  eo.clock = Clock::kSimulated;
  eo.voice = options.voice;
  eo.rate = options.rate;
  eo.record_timeline = true;
  Engine engine(model, eo);
  SubmitResult submitted = engine.submit(read.utterance);
  r.diagnostics.insert(r.diagnostics.end(), submitted.diagnostics.begin(), submitted.diagnostics.end());
  if (!submitted.ok()) {
    r.status = 1;
    return r;
  }
  RecordOptions ro;
  ro.fps = options.fps;
  ro.progress = options.progress;
  try {
    r.recording = record(engine, ro);
    for (const auto& w : r.recording.warnings) {
      r.diagnostics.push_back({spec::Severity::kWarning, spec::SourceLocation{input.string(), 0, 0}, w});
    }
  } catch (const speech::VoiceUnavailable& e) {
    r.status = 3;
    r.message = e.what();
  } catch (const Error& e) {
    r.status = 1;
    r.message = input.string() + ": error: " + e.what();
  }
  return r;
}

RenderResult render(const fs::path& input, const fs::path& outdir, const RenderOptions& options) {
  RenderResult r = perform(input, options);
  if (r.status != 0) return r;
  const Recording& rec = r.recording;
  // Stage everything beside the output folder, then move it in. ("out/" names the folder out.)
  fs::path target = fs::absolute(outdir).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();
  const fs::path parent = target.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  const std::string tag = std::to_string(::getpid()) + "-" + target.filename().string();
  const fs::path staging = parent / (".coverbal-render-" + tag);
  const fs::path previous = parent / (".coverbal-previous-" + tag);
  fs::remove_all(staging, ec);
  try {
    if (!fs::create_directories(staging, ec) && ec)
      throw Error("cannot create " + staging.string() + ": " + ec.message());
    const body::Skeleton& s = Model::builtin()->parts().skeleton;
    io::write_wav(staging / "speech.wav", rec.audio, rec.sample_rate);
    io::write_bvh(staging / "animation.bvh", s, rec.motion);
    avatar::write_glb(staging / "animation.glb", s, rec.motion, rec.face);
    io::write_file_atomically(staging / "timeline.json", timeline_json(rec.timeline));
    io::write_file_atomically(staging / "timeline.svg", timeline_svg(rec.timeline));
    if (options.viewer) {
      if (avatar::viewer_files().empty()) {
        // Everything else still serves: say what is missing and how to get it.
        r.diagnostics.push_back(
            {spec::Severity::kWarning, spec::SourceLocation{input.string(), 0, 0},
             "the browser viewer was not built into this coverbal, so index.html is not written: "
             "run scripts/setup-web.sh and build again"});
      } else {
        avatar::write_viewer(staging);
      }
    }
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(staging)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    if (!fs::exists(target)) {
      fs::rename(staging, target);
    } else {
      // Into an existing folder: its files of the same names are moved aside first and put back if any
      // step fails, so the folder holds either the old render or the new one; other files stay.
      if (!fs::is_directory(target)) throw Error(target.string() + " exists and is not a folder");
      fs::remove_all(previous, ec);
      fs::create_directories(previous);
      std::vector<std::string> moved_aside, moved_in;
      try {
        for (const auto& n : names) {
          if (!fs::exists(fs::symlink_status(target / n))) continue;
          fs::rename(target / n, previous / n);
          moved_aside.push_back(n);
        }
        for (const auto& n : names) {
          fs::rename(staging / n, target / n);
          moved_in.push_back(n);
        }
      } catch (...) {
        for (const auto& n : moved_in) fs::remove_all(target / n, ec);
        for (const auto& n : moved_aside) fs::rename(previous / n, target / n, ec);
        fs::remove_all(previous, ec);
        throw;
      }
      fs::remove_all(previous, ec);
      fs::remove_all(staging, ec);
    }
    r.files = names;
  } catch (const std::exception& e) {
    fs::remove_all(staging, ec);
    r.status = 3;
    r.message = std::string("coverbal: error: ") + e.what();
  }
  return r;
}

}  // namespace coverbal::render
