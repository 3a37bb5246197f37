// The one validation pipeline of `coverbal check` and the engine: what it accepts an engine performs, and it
// refuses what planning could not perform, before anything is synthesized, at the line and column of the
// cause. Through production::validate, then through the command (check and render agree).
#include "production/validation.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/builtin.h"
#include "common/embedded_data.h"
#include "murml/reader.h"
#include "run.h"

namespace coverbal::production {
namespace {

namespace fs = std::filesystem;

const Model::Parts& model() { return Model::builtin()->parts(); }

Validation validate_text(const std::string& text, const ValidationOptions& options = {}) {
  murml::ReadResult r = murml::parse(text, "v.xml", model().vocabulary);
  EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : spec::to_string(r.diagnostics[0]));
  return validate(std::move(r.utterance), model(), options);
}

std::string utterance(const std::string& words) {
  return "<definition><utterance><specification>" + words + "</specification></utterance></definition>";
}

const spec::Diagnostic* first_error(const Validation& v) {
  for (const auto& d : v.diagnostics) {
    if (d.severity == spec::Severity::kError) return &d;
  }
  return nullptr;
}

TEST(Validation, AValidUtteranceComesBackResolvedGestureByGesture) {
  std::ifstream in(std::string(COVERBAL_SOURCE_DIR) + "/examples/figure2.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  const Validation v = validate_text(ss.str());
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(v.utterance->segmentation.chunks.size(), 2u);
  ASSERT_EQ(v.utterance->by_gesture.size(), v.utterance->spec.gestures.size());
  for (std::size_t k = 0; k < v.utterance->by_gesture.size(); ++k) {
    ASSERT_NE(v.utterance->by_gesture[k], nullptr);
    EXPECT_EQ(v.utterance->by_gesture[k]->id, v.utterance->spec.gestures[k].id);
  }
}

TEST(Validation, CharactersNoVoiceSpeaksAreRefusedWhereTheyStand) {
  // Emoji, CJK, a noncharacter: each an error at its own column, naming the code point.
  for (const auto& [word, name] : std::vector<std::pair<std::string, std::string>>{
           {"ok\U0001F600", "U+1F600"}, {"\u4E2D", "U+4E2D"}, {"a\uFFFE", "U+FFFE"}}) {
    const Validation v = validate_text(utterance("Say " + word + " now."));
    ASSERT_FALSE(v.ok()) << name;
    const spec::Diagnostic* d = first_error(v);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->where.line, 1);
    const int word_column =
        1 + static_cast<int>(std::string("<definition><utterance><specification>Say ").size());
    const int offending = word == "\u4E2D" ? 0 : (word.rfind("ok", 0) == 0 ? 2 : 1);
    EXPECT_EQ(d->where.column, word_column + offending) << name;
    EXPECT_NE(d->message.find(name), std::string::npos) << d->message;
  }
}

TEST(Validation, WordsAndTagsBuiltInCodeAreCheckedToo) {
  spec::Utterance u;
  u.file = "code";
  u.tokens.push_back({spec::Token::Kind::kWord, "fine", false, {"code", 3, 4}});
  u.tokens.push_back({spec::Token::Kind::kWord, "tab\tbed", false, {"code", 3, 9}});
  u.tokens.push_back({spec::Token::Kind::kTimeTag, "no spaces", false, {"code", 3, 17}});
  u.tokens.push_back({spec::Token::Kind::kWord, "\xff\xfe", false, {"code", 3, 30}});
  const Validation v = validate(u, model(), {});
  ASSERT_FALSE(v.ok());
  std::vector<std::string> errors;
  for (const auto& d : v.diagnostics) errors.push_back(spec::to_string(d));
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0], "code:3:12: error: the word 'tab\tbed' contains whitespace");
  EXPECT_NE(errors[1].find("code:3:17: error: time tag id 'no spaces'"), std::string::npos) << errors[1];
  EXPECT_EQ(errors[2], "code:3:30: error: a word is not valid UTF-8");  // its bytes are not repeated
}

TEST(Validation, AnUtteranceLongerThanAnHourAtTheRateIsRefusedAtTheFirstWordPastIt) {
  // 10,000 words at 160 words per minute take 3,750 s: word 9,601 is past the hour.
  std::string words;
  for (int k = 0; k < 10000; ++k) words += k % 20 == 19 ? "word\n" : "word ";
  const Validation slow = validate_text(utterance(words), {.rate = 160});
  ASSERT_FALSE(slow.ok());
  const spec::Diagnostic* d = first_error(slow);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->where.line, 1 + 9600 / 20);  // word 9,601: the first of line 481
  EXPECT_NE(d->message.find("10000 words takes about 3750 s"), std::string::npos) << d->message;
  // At 450 words per minute the same words take 1,334 s.
  EXPECT_TRUE(validate_text(utterance(words), {.rate = 450}).ok());
}

