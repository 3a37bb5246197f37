// The face model: its named weight channels, the viseme of every espeak-ng phoneme with its co-articulation
// parameters, brow, blink and jaw parameters, and the channels each emotional expression drives. Built once
// from data/face/*.json and constant afterwards; any number of agents share it (the Pinocchio model/data
// split: per-agent state lives in a FacePlan).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace coverbal::face {

// The 15 MPEG-4 / Oculus visemes, in the order of their channels.
enum class Viseme : std::uint8_t {
  kSil,
  kPP,
  kFF,
  kTH,
  kDD,
  kKk,
  kCH,
  kSS,
  kNn,
  kRR,
  kAa,
  kE,
  kIh,
  kOh,
  kOu
};
inline constexpr int kVisemeCount = 15;
// "sil", "PP", ... "ou".
std::string_view viseme_name(Viseme v);

// A viseme's co-articulation after Cohen & Massaro (1993): a phoneme's dominance over the mouth is alpha
// inside its segment and falls off as alpha * exp(-theta * d) at distance d (seconds) before it
// (theta_before: anticipation) and after it (theta_after: carry-over).
struct VisemeParams {
  float alpha = 1.0f;
  float theta_before = 20.0f;  // 1/s
  float theta_after = 20.0f;   // 1/s
  float jaw = 0.0f;            // jaw opening, 0..1 of JawParams::speech_max
};

// What one phoneme asks of the mouth.
struct VisemeTarget {
  Viseme viseme = Viseme::kSil;
  float alpha = 1.0f;  // the viseme's alpha, or less for a phoneme the neighbours show through (h, ?)
};

struct BrowParams {
  float attack = 0.12f;  // s: the brow rises before the accented syllable
  float decay = 0.3f;    // s: and settles after it
  float accent = 0.35f;  // height on a pitch accent
  float nucleus = 0.8f;  // height on the nucleus
};

struct BlinkParams {
  float min_interval = 1.5f;  // s between blinks: min + exponential(mean - min), at most max
  float mean_interval = 4.0f;
  float max_interval = 9.0f;
  float close = 0.06f;   // s: lid closing
  float closed = 0.03f;  // s: held shut
  float open = 0.12f;    // s: reopening
};

// The named channels of every face, in order: viseme_sil .. viseme_ou, brow_up, brow_down, blink, happy,
// sad, angry, surprised (data/face/channels.json; the GLB avatar's morph targets carry the same names).
class FaceModel {
 public:
  // Builds a model from the three files' JSON; throws coverbal::Error naming the file and the path on
  // anything malformed or missing (a viseme without parameters, a channel the engine needs, an expression
  // driving an unknown channel) and on unknown keys (the phoneme tables and expressions take any name).
  static FaceModel from_json(std::string_view channels_json, std::string_view visemes_json,
                             std::string_view face_json);

  int channel_count() const { return static_cast<int>(channels_.size()); }
  const std::string& channel(int c) const { return channels_[c]; }
  const std::vector<std::string>& channels() const { return channels_; }
  int find_channel(std::string_view name) const;  // -1 if none

  int viseme_channel(Viseme v) const { return viseme_channel_[static_cast<int>(v)]; }
  int brow_up_channel() const { return brow_up_channel_; }
  int blink_channel() const { return blink_channel_; }

  const VisemeParams& viseme(Viseme v) const { return visemes_[static_cast<int>(v)]; }
  // The target of an espeak-ng phoneme of voice "en" or "de"; nullopt when the tables lack it.
  std::optional<VisemeTarget> target(std::string_view voice, std::string_view phoneme) const;
  // Every phoneme the tables map for a voice (its own entries and the common ones).
  std::vector<std::string> mapped_phonemes(std::string_view voice) const;

  float jaw_speech_max() const { return jaw_speech_max_; }  // radians
  const BrowParams& brow() const { return brow_; }
  const BlinkParams& blink() const { return blink_; }

  // The channel weights an expression drives at intensity 1 ("happy" -> happy 1; "angry" -> angry 1,
  // brow_down 0.7); nullptr for an unknown expression.
  const std::vector<std::pair<int, float>>* expression(std::string_view name) const;
  std::vector<std::string> expression_names() const;

 private:
  std::vector<std::string> channels_;
  std::array<int, kVisemeCount> viseme_channel_{};
  int brow_up_channel_ = -1, blink_channel_ = -1;
  std::array<VisemeParams, kVisemeCount> visemes_{};
  std::unordered_map<std::string, VisemeTarget> common_;
  std::unordered_map<std::string, std::unordered_map<std::string, VisemeTarget>> by_voice_;
  float jaw_speech_max_ = 0.0f;
  BrowParams brow_;
  BlinkParams blink_;
  std::vector<std::pair<std::string, std::vector<std::pair<int, float>>>> expressions_;
};

}  // namespace coverbal::face
