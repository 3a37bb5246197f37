// coverbal_viewer_fixture OUTDIR: a stand-in for `coverbal render` until it exists. Writes what render
// writes for the viewer (animation.glb, speech.wav, timeline.json, index.html, viewer.js) for an utterance
// shaped like the paper's Figure 2: "And now take the bar | and make it this big.", two hands raised to
// the chest, palms facing each other, the stroke on "this big". The poses are set by hand within the joint
// limits (no IK); the speech is a buzz per word.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "avatar/glb.h"
#include "avatar/viewer.h"
#include "body/pose.h"
#include "common/error.h"
#include "io/atomic_file.h"
#include "io/wav.h"

namespace {

using namespace coverbal;
using body::Quat;
using body::Skeleton;
using body::Vec3;
using json = nlohmann::ordered_json;

constexpr float kFps = 60.0f;
constexpr float kDuration = 4.0f;

struct Word {
  const char* text;
  float start, end;
  int chunk;
};
const Word kWords[] = {{"And", 0.15f, 0.32f, 0},  {"now", 0.34f, 0.58f, 0}, {"take", 0.62f, 0.86f, 0},
                       {"the", 0.88f, 0.98f, 0},  {"bar", 1.0f, 1.35f, 0},  {"and", 1.75f, 1.9f, 1},
                       {"make", 1.92f, 2.12f, 1}, {"it", 2.14f, 2.25f, 1},  {"this", 2.3f, 2.58f, 1},
                       {"big.", 2.62f, 2.95f, 1}};
constexpr float kPrep = 1.7f, kStroke = 2.3f, kStrokeEnd = 2.95f, kHoldEnd = 3.1f, kRetractEnd = 3.8f;

// The arm pose that raises the upper arm forward by `raise_deg` and out by `out_deg`, bends the elbow by
// `elbow_deg` and turns the hand so its fingers point forward (+z) with the palm towards the midline:
// Figure 2's flat hands (DirA, palm DirL).
void arm_pose(const Skeleton& s, const char side, float raise_deg, float out_deg, float elbow_deg,
              std::vector<Quat>& local) {
  const std::string p(1, side);
  const int sh = s.require(p + "_shoulder"), el = s.require(p + "_elbow"), wr = s.require(p + "_wrist");
  const float out = (side == 'r' ? -out_deg : out_deg) * body::kDegToRad;
  local[sh] = s.clamp(sh, body::axis_angle(Vec3::UnitZ(), out) *
                              body::axis_angle(Vec3::UnitX(), -raise_deg * body::kDegToRad));
  local[el] = s.clamp(el, s.hinge(el).rotation(elbow_deg * body::kDegToRad));
  const Quat target = body::axis_angle(Vec3::UnitX(), -90.0f * body::kDegToRad);
  local[wr] = s.clamp(wr, (local[sh] * local[el]).conjugate() * target);
  for (const char* f : {"index", "middle", "ring", "pinky", "thumb"}) {
    for (int k = 1; k <= 3; ++k) local[s.require(p + "_" + f + std::to_string(k))] = Quat::Identity();
  }
}

// Fingers relaxed at rest: a little curl at every knuckle, towards the palm.
void relaxed_hands(const Skeleton& s, std::vector<Quat>& local) {
  for (const char side : {'l', 'r'}) {
    const float sign = side == 'r' ? 1.0f : -1.0f;
    for (const char* f : {"index", "middle", "ring", "pinky"}) {
      for (int k = 1; k <= 3; ++k) {
        const int j = s.require(std::string(1, side) + "_" + f + std::to_string(k));
        const float deg = k == 1 ? 12.0f : (k == 2 ? 22.0f : 12.0f);
        local[j] = s.clamp(j, body::axis_angle(Vec3::UnitZ(), sign * deg * body::kDegToRad));
      }
    }
  }
}

float smooth(float x) {
  x = std::clamp(x, 0.0f, 1.0f);
  return x * x * x * (10.0f + x * (-15.0f + 6.0f * x));  // minimum jerk
}

std::vector<Quat> blend(const std::vector<Quat>& a, const std::vector<Quat>& b, float t) {
  std::vector<Quat> out(a.size());
  for (std::size_t j = 0; j < a.size(); ++j) out[j] = a[j].slerp(t, b[j]);
  return out;
}

void write_wav(const std::filesystem::path& path) {
  const int rate = 22050;
  const int n = static_cast<int>(kDuration * rate);
  std::vector<std::int16_t> samples(n, 0);
  for (const Word& w : kWords) {
    for (int i = static_cast<int>(w.start * rate); i < static_cast<int>(w.end * rate) && i < n; ++i) {
      const float t = static_cast<float>(i) / rate;
      const float env = std::sin(body::kPi * (t - w.start) / (w.end - w.start));
      float v = 0;
      for (int h = 1; h <= 6; ++h) v += std::sin(2.0f * body::kPi * 130.0f * h * t) / static_cast<float>(h);
      samples[i] = static_cast<std::int16_t>(6000.0f * env * v);
    }
  }
  io::write_wav(path, samples, rate);
}

int run(const std::filesystem::path& out) {
  const Skeleton& s = Skeleton::standard();
  const int n = s.size();
  std::vector<Quat> rest(n, Quat::Identity());
  relaxed_hands(s, rest);
  std::vector<Quat> a = rest, b = rest;
  // Hands at the chest, right of centre and mirrored left, then drawn a little apart ("this big").
  for (const char side : {'r', 'l'}) {
    arm_pose(s, side, 30.0f, 12.0f, 72.0f, a);
    arm_pose(s, side, 32.0f, 22.0f, 70.0f, b);
  }

  const int jaw = s.require("temporomandibular");
  const int frames = static_cast<int>(kDuration * kFps) + 1;
  io::MotionClip motion;
  motion.fps = kFps;
  motion.joint_count = n;
  io::FaceClip face;
  face.fps = kFps;
  face.channels = {"viseme_aa", "viseme_E", "viseme_oh", "viseme_PP", "blink", "brow_up", "happy"};
  const int visemes[] = {0, 1, 2, 3};
  std::vector<body::Transform> model(n);
  json right = json::array(), left = json::array();
  Vec3 last_r, last_l;
  const int rw = s.require("r_wrist"), lw = s.require("l_wrist");
  for (int f = 0; f < frames; ++f) {
    const float t = static_cast<float>(f) / kFps;
    std::vector<Quat> pose;
    if (t < kPrep) {
      pose = rest;
    } else if (t < kStroke) {
      pose = blend(rest, a, smooth((t - kPrep) / (kStroke - kPrep)));
    } else if (t < kStrokeEnd) {
      pose = blend(a, b, smooth((t - kStroke) / (kStrokeEnd - kStroke)));
    } else if (t < kHoldEnd) {
      pose = b;
    } else {
      pose = blend(b, rest, smooth((t - kHoldEnd) / (kRetractEnd - kHoldEnd)));
    }
    std::array<float, 7> w{};
    float open = 0;
    for (std::size_t i = 0; i < std::size(kWords); ++i) {
      const Word& word = kWords[i];
      if (t < word.start || t > word.end) continue;
      const float env = std::sin(body::kPi * (t - word.start) / (word.end - word.start));
      w[visemes[i % 4]] = env;
      open = env;
    }
    pose[jaw] = s.clamp(jaw, s.hinge(jaw).rotation(open * 9.0f * body::kDegToRad));
    for (int j = 0; j < n; ++j) pose[j] = s.clamp(j, pose[j]);
    w[4] =
        std::max(0.0f, 1.0f - std::abs(t - 0.9f) / 0.07f) + std::max(0.0f, 1.0f - std::abs(t - 3.5f) / 0.07f);
    w[5] = t > 2.25f && t < 2.85f ? std::sin(body::kPi * (t - 2.25f) / 0.6f) : 0.0f;
    w[6] = 0.25f;
    if (body::worst_violation(s, pose).radians > 1e-4f)
      throw Error("fixture: a pose outside the joint limits");
    motion.local_rotations.insert(motion.local_rotations.end(), pose.begin(), pose.end());
    motion.root_translations.push_back(Vec3::Zero());
    face.weights.insert(face.weights.end(), w.begin(), w.end());
    body::local_to_model(s, pose, Vec3::Zero(), model);
    const Vec3 pr = model[rw].translation, pl = model[lw].translation;
    right.push_back(f == 0 ? 0.0 : std::round((pr - last_r).norm() * kFps * 1e4) / 1e4);
    left.push_back(f == 0 ? 0.0 : std::round((pl - last_l).norm() * kFps * 1e4) / 1e4);
    last_r = pr;
    last_l = pl;
  }

  json words = json::array();
  for (const Word& w : kWords)
    words.push_back({{"text", w.text}, {"start", w.start}, {"end", w.end}, {"chunk", w.chunk}});
  json timeline = {
      {"fps", kFps},
      {"duration", kDuration},
      {"words", words},
      {"marks", {{"t1", 1.35}, {"t2", kStroke}, {"t3", kStrokeEnd}}},
      {"chunks", json::array({{{"index", 0},
                               {"speech", {{"start", 0.15}, {"end", 1.35}}},
                               {"nucleus", 1.0},
                               {"states", json::array({{{"state", "InPrep"}, {"t", 0.0}},
                                                       {{"state", "InExec"}, {"t", 0.15}},
                                                       {{"state", "Done"}, {"t", 1.4}}})}},
                              {{"index", 1},
                               {"speech", {{"start", 1.75}, {"end", 2.95}}},
                               {"nucleus", 2.3},
                               {"states", json::array({{{"state", "InPrep"}, {"t", 0.2}},
                                                       {{"state", "InExec"}, {"t", kPrep}},
                                                       {{"state", "Subsiding"}, {"t", kStrokeEnd}},
                                                       {{"state", "Done"}, {"t", kRetractEnd}}})}}})},
      {"gestures",
       json::array(
           {{{"id", "gesture_1"},
             {"chunk", 1},
             {"arms", {"right_arm", "left_arm"}},
             {"affiliate", {{"start", kStroke}, {"end", kStrokeEnd}, {"focus", 2.3}}},
             {"phases", json::array({{{"type", "preparation"}, {"start", kPrep}, {"end", kStroke}},
                                     {{"type", "stroke"}, {"start", kStroke}, {"end", kStrokeEnd}},
                                     {{"type", "hold"}, {"start", kStrokeEnd}, {"end", kHoldEnd}},
                                     {{"type", "retraction"}, {"start", kHoldEnd}, {"end", kRetractEnd}}})},
             {"breakpoints", json::array()},
             {"transition", "rest"}}})},
      {"visemes", json::array()},
      {"accents", json::array({{{"word", "this"}, {"t", 2.3}}})},
      {"wrist_speed", {{"fps", kFps}, {"right", right}, {"left", left}}},
  };
  std::filesystem::create_directories(out);
  avatar::write_glb(out / "animation.glb", s, motion, face);
  write_wav(out / "speech.wav");
  io::write_file_atomically(out / "timeline.json", timeline.dump(1));
  avatar::write_viewer(out);
  std::cout << "wrote " << out.string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: coverbal_viewer_fixture OUTDIR\n";
    return 2;
  }
  try {
    return run(argv[1]);
  } catch (const std::exception& e) {
    std::cerr << "coverbal_viewer_fixture: " << e.what() << "\n";
    return 3;
  }
}