TEST(Validation, AGestureTimedPastTheLimitIsRefusedAtItsTiming) {
  const std::string text = R"(<definition><utterance><behaviorspec><gesture id="g1">
<timing onset="0" end="120"/><constraints><static slot="HandShape" value="ASL5"/></constraints>
</gesture></behaviorspec></utterance></definition>)";
  EXPECT_TRUE(validate_text(text, {.max_duration = 120.0}).ok());
  const Validation v = validate_text(text, {.max_duration = 100.0});
  ASSERT_FALSE(v.ok());
  const spec::Diagnostic* d = first_error(v);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->where.line, 2);
  EXPECT_EQ(d->where.column, 1);
  EXPECT_NE(d->message.find("'g1' is timed to end at 120 s, past the limit of 100 s"), std::string::npos)
      << d->message;
}

TEST(Validation, ErrorsAboutWordsAreBoundedOnHostileInput) {
  std::string words;
  for (int k = 0; k < 5000; ++k) words += "\U0001F600 ";
  const Validation v = validate_text(utterance(words));
  ASSERT_FALSE(v.ok());
  EXPECT_LE(v.diagnostics.size(), 101u);
  EXPECT_EQ(v.diagnostics.back().severity, spec::Severity::kNote);
  EXPECT_NE(v.diagnostics.back().message.find("4900 more"), std::string::npos)
      << v.diagnostics.back().message;
}

// check and render agree: what check refuses, render refuses with the same diagnostics, before synthesis,
// and writes nothing.
class CheckAndRender : public testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("coverbal-validation-test-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
  void expect_agree(const fs::path& file, const std::string& needle) {
    const auto check = test::run_coverbal("check " + file.string());
    EXPECT_EQ(check.status, 1) << check.out;
    EXPECT_NE(check.out.find(file.string() + ":"), std::string::npos) << check.out;
    EXPECT_NE(check.out.find(needle), std::string::npos) << check.out;
    const fs::path out = dir / (file.stem().string() + "-out");
    const auto render = test::run_coverbal("render " + file.string() + " -o " + out.string() + " -q");
    EXPECT_EQ(render.status, 1) << render.out;
    EXPECT_NE(render.out.find(check.out.substr(0, check.out.find('\n'))), std::string::npos)
        << "check:\n"
        << check.out << "render:\n"
        << render.out;
    EXPECT_FALSE(fs::exists(out));
  }
};

TEST_F(CheckAndRender, AgreeOnWordsNoVoiceSpeaks) {
  expect_agree(write("emoji.xml", utterance("Hello \U0001F600 there.")), "U+1F600");
  expect_agree(write("cjk.xml", utterance("\n  Hello \u4E2D.")), ":2:9: error:");
}

TEST_F(CheckAndRender, AgreeOnTwoHundredKilobytesOfWords) {
  std::string words;
  for (int k = 0; k < 40000; ++k) words += k % 16 == 15 ? "and\n" : "and ";
  expect_agree(write("long.xml", utterance(words)), "more than the limit of 3600 s");
}

// A model of one's own: render and check take a folder laid out as data/; a bad file in it is invalid input.
TEST_F(CheckAndRender, AModelFolderReplacesTheBuiltInFiles) {
  const fs::path model = dir / "model";
  fs::create_directories(model);
  // The built-in skeleton with every offset one and a half times as long: so are the BVH's.
  nlohmann::json skeleton = nlohmann::json::parse(data::file("skeleton.json"));
  for (auto& joint : skeleton["joints"]) {
    for (auto& v : joint["offset"]) v = 1.5 * v.get<double>();
  }
  std::ofstream(model / "skeleton.json") << skeleton.dump();
  const fs::path input = write("hello.xml", utterance("Hello there."));
  const auto tall = test::run_coverbal("render " + input.string() + " -o " + (dir / "tall").string() +
                                       " -q --model " + model.string());
  ASSERT_EQ(tall.status, 0) << tall.out;
  // The sacroiliac sits 2 cm above the root in the built-in body.
  std::ifstream bvh(dir / "tall" / "animation.bvh");
  std::string word;
  while (bvh >> word && word != "sacroiliac") {
  }
  double x = 0, y = 0, z = 0;
  bvh >> word >> word >> x >> y >> z;  // "{" "OFFSET"
  EXPECT_EQ(word, "OFFSET");
  EXPECT_NEAR(y, 3.0, 1e-6);
  std::ofstream(model / "skeleton.json") << "{ \"joints\": 5 }";
  const auto check = test::run_coverbal("check " + input.string() + " --model " + model.string());
  EXPECT_EQ(check.status, 1) << check.out;
  EXPECT_NE(check.out.find((model / "skeleton.json").string()), std::string::npos) << check.out;
  const auto render = test::run_coverbal("render " + input.string() + " -o " + (dir / "bad").string() +
                                         " -q --model " + model.string());
  EXPECT_EQ(render.status, 1) << render.out;
  EXPECT_FALSE(fs::exists(dir / "bad"));
  const auto missing = test::run_coverbal("check " + input.string() + " --model " + (dir / "none").string());
  EXPECT_EQ(missing.status, 2) << missing.out;
}

}  // namespace
}  // namespace coverbal::production
