// read_case on every corpus file, the timing grammar, and what a case expects of warnings.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "test_util.h"

namespace coverbal::bml_judge {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(ReadCase, EveryCorpusFileReadsAndYieldsItsTiming) {
  const auto files = test::corpus_files();
  ASSERT_EQ(files.size(), 59u) << "the corpus is expected in " << test::corpus_root();
  int with_section = 0, with_relations = 0, none = 0;
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    Case c;
    ASSERT_NO_THROW(c = read_case(f));
    const std::string text = slurp(f);
    // Counted from the text, independently of the reader.
    const bool section = std::regex_search(text, std::regex("(Required|Expected) timing:"));
    EXPECT_EQ(c.has_timing_section, section);
    ASSERT_FALSE(c.blocks.empty());
    static const std::regex bml_tag("<bml[\\s/>]");
    const int bml_tags = static_cast<int>(
        std::distance(std::sregex_iterator(text.begin(), text.end(), bml_tag), std::sregex_iterator()));
    EXPECT_EQ(static_cast<int>(c.blocks.size()), bml_tags);
    if (section) ++with_section;
    if (c.timing_none) {
      ++none;
      EXPECT_TRUE(c.comment_timing.empty());
    } else if (section) {
      EXPECT_GE(c.comment_timing.size(), 1u) << "a timing section without relations";
      ++with_relations;
    }
    for (const Chain& ch : c.timing) EXPECT_EQ(ch.terms.size(), ch.relations.size() + 1);
  }
  EXPECT_EQ(with_section, 34);
  EXPECT_EQ(none, 6);
  EXPECT_EQ(with_relations, 28);
}

TEST(ReadCase, ReadsBlocksBehavioursAndSpeechSyncs) {
  const Case c = read_case(test::corpus_root() / "core/testspeechandnod_synctimed.xml");
  ASSERT_EQ(c.blocks.size(), 1u);
  EXPECT_EQ(c.own_block(), "bml1");
  ASSERT_EQ(c.blocks[0].behaviours.size(), 2u);  // <constraint> is not a behaviour
  EXPECT_EQ(c.blocks[0].behaviours[0].name, "speech");
  EXPECT_EQ(c.blocks[0].behaviours[0].speech_syncs, std::vector<std::string>{"s1"});
  EXPECT_EQ(c.blocks[0].behaviours[1].name, "head");
  EXPECT_EQ(c.blocks[0].behaviours[1].id, "nod1");
  ASSERT_EQ(c.timing.size(), 4u);
  EXPECT_EQ(to_string(c.timing[2]), "speech1:start < 10");  // qualified only when written so
  EXPECT_EQ(c.timing[3].relations[0], Relation::kGreater);
  EXPECT_FALSE(c.timing[0].required);  // "Expected timing:"

  const Case m = read_case(test::corpus_root() / "murml/murmlbodykeyframe.xml");
  ASSERT_EQ(m.blocks[0].behaviours.size(), 1u);
  EXPECT_EQ(m.blocks[0].behaviours[0].ns, kMurmlNamespace);
  EXPECT_EQ(default_sync_points(m.blocks[0].behaviours[0]).size(), 7u);

  const Case a = read_case(test::corpus_root() / "asap/interruptbehavior/testspeechinterrupt.xml");
  EXPECT_EQ(a.blocks[0].refers_to, (std::vector<std::string>{"bml1", "bml3"}));
  EXPECT_EQ(a.blocks[0].interrupts, std::vector<std::string>{"bml1"});
  EXPECT_EQ(a.blocks[0].behaviours[0].ns, kBmlaNamespace);
  const Case n = read_case(test::corpus_root() / "asap/appendafter/testnodappendafter.xml");
  EXPECT_EQ(n.blocks[0].refers_to, (std::vector<std::string>{"bml1", "bml2"}));
}

