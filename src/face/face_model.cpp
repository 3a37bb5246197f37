#include "face/face_model.h"

#include <algorithm>
#include <cmath>

#include "common/embedded_data.h"
#include "common/error.h"
#include "common/json_reader.h"

namespace coverbal::face {
namespace {

using data::JsonObject;
using data::JsonValue;

constexpr std::array<std::string_view, kVisemeCount> kVisemeNames = {
    "sil", "PP", "FF", "TH", "DD", "kk", "CH", "SS", "nn", "RR", "aa", "E", "ih", "oh", "ou"};
constexpr float kDegToRad = 3.14159265358979323846f / 180.0f;

std::optional<Viseme> parse_viseme(std::string_view s) {
  for (int v = 0; v < kVisemeCount; ++v) {
    if (kVisemeNames[v] == s) return static_cast<Viseme>(v);
  }
  return std::nullopt;
}

// A number in (0, hi].
float positive(const JsonValue& v, double hi) {
  const auto x = static_cast<float>(v.number(0.0, hi));
  if (!(x > 0.0f)) v.fail("must be positive");
  return x;
}

float unit(const JsonValue& v) { return static_cast<float>(v.number(0.0, 1.0)); }

// Seconds of a blink or a brow movement, rates of co-articulation (1/s): far beyond any face.
constexpr double kMaxSeconds = 60.0;
constexpr double kMaxRate = 1000.0;

}  // namespace

std::string_view viseme_name(Viseme v) { return kVisemeNames[static_cast<int>(v)]; }

FaceModel FaceModel::from_json(std::string_view channels_json, std::string_view visemes_json,
                               std::string_view face_json) {
  FaceModel m;
  data::read_json(channels_json, "face/channels.json", [&](const JsonObject& root) {
    root.comment("about");
    const data::JsonArray channels = root.array("channels");
    root.finish();
    for (const JsonValue c : channels) {
      const std::string name = c.string();
      if (m.find_channel(name) >= 0) c.fail("channel '" + name + "' appears twice");
      m.channels_.push_back(name);
    }
    auto require = [&](const std::string& name) {
      const int c = m.find_channel(name);
      if (c < 0) channels.fail("the channel '" + name + "' is missing");
      return c;
    };
    for (int v = 0; v < kVisemeCount; ++v)
      m.viseme_channel_[v] = require("viseme_" + std::string(kVisemeNames[v]));
    m.brow_up_channel_ = require("brow_up");
    m.blink_channel_ = require("blink");
  });

  data::read_json(visemes_json, "face/visemes.json", [&](const JsonObject& root) {
    root.comment("about");
    const JsonObject visemes = root.object("visemes");
    for (int v = 0; v < kVisemeCount; ++v) {
      const JsonObject p = visemes.object(kVisemeNames[v]);
      m.visemes_[v] = VisemeParams{unit(p.at("alpha")), positive(p.at("theta_before"), kMaxRate),
                                   positive(p.at("theta_after"), kMaxRate), unit(p.at("jaw"))};
      p.finish();
    }
    visemes.finish();
    // Phonemes the neighbours show through (h, ?): their alpha replaces their viseme's.
    std::unordered_map<std::string, float> weak;
    for (const auto& [phoneme, alpha] : root.object("weak_phonemes").entries())
      weak.emplace(phoneme, unit(alpha));
    auto table = [&](const JsonObject& t) {
      std::unordered_map<std::string, VisemeTarget> out;
      for (const auto& [phoneme, name_value] : t.entries()) {
        const std::string name = name_value.string();
        const auto v = parse_viseme(name);
        if (!v)
          name_value.fail(
              std::string("phoneme '").append(phoneme).append("' maps to unknown viseme '").append(name) +
              "'");
        VisemeTarget target{*v, m.visemes_[static_cast<int>(*v)].alpha};
        if (const auto w = weak.find(phoneme); w != weak.end()) target.alpha = w->second;
        out.emplace(phoneme, target);
      }
      return out;
    };
    const JsonObject phonemes = root.object("phonemes");
    root.finish();
    phonemes.at("common");  // required; the voices' own tables are optional
    for (const auto& [voice, t] : phonemes.entries()) {
      if (voice == "common") {
        m.common_ = table(t.object());
      } else {
        m.by_voice_.emplace(voice, table(t.object()));
      }
    }
  });

  data::read_json(face_json, "face/face.json", [&](const JsonObject& root) {
    root.comment("about");
    const JsonObject jaw = root.object("jaw");
    m.jaw_speech_max_ = positive(jaw.at("speech_max_deg"), 90.0) * kDegToRad;
    jaw.finish();
    const JsonObject brow = root.object("brow");
    m.brow_ =
        BrowParams{positive(brow.at("attack_s"), kMaxSeconds), positive(brow.at("decay_s"), kMaxSeconds),
                   unit(brow.at("accent")), unit(brow.at("nucleus"))};
    brow.finish();
    const JsonObject blink = root.object("blink");
    auto seconds = [&](const char* key) { return positive(blink.at(key), kMaxSeconds); };
    m.blink_ = BlinkParams{seconds("min_interval_s"), seconds("mean_interval_s"), seconds("max_interval_s"),
                           seconds("close_s"),        seconds("closed_s"),        seconds("open_s")};
    blink.finish();
    if (!(m.blink_.min_interval <= m.blink_.mean_interval &&
          m.blink_.mean_interval <= m.blink_.max_interval)) {
      blink.fail("intervals must satisfy min <= mean <= max");
    }
    if (m.blink_.close + m.blink_.closed + m.blink_.open >= m.blink_.min_interval) {
      blink.fail("a blink must be shorter than the shortest interval");
    }
    for (const auto& [name, drives] : root.object("expressions").entries()) {
      std::vector<std::pair<int, float>> w;
      for (const auto& [channel, weight] : drives.object().entries()) {
        const int c = m.find_channel(channel);
        if (c < 0)
          weight.fail(
              std::string("expression '").append(name).append("' drives unknown channel '").append(channel) +
              "'");
        w.emplace_back(c, unit(weight));
      }
      m.expressions_.emplace_back(name, std::move(w));
    }
  });
  return m;
}

int FaceModel::find_channel(std::string_view name) const {
  const auto it = std::find(channels_.begin(), channels_.end(), name);
  return it == channels_.end() ? -1 : static_cast<int>(it - channels_.begin());
}

std::optional<VisemeTarget> FaceModel::target(std::string_view voice, std::string_view phoneme) const {
  const std::string key(phoneme);
  if (const auto v = by_voice_.find(std::string(voice)); v != by_voice_.end()) {
    if (const auto it = v->second.find(key); it != v->second.end()) return it->second;
  }
  if (const auto it = common_.find(key); it != common_.end()) return it->second;
  return std::nullopt;
}

std::vector<std::string> FaceModel::mapped_phonemes(std::string_view voice) const {
  std::vector<std::string> out;
  for (const auto& [p, t] : common_) out.push_back(p);
  if (const auto v = by_voice_.find(std::string(voice)); v != by_voice_.end()) {
    for (const auto& [p, t] : v->second) {
      if (!common_.contains(p)) out.push_back(p);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

const std::vector<std::pair<int, float>>* FaceModel::expression(std::string_view name) const {
  for (const auto& [n, w] : expressions_) {
    if (n == name) return &w;
  }
  return nullptr;
}

std::vector<std::string> FaceModel::expression_names() const {
  std::vector<std::string> out;
  for (const auto& [n, w] : expressions_) out.push_back(n);
  return out;
}

}  // namespace coverbal::face
