// coverbal-bml-judge CASE_OR_FOLDER FEEDBACK.xml: judges a realizer's feedback.xml for one BMLRealizerTester
// case file or multi-block folder and prints the verdict. Exit 0 pass, 1 fail, 2 usage or unreadable input.
// A developer's tool, not installed.
#include <iostream>

#include "bml_judge/judge.h"

int main(int argc, char** argv) {
  using namespace coverbal::bml_judge;
  if (argc != 3) {
    std::cerr << "usage: coverbal-bml-judge CASE_OR_FOLDER FEEDBACK.xml\n";
    return 2;
  }
  try {
    const Scenario scenario = scenario_of(argv[1]);
    const Feedback feedback = read_feedback(argv[2]);
    std::cout << "order:";
    for (const auto& f : scenario.files) std::cout << " " << f.filename().string();
    std::cout << "\n";
    const Verdict verdict = judge(scenario, feedback);
    std::cout << verdict.to_string();
    return verdict.passed() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "coverbal-bml-judge: " << e.what() << "\n";
    return 2;
  }
}
