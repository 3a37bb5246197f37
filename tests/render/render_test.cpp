// `coverbal render` end to end: each example rendered once by the command (as a user runs it), then its
// outputs checked — synchrony, phases, states, pauses, continuity, holds, lengths, the hand's place — from
// the files alone (speech.wav, animation.bvh, timeline.json), plus determinism and bad input.
#include "render/render.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/builtin.h"
#include "../support/bvh_channels.h"
#include "../support/rendered.h"
#include "body/pose.h"
#include "io/bvh.h"
#include "io/wav.h"
#include "murml/reader.h"
#include "murml/resolver.h"
#include "run.h"

namespace coverbal {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using test::Rendered;
using test::slurp;

fs::path example(const std::string& name) {
  return fs::path(COVERBAL_SOURCE_DIR) / "examples" / (name + ".xml");
}

const fs::path& scratch() { return test::scratch("coverbal-render-test"); }

// One render per example, shared by the tests.
const Rendered& rendered(const std::string& name) {
  static std::map<std::string, Rendered> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  const std::string voice = name.size() > 3 && name.substr(name.size() - 3) == "_de" ? "de" : "en";
  Rendered r = test::render(example(name), scratch() / name, "--voice " + voice + " -q");
  EXPECT_EQ(r.run.status, 0) << r.run.out;
  return cache.emplace(name, std::move(r)).first->second;
}

const std::vector<std::string> kExamples = {
    "figure2", "circle", "shape_de", "early_affiliate", "quick_succession", "symmetric_dynamic", "pointing"};

double frame_time(const Rendered& r) { return r.frame_time(); }

const json* phase(const json& g, const std::string& type) {
  for (const auto& p : g["phases"]) {
    if (p["type"] == type) return &p;
  }
  return nullptr;
}

class Render : public testing::TestWithParam<std::string> {};

TEST_P(Render, TheStrokeMeetsItsAffiliateOrNucleusWithinOneFrame) {
  const Rendered& r = rendered(GetParam());
  const double frame = frame_time(r);
  for (const auto& g : r.timeline["gestures"]) {
    const json* stroke = phase(g, "stroke");
    ASSERT_TRUE(stroke) << g["id"];
    const double onset = (*stroke)["start"].get<double>();
    if (!g["affiliate"]["focus"].is_null()) {
      const auto& chunk = r.timeline["chunks"][g["chunk"].get<int>()];
      ASSERT_FALSE(chunk["nucleus"].is_null());
      EXPECT_NEAR(onset, chunk["nucleus"].get<double>(), frame) << g["id"];
      // The nucleus lies in the focus word.
      bool inside = false;
      for (const auto& w : r.timeline["words"]) {
        if (w["chunk"] == g["chunk"] && w["start"].get<double>() <= chunk["nucleus"].get<double>() + 1e-6 &&
            chunk["nucleus"].get<double>() < w["end"].get<double>()) {
          inside = w["text"].get<std::string>().find(g["affiliate"]["focus"].get<std::string>()) !=
                   std::string::npos;
        }
      }
      EXPECT_TRUE(inside) << g["id"];
    } else {
      EXPECT_NEAR(onset, g["affiliate"]["start"].get<double>() - 0.3, frame) << g["id"];
    }
  }
}

// The BVH's Euler curves are continuous (each frame's triple the one nearest the frame before): no channel
// jumps by 180 or 360 degrees from one frame to the next, as the principal triple does where an elbow's
// flexion passes 90 degrees. At 60 fps no joint turns 30 degrees in a frame.
TEST_P(Render, TheBvhCurvesDoNotJump) {
  const Rendered& r = rendered(GetParam());
  EXPECT_LT(test::largest_rotation_step(test::rotation_channels(r.bvh_text)), 30.0);
}

TEST_P(Render, StrokeAndHoldCoverTheAffiliate) {
  const Rendered& r = rendered(GetParam());
  for (const auto& g : r.timeline["gestures"]) {
    const json* stroke = phase(g, "stroke");
    const json* hold = phase(g, "hold");
    ASSERT_TRUE(stroke);
    const double end = hold ? (*hold)["end"].get<double>() : (*stroke)["end"].get<double>();
    EXPECT_LE((*stroke)["start"].get<double>(),
              g["affiliate"]["start"].get<double>() + 1e-6 + (g["affiliate"]["focus"].is_null() ? 0.0 : 0.5));
    EXPECT_GE(end, g["affiliate"]["end"].get<double>() - 1e-6) << g["id"];
  }
}

TEST_P(Render, PhasesOfOneArmNeverOverlapAndComeInOrder) {
  const Rendered& r = rendered(GetParam());
  for (const std::string arm : {"right_arm", "left_arm"}) {
    std::vector<std::pair<double, double>> spans;
    for (const auto& g : r.timeline["gestures"]) {
      bool uses = false;
      for (const auto& a : g["arms"]) uses = uses || a == arm;
      if (!uses) continue;
      double last_end = -1.0;
      static const std::vector<std::string> order = {"preparation", "stroke", "hold", "retraction"};
      int last = -1;
      for (const auto& p : g["phases"]) {
        const int k = static_cast<int>(std::find(order.begin(), order.end(), p["type"]) - order.begin());
        EXPECT_GT(k, last) << g["id"] << " " << p["type"];
        last = k;
        EXPECT_GE(p["start"].get<double>(), last_end - 1e-6);
        EXPECT_GE(p["end"].get<double>(), p["start"].get<double>());
        last_end = p["end"].get<double>();
        spans.push_back({p["start"].get<double>(), p["end"].get<double>()});
      }
    }
    std::sort(spans.begin(), spans.end());
    for (std::size_t k = 1; k < spans.size(); ++k)
      EXPECT_GE(spans[k].first, spans[k - 1].second - 1e-6) << arm;
  }
}

TEST_P(Render, EveryChunkPassesEveryStateInOrder) {
  const Rendered& r = rendered(GetParam());
  static const std::vector<std::string> order = {"InPrep", "Pending",   "Lurking",
                                                 "InExec", "Subsiding", "Done"};
  for (const auto& c : r.timeline["chunks"]) {
    std::vector<std::string> seen;
    double t = -1.0;
    for (const auto& s : c["states"]) {
      seen.push_back(s["state"]);
      EXPECT_GE(s["t"].get<double>(), t - 1e-9);
      t = s["t"].get<double>();
    }
    // Subsiding only when a gesture of the chunk was still moving when speech and strokes were over.
    std::vector<std::string> expected = order;
    if (std::find(seen.begin(), seen.end(), "Subsiding") == seen.end()) expected.erase(expected.begin() + 4);
    EXPECT_EQ(seen, expected) << "chunk " << c["index"];
  }
}

TEST_P(Render, ThePauseIsStretchedExactlyWhenAPreparationNeedsIt) {
  const Rendered& r = rendered(GetParam());
  const auto& chunks = r.timeline["chunks"];
  for (std::size_t k = 1; k < chunks.size(); ++k) {
    const auto& c = chunks[k];
    const double stretch = c["pause_stretch"].get<double>();
    EXPECT_NEAR(c["pause_before"].get<double>(), 0.25 + stretch, 1e-5);
    // A stretched pause: some gesture of the chunk began preparing the moment the chunk could start (it
    // lurked), and its stroke still only just meets its synchrony point.
    double lurk = 0.0;
    for (const auto& s : c["states"]) {
      if (s["state"] == "Lurking") lurk = s["t"].get<double>();
    }
    bool needed = false;
    for (const auto& g : r.timeline["gestures"]) {
      if (g["chunk"] != c["index"]) continue;
      const json* prep = phase(g, "preparation");
      if (prep && std::abs((*prep)["start"].get<double>() - lurk) < frame_time(r) + 1e-6) needed = true;
    }
    EXPECT_EQ(stretch > 1e-6, needed) << "chunk " << k << " stretch " << stretch;
  }
}

TEST_P(Render, WristVelocityIsContinuous) {
  const Rendered& r = rendered(GetParam());
  const double dt = frame_time(r);
  for (const auto* track : {&r.right, &r.left}) {
    const auto& p = *track;
    double worst = 0.0;
    for (std::size_t f = 2; f < p.size(); ++f) {
      const body::Vec3 v1 = (p[f - 1] - p[f - 2]) / dt, v2 = (p[f] - p[f - 1]) / dt;
      worst = std::max(worst, static_cast<double>((v2 - v1).norm()) / dt);
    }
    // No velocity jump: the change per frame stays within what human arm acceleration allows (< 40 m/s^2).
    EXPECT_LT(worst, 40.0) << GetParam();
  }
}

TEST_P(Render, HandsAreStillDuringHolds) {
  const Rendered& r = rendered(GetParam());
  const double fps = r.timeline["fps"].get<double>();
  for (const auto& g : r.timeline["gestures"]) {
    const json* hold = phase(g, "hold");
    if (!hold) continue;
    for (const auto& arm : g["arms"]) {
      const auto& p = arm == "right_arm" ? r.right : r.left;
      const int a = static_cast<int>(std::ceil((*hold)["start"].get<double>() * fps)) + 1;
      const int b = static_cast<int>(std::floor((*hold)["end"].get<double>() * fps)) - 1;
      for (int f = a + 1; f <= b && f < static_cast<int>(p.size()); ++f) {
        EXPECT_LT((p[f] - p[f - 1]).norm() * fps, 0.01) << g["id"] << " frame " << f;
      }
    }
  }
}

TEST_P(Render, LengthsAgree) {
  const Rendered& r = rendered(GetParam());
  const double duration = r.timeline["duration"].get<double>();
  const double fps = r.timeline["fps"].get<double>();
  EXPECT_EQ(r.bvh.motion.frame_count(), static_cast<int>(std::lround(duration * fps)));
  // The WAV as long as the frames (frame f at f / fps: the frames cover frames / fps seconds).
  EXPECT_EQ(static_cast<long>(r.wav.samples.size()),
            std::lround(r.bvh.motion.frame_count() / fps * r.wav.sample_rate));
  EXPECT_NEAR(duration, r.bvh.motion.frame_count() / fps, 1e-6);
  EXPECT_EQ(r.wav.channels, 1);
  EXPECT_EQ(r.timeline["wrist_speed"]["right"].size(), static_cast<std::size_t>(r.bvh.motion.frame_count()));
  // Every word of the timeline is heard: the audio is not silent there.
  for (const auto& w : r.timeline["words"]) {
    const long a = std::lround(w["start"].get<double>() * r.wav.sample_rate);
    const long b = std::lround(w["end"].get<double>() * r.wav.sample_rate);
    int peak = 0;
    for (long k = a; k < b && k < static_cast<long>(r.wav.samples.size()); ++k)
      peak = std::max(peak, std::abs(int(r.wav.samples[k])));
    EXPECT_GT(peak, 1000) << w["text"];
  }
}

TEST_P(Render, NoPoseViolatesAJointLimit) {
  const Rendered& r = rendered(GetParam());
  const body::Skeleton& s = builtin::skeleton();
  for (std::size_t f = 0; f < r.local.size(); ++f) {
    const auto v = body::worst_violation(s, r.local[f]);
    ASSERT_LE(v.radians, 1e-3f) << "frame " << f << " " << (v.joint >= 0 ? s.name(v.joint) : "");
  }
}

TEST_P(Render, TheHandIsAtTheStrokeWhereTheMurmlPutIt) {
  const Rendered& r = rendered(GetParam());
  auto read = murml::parse_file(example(GetParam()), builtin::vocabulary());
  ASSERT_TRUE(read.ok());
  const auto resolved = murml::resolve(read.utterance, builtin::body_vocabulary());
  const double fps = r.timeline["fps"].get<double>();
  for (const auto& g : r.timeline["gestures"]) {
    const murml::ResolvedGesture* rg = nullptr;
    for (const auto& x : resolved.gestures) {
      if ((x.id.empty() ? x.behavior_id : x.id) == g["id"]) rg = &x;
    }
    ASSERT_TRUE(rg);
    const json* stroke = phase(g, "stroke");
    const int f = static_cast<int>(std::lround((*stroke)["start"].get<double>() * fps));
    for (const auto& c : rg->constraints) {
      if (c.slot != spec::Slot::kHandLocation || c.locations.empty()) continue;
      const auto& seg = c.locations.front();
      const body::Vec3 want = c.dynamic ? (seg.has_start ? seg.start : seg.end) : seg.end;
      const auto& p = c.part == murml::Part::kRightArm ? r.right : r.left;
      ASSERT_LT(f, static_cast<int>(p.size()));
      EXPECT_LT((p[f] - want).norm(), 0.005f) << g["id"] << " " << murml::part_name(c.part);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, Render, testing::ValuesIn(kExamples));

TEST(RenderFigure2, TwoChunksTheGestureInTheSecondAtTheNucleus) {
  const Rendered& r = rendered("figure2");
  const auto& tl = r.timeline;
  ASSERT_EQ(tl["chunks"].size(), 2u);
  ASSERT_EQ(tl["gestures"].size(), 1u);
  const auto& g = tl["gestures"][0];
  EXPECT_EQ(g["chunk"], 1);
  EXPECT_EQ(g["arms"], json::array({"right_arm", "left_arm"}));
  EXPECT_EQ(g["affiliate"]["focus"], "this");
  // t1 after "bar", t2 before "this", t3 after "big".
  const auto& w = tl["words"];
  EXPECT_NEAR(tl["marks"]["t1"].get<double>(), w[4]["end"].get<double>(), 0.03);
  EXPECT_LE(tl["marks"]["t2"].get<double>(), w[8]["start"].get<double>() + 1e-6);
  EXPECT_NEAR(tl["marks"]["t3"].get<double>(), w[9]["end"].get<double>(), 0.03);
  // The two hands mirror each other at the stroke: palms facing each other.
  const body::Skeleton& s = builtin::skeleton();
  const int f = static_cast<int>(std::lround(phase(g, "stroke")->at("end").get<double>() * 60));
  EXPECT_NEAR(r.right[f].x(), -r.left[f].x(), 0.01f);
  EXPECT_NEAR(r.right[f].y(), r.left[f].y(), 0.01f);
  std::vector<body::Transform> model(s.size());
  body::local_to_model(s, r.local[f], body::Vec3::Zero(), model);
  const body::Vec3 right_palm = model[s.require("r_wrist")].rotation * body::Vec3(1, 0, 0);
  const body::Vec3 left_palm = model[s.require("l_wrist")].rotation * body::Vec3(-1, 0, 0);
  EXPECT_GT(right_palm.x(), 0.9f);  // the right palm faces left
  EXPECT_LT(left_palm.x(), -0.9f);  // the left palm faces right
  const body::Vec3 fingers = model[s.require("r_wrist")].rotation * body::Vec3(0, -1, 0);
  EXPECT_GT(fingers.z(), 0.9f);  // extended fingers away from the body
}

TEST(RenderExamples, EarlyAffiliateStretchesThePauseAndPreparesBeforeSpeech) {
  const Rendered& r = rendered("early_affiliate");
  const auto& c = r.timeline["chunks"][1];
  EXPECT_GT(c["pause_stretch"].get<double>(), 0.3);
  const auto& g = r.timeline["gestures"][1];
  EXPECT_LT(phase(g, "preparation")->at("start").get<double>(), c["speech"]["start"].get<double>() - 0.3);
}

TEST(RenderExamples, QuickSuccessionCoarticulates) {
  const Rendered& r = rendered("quick_succession");
  const auto& g = r.timeline["gestures"];
  ASSERT_EQ(g.size(), 3u);
  // The next preparation due within the threshold: no retraction, the preparation starts at the hold's end.
  EXPECT_EQ(g[0]["transition"], "direct");
  EXPECT_EQ(phase(g[0], "retraction"), nullptr);
  EXPECT_NEAR(phase(g[1], "preparation")->at("start").get<double>(),
              phase(g[0], "hold")->at("end").get<double>(), 1e-6);
  // The next chunk's preparation takes over the retraction in mid-movement (the hand still moving).
  EXPECT_EQ(g[1]["transition"], "direct");
  const double cut = phase(g[1], "retraction")->at("end").get<double>();
  EXPECT_NEAR(phase(g[2], "preparation")->at("start").get<double>(), cut, 1e-6);
  const auto& v = r.timeline["wrist_speed"]["right"];
  EXPECT_GT(v[static_cast<int>(std::lround(cut * 60))].get<double>(), 0.05);
  EXPECT_EQ(g[2]["transition"], "rest");
  for (const auto& x : g) EXPECT_EQ(x["stroke_delay"].get<double>(), 0.0);
}

TEST(RenderCommand, AGestureThatCannotBePreparedInTimeWaitsWithAWarning) {
  // Two gestures on one arm whose affiliates follow each other too closely: the later one waits.
  const fs::path in = scratch() / "crowded.xml";
  std::ofstream(in) << R"xml(<definition><utterance><specification>
    Put <time id="a"/> this <time id="b"/> <time id="c"/> here. <time id="d"/></specification>
  <behaviorspec id="one"><gesture><affiliate onset="a" end="b"/><constraints><parallel>
    <static scope="right_arm" slot="HandLocation" value="LocHip LocCenterRight LocNorm"/></parallel></constraints></gesture></behaviorspec>
  <behaviorspec id="two"><gesture><affiliate onset="c" end="d"/><constraints><parallel>
    <static scope="right_arm" slot="HandLocation" value="LocAboveHead LocPeripheryRight LocFar"/></parallel></constraints></gesture></behaviorspec>
</utterance></definition>)xml";
  const fs::path out = scratch() / "crowded";
  const auto r = test::run_coverbal("render " + in.string() + " -o " + out.string() + " -q");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("warning: gesture 'two'"), std::string::npos) << r.out;
  const json tl = json::parse(slurp(out / "timeline.json"));
  EXPECT_GT(tl["gestures"][1]["stroke_delay"].get<double>(), 0.05);
  // Waiting, the phases of the arm still do not overlap and the hand never moves impossibly fast.
  EXPECT_GE(phase(tl["gestures"][1], "preparation")->at("start").get<double>(),
            phase(tl["gestures"][0], "hold")->at("end").get<double>() - 1e-6);
  for (const auto& v : tl["wrist_speed"]["right"]) EXPECT_LT(v.get<double>(), 4.0);
}

TEST(RenderExamples, TheCircleHasThreeSpeedPeaks) {
  const Rendered& r = rendered("circle");
  const auto& g = r.timeline["gestures"][0];
  const double a = phase(g, "stroke")->at("start").get<double>(),
               b = phase(g, "stroke")->at("end").get<double>();
  const auto& v = r.timeline["wrist_speed"]["right"];
  int peaks = 0;
  const int fa = static_cast<int>(a * 60) + 1, fb = static_cast<int>(b * 60) - 1;
  for (int f = fa + 1; f < fb; ++f) {
    if (v[f] > v[f - 1] && v[f] >= v[f + 1] && v[f].get<double>() > 0.05) ++peaks;
  }
  EXPECT_EQ(peaks, 3);
}

TEST(RenderExamples, TheGermanExampleSpeaksGerman) {
  const Rendered& r = rendered("shape_de");
  EXPECT_EQ(r.timeline["chunks"].size(), 3u);
  EXPECT_EQ(r.timeline["gestures"].size(), 3u);
  bool umlaut = false;
  for (const auto& w : r.timeline["words"]) umlaut = umlaut || w["text"] == "schräg";
  EXPECT_TRUE(umlaut);
}

// The corpus's ACE-style utterances time their gestures in seconds: every one is performed with its stroke at
// the timing's onset (unless its arm was busy: then it waits, with a warning), within the limits.
TEST(RenderCorpus, GesturesTimedInSecondsAreHonoured) {
  const fs::path dir = fs::path(COVERBAL_SHARED_DIR) / "corpus/asap-murml/examples";
  int files = 0, gestures = 0, on_time = 0, undelayed = 0;
  double max_delay = 0.0;
  const body::Skeleton& s = builtin::skeleton();
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".us") continue;
    ++files;
    const render::RenderResult r = render::perform(entry.path(), render::RenderOptions{});
    ASSERT_EQ(r.status, 0) << entry.path() << " " << r.message;
    auto read = murml::parse_file(entry.path(), builtin::vocabulary());
    for (const auto& g : r.recording.timeline.gestures) {
      EXPECT_EQ(g.chunk, -1);
      if (g.arms.empty()) continue;  // gaze or face only: no arm phases
      ++gestures;
      const auto stroke = std::find_if(g.phases.begin(), g.phases.end(), [](const TimelinePhase& p) {
        return p.type == GesturePhase::kStroke;
      });
      ASSERT_NE(stroke, g.phases.end()) << entry.path();
      if (std::abs(stroke->start - (g.affiliate_start + g.stroke_delay)) < 1.0 / 60 + 1e-6) ++on_time;
      if (g.stroke_delay < 1e-6) ++undelayed;
      max_delay = std::max(max_delay, g.stroke_delay);
      EXPECT_GE(g.phases.back().end, g.affiliate_end - 1e-6);
    }
    const auto& m = r.recording.motion;
    for (int f = 0; f < m.frame_count(); f += 5) {
      const auto v = body::worst_violation(s, m.frame(f));
      ASSERT_LE(v.radians, 1e-3f) << entry.path() << " frame " << f << " "
                                  << (v.joint >= 0 ? s.name(v.joint) : "");
    }
  }
  EXPECT_EQ(files, 45);
  EXPECT_GE(gestures, 40);  // 43 of the 45 files move the arms
  EXPECT_EQ(on_time, gestures);
  // "On time" above allows the engine's own delay; the delays themselves are bounded too: measured 33 of 43
  // gestures undelayed, the longest wait 0.241 s (an arm busy with the gesture before, or a timing that
  // leaves less than the log law's preparation time).
  EXPECT_GE(undelayed, 30);
  EXPECT_LE(max_delay, 0.3);
}

