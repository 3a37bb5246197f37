// coverbal eval OUTDIR [--json]: objective statistics of a render, measured from its animation.bvh and
// timeline.json (src/eval/render_eval.h); prints them and writes OUTDIR/eval.json.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/command.h"
#include "common/error.h"
#include "eval/render_eval.h"
#include "io/atomic_file.h"
#include "io/bvh.h"

namespace coverbal::cli {
namespace {

namespace fs = std::filesystem;

std::string eval_dir;
bool eval_json = false;

bool read_whole(const fs::path& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  *text = ss.str();
  return static_cast<bool>(in) || in.eof();
}

int run_eval() {
  const fs::path dir(eval_dir);
  std::string bvh_text, timeline_text;
  for (const auto& [name, text] :
       {std::pair{"animation.bvh", &bvh_text}, {"timeline.json", &timeline_text}}) {
    if (!read_whole(dir / name, text)) {
      std::cerr << (dir / name).string() << ": error: cannot read it (coverbal render writes it)\n";
      return kInvalidInput;
    }
  }
  // Errors as the model files' (`coverbal: error: FILE: ...`): the timeline's name the file and the value.
  io::BvhFile bvh;
  try {
    bvh = io::parse_bvh(bvh_text);
  } catch (const Error& error) {
    std::cerr << "coverbal eval: error: " << (dir / "animation.bvh").string() << ": " << error.what() << "\n";
    return kInvalidInput;
  }
  eval::RenderEvaluation e;
  try {
    e = eval::evaluate_render(bvh, timeline_text, (dir / "timeline.json").string());
  } catch (const Error& error) {
    std::cerr << "coverbal eval: error: " << error.what() << "\n";
    return kInvalidInput;
  }
  const std::string json = eval::to_json(e).dump(2) + "\n";
  try {
    io::write_file_atomically(dir / "eval.json", json);
  } catch (const Error& error) {
    std::cerr << "coverbal eval: error: " << error.what() << "\n";
    return kEnvironment;
  }
  std::cout << (eval_json ? json : eval::to_text(e));
  return kOk;
}

const Register reg{{
    .setup =
        [](CLI::App& app) {
          auto* sub = app.add_subcommand(
              "eval",
              "Measure a render: wrist speed, acceleration and jerk, frozen frames, head motion, "
              "stroke and speed-peak timing (writes OUTDIR/eval.json)");
          sub->add_option("OUTDIR", eval_dir,
                          "The folder coverbal render wrote (animation.bvh, timeline.json)")
              ->required()
              ->check(non_empty());
          sub->add_flag("--json", eval_json, "Print eval.json rather than the text");
          return sub;
        },
    .run = [] { return run_eval(); },
    .order = 65,
}};

}  // namespace
}  // namespace coverbal::cli
