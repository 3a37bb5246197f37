// The BML parts that exist so far, end to end on a case of the shared corpus, up to the performance: the
// reader's block, timed by the scheduler with estimated layouts (bml/layout.h), its progress written as
// feedback.xml and judged by tests/bml_judge as BML.md says.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <vector>

#include "../support/builtin.h"
#include "bml/feedback.h"
#include "bml/layout.h"
#include "bml/reader.h"
#include "bml/schedule.h"
#include "bml_judge/feedback.h"
#include "bml_judge/judge.h"
#include "bml_judge/scenario.h"

namespace coverbal::bml {
namespace {

namespace fs = std::filesystem;

const fs::path kCases = fs::path(COVERBAL_SHARED_DIR) / "corpus/bml-realizer-tester/testcases/bml-1";

TEST(Pipeline, ChainedGesturesAroundASpeechMarkAreJudgedAsTheCaseRequires) {
  // core/testspeechgestures.xml: its required timing depends on no speech duration (the mark opens the
  // text), only on references, offsets and the shift that keeps the block after 0.
  const fs::path file = kCases / "core/testspeechgestures.xml";
  const ReadResult read = read_file(file, builtin::vocabulary());
  ASSERT_TRUE(read.ok());
  std::vector<Layout> layouts;
  for (const Behavior& b : read.block.behaviors) layouts.push_back(estimated_layout(b, LayoutParams{}));
  const Schedule s = schedule(read.block, layouts);
  EXPECT_TRUE(s.warnings.empty());
  const std::string xml = feedback_document(progress(read.block, s, 0.0));
  const bml_judge::Verdict v =
      bml_judge::judge(bml_judge::scenario_of(file), bml_judge::parse_feedback(xml, "feedback.xml"));
  EXPECT_TRUE(v.passed()) << v.to_string() << "\n" << xml;

  // The judge is not fooled: the same feedback without the shift fails.
  Schedule unshifted = s;
  for (auto& b : unshifted.behaviors) {
    for (double& t : b.times) t -= s.shift;
  }
  const std::string wrong = feedback_document(progress(read.block, unshifted, 0.0));
  EXPECT_FALSE(
      bml_judge::judge(bml_judge::scenario_of(file), bml_judge::parse_feedback(wrong, "wrong.xml")).passed());
}

}  // namespace
}  // namespace coverbal::bml