TEST(RenderCommand, SameInputSameBytes) {
  const fs::path a = scratch() / "same-a", b = scratch() / "same-b";
  ASSERT_EQ(test::run_coverbal("render " + example("figure2").string() + " -o " + a.string() + " -q").status,
            0);
  ASSERT_EQ(test::run_coverbal("render " + example("figure2").string() + " -o " + b.string() + " -q").status,
            0);
  for (const char* f :
       {"speech.wav", "animation.bvh", "animation.glb", "timeline.json", "timeline.svg", "index.html"}) {
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  }
}

TEST(RenderCommand, IntoAnExistingFolderReplacesItsOwnFilesOnly) {
  const fs::path parent = scratch() / "existing";
  const fs::path out = parent / "out";
  fs::create_directories(out);
  std::ofstream(out / "timeline.json") << "stale";
  std::ofstream(out / "notes.txt") << "mine";
  // "out/" with its trailing slash names the folder out, not a folder inside it.
  const auto r = test::run_coverbal("render " + example("figure2").string() + " -o " + out.string() + "/ -q");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(slurp(out / "timeline.json"), "stale");
  EXPECT_TRUE(nlohmann::json::accept(slurp(out / "timeline.json")));
  EXPECT_EQ(slurp(out / "notes.txt"), "mine");
  EXPECT_TRUE(fs::exists(out / "animation.glb"));
  std::vector<std::string> beside;
  for (const auto& e : fs::directory_iterator(parent)) beside.push_back(e.path().filename().string());
  EXPECT_EQ(beside, std::vector<std::string>{"out"});
  std::vector<std::string> inside;
  for (const auto& e : fs::directory_iterator(out)) inside.push_back(e.path().filename().string());
  for (const auto& n : inside) EXPECT_EQ(n.find(".coverbal"), std::string::npos) << n;
}

TEST(RenderCommand, BadInputIsExitOneAndLeavesNothing) {
  const fs::path bad = scratch() / "bad.xml";
  std::ofstream(bad) << R"(<definition><utterance><specification>Hello <time id="t1"/> there.</specification>
<behaviorspec id="g"><gesture><affiliate onset="t1" end="t9"/><constraints><static slot="HandShape" value="BSfist"/></constraints></gesture></behaviorspec>
</utterance></definition>)";
  const fs::path out = scratch() / "bad-out";
  const auto r = test::run_coverbal("render " + bad.string() + " -o " + out.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("bad.xml:2:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("error:"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
  const auto usage =
      test::run_coverbal("render " + example("figure2").string() + " -o " + out.string() + " --voice xx");
  EXPECT_EQ(usage.status, 2);
  EXPECT_FALSE(fs::exists(out));
  // An output folder that cannot be written: exit 3, nothing half-written left.
  const auto env =
      test::run_coverbal("render " + example("figure2").string() + " -o /proc/coverbal-no/out -q");
  EXPECT_EQ(env.status, 3) << env.out;
}

}  // namespace
}  // namespace coverbal