TEST(ReadCase, ChainGrammar) {
  auto one = [](const char* line) {
    const auto chains = parse_timing_line(line, "bml1", true, "t:1");
    EXPECT_EQ(chains.size(), 1u);
    return chains.front();
  };
  Chain c = one("g1:start = welkom:deicticheart1 = transleft:end = 1");
  ASSERT_EQ(c.terms.size(), 4u);
  EXPECT_EQ(c.terms[1].ref.behaviour, "welkom");
  EXPECT_EQ(c.terms[1].ref.sync, "deicticheart1");
  EXPECT_EQ(c.terms[1].ref.block, "bml1");
  EXPECT_TRUE(c.terms[3].is_number);
  c = one("relaxleft:start=g1:end+0.5 = 2.5");
  EXPECT_DOUBLE_EQ(c.terms[1].offset, 0.5);
  EXPECT_DOUBLE_EQ(c.terms[2].number, 2.5);
  c = one("transleft:start=g1:start-1=0");
  EXPECT_DOUBLE_EQ(c.terms[1].offset, -1);
  EXPECT_DOUBLE_EQ(c.terms[2].number, 0);
  c = one("g1:end = welkom:deicticheart1 + 1 = 2");
  EXPECT_DOUBLE_EQ(c.terms[1].offset, 1);
  c = one("bml1:g1:relax = bml2:g1:start");
  EXPECT_TRUE(c.terms[1].ref.qualified);
  EXPECT_EQ(c.terms[1].ref.block, "bml2");
  c = one("speech1:start < 10");
  EXPECT_EQ(c.relations[0], Relation::kLess);
  EXPECT_EQ(parse_timing_line("nod1:start = 0, nod1:end = 10", "bml1", false, "t:1").size(), 2u);
  EXPECT_DOUBLE_EQ(one("nod1:end = 0.00001").terms[1].number, 0.00001);
}

