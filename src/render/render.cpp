#include "render/render.h"

#include <functional>
#include <system_error>
#include <vector>

#include "avatar/glb.h"
#include "avatar/viewer.h"
#include "bml/feedback.h"
#include "bml/reader.h"
#include "common/error.h"
#include "common/read_input.h"
#include "io/atomic_file.h"
#include "io/bvh.h"
#include "io/wav.h"
#include "murml/reader.h"
#include "murml/xml_reader.h"
#include "production/model_parts.h"
#include "render/timeline_files.h"
#include "speech/synthesizer.h"

namespace coverbal::render {

namespace fs = std::filesystem;

namespace {

bool cancelled(const RenderOptions& options) { return options.cancelled && options.cancelled(); }

RenderResult& stopped(RenderResult& r) {
  r.status = 3;
  r.cancelled = true;
  r.message = "coverbal: the render was cancelled; nothing was written";
  return r;
}

}  // namespace

RenderResult perform(const std::vector<fs::path>& inputs, const RenderOptions& options) {
  RenderResult r;
  const std::shared_ptr<const Model> model = options.model ? options.model : Model::builtin();
  murml::ReadOptions read_options;
  read_options.cancelled = options.cancelled;
  // Every input read first: one that cannot be read stops the render before anything is performed.
  struct Source {
    std::string name, text;
    bool bml = false;
  };
  std::vector<Source> sources;
  for (const fs::path& input : inputs) {
    const Input in = murml::detail::read_source(input, read_options, r.diagnostics);
    if (cancelled(options)) return stopped(r);
    if (!in.ok()) {
      r.status = 1;
      return r;
    }
    sources.push_back({in.name, in.bytes, bml::is_bml(in.bytes)});
    r.bml = r.bml || sources.back().bml;
  }
  const std::string name = sources.empty() ? std::string("<none>") : sources.front().name;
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
  for (const Source& source : sources) {
    const SubmitResult submitted = source.bml ? engine.submit_bml(source.text, source.name)
                                              : engine.submit_murml(source.text, source.name);
    r.diagnostics.insert(r.diagnostics.end(), submitted.diagnostics.begin(), submitted.diagnostics.end());
    if (!submitted.ok()) r.status = 1;
  }
  if (r.status != 0) {
    // Nothing is performed or written; what a realizer would have answered (a warningFeedback for a block
    // it refused) is still told.
    for (const Event& e : engine.poll_events()) {
      if (e.kind == Event::Kind::kBmlFeedback) r.recording.feedback.push_back(e.text);
    }
    return r;
  }
  RecordOptions ro;
  ro.fps = options.fps;
  ro.progress = options.progress;
  ro.cancelled = options.cancelled;
  try {
    r.recording = record(engine, ro);
    for (const auto& w : r.recording.warnings) {
      r.diagnostics.push_back({spec::Severity::kWarning, spec::SourceLocation{name, 0, 0}, w});
    }
  } catch (const Cancelled&) {
    return stopped(r);
  } catch (const speech::VoiceUnavailable& e) {
    r.status = 3;
    r.message = e.what();
  } catch (const PerformanceFailed& e) {
    r.status = 3;
    r.message = name + ": error: " + e.what();
  } catch (const Error& e) {
    r.status = 1;
    r.message = name + ": error: " + e.what();
  }
  return r;
}

RenderResult perform(const fs::path& input, const RenderOptions& options) {
  return perform(std::vector<fs::path>{input}, options);
}

RenderResult render(const fs::path& input, const fs::path& outdir, const RenderOptions& options) {
  return render(std::vector<fs::path>{input}, outdir, options);
}

RenderResult render(const std::vector<fs::path>& inputs, const fs::path& outdir,
                    const RenderOptions& options) {
  RenderResult r = perform(inputs, options);
  if (r.status != 0) return r;
  const Recording& rec = r.recording;
  const std::string name = inputs.empty() ? std::string("<none>") : input_name(inputs.front());
  try {
    OutputFolder out(outdir);
    const fs::path staging = out.files();
    const body::Skeleton& s = rec.model->parts().skeleton;
    std::vector<std::function<void()>> writes = {
        [&] { io::write_wav(staging / "speech.wav", rec.audio, rec.sample_rate); },
        [&] { io::write_bvh(staging / "animation.bvh", s, rec.motion); },
        [&] { avatar::write_glb(staging / "animation.glb", s, rec.motion, rec.face); },
        [&] {
          io::write_file_atomically(staging / "timeline.json", timeline_json(rec.timeline, r.diagnostics));
        },
        [&] { io::write_file_atomically(staging / "timeline.svg", timeline_svg(rec.timeline)); },
    };
    if (r.bml) {
      writes.emplace_back(
          [&] { io::write_file_atomically(staging / "feedback.xml", bml::feedback_document(rec.feedback)); });
    }
    if (options.viewer) {
      if (avatar::viewer_files().empty()) {
        // Everything else still serves: say what is missing and how to get it.
        r.diagnostics.push_back(
            {spec::Severity::kWarning, spec::SourceLocation{name, 0, 0},
             "the browser viewer was not built into this coverbal, so index.html is not written: "
             "run scripts/setup-web.sh and build again"});
      } else {
        writes.emplace_back([&] { avatar::write_viewer(staging); });
      }
    }
    // A cancelled render stops before the next file (or the commit), and `out` removes what it staged.
    for (const auto& write : writes) {
      if (cancelled(options)) throw Cancelled();
      write();
    }
    if (cancelled(options)) throw Cancelled();
    r.files = out.commit();
  } catch (const Cancelled&) {
    stopped(r);
  } catch (const std::exception& e) {
    r.status = 3;
    r.message = std::string("coverbal: error: ") + e.what();
  }
  return r;
}

}  // namespace coverbal::render
