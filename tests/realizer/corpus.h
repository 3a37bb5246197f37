// The BMLRealizerTester corpus as the realizer's tests run it — rendered offline
// (tests/realizer/corpus_judge_test.cpp) and performed live through coverbal serve
// (tests/serve/live_judge_test.cpp): where it is, how a case file is read, and the scenarios that pass
// today (docs/bml.md says what the others still need), each of which must pass the judge.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace coverbal::test {

inline const std::filesystem::path kCorpus =
    std::filesystem::path(COVERBAL_SHARED_DIR) / "corpus/bml-realizer-tester/testcases/bml-1";

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline const std::vector<std::string> kPassing = {
    "asap/activate",
    "asap/appendafter",
    "asap/chunking",
    "asap/chunkingconflictres",
    "asap/chunkspeech",
    "asap/interrupt",
    "asap/interruptbehavior",
    "asap/interruptblock",
    "asap/parametervaluechange",
    "asap/parametervaluechange.xml",
    "asap/preplan",
    "bmlis/filler.xml",
    "bmlis/speech_retime.xml",
    "bmlt/transition.xml",
    "core/appendandreplace",
    "core/bmlnoid.xml",
    "core/empty.xml",
    "core/replace",
    "core/testbeatgesture.xml",
    "core/testface.xml",
    "core/testgaze.xml",
    "core/testgazeoverlap.xml",
    "core/testgazeshift.xml",
    "core/testgazewaist.xml",
    "core/testnodlong.xml",
    "core/testpoint.xml",
    "core/testpose.xml",
    "core/testshortbeh.xml",
    "core/testspeech.xml",
    "core/testspeech2.xml",
    "core/testspeechgestures.xml",
    "core/testspeech_nodtimedtosync.xml",
    "core/testspeech_nodtimedtosyncinverseorder.xml",
    "core/testspeechandnod_synctimed.xml",
    "core/testspeechappend.xml",
    "core/testspeechgesturesync2x.xml",
    "murml/murmlbodykeyframe.xml",
    "murml/murmlfacekeyframe.xml",
    "murml/murmlhandlocation.xml",
    "murml/murmlpalmorientation.xml",
    "murml/murmlrelativepalmorientation.xml",
};

}  // namespace coverbal::test
