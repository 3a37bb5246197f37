// coverbal render INPUT [INPUT ...] -o OUTDIR [--fps N] [--voice en|de] [--rate WPM] [--quiet]: performs
// MURML utterances and BML blocks, submitted in order at time 0, and writes speech.wav, animation.bvh,
// animation.glb, timeline.json, timeline.svg and the viewer (and feedback.xml when an input is BML).
#include <filesystem>
#include <vector>

#include <csignal>
#include <iostream>

#include "cli/command.h"
#include "render/render.h"

namespace coverbal::cli {
namespace {

std::vector<std::string> inputs;
std::string out_dir, voice = "en", model_folder;
double fps = 60.0;
int rate = 160;
bool quiet = false;

// SIGINT and SIGTERM only set this; the render asks it (between frames and files), removes its staging
// folder, and the process then ends by the signal itself, so the shell sees what happened.
volatile std::sig_atomic_t stop_signal = 0;

extern "C" void on_stop_signal(int signal) { stop_signal = signal; }

void catch_stop_signals() {
  for (const int signal : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    // An ignored signal stays ignored (nohup, background jobs of a non-interactive shell).
    if (::sigaction(signal, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    ::sigaction(signal, &action, nullptr);
  }
}

[[noreturn]] void die_of(int signal) {
  std::signal(signal, SIG_DFL);
  std::raise(signal);
  std::_Exit(128 + signal);
}

int run() {
  catch_stop_signals();
  render::RenderOptions o;
  o.model = model_from(model_folder);
  if (!o.model) return kInvalidInput;
  o.cancelled = [] { return stop_signal != 0; };
  o.fps = fps;
  o.voice = voice;
  o.rate = rate;
  if (!quiet) {
    o.progress = [](double t) {
      std::cerr << "coverbal: rendered " << static_cast<int>(t) << " s\r" << std::flush;
    };
  }
  const std::vector<std::filesystem::path> paths(inputs.begin(), inputs.end());
  const render::RenderResult r = render::render(paths, out_dir, o);
  for (const auto& d : r.diagnostics) std::cerr << spec::to_string(d) << "\n";
  if (!r.message.empty()) std::cerr << r.message << "\n";
  if (stop_signal != 0) die_of(stop_signal);
  if (r.status != 0) return r.status;
  if (!quiet) {
    const auto& rec = r.recording;
    std::cerr << "coverbal: " << rec.timeline.chunks.size() << " chunks, " << rec.timeline.gestures.size()
              << " gestures, " << rec.duration() << " s, " << rec.motion.frame_count() << " frames\n";
    std::cout << "wrote " << out_dir << ": ";
    for (std::size_t k = 0; k < r.files.size(); ++k) std::cout << (k ? ", " : "") << r.files[k];
    std::cout << "\nopen it with: coverbal view " << out_dir << "\n";
  }
  return kOk;
}

const Register reg{{
    .setup =
        [](CLI::App& app) {
          auto* sub = app.add_subcommand(
              "render", "Perform MURML utterances or BML blocks and write audio, BVH, GLB, timeline and viewer");
          sub->add_option("input", inputs, "MURML or BML files, performed in order (-: standard input)")
              ->required()
              ->check(input_file());
          sub->add_option("-o,--output", out_dir, "Output folder")->required()->check(non_empty());
          sub->add_option("--fps", fps, "Frames per second of the animation")
              ->check(finite_range(1.0, 1000.0));
          sub->add_option("--voice", voice, "Voice: en or de")->check(CLI::IsMember({"en", "de"}));
          sub->add_option("--rate", rate, "Speech rate, words per minute")->check(CLI::Range(80, 450));
          add_model_option(*sub, model_folder);
          sub->add_flag("-q,--quiet", quiet, "No progress or summary");
          return sub;
        },
    .run = run,
    .order = 10,
}};

}  // namespace
}  // namespace coverbal::cli
