// Embedding coverbal: perform the paper's Figure 2 utterance on the simulated clock through the public API
// (<coverbal/engine.h>) and print what was performed. Exits 0 only when words were spoken, the gesture's
// phases were seen and no error was reported.
#include <coverbal/engine.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <set>

namespace {

// Kopp & Wachsmuth 2004, Figure 2: "And now take the bar, and make it this big", the gesture on "this big".
constexpr const char* kUtterance = R"murml(<definition><utterance>
  <specification>
    And now take the bar <time id="t1" chunkborder="true"/> and make it <time id="t2"/> this big. <time id="t3"/>
  </specification>
  <behaviorspec id="gesture_1"><gesture>
    <affiliate onset="t2" end="t3" focus="this"/>
    <constraints><symmetrical dominant="right_arm" symmetry="SymMS"><parallel>
      <static slot="HandShape" value="BSflat(FBround all o)(ThCpart o)"/>
      <static slot="PalmOrientation" value="DirL"/>
      <static slot="ExtFingerOrientation" value="DirA"/>
      <static slot="HandLocation" value="LocChest LocCenterRight LocNorm"/>
    </parallel></symmetrical></constraints>
  </gesture></behaviorspec>
</utterance></definition>)murml";

}  // namespace

int main() {
  // One model (the body, its limits, the vocabulary, the parameters), shared by every engine made from it.
  const std::shared_ptr<const coverbal::Model> model = coverbal::Model::builtin();
  coverbal::Engine engine(model, {.clock = coverbal::Clock::kSimulated, .voice = "en"});
  const coverbal::SubmitResult submitted = engine.submit_murml(kUtterance, "figure2.xml");
  for (const auto& d : submitted.diagnostics) std::printf("%s\n", coverbal::spec::to_string(d).c_str());
  if (!submitted.ok()) return 1;

  int words = 0, phases = 0, errors = 0;
  double speech = 0.0;                    // seconds of audio handed out (play e.speech->samples)
  std::set<coverbal::GesturePhase> seen;  // which kinds of phase began
  double max_angle = 0.0;                 // the largest joint rotation (radians): the body did move
  while (!engine.idle() && engine.time() < 60.0) {
    engine.advance(1.0 / 60.0);
    for (const coverbal::Event& e : engine.poll_events()) {
      using Kind = coverbal::Event::Kind;
      if (e.kind == Kind::kWord) ++words;
      if (e.kind == Kind::kSpeechStart) speech += e.speech->end() - e.speech->start;
      if (e.kind == Kind::kPhaseStart) {
        ++phases;
        seen.insert(e.phase);
      }
      if (e.kind == Kind::kError) {
        ++errors;
        std::printf("error: %s\n", e.text.c_str());
      }
    }
    for (const coverbal::JointRotation& r : engine.joint_rotations()) {
      max_angle = std::fmax(max_angle, 2.0 * std::acos(std::fmin(1.0, std::fabs(r.w))));
    }
  }

  std::printf("performed in %.2f s: %d words (%.2f s of speech), %d gesture phases (", engine.time(), words,
              speech, phases);
  for (coverbal::GesturePhase p : seen) std::printf(" %s", coverbal::to_string(p));
  std::printf(" ), %zu joints, largest rotation %.0f degrees, %d errors\n", engine.joint_rotations().size(),
              max_angle * 180.0 / std::numbers::pi, errors);
  const bool performed = engine.idle() && words > 0 && speech > 0.0 &&
                         seen.count(coverbal::GesturePhase::kStroke) > 0 && errors == 0 && max_angle > 0;
  return performed ? 0 : 1;
}
