#include "face/face_model.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "common/embedded_data.h"
#include "common/error.h"

namespace coverbal::face {
namespace {

using json = nlohmann::json;

constexpr std::array<std::string_view, kVisemeCount> kVisemeNames = {
    "sil", "PP", "FF", "TH", "DD", "kk", "CH", "SS", "nn", "RR", "aa", "E", "ih", "oh", "ou"};
constexpr float kDegToRad = 3.14159265358979323846f / 180.0f;

std::optional<Viseme> parse_viseme(std::string_view s) {
  for (int v = 0; v < kVisemeCount; ++v) {
    if (kVisemeNames[v] == s) return static_cast<Viseme>(v);
  }
  return std::nullopt;
}

float positive(const json& j, const char* key, const std::string& where) {
  const float v = j.at(key).get<float>();
  if (!(v > 0.0f) || !std::isfinite(v)) throw Error(where + ": " + key + " must be positive");
  return v;
}

float unit(const json& j, const char* key, const std::string& where) {
  const float v = j.at(key).get<float>();
  if (!(v >= 0.0f && v <= 1.0f)) throw Error(where + ": " + key + " must lie in [0, 1]");
  return v;
}

}  // namespace

std::string_view viseme_name(Viseme v) { return kVisemeNames[static_cast<int>(v)]; }

FaceModel FaceModel::from_json(std::string_view channels_json, std::string_view visemes_json,
                               std::string_view face_json) {
  FaceModel m;
  try {
    const json channels = json::parse(channels_json).at("channels");
    for (const auto& c : channels) {
      const auto name = c.get<std::string>();
      if (m.find_channel(name) >= 0) throw Error("face/channels.json: channel '" + name + "' appears twice");
      m.channels_.push_back(name);
    }
    auto require = [&](const std::string& name) {
      const int c = m.find_channel(name);
      if (c < 0) throw Error("face/channels.json: the channel '" + name + "' is missing");
      return c;
    };
    for (int v = 0; v < kVisemeCount; ++v)
      m.viseme_channel_[v] = require("viseme_" + std::string(kVisemeNames[v]));
    m.brow_up_channel_ = require("brow_up");
    m.blink_channel_ = require("blink");

    const json vis = json::parse(visemes_json);
    for (int v = 0; v < kVisemeCount; ++v) {
      const std::string where = "face/visemes.json: viseme " + std::string(kVisemeNames[v]);
      const json& p = vis.at("visemes").at(std::string(kVisemeNames[v]));
      m.visemes_[v] = VisemeParams{unit(p, "alpha", where), positive(p, "theta_before", where),
                                   positive(p, "theta_after", where), unit(p, "jaw", where)};
    }
    const json& weak = vis.at("weak_phonemes");
    auto table = [&](const json& t, const std::string& where) {
      std::unordered_map<std::string, VisemeTarget> out;
      for (const auto& [phoneme, name] : t.items()) {
        const auto v = parse_viseme(name.get<std::string>());
        if (!v)
          throw Error(where + ": phoneme '" + phoneme + "' maps to unknown viseme '" +
                      name.get<std::string>() + "'");
        VisemeTarget target{*v, m.visemes_[static_cast<int>(*v)].alpha};
        if (weak.contains(phoneme))
          target.alpha = unit(weak, phoneme.c_str(), "face/visemes.json: weak_phonemes");
        out.emplace(phoneme, target);
      }
      return out;
    };
    const json& phonemes = vis.at("phonemes");
    m.common_ = table(phonemes.at("common"), "face/visemes.json: phonemes.common");
    for (const auto& [voice, t] : phonemes.items()) {
      if (voice != "common") m.by_voice_.emplace(voice, table(t, "face/visemes.json: phonemes." + voice));
    }

    const json face = json::parse(face_json);
    m.jaw_speech_max_ = positive(face.at("jaw"), "speech_max_deg", "face/face.json: jaw") * kDegToRad;
    const json& brow = face.at("brow");
    m.brow_ = BrowParams{
        positive(brow, "attack_s", "face/face.json: brow"), positive(brow, "decay_s", "face/face.json: brow"),
        unit(brow, "accent", "face/face.json: brow"), unit(brow, "nucleus", "face/face.json: brow")};
    const json& blink = face.at("blink");
    const std::string bw = "face/face.json: blink";
    m.blink_ = BlinkParams{positive(blink, "min_interval_s", bw), positive(blink, "mean_interval_s", bw),
                           positive(blink, "max_interval_s", bw), positive(blink, "close_s", bw),
                           positive(blink, "closed_s", bw),       positive(blink, "open_s", bw)};
    if (!(m.blink_.min_interval <= m.blink_.mean_interval &&
          m.blink_.mean_interval <= m.blink_.max_interval)) {
      throw Error(bw + ": intervals must satisfy min <= mean <= max");
    }
    if (m.blink_.close + m.blink_.closed + m.blink_.open >= m.blink_.min_interval) {
      throw Error(bw + ": a blink must be shorter than the shortest interval");
    }
    for (const auto& [name, drives] : face.at("expressions").items()) {
      std::vector<std::pair<int, float>> w;
      for (const auto& [channel, weight] : drives.items()) {
        const int c = m.find_channel(channel);
        if (c < 0)
          throw Error("face/face.json: expression '" + name + "' drives unknown channel '" + channel + "'");
        w.emplace_back(c, unit(drives, channel.c_str(), "face/face.json: expression " + name));
      }
      m.expressions_.emplace_back(name, std::move(w));
    }
  } catch (const json::exception& e) {
    throw Error(std::string("face data: ") + e.what());
  }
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
