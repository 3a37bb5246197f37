// The shared corpus: every BMLRealizerTester case reads without error (a block without id is the one error,
// where the file's root has no id), with as many behaviours as the file has behaviour elements (counted here
// with pugixml, independently of the reader) and every speech's <sync> ids in order; and the <bml> files of
// the ASAP MURML corpus read their <murmlgesture>s.
#include <filesystem>
#include <fstream>
#include <pugixml.hpp>
#include <sstream>

#include "test_util.h"

namespace coverbal::bml {
namespace {

std::string local(const char* name) {
  const std::string n(name);
  const std::size_t colon = n.rfind(':');
  return colon == std::string::npos ? n : n.substr(colon + 1);
}

std::vector<std::filesystem::path> files_under(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  if (!std::filesystem::is_directory(dir)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The behaviour elements of a block: its element children but <constraint>.
std::vector<pugi::xml_node> behavior_elements(const pugi::xml_node& root) {
  std::vector<pugi::xml_node> out;
  for (const pugi::xml_node c : root.children()) {
    if (c.type() == pugi::node_element && local(c.name()) != "constraint") out.push_back(c);
  }
  return out;
}

std::vector<std::string> sync_ids(const pugi::xml_node& speech) {
  std::vector<std::string> out;
  for (const pugi::xml_node t : speech.children()) {
    if (local(t.name()) != "text") continue;
    for (const pugi::xml_node s : t.children()) {
      if (local(s.name()) == "sync") out.push_back(s.attribute("id").value());
    }
  }
  return out;
}

void check_file(const std::filesystem::path& path, int& murml_behaviors) {
  SCOPED_TRACE(path.string());
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(path.c_str())) << "pugixml cannot read it";
  const pugi::xml_node root = doc.document_element();
  const auto r = read_file(path, builtin::vocabulary());
  const auto errors = test::messages_of(r, spec::Severity::kError);
  if (!root.attribute("id")) {
    ASSERT_EQ(errors.size(), 1u) << ::testing::PrintToString(errors);
    EXPECT_NE(errors[0].find("no id"), std::string::npos) << errors[0];
  } else {
    EXPECT_THAT(errors, ::testing::IsEmpty());
  }
  const auto elements = behavior_elements(root);
  ASSERT_EQ(r.block.behaviors.size(), elements.size());
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const Behavior& b = r.block.behaviors[i];
    EXPECT_EQ(b.id, elements[i].attribute("id").value());
    if (b.kind == BehaviorKind::kSpeech) {
      std::vector<std::string> read_ids;
      for (const TextItem& t : b.text) {
        if (t.kind == TextItem::Kind::kSync) read_ids.push_back(t.text);
      }
      EXPECT_EQ(read_ids, sync_ids(elements[i])) << b.id;
    }
    if (b.kind == BehaviorKind::kMurmlGesture || b.kind == BehaviorKind::kMurmlFace) {
      EXPECT_TRUE(b.murml.has_value()) << b.id;
      ++murml_behaviors;
    }
  }
}

TEST(BmlCorpus, EveryRealizerTesterCaseReads) {
  const auto files = files_under(std::filesystem::path(COVERBAL_SHARED_DIR) / "corpus" /
                                 "bml-realizer-tester" / "testcases");
  ASSERT_GE(files.size(), 50u) << "the corpus is missing";
  int murml = 0;
  for (const auto& f : files) check_file(f, murml);
  EXPECT_GE(murml, 5);  // the murml/ cases
}

// Bad input never throws: every case cut short at many places reads to diagnostics, with an error for a cut
// that leaves the XML unclosed.
TEST(BmlCorpus, EveryCaseCutShortReadsToDiagnostics) {
  for (const auto& f : files_under(std::filesystem::path(COVERBAL_SHARED_DIR) / "corpus" /
                                   "bml-realizer-tester" / "testcases")) {
    const std::string text = text_of(f);
    const std::size_t last = text.find_last_of('>');
    for (std::size_t cut = 0; cut < last; cut += 13) {
      ReadResult r;
      EXPECT_NO_THROW(r = read(std::string_view(text).substr(0, cut), "cut.xml", builtin::vocabulary()))
          << f << " cut at " << cut;
      EXPECT_FALSE(r.ok()) << f << " cut at " << cut;
    }
  }
}

TEST(BmlCorpus, TheBmlFilesOfTheAsapMurmlCorpusReadTheirMurmlGestures) {
  int bml_files = 0;
  int murml = 0;
  for (const auto& f : files_under(std::filesystem::path(COVERBAL_SHARED_DIR) / "corpus" / "asap-murml")) {
    if (text_of(f).find("<bml") == std::string::npos) continue;
    ++bml_files;
    check_file(f, murml);
  }
  // Today the ASAP corpus holds no <bml> file (its MURML is in utterances and lexicons); the test reads any
  // that come.
  RecordProperty("bml_files", bml_files);
  EXPECT_GE(murml, 0);
}

}  // namespace
}  // namespace coverbal::bml
