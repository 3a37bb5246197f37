// Every scenario of the BMLRealizerTester corpus (../shared/corpus/bml-realizer-tester, BML.md) rendered
// as `coverbal render A.xml [B.xml ...]` does — the scenario's files submitted in order at time 0 — and its
// feedback.xml judged by tests/bml_judge. The judge knows no case by name; this test keeps the realizer's
// state: the scenarios listed in kPassing (corpus.h) must pass (a regression fails the test), and one that
// passes without being listed is reported so that it is added.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bml_judge/feedback.h"
#include "bml_judge/judge.h"
#include "bml_judge/scenario.h"
#include "realizer/corpus.h"
#include "render/render.h"

namespace coverbal {
namespace {

namespace fs = std::filesystem;

using test::kCorpus;
using test::slurp;

TEST(RealizerCorpus, EveryScenarioIsRenderedAndJudged) {
  const fs::path scratch = fs::temp_directory_path() / ("coverbal-realizer-" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  const std::vector<bml_judge::Scenario> all = bml_judge::scenarios(kCorpus);
  ASSERT_GE(all.size(), 40u);
  std::vector<std::string> passed;
  int rendered = 0;
  for (const bml_judge::Scenario& s : all) {
    render::RenderOptions o;
    o.viewer = false;
    o.fps = 30.0;
    const fs::path out = scratch / std::to_string(rendered);
    const render::RenderResult r = render::render(s.files, out, o);
    std::string verdict;
    bml_judge::Feedback feedback;
    if (r.status == 0 && fs::exists(out / "feedback.xml")) {
      ++rendered;
      feedback = bml_judge::parse_feedback(slurp(out / "feedback.xml"));
    } else if (r.status == 1 && !r.recording.feedback.empty()) {
      // A block render refuses (it cannot be read) fails the render, which writes nothing: judged on the
      // feedback it still gives (the warning a realizer sends for a dropped block).
      for (const std::string& element : r.recording.feedback) {
        feedback.add(bml_judge::parse_feedback_elements(element));
      }
    } else {
      verdict = "FAIL " + s.name + "\n  render status " + std::to_string(r.status) + " " + r.message;
      for (const auto& d : r.diagnostics) verdict += "\n  " + spec::to_string(d);
    }
    if (verdict.empty()) {
      const bml_judge::Verdict v = bml_judge::judge(s, feedback);
      verdict = v.to_string();
      if (v.passed()) passed.push_back(s.name);
    }
    std::cout << verdict << "\n";
  }
  fs::remove_all(scratch);
  std::cout << passed.size() << " of " << all.size() << " scenarios pass\n";
  for (const std::string& name : test::kPassing) {
    EXPECT_NE(std::find(passed.begin(), passed.end(), name), passed.end()) << name << " passed before";
  }
  for (const std::string& name : passed) {
    if (std::find(test::kPassing.begin(), test::kPassing.end(), name) == test::kPassing.end()) {
      std::cout << "now passing (add it to test::kPassing): " << name << "\n";
    }
  }
}

}  // namespace
}  // namespace coverbal
