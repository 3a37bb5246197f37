// coverbal eval: statistics of motion whose numbers are known in closed form, and the command on a render.
#include "eval/render_eval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../cli/run.h"
#include "../support/builtin.h"
#include "body/math.h"
#include "common/error.h"
#include "io/bvh.h"

namespace coverbal::eval {
namespace {

namespace fs = std::filesystem;
using body::Quat;
using body::Vec3;

constexpr double kFps = 60.0;
constexpr int kFrames = 121;  // two seconds

// A timeline with one chunk speaking from `speech_start` to the end, an accent and a gesture whose stroke
// spans it.
std::string timeline(double speech_start) {
  nlohmann::json t;
  t["chunks"] = {{{"index", 0}, {"speech", {{"start", speech_start}, {"end", 2.0}}}}};
  t["accents"] = {{{"start", 0.9}, {"end", 1.1}, {"nucleus", true}}};
  t["gestures"] = {{{"id", "g1"},
                    {"affiliate", {{"start", 0.8}, {"end", 1.2}}},
                    {"phases",
                     {{{"type", "preparation"}, {"start", 0.2}, {"end", 0.7}},
                      {{"type", "stroke"}, {"start", 0.7}, {"end", 1.3}}}}}};
  return t.dump();
}

// The built-in skeleton written as BVH and read back, its joints turned by `pose(f, local)`.
template <class Pose>
io::BvhFile clip(Pose pose) {
  const body::Skeleton& s = builtin::skeleton();
  io::MotionClip c;
  c.fps = static_cast<float>(kFps);
  c.joint_count = s.size();
  for (int f = 0; f < kFrames; ++f) {
    std::vector<Quat> local(static_cast<std::size_t>(s.size()), Quat::Identity());
    pose(f, local);
    c.local_rotations.insert(c.local_rotations.end(), local.begin(), local.end());
    c.root_translations.push_back(Vec3::Zero());
  }
  return io::parse_bvh(io::bvh_text(s, c));
}

TEST(Eval, AWristOnACircleHasItsSpeedAccelerationAndJerk) {
  // The right arm turned about the shoulder at a constant rate: the wrist runs on a circle of radius r at
  // omega r, its acceleration omega^2 r, its jerk omega^3 r. The other joints still: the left wrist is still,
  // and no frame is frozen (the shoulder turns in each).
  const body::Skeleton& s = builtin::skeleton();
  const int shoulder = s.require("r_shoulder");
  const double omega = 1.5;  // rad/s
  const Vec3 axis = Vec3::UnitX();
  const io::BvhFile bvh = clip([&](int f, std::vector<Quat>& local) {
    local[shoulder] = body::axis_angle(axis, static_cast<float>(omega * f / kFps));
  });
  const RenderEvaluation e = evaluate_render(bvh, timeline(0.0));
  const Vec3 arm = s.rest_positions()[s.require("r_wrist")] - s.rest_positions()[shoulder];
  const double r = (arm - axis * axis.dot(arm)).norm();
  ASSERT_EQ(e.wrists.size(), 2u);
  EXPECT_EQ(e.frames, kFrames);
  EXPECT_EQ(e.fps, kFps);
  EXPECT_NEAR(e.duration, 2.0, 1e-9);
  const WristMotion& right = e.wrists[0];
  EXPECT_EQ(right.joint, "r_wrist");
  // Finite differences of a circle: chords, a few parts in 10^4 short of the arc.
  EXPECT_NEAR(right.speed.median, omega * r, 1e-3 * omega * r);
  EXPECT_NEAR(right.acceleration.median, omega * omega * r, 5e-3 * omega * omega * r);
  EXPECT_NEAR(right.jerk.median, omega * omega * omega * r, 0.05 * omega * omega * omega * r);
  EXPECT_EQ(right.speed.count, kFrames - 1);
  EXPECT_LT(e.wrists[1].speed.max, 1e-4);
  EXPECT_EQ(e.frozen_frames, 0);
  EXPECT_NEAR(e.head_degrees_per_speech_second, 0.0, 1e-6);
}

TEST(Eval, HeadMotionCountsSpeechOnlyAndStillFramesAreFrozen) {
  // The head turns at 20 deg/s during the first second only; speech runs from 0.5 s to 2 s: 10 degrees in
  // 1.5 s of speech. The second second is frozen.
  const body::Skeleton& s = builtin::skeleton();
  const int head = s.require("skullbase");
  const io::BvhFile bvh = clip([&](int f, std::vector<Quat>& local) {
    const double t = std::min(static_cast<double>(f) / kFps, 1.0);
    local[head] = body::axis_angle(Vec3::UnitY(), static_cast<float>(20.0 * body::kDegToRad * t));
  });
  const RenderEvaluation e = evaluate_render(bvh, timeline(0.5));
  EXPECT_NEAR(e.speech_seconds, 1.5, 1e-9);
  EXPECT_NEAR(e.head_degrees_per_speech_second, 10.0 / 1.5, 0.02);
  EXPECT_EQ(e.frozen_frames, 60);
  EXPECT_NEAR(e.frozen_fraction, 0.5, 1e-9);
}

TEST(Eval, TheStrokesSpeedPeakIsFoundAndSetAgainstTheAccent) {
  // The right arm swings with its speed peaking at 1.0 s (a minimum-jerk sweep from 0.7 to 1.3 s): the
  // peak sits in the accent (0.9 - 1.1 s), 0.1 s after its start; the stroke starts 0.1 s before its
  // affiliate.
  const body::Skeleton& s = builtin::skeleton();
  const int shoulder = s.require("r_shoulder");
  const io::BvhFile bvh = clip([&](int f, std::vector<Quat>& local) {
    const double u = std::clamp((static_cast<double>(f) / kFps - 0.7) / 0.6, 0.0, 1.0);
    const double ease = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
    local[shoulder] = body::axis_angle(Vec3::UnitX(), static_cast<float>(0.8 * ease));
  });
  const RenderEvaluation e = evaluate_render(bvh, timeline(0.0));
  ASSERT_EQ(e.strokes.size(), 1u);
  const StrokeTiming& st = e.strokes[0];
  EXPECT_EQ(st.gesture, "g1");
  EXPECT_NEAR(st.onset_to_affiliate, -0.1, 1e-9);
  EXPECT_NEAR(st.speed_peak, 1.0, 1.0 / kFps);  // speeds are between frames
  EXPECT_TRUE(st.peak_on_accent);
  EXPECT_NEAR(st.peak_to_accent, 0.1, 1.0 / kFps);
  const nlohmann::ordered_json j = to_json(e);
  EXPECT_EQ(j["strokes"][0]["gesture"], "g1");
  EXPECT_TRUE(j["strokes"][0]["peak_on_accent"].get<bool>());
}

TEST(Eval, WhatIsMissingIsNamed) {
  const io::BvhFile bvh = clip([](int, std::vector<Quat>&) {});
  nlohmann::json t = nlohmann::json::parse(timeline(0.0));
  t["gestures"][0]["phases"][1].erase("end");
  try {
    evaluate_render(bvh, t.dump(), "out/timeline.json");
    ADD_FAILURE() << "accepted a stroke without an end";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("out/timeline.json: gestures[0].phases[1].end: missing"),
              std::string::npos)
        << e.what();
  }
  io::BvhFile short_clip = bvh;
  short_clip.motion.local_rotations.resize(static_cast<std::size_t>(3 * bvh.motion.joint_count));
  EXPECT_THROW(evaluate_render(short_clip, timeline(0.0)), Error);
}

TEST(Eval, TheCommandMeasuresARenderAndWritesEvalJson) {
  const fs::path dir = fs::temp_directory_path() / ("coverbal-eval-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto render = test::run_coverbal("render " + std::string(COVERBAL_SOURCE_DIR) +
                                         "/examples/figure2.xml -o " + dir.string());
  ASSERT_EQ(render.status, 0) << render.out;
  const auto r = test::run_coverbal("eval " + dir.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("frozen frames"), std::string::npos) << r.out;
  std::ifstream in(dir / "eval.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_GT(j["wrists"]["r_wrist"]["speed"]["max"].get<double>(), 0.5);
  ASSERT_EQ(j["strokes"].size(), 1u);
  // Figure 2: the stroke starts on its affiliate ("this"), its speed peak on the nucleus's accent.
  EXPECT_NEAR(j["strokes"][0]["onset_to_affiliate"].get<double>(), 0.0, 0.05);
  EXPECT_TRUE(j["strokes"][0]["peak_on_accent"].get<bool>());
  const auto json = test::run_coverbal("eval " + dir.string() + " --json");
  EXPECT_EQ(json.status, 0);
  EXPECT_EQ(nlohmann::json::parse(json.out), j);
  // Bad input: a folder without a render, a broken timeline; nothing written.
  const fs::path empty = dir / "empty";
  fs::create_directories(empty);
  const auto none = test::run_coverbal("eval " + empty.string());
  EXPECT_EQ(none.status, 1);
  EXPECT_NE(none.out.find("animation.bvh: error: cannot read it"), std::string::npos) << none.out;
  EXPECT_FALSE(fs::exists(empty / "eval.json"));
  fs::copy_file(dir / "animation.bvh", empty / "animation.bvh");
  std::ofstream(empty / "timeline.json") << "{\"chunks\": [";
  const auto broken = test::run_coverbal("eval " + empty.string());
  EXPECT_EQ(broken.status, 1);
  EXPECT_NE(broken.out.find("timeline.json"), std::string::npos) << broken.out;
  EXPECT_NE(broken.out.find("error"), std::string::npos) << broken.out;
  EXPECT_FALSE(fs::exists(empty / "eval.json"));
  EXPECT_EQ(test::run_coverbal("eval").status, 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace coverbal::eval
