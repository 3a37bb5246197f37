// docs/bml.md lists the behaviours from the table the reader validates by: the test fails when they disagree.
#include "bml/docs.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace coverbal::bml {
namespace {

TEST(BmlDocs, TheBehaviourTableIsUpToDate) {
  // COVERBAL_PRINT_BEHAVIORS=1 prints the table, to paste into docs/bml.md.
  if (std::getenv("COVERBAL_PRINT_BEHAVIORS") != nullptr) std::fputs(behaviors_markdown().c_str(), stdout);
  std::ifstream in(std::filesystem::path(COVERBAL_SOURCE_DIR) / "docs" / "bml.md");
  std::ostringstream s;
  s << in.rdbuf();
  const std::string doc = s.str();
  const std::string begin = "<!-- behaviors:begin -->\n";
  const std::string end = "<!-- behaviors:end -->";
  const std::size_t b = doc.find(begin);
  const std::size_t e = doc.find(end);
  ASSERT_NE(b, std::string::npos) << "docs/bml.md lacks " << begin;
  ASSERT_NE(e, std::string::npos) << "docs/bml.md lacks " << end;
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), behaviors_markdown())
      << "docs/bml.md is out of date: replace its behaviour table with bml::behaviors_markdown()";
}

TEST(BmlDocs, EveryBehaviourIsListed) {
  const std::string md = behaviors_markdown();
  for (const char* e : {"`<speech>`", "`<gazeShift>`", "`<murmlface>`", "`<parametervaluechange>`",
                        "LEFT_HAND, RIGHT_HAND, BOTH_HANDS", "start, attackPeak, relax, end"}) {
    EXPECT_NE(md.find(e), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace coverbal::bml
