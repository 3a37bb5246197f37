// Shared by the judge's tests: the corpus, and hand-written feedback.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bml_judge/judge.h"

namespace coverbal::bml_judge::test {

inline std::filesystem::path corpus_root() {
  return std::filesystem::path(COVERBAL_SHARED_DIR) / "corpus/bml-realizer-tester/testcases/bml-1";
}

inline std::vector<std::filesystem::path> corpus_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(corpus_root())) {
    if (e.is_regular_file() && e.path().extension() == ".xml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// One feedback element: "bml1:start"/"bml1:end" is blockProgress (time unused), "bml1:g1:stroke" a
// syncPointProgress with time and globalTime.
struct Ev {
  std::string id;
  double time;
  double global;
};

inline std::string element(const Ev& e) {
  const auto colons = std::count(e.id.begin(), e.id.end(), ':');
  if (colons == 1) {
    return "<blockProgress id=\"" + e.id + "\" globalTime=\"" + std::to_string(e.global) +
           "\" characterId=\"Max\"/>\n";
  }
  return "<syncPointProgress id=\"" + e.id + "\" time=\"" + std::to_string(e.time) + "\" globalTime=\"" +
         std::to_string(e.global) + "\" characterId=\"Max\"/>\n";
}

// A feedback.xml holding the elements in the order given, then extra (warnings) as written.
inline std::string feedback_xml(const std::vector<Ev>& evs, const std::string& extra = "") {
  std::string s = "<feedback xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\">\n";
  for (const Ev& e : evs) s += element(e);
  return s + extra + "</feedback>\n";
}

inline Verdict judge_xml(const Scenario& s, const std::vector<Ev>& evs, const std::string& extra = "") {
  return judge(s, parse_feedback(feedback_xml(evs, extra), "hand-written"));
}

inline bool has_failure(const Verdict& v, const std::string& part) {
  for (const std::string& f : v.failures) {
    if (f.find(part) != std::string::npos) return true;
  }
  return false;
}

}  // namespace coverbal::bml_judge::test