TEST(ReadCase, ATimingLineThatDoesNotParseIsAnError) {
  for (const char* bad : {"speech1:start =", "speech1:start 6", "speech1:start", "g1 = 2", "a:b:c:d = 1",
                          "speech1:start = 6x", "speech1:start == 6", "g1:end+ = 2", "nod1:start = 0,",
                          "g1:start = 1 2", "g1:start = -", "g1:end+-1 = 2"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parse_timing_line(bad, "bml1", true, "t:1"), CaseError);
  }
  // In a file: file:line, and the line is not skipped.
  const auto path = std::filesystem::temp_directory_path() / "bml_judge_bad_case.xml";
  std::ofstream(path) << "<!--\nRequired timing:\nspeech1:start = 0\nspeech1:end =: 3\n-->\n"
                         "<bml xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" id=\"bml1\"/>\n";
  try {
    read_case(path);
    ADD_FAILURE() << "no error";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":4:"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "<bml xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" id=\"bml1\">";
  EXPECT_THROW(read_case(path), CaseError);  // not well-formed
  std::ofstream(path) << "<!-- only a comment -->";
  EXPECT_THROW(read_case(path), CaseError);  // no block
  std::filesystem::remove(path);
}

TEST(ReadCase, ProseEndsATimingSectionOtherSectionsAreNotTiming) {
  const Case s = read_case(test::corpus_root() / "core/testshortbeh.xml");
  EXPECT_EQ(s.timing.size(), 2u);  // "Could send warning, ..." ends the section
  const Case p = read_case(test::corpus_root() / "asap/parametervaluechange.xml");
  ASSERT_EQ(p.timing.size(), 1u);  // Constraints: pvc1:start = speech1:start is not timing
  EXPECT_EQ(p.timing[0].terms.size(), 3u);
}

TEST(ReadCase, WarningsExpectedFromPropertiesOfTheCase) {
  std::map<std::string, WarningExpectation> found;
  for (const auto& f : test::corpus_files()) {
    const Case c = read_case(f);
    if (c.warnings != WarningExpectation::kNone) {
      found[f.filename().string()] = c.warnings;
      EXPECT_FALSE(c.warning_reason.empty());
    }
  }
  const std::map<std::string, WarningExpectation> want{{"bmlnoid.xml", WarningExpectation::kExpected},
                                                       {"testgazeoverlap.xml", WarningExpectation::kExpected},
                                                       {"testshortbeh.xml", WarningExpectation::kPermitted}};
  EXPECT_EQ(found, want);
  EXPECT_NE(read_case(test::corpus_root() / "core/bmlnoid.xml").warning_reason.find("without id"),
            std::string::npos);
}

TEST(ReadCase, TheNamedExceptionTakesItsTimingFromTheBlock) {
  const Case c = read_case(test::corpus_root() / "core/testspeechgestures.xml");
  ASSERT_EQ(c.comment_timing.size(), 5u);
  EXPECT_EQ(to_string(c.comment_timing[1]), "g1:end = welkom:deicticheart1+1 = 2");
  EXPECT_FALSE(c.timing_correction.empty());
  std::vector<std::string> judged;
  for (const Chain& ch : c.timing) judged.push_back(to_string(ch));
  EXPECT_EQ(judged, (std::vector<std::string>{
                        "g1:start = welkom:deicticheart1 = 2", "g1:end = welkom:deicticheart1+2 = 4",
                        "relaxleft:start = g1:end+0.5 = 4.5", "relaxleft:end = g1:end+2.8 = 6.8",
                        "transleft:start = g1:start-2 = 0", "transleft:end = g1:start = 2"}));
  // Every other case is judged on its comment as written, but where the comment sets a sync point the
  // block's own numbers fix to another number (ReadCase.ACommentContradictingTheBlocksNumbersIsCorrected).
  for (const auto& f : test::corpus_files()) {
    if (f.filename() == "testspeechgestures.xml") continue;
    const Case o = read_case(f);
    EXPECT_EQ(o.timing.size(), o.comment_timing.size()) << f;
    for (std::size_t k = 0; k < o.timing.size(); ++k) {
      if (to_string(o.timing[k]) == to_string(o.comment_timing[k])) continue;
      EXPECT_FALSE(o.timing_correction.empty()) << f;
      EXPECT_NE(o.timing[k].source.find("(from the block)"), std::string::npos) << f;
    }
  }
}

TEST(ReadCase, ACommentContradictingTheBlocksNumbersIsCorrected) {
  // The comment says speech1 starts at 0; the block says start="1" (through a reference for s2): the
  // block's numbers are judged. A point no number fixes (nod1, tied to the speech's end) keeps the comment.
  const auto dir = std::filesystem::temp_directory_path() / "coverbal_case_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "contradiction.xml";
  {
    std::ofstream out(file);
    out << R"(<!--
Expected timing:
speech1:start = 0
s2:start = 0.5
nod1:start = 3
-->
<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1">
  <speech id="speech1" start="1"><text>Hello.</text></speech>
  <wait id="s2" start="speech1:start+0.5" end="4"/>
  <head id="nod1" start="speech1:end" lexeme="NOD"/>
</bml>)";
  }
  const Case c = read_case(file);
  ASSERT_EQ(c.timing.size(), 3u);
  EXPECT_EQ(to_string(c.timing[0]), "speech1:start = 1");
  EXPECT_EQ(to_string(c.timing[1]), "s2:start = 1.5");
  EXPECT_EQ(to_string(c.timing[2]), "nod1:start = 3");
  EXPECT_NE(c.timing_correction.find("the block is the authority"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(ReadCase, ChainsFromABlockAnchorNumbers) {
  Block b;
  b.id = "bml1";
  Behaviour n;
  n.id = "nod1";
  n.sync_attributes = {{"start", "speech1:syncstart1"}, {"end", "9"}};
  b.behaviours.push_back(n);
  const auto chains = chains_from_block(b, "t");
  ASSERT_EQ(chains.size(), 2u);
  EXPECT_EQ(to_string(chains[0]), "nod1:start = speech1:syncstart1 = 0");
  EXPECT_EQ(to_string(chains[1]), "nod1:end = 9");
}

}  // namespace
}  // namespace coverbal::bml_judge
