// What an engine planned and performed, and when: the words and marks as spoken, the chunks with their
// states, the gestures with their phases, visemes and pitch accents, and both wrists' speed. Seconds on the
// engine's clock (for `coverbal render`: from the first sample of speech.wav). `coverbal render` writes it
// as timeline.json.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace coverbal {

// A chunk's processing states (Kopp & Wachsmuth 2004, Figure 3).
enum class ChunkState : std::uint8_t { kInPrep, kPending, kLurking, kInExec, kSubsiding, kDone };
const char* to_string(ChunkState state);  // "InPrep", "Pending", ...

enum class GesturePhase : std::uint8_t { kPreparation, kStroke, kHold, kRetraction };
const char* to_string(GesturePhase phase);  // "preparation", "stroke", "hold", "retraction"

// How a gesture's movement ended: back to the rest position, to the interim rest position in anticipation
// of a next chunk, or straight into the next gesture's preparation (co-articulation).
enum class Transition : std::uint8_t { kRest, kInterimRest, kDirect };
const char* to_string(Transition transition);  // "rest", "interim_rest", "direct"

struct TimelineWord {
  std::string text;
  double start = 0.0, end = 0.0;
  int chunk = 0;
};

struct TimelineMark {
  std::string id;
  double time = 0.0;
};

struct TimelineChunk {
  int index = 0;
  int utterance = 0;
  double speech_start = 0.0, speech_end = 0.0;
  std::optional<double> nucleus;
  std::vector<std::pair<ChunkState, double>> states;  // every change, in order
  double pause_before = 0.0;   // silence since the previous phrase ended (0 for the first)
  double pause_stretch = 0.0;  // how much of it a gesture preparation added to the normal pause
};

struct TimelinePhase {
  GesturePhase type = GesturePhase::kPreparation;
  double start = 0.0, end = 0.0;
};

struct TimelineGesture {
  std::string id;
  int chunk = -1;                 // -1: timed in seconds, outside the chunks
  std::vector<std::string> arms;  // "right_arm", "left_arm"
  double affiliate_start = 0.0, affiliate_end = 0.0;
  std::string focus;  // empty: none
  std::vector<TimelinePhase> phases;
  std::vector<double> breakpoints;  // the wrist movement's segmentation points (preparation's end included)
  Transition transition = Transition::kRest;
  int repetitions = 1;
  // Seconds the stroke began after its synchrony point because its arm was still busy with an earlier
  // gesture or its preparation could not be shorter (the later gesture waits; 0 normally).
  double stroke_delay = 0.0;
};

struct TimelineViseme {
  std::string viseme;
  double start = 0.0, end = 0.0;
};

struct TimelineAccent {
  double time = 0.0;  // the accented syllable's start
  double end = 0.0;
  bool nucleus = false;
  int chunk = 0;
};

struct Timeline {
  double fps = 60.0;
  double duration = 0.0;
  std::vector<TimelineWord> words;
  std::vector<TimelineMark> marks;
  std::vector<TimelineChunk> chunks;
  std::vector<TimelineGesture> gestures;
  std::vector<TimelineViseme> visemes;
  std::vector<TimelineAccent> accents;
  // Both wrists' speed (m/s) at every frame of the recording (empty when nothing was recorded).
  std::vector<float> right_wrist_speed, left_wrist_speed;
};

}  // namespace coverbal
