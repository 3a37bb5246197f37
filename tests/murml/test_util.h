// Helpers shared by the MURML tests: reading files, parsing strings, finding diagnostics.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/builtin.h"
#include "murml/reader.h"
#include "murml/resolver.h"

namespace coverbal::murml::test {

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::filesystem::path shared_dir() { return COVERBAL_SHARED_DIR; }
inline std::filesystem::path test_dir() { return COVERBAL_MURML_TEST_DATA; }

// The corpus the issue names: every file must read and resolve without error.
inline std::vector<std::filesystem::path> corpus_files() {
  std::vector<std::filesystem::path> files;
  const auto add = [&](const std::filesystem::path& dir, const std::string& ext) {
    if (!std::filesystem::is_directory(dir)) return;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() == ext) files.push_back(e.path());
    }
  };
  const auto corpus = shared_dir() / "corpus";
  add(corpus / "asap-murml" / "examples", ".us");
  add(corpus / "asap-murml" / "gestures", ".xml");
  add(corpus / "bml-realizer-tester" / "testcases" / "bml-1" / "murml", ".xml");
  std::sort(files.begin(), files.end());
  return files;
}

// The first diagnostic of that severity whose message contains `text`, or null.
inline const spec::Diagnostic* find(const std::vector<spec::Diagnostic>& ds, const std::string& text,
                                    spec::Severity severity = spec::Severity::kError) {
  for (const auto& d : ds) {
    if (d.severity == severity && d.message.find(text) != std::string::npos) return &d;
  }
  return nullptr;
}

inline std::string dump(const std::vector<spec::Diagnostic>& ds) {
  std::string out;
  for (const auto& d : ds) out += spec::to_string(d) + "\n";
  return out;
}

inline int errors(const std::vector<spec::Diagnostic>& ds) {
  return static_cast<int>(std::count_if(ds.begin(), ds.end(),
                                        [](const auto& d) { return d.severity == spec::Severity::kError; }));
}

// Reads and resolves; diagnostics of both steps.
struct Checked {
  ReadResult read;
  ResolveResult resolved;
  std::vector<spec::Diagnostic> all;
};
inline Checked check(std::string_view text, std::string_view name = "test.xml") {
  Checked c;
  c.read = parse(text, name, builtin::vocabulary());
  c.all = c.read.diagnostics;
  if (c.read.ok()) {
    c.resolved = resolve(c.read.utterance, builtin::body_vocabulary());
    c.all.insert(c.all.end(), c.resolved.diagnostics.begin(), c.resolved.diagnostics.end());
  }
  return c;
}

// A murml-description around constraints, on line 1 (so a constraint on its own line N is at line N).
inline std::string description(const std::string& body) {
  return "<murml-description scope=\"hand\">\n" + body + "\n</murml-description>\n";
}

}  // namespace coverbal::murml::test
