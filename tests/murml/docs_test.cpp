// docs/murml.md lists the vocabulary from the same tables the code uses: the test fails when they disagree.
#include "murml/docs.h"

#include <gtest/gtest.h>

#include "../support/builtin.h"
#include "test_util.h"

namespace coverbal::murml {
namespace {

TEST(Docs, VocabularyListingMatchesTheTables) {
  const std::string doc = test::read_text(std::filesystem::path(COVERBAL_SOURCE_DIR) / "docs" / "murml.md");
  const std::string begin = "<!-- vocabulary:begin -->\n";
  const std::string end = "<!-- vocabulary:end -->";
  const std::size_t b = doc.find(begin);
  const std::size_t e = doc.find(end);
  ASSERT_NE(b, std::string::npos) << "docs/murml.md lacks " << begin;
  ASSERT_NE(e, std::string::npos) << "docs/murml.md lacks " << end;
  const std::string listed = doc.substr(b + begin.size(), e - b - begin.size());
  EXPECT_EQ(listed, vocabulary_markdown(builtin::body_vocabulary()))
      << "docs/murml.md is out of date: replace its vocabulary section "
         "with the output of `coverbal vocabulary`";
}

TEST(Docs, ListingNamesEverySymbol) {
  const std::string md = vocabulary_markdown(builtin::body_vocabulary());
  const Vocabulary& v = builtin::vocabulary();
  for (const auto& h : v.heights()) EXPECT_NE(md.find("`" + h.name + "`"), std::string::npos) << h.name;
  for (const auto& l : v.laterals()) EXPECT_NE(md.find("`" + l.name + "`"), std::string::npos) << l.name;
  for (const auto& d : v.distances()) EXPECT_NE(md.find("`" + d.name + "`"), std::string::npos) << d.name;
  for (const auto& s : v.hand_shapes().shapes())
    EXPECT_NE(md.find("`" + s.name + "`"), std::string::npos) << s.name;
  for (const auto& a : v.aliases()) EXPECT_NE(md.find("`" + a.alias + "`"), std::string::npos) << a.alias;
  for (const auto& p : v.posture_joints())
    EXPECT_NE(md.find("`" + p.name + "`"), std::string::npos) << p.name;
  for (const auto& f : v.face_controls()) EXPECT_NE(md.find("`" + f.name + "`"), std::string::npos) << f.name;
}

}  // namespace
}  // namespace coverbal::murml
