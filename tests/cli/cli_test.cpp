#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/builtin.h"
#include "body/pose.h"
#include "io/bvh.h"
#include "run.h"

namespace coverbal {
namespace {

using test::run_coverbal;

std::filesystem::path scratch_dir(const std::string& name) {
  auto d =
      std::filesystem::temp_directory_path() / ("coverbal-cli-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(d);
  return d;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Cli, CheckRefusesWhatRenderWouldRefuse) {
  // Valid MURML that cannot be performed: the affiliate crosses the chunk border at t1. check says so at
  // the affiliate, as render does, instead of passing it.
  const auto dir = scratch_dir("check");
  std::filesystem::create_directories(dir);
  const auto file = dir / "across.xml";
  std::ofstream(file) << "<definition><utterance>\n"
                         "<specification>And now <time id=\"t0\"/> take the bar <time id=\"t1\" "
                         "chunkborder=\"true\"/>\n"
                         "and make it this big. <time id=\"t3\"/></specification>\n"
                         "<behaviorspec id=\"g\"><gesture>\n"
                         "  <affiliate onset=\"t0\" end=\"t3\"/>\n"
                         "  <constraints><static slot=\"HandShape\" value=\"BSfist\"/></constraints>\n"
                         "</gesture></behaviorspec></utterance></definition>\n";
  const auto r = run_coverbal("check " + file.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find(file.string() + ":5:3: error: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("crosses a chunk border"), std::string::npos) << r.out;
  const auto out = dir / "out";
  const auto rendered = run_coverbal("render " + file.string() + " -o " + out.string());
  EXPECT_EQ(rendered.status, 1) << rendered.out;
  EXPECT_FALSE(std::filesystem::exists(out));
  // A border with no words before it is ignored with a warning: the file stays valid.
  const auto lead = dir / "leading.xml";
  std::ofstream(lead) << "<definition><utterance><specification><time id=\"a\" chunkborder=\"true\"/>"
                         "Hello there.</specification></utterance></definition>\n";
  const auto w = run_coverbal("check " + lead.string());
  EXPECT_EQ(w.status, 0) << w.out;
  EXPECT_NE(w.out.find("warning: chunk border at time tag 'a' ends no words: ignored"), std::string::npos)
      << w.out;
  std::filesystem::remove_all(dir);
}

TEST(Cli, CheckReadsBmlAsRenderPerformsIt) {
  const auto dir = scratch_dir("check-bml");
  std::filesystem::create_directories(dir);
  // An unknown behaviour: an error at its element.
  const auto bad = dir / "bad.xml";
  std::ofstream(bad) << "<bml xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" id=\"b1\">\n"
                        "  <speech id=\"s\"><text>Hi <sync id=\"m\"/> there.</text></speech>\n"
                        "  <flail id=\"f\"/>\n"
                        "</bml>\n";
  const auto r = run_coverbal("check " + bad.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find(bad.string() + ":3:3: error: unknown BML behaviour"), std::string::npos) << r.out;
  // A reference to nothing and a target the scene lacks: warnings at their place, the block valid.
  const auto warned = dir / "warned.xml";
  std::ofstream(warned) << "<bml xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" id=\"b1\">\n"
                           "  <speech id=\"s\"><text>Hi <sync id=\"m\"/> there.</text></speech>\n"
                           "  <gesture id=\"g\" lexeme=\"BEAT\" stroke=\"s:nowhere\"/>\n"
                           "  <gaze id=\"z\" target=\"moon\"/>\n"
                           "</bml>\n";
  const auto w = run_coverbal("check " + warned.string());
  EXPECT_EQ(w.status, 0) << w.out;
  EXPECT_NE(w.out.find(warned.string() + ":4:24: warning: unknown target 'moon': the scene has listener"),
            std::string::npos)
      << w.out;
  EXPECT_NE(w.out.find("nowhere"), std::string::npos) << w.out;
  // A word no voice can speak: the engine's validation, as for MURML.
  const auto unspeakable = dir / "emoji.xml";
  std::ofstream(unspeakable) << "<bml xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" id=\"b1\">\n"
                                "  <speech id=\"s\"><text>Hi \xF0\x9F\x98\x80 there.</text></speech>\n"
                                "</bml>\n";
  const auto u = run_coverbal("check " + unspeakable.string());
  EXPECT_EQ(u.status, 1) << u.out;
  EXPECT_NE(u.out.find(unspeakable.string() + ":2:"), std::string::npos) << u.out;
  std::filesystem::remove_all(dir);
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run_coverbal("").status, 2);
  EXPECT_EQ(run_coverbal("no-such-command").status, 2);
  EXPECT_EQ(run_coverbal("body-demo").status, 2);  // -o is required
  EXPECT_EQ(run_coverbal("--help").status, 0);
}

// Values CLI11's own checks let through are wrong usage too: NaN passes every comparison, and an empty name
// names no file or folder. Each is refused before anything runs, with the option named.
TEST(Cli, NonFiniteNumbersAndEmptyNamesAreUsageErrors) {
  const auto dir = scratch_dir("usage");
  const std::string figure2 = std::string(COVERBAL_SOURCE_DIR) + "/examples/figure2.xml";
  const std::string out = (dir / "out").string();
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"render " + figure2 + " -o " + out + " --fps nan", "--fps: Value nan is not a finite number"},
      {"render " + figure2 + " -o " + out + " --fps inf", "--fps: Value inf is not a finite number"},
      {"render " + figure2 + " -o " + out + " --fps -inf", "--fps: Value -inf is not a finite number"},
      {"render " + figure2 + " -o " + out + " --fps -1", "--fps: Value -1 not in range 1 to 1000"},
      {"render " + figure2 + " -o " + out + " --fps 2x", "--fps: Value 2x is not a number"},
      {"render " + figure2 + " -o " + out + " --rate nan", "--rate"},
      {"render " + figure2 + " -o ''", "--output: an empty name names nothing"},
      {"render '' -o " + out, "input: an empty name names no file"},
      {"render " + (dir / "missing.xml").string() + " -o " + out, "File does not exist"},
      {"body-demo -o " + out + " --fps nan", "--fps: Value nan is not a finite number"},
      {"body-demo -o ''", "--output: an empty name names nothing"},
      {"say hello -o ''", "--output: an empty name names nothing"},
      {"say hello -o " + out + ".wav --rate nan", "--rate"},
      {"figures -o ''", "--output: an empty name names nothing"},
      {"view " + out + " --for nan", "--for: Value nan is not a finite number"},
      {"view " + out + " --for -1", "--for: Value -1 is not at least 0"},
      {"view ''", "OUTDIR: an empty name names nothing"},
      {"check ''", "files: an empty name names nothing"},
      {"serve --port 70000", "coverbal serve: error: --port must be 0..65535"},
      {"serve --max-agents 0", "--max-agents: Value 0 not in range 1 to 100000"},
      {"serve --timeout nan", "--timeout: Value nan is not a finite number"},
      {"serve --rate 20", "--rate: Value 20 not in range 80 to 450"},
  };
  for (const auto& c : cases) {
    const auto r = run_coverbal(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << c.args << "\n" << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out.wav"));
  // In range, the same options are fine.
  const auto ok = run_coverbal("body-demo -o " + out + " --fps 30");
  EXPECT_EQ(ok.status, 0) << ok.out;
  std::filesystem::remove_all(dir);
}

TEST(Cli, ServeSaysWhereItListensAndEndsCleanly) {
  const auto r = run_coverbal("serve --port 0 --for 0.3");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.rfind("listening on http://127.0.0.1:", 0), 0u) << r.out;
  // What cannot be listened on is the environment's fault (exit 3), said clearly.
  const auto bad = run_coverbal("serve --host no.such.address --port 0 --for 0.3");
  EXPECT_EQ(bad.status, 3) << bad.out;
  EXPECT_NE(bad.out.find("coverbal: error: coverbal serve: 'no.such.address' is not an IP address"),
            std::string::npos)
      << bad.out;
  const auto voice = run_coverbal("serve --voice xx --port 0 --for 0.3");
  EXPECT_NE(voice.status, 0) << voice.out;
  EXPECT_NE(voice.out.find("unknown voice 'xx'"), std::string::npos) << voice.out;
}

TEST(Cli, SkeletonJsonListsEveryJoint) {
  const auto r = run_coverbal("skeleton --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc["joints"].size(), 57u);
  int dof = 0;
  for (const auto& j : doc["joints"]) {
    for (const char* key : {"name", "parent", "dof", "offset", "limits"}) EXPECT_TRUE(j.contains(key)) << key;
    dof += j["dof"].get<int>();
    EXPECT_TRUE(j["limits"].contains("type"));
  }
  EXPECT_EQ(dof, 105);
  EXPECT_TRUE(doc["joints"][0]["parent"].is_null());
  EXPECT_EQ(doc["joints"][0]["name"], "humanoid_root");
}

TEST(Cli, BodyDemoVisitsItsTargetsWithinTheLimits) {
  const auto dir = scratch_dir("demo");
  const auto r = run_coverbal("body-demo -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const io::BvhFile f = io::parse_bvh(slurp(dir / "body-demo.bvh"));
  const body::Skeleton& s = builtin::skeleton();
  ASSERT_EQ(f.joints.size(), 57u);
  ASSERT_GT(f.motion.frame_count(), 600);
  EXPECT_NEAR(f.frame_time, 1.0f / 60.0f, 1e-6f);
  std::vector<body::Transform> model(s.size());
  std::vector<body::Quat> local(s.size());
  const int wrist = s.require("r_wrist");
  body::Vec3 lo = body::Vec3::Constant(1e9f), hi = body::Vec3::Constant(-1e9f);
  for (int fr = 0; fr < f.motion.frame_count(); ++fr) {
    for (std::size_t k = 0; k < f.joints.size(); ++k)
      local[s.require(f.joints[k].name)] = f.motion.frame(fr)[k];
    // Rotations as written (4 decimals of a degree): within 1e-3 rad of the limits.
    const body::PoseViolation v = body::worst_violation(s, local);
    EXPECT_LE(v.radians, 1e-3f) << "frame " << fr << " joint " << (v.joint >= 0 ? s.name(v.joint) : "");
    body::local_to_model(s, local, f.motion.root_translations[fr] - s.offset(0), model);
    lo = lo.cwiseMin(model[wrist].translation);
    hi = hi.cwiseMax(model[wrist].translation);
  }
  // The grid spans about 22 cm across, 30 cm up and down, and reaches 38 cm in front of the shoulder.
  const body::Vec3 shoulder = s.rest_positions()[s.require("r_shoulder")];
  EXPECT_GT(hi.x() - lo.x(), 0.2f);
  EXPECT_GT(hi.y() - lo.y(), 0.28f);
  EXPECT_GT(hi.z() - shoulder.z(), 0.37f);
  std::filesystem::remove_all(dir);
}

TEST(Cli, BodyDemoIntoAnUnwritablePlaceFailsCleanly) {
  const auto r = run_coverbal("body-demo -o /proc/coverbal-cannot-write-here");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("error"), std::string::npos);
}

}  // namespace
}  // namespace coverbal
