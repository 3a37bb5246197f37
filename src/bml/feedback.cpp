#include "bml/feedback.h"

#include <algorithm>
#include <cstdio>
#include <pugixml.hpp>
#include <stdexcept>

namespace coverbal::bml {
namespace {

std::string seconds(double t) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4f", t);
  return buffer;
}

struct StringWriter : pugi::xml_writer {
  std::string out;
  void write(const void* data, std::size_t size) override {
    out.append(static_cast<const char*>(data), size);
  }
};

std::string print(const pugi::xml_node& node) {
  StringWriter w;
  node.print(w, "", pugi::format_raw | pugi::format_no_declaration);
  return std::move(w.out);
}

void append(pugi::xml_node parent, const Feedback& f) {
  switch (f.kind) {
    case Feedback::Kind::kBlockProgress: {
      auto e = parent.append_child("blockProgress");
      e.append_attribute("id") = f.id.c_str();
      e.append_attribute("globalTime") = seconds(f.global_time).c_str();
      if (!f.character.empty()) e.append_attribute("characterId") = f.character.c_str();
      return;
    }
    case Feedback::Kind::kSyncPointProgress: {
      auto e = parent.append_child("syncPointProgress");
      e.append_attribute("id") = f.id.c_str();
      e.append_attribute("time") = seconds(f.time).c_str();
      e.append_attribute("globalTime") = seconds(f.global_time).c_str();
      if (!f.character.empty()) e.append_attribute("characterId") = f.character.c_str();
      return;
    }
    case Feedback::Kind::kWarning: {
      auto e = parent.append_child("warningFeedback");
      e.append_attribute("id") = f.id.c_str();
      e.append_attribute("type") = std::string(to_string(f.warning)).c_str();
      if (!f.character.empty()) e.append_attribute("characterId") = f.character.c_str();
      e.append_child(pugi::node_pcdata).set_value(f.text.c_str());
      return;
    }
    case Feedback::Kind::kPrediction: {
      auto e = parent.append_child("predictionFeedback");
      if (!f.character.empty()) e.append_attribute("characterId") = f.character.c_str();
      // The planned block, as prediction() wrote it (well-formed by construction).
      e.append_buffer(f.text.data(), f.text.size());
      return;
    }
  }
}

}  // namespace

std::string to_xml(const Feedback& feedback) {
  pugi::xml_document doc;
  append(doc, feedback);
  return print(doc.first_child());
}

std::string feedback_document(std::span<const Feedback> feedback) {
  std::vector<std::string> elements;
  elements.reserve(feedback.size());
  for (const Feedback& f : feedback) elements.push_back(to_xml(f));
  return feedback_document(std::span<const std::string>(elements));
}

std::string feedback_document(std::span<const std::string> elements) {
  pugi::xml_document doc;
  auto root = doc.append_child("feedback");
  root.append_attribute("xmlns") = std::string(kBmlNamespace).c_str();
  for (const std::string& e : elements) {
    if (!root.append_buffer(e.data(), e.size()))
      throw std::invalid_argument("feedback_document: not XML: " + e);
  }
  StringWriter w;
  doc.save(w, "  ", pugi::format_indent, pugi::encoding_utf8);
  return std::move(w.out);
}

std::vector<Feedback> progress(const Block& block, const Schedule& schedule, double block_start) {
  struct Point {
    double time;
    std::size_t behavior, sync;
  };
  std::vector<Point> points;
  double end = 0.0;
  for (std::size_t b = 0; b < schedule.behaviors.size(); ++b) {
    const auto& times = schedule.behaviors[b].times;
    for (std::size_t k = 0; k < times.size(); ++k) {
      points.push_back({times[k], b, k});
      end = std::max(end, times[k]);
    }
  }
  // By time; at equal times in the block's order. A behaviour's own times never decrease, so each keeps its
  // sync points' order.
  std::stable_sort(points.begin(), points.end(),
                   [](const Point& a, const Point& b) { return a.time < b.time; });

  std::vector<Feedback> out;
  out.reserve(points.size() + 2);
  Feedback start;
  start.kind = Feedback::Kind::kBlockProgress;
  start.id = block.id + ":start";
  start.global_time = block_start;
  start.character = block.character;
  out.push_back(start);
  for (const Point& p : points) {
    Feedback f;
    f.kind = Feedback::Kind::kSyncPointProgress;
    f.id = block.id + ":" + block.behaviors[p.behavior].id + ":" +
           schedule.behaviors[p.behavior].sync_points[p.sync];
    f.time = p.time;
    f.global_time = block_start + p.time;
    f.character = block.character;
    out.push_back(std::move(f));
  }
  Feedback finish = start;
  finish.id = block.id + ":end";
  finish.global_time = block_start + end;
  out.push_back(std::move(finish));
  return out;
}

Feedback prediction(const Block& block, const Schedule& schedule, double block_start) {
  pugi::xml_document doc;
  auto bml = doc.append_child("bml");
  bml.append_attribute("xmlns") = std::string(kBmlNamespace).c_str();
  bml.append_attribute("id") = block.id.c_str();
  double end = 0.0;
  for (const auto& b : schedule.behaviors) {
    for (double t : b.times) end = std::max(end, t);
  }
  bml.append_attribute("globalStart") = seconds(block_start).c_str();
  bml.append_attribute("globalEnd") = seconds(block_start + end).c_str();
  for (std::size_t b = 0; b < schedule.behaviors.size() && b < block.behaviors.size(); ++b) {
    auto e = bml.append_child(std::string(to_string(block.behaviors[b].kind)).c_str());
    e.append_attribute("id") = block.behaviors[b].id.c_str();
    const auto defaults = default_sync_points(block.behaviors[b].kind);
    const auto& s = schedule.behaviors[b];
    for (std::size_t k = 0; k < s.sync_points.size(); ++k) {
      // Attributes name default sync points only; a speech's own marks are not attributes.
      if (std::find(defaults.begin(), defaults.end(), s.sync_points[k]) == defaults.end()) continue;
      e.append_attribute(s.sync_points[k].c_str()) = seconds(s.times[k]).c_str();
    }
  }
  Feedback f;
  f.kind = Feedback::Kind::kPrediction;
  f.id = block.id;
  f.global_time = block_start;
  f.character = block.character;
  f.text = print(bml);
  return f;
}

}  // namespace coverbal::bml
