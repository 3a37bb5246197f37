// What `coverbal render` wrote, read back as a user checking the output would: timeline.json, speech.wav and
// animation.bvh (its text, its frames as rotations, and every joint's place by forward kinematics of the
// built-in skeleton). For the end-to-end tests (they need COVERBAL_BINARY_DIR, tests/cli/run.h).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "../support/builtin.h"
#include "body/pose.h"
#include "io/bvh.h"
#include "io/wav.h"
#include "run.h"

namespace coverbal::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One folder per test process, removed when the process ends (ctest runs every test in a process of its own,
// so a folder left behind each time filled /tmp by gigabytes).
inline const std::filesystem::path& scratch(const std::string& name) {
  static const struct Folder {
    std::filesystem::path dir;
    explicit Folder(const std::string& n)
        : dir(std::filesystem::temp_directory_path() / (n + "-" + std::to_string(::getpid()))) {
      std::filesystem::remove_all(dir);
      std::filesystem::create_directories(dir);
    }
    Folder(const Folder&) = delete;
    Folder& operator=(const Folder&) = delete;
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } folder(name);
  return folder.dir;
}

struct Rendered {
  std::filesystem::path dir;
  Run run;  // the command's exit status and output
  nlohmann::json timeline;
  std::string bvh_text;
  io::BvhFile bvh;
  io::WavData wav;
  // Per BVH frame: every joint's local rotation in the skeleton's order, its place in the body frame (FK),
  // and both wrists' positions.
  std::vector<std::vector<body::Quat>> local;
  std::vector<std::vector<body::Transform>> model;
  std::vector<body::Vec3> right, left;

  double frame_time() const { return 1.0 / timeline["fps"].get<double>(); }
  // The frame nearest time t (seconds), clamped to the clip.
  int frame_at(double t) const {
    const int f = static_cast<int>(t / frame_time() + 0.5);
    return std::clamp(f, 0, static_cast<int>(model.size()) - 1);
  }
};

// `coverbal render INPUT -o DIR ARGS`, and its outputs read back (empty when it failed: see run).
inline Rendered render(const std::filesystem::path& input, const std::filesystem::path& dir,
                       const std::string& args = "-q") {
  Rendered r;
  r.dir = dir;
  r.run = run_coverbal("render " + input.string() + " -o " + dir.string() + " " + args);
  if (r.run.status != 0) return r;
  r.timeline = nlohmann::json::parse(slurp(dir / "timeline.json"));
  r.bvh_text = slurp(dir / "animation.bvh");
  r.bvh = io::parse_bvh(r.bvh_text);
  r.wav = io::read_wav(dir / "speech.wav");
  const body::Skeleton& s = builtin::skeleton();
  std::vector<int> joint(r.bvh.joints.size());
  for (std::size_t k = 0; k < joint.size(); ++k) joint[k] = s.require(r.bvh.joints[k].name);
  const int rw = s.require("r_wrist"), lw = s.require("l_wrist");
  for (int f = 0; f < r.bvh.motion.frame_count(); ++f) {
    std::vector<body::Quat> local(s.size());
    for (std::size_t k = 0; k < joint.size(); ++k) local[joint[k]] = r.bvh.motion.frame(f)[k];
    std::vector<body::Transform> model(s.size());
    body::local_to_model(s, local, r.bvh.motion.root_translations[f] - s.offset(0), model);
    r.right.push_back(model[rw].translation);
    r.left.push_back(model[lw].translation);
    r.local.push_back(std::move(local));
    r.model.push_back(std::move(model));
  }
  return r;
}

}  // namespace coverbal::test
