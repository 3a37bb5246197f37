// scenarios(): every corpus file in exactly one scenario, multi-block folders in the order the rule gives.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

#include "test_util.h"

namespace coverbal::bml_judge {
namespace {

TEST(Scenarios, NaturalOrder) {
  EXPECT_TRUE(natural_less("bml2", "bml10"));
  EXPECT_FALSE(natural_less("bml10", "bml2"));
  EXPECT_TRUE(natural_less("firstchunk.xml", "secondchunk.xml"));
  EXPECT_TRUE(natural_less("testspeech1.xml", "testspeech2.xml"));
  EXPECT_TRUE(natural_less("bml", "bml1"));
  EXPECT_FALSE(natural_less("bml1", "bml1"));
}

TEST(Scenarios, CoverEveryCorpusFileExactlyOnce) {
  std::multiset<std::filesystem::path> seen;
  for (const Scenario& s : scenarios(test::corpus_root())) {
    EXPECT_EQ(s.files.size(), s.cases.size());
    for (const auto& f : s.files) seen.insert(f);
  }
  const auto files = test::corpus_files();
  EXPECT_EQ(seen.size(), files.size());
  for (const auto& f : files) EXPECT_EQ(seen.count(f), 1u) << f;
}

TEST(Scenarios, MultiBlockFoldersInTheOrderTheirReferencesAndIdsGive) {
  std::map<std::string, std::vector<std::string>> got;
  int single = 0;
  for (const Scenario& s : scenarios(test::corpus_root())) {
    if (s.files.size() == 1 && s.name.ends_with(".xml")) {
      ++single;
      continue;
    }
    for (const auto& f : s.files) got[s.name].push_back(f.stem().string());
  }
  const std::map<std::string, std::vector<std::string>> want{
      {"asap/activate", {"testpreplannedspeech1", "testactivate"}},
      {"asap/appendafter", {"testspeech1", "testspeech2", "testspeech3", "testnodappendafter"}},
      {"asap/chunking", {"firstchunk", "secondchunk"}},
      {"asap/chunkingconflictres", {"firstchunk", "secondchunk"}},
      {"asap/chunkspeech", {"firstchunk", "secondchunk"}},
      {"asap/interrupt", {"testlongspeechandnod", "testspeechinterrupt"}},
      {"asap/interruptbehavior", {"testlongspeechandnod", "testinterruptionspeech", "testspeechinterrupt"}},
      {"asap/interruptblock", {"testlongspeechandnod", "testinterruptbml1"}},
      {"asap/parametervaluechange", {"speechandnod", "volumechange"}},
      {"asap/preplan", {"testspeech1", "testspeechinterrupt", "testnod"}},
      {"core/appendandreplace", {"testspeech1", "testspeech2", "replace"}},
      {"core/replace", {"testlongspeechandnod", "replace"}},
  };
  EXPECT_EQ(got, want);
  EXPECT_EQ(single, 59 - 29);
}

TEST(Scenarios, AReferenceOrdersBeforeIdsAndACycleIsAnError) {
  const auto dir = std::filesystem::temp_directory_path() / "bml_judge_order";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string ns =
      "xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" "
      "xmlns:bmla=\"http://www.asap-project.org/bmla\"";
  // a.xml is bml1 but appends after bml2: it goes second.
  std::ofstream(dir / "a.xml") << "<bml " << ns << " id=\"bml1\" bmla:appendAfter=\"bml2\"/>";
  std::ofstream(dir / "b.xml") << "<bml " << ns << " id=\"bml2\"/>";
  const Scenario s = scenario_of(dir);
  ASSERT_EQ(s.files.size(), 2u);
  EXPECT_EQ(s.files[0].filename(), "b.xml");
  std::ofstream(dir / "b.xml") << "<bml " << ns << " id=\"bml2\"><gaze id=\"g\" start=\"bml1:x:end\"/></bml>";
  EXPECT_THROW(scenario_of(dir), CaseError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace coverbal::bml_judge
