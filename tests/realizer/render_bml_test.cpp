// `render` with BML: several inputs, MURML and BML, submitted in order; feedback.xml on the render's clock.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "bml_judge/feedback.h"
#include "io/wav.h"
#include "render/render.h"

namespace coverbal {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("coverbal-render-bml-" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

fs::path write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(RenderBml, SeveralInputsArePerformedInOrderAndTheirFeedbackWritten) {
  Scratch s;
  const fs::path murml = fs::path(COVERBAL_SOURCE_DIR) / "examples/figure2.xml";
  const fs::path bml =
      write(s.dir / "b.xml", R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1"
    composition="APPEND"><speech id="speech1"><text>And <sync id="s1"/> then.</text></speech></bml>)");
  render::RenderOptions o;
  o.viewer = false;
  const render::RenderResult r = render::render({murml, bml}, s.dir / "out", o);
  ASSERT_EQ(r.status, 0) << r.message;
  ASSERT_TRUE(fs::exists(s.dir / "out/feedback.xml"));
  const bml_judge::Feedback f = bml_judge::parse_feedback(slurp(s.dir / "out/feedback.xml"));
  ASSERT_FALSE(f.items.empty());
  ASSERT_GE(f.items.size(), 2u);
  EXPECT_EQ(f.items[0].kind, bml_judge::FeedbackKind::kPrediction);
  EXPECT_EQ(f.items[1].id, "bml1:start");
  EXPECT_EQ(f.items.back().id, "bml1:end");
  // The BML block follows the MURML utterance: its speech begins after the figure's (4 s of speech and more),
  // on the clock of speech.wav.
  double speech_start = -1.0, speech_end = -1.0;
  for (const auto& item : f.items) {
    if (item.id == "bml1:speech1:start") speech_start = item.global_time;
    if (item.id == "bml1:speech1:end") speech_end = item.global_time;
  }
  EXPECT_GT(speech_start, 3.0);
  EXPECT_GT(speech_end, speech_start);
  const io::WavData wav = io::read_wav(s.dir / "out/speech.wav");
  EXPECT_GE(static_cast<double>(wav.samples.size()) / wav.sample_rate, speech_end);
}

TEST(RenderBml, AnInterruptedSpeechIsSilentFromItsCutInSpeechWav) {
  Scratch s;
  const fs::path a =
      write(s.dir / "a.xml", R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1">
    <speech id="speech1"><text>This sentence goes on and on for quite a while, many seconds of words that the
    agent would say if nobody stopped it before its end.</text></speech></bml>)");
  const fs::path b = write(s.dir / "b.xml", R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0"
    xmlns:bmla="http://www.asap-project.org/bmla" id="bml2"><bmla:interrupt id="i1" target="bml1" start="1.5"/>
    </bml>)");
  render::RenderOptions o;
  o.viewer = false;
  const render::RenderResult r = render::render({a, b}, s.dir / "out", o);
  ASSERT_EQ(r.status, 0) << r.message;
  const bml_judge::Feedback f = bml_judge::parse_feedback(slurp(s.dir / "out/feedback.xml"));
  double cut = -1.0;
  for (const auto& item : f.items) {
    if (item.id == "bml2:i1:start") cut = item.global_time;
  }
  ASSERT_GT(cut, 1.0);
  const io::WavData wav = io::read_wav(s.dir / "out/speech.wav");
  const auto at = [&](double t) { return static_cast<std::size_t>(t * wav.sample_rate); };
  int loud_before = 0;
  for (std::size_t k = at(0.2); k < at(cut); ++k) loud_before += std::abs(wav.samples[k]) > 500;
  EXPECT_GT(loud_before, 1000);  // it spoke
  for (std::size_t k = at(cut) + 1; k < wav.samples.size(); ++k) ASSERT_EQ(wav.samples[k], 0) << k;
  EXPECT_LT(static_cast<double>(wav.samples.size()) / wav.sample_rate, cut + 3.0);  // not the whole sentence
}

TEST(RenderBml, AMurmlRenderWritesNoFeedback) {
  Scratch s;
  render::RenderOptions o;
  o.viewer = false;
  const render::RenderResult r =
      render::render(fs::path(COVERBAL_SOURCE_DIR) / "examples/figure2.xml", s.dir / "out", o);
  ASSERT_EQ(r.status, 0) << r.message;
  EXPECT_FALSE(fs::exists(s.dir / "out/feedback.xml"));
}

TEST(RenderBml, AnInputWithErrorsStopsTheRenderAndNamesItsPlace) {
  Scratch s;
  const fs::path good =
      write(s.dir / "good.xml", R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="a">
  <speech id="s"><text>Fine.</text></speech></bml>)");
  const fs::path bad =
      write(s.dir / "bad.xml", R"(<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="b">
  <flail id="x"/></bml>)");
  render::RenderOptions o;
  o.viewer = false;
  const render::RenderResult r = render::render({good, bad}, s.dir / "out", o);
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(fs::exists(s.dir / "out"));
  bool located = false;
  for (const auto& d : r.diagnostics) {
    located = located ||
              (d.where.file == bad.string() && d.where.line == 2 && d.severity == spec::Severity::kError);
  }
  EXPECT_TRUE(located);
}

}  // namespace
}  // namespace coverbal
