#include "bml_judge/feedback.h"

#include <charconv>
#include <fstream>
#include <pugixml.hpp>
#include <sstream>

#include "bml_judge/case.h"

namespace coverbal::bml_judge {
namespace {

std::string local_name(std::string_view qname) {
  const size_t colon = qname.find(':');
  return std::string(colon == std::string_view::npos ? qname : qname.substr(colon + 1));
}

std::vector<std::string> split(const std::string& id) {
  std::vector<std::string> parts;
  size_t begin = 0;
  while (true) {
    const size_t colon = id.find(':', begin);
    parts.push_back(id.substr(begin, colon == std::string::npos ? std::string::npos : colon - begin));
    if (colon == std::string::npos) break;
    begin = colon + 1;
  }
  return parts;
}

double seconds(pugi::xml_node e, const char* attr, const std::string& where) {
  const pugi::xml_attribute a = e.attribute(attr);
  if (!a) throw FeedbackError(where + ": <" + e.name() + "> has no " + attr + " attribute");
  const std::string_view v = a.value();
  double value = 0;
  const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), value);
  if (ec != std::errc() || ptr != v.data() + v.size() || v.empty()) {
    throw FeedbackError(where + ": " + attr + "=\"" + std::string(v) + "\" is not a number of seconds");
  }
  return value;
}

FeedbackItem parse_element(pugi::xml_node e, const std::string& source, int index) {
  const std::string name = local_name(e.name());
  const std::string where = source + ": element " + std::to_string(index + 1) + " <" + name + ">";
  FeedbackItem item;
  item.id = e.attribute("id").value();
  item.character_id = e.attribute("characterId").value();
  if (name == "predictionFeedback") {
    item.kind = FeedbackKind::kPrediction;
    return item;
  }
  if (item.id.empty()) throw FeedbackError(where + " has no id");
  const std::vector<std::string> parts = split(item.id);
  item.block = parts[0];
  if (name == "blockProgress") {
    if (parts.size() != 2 || (parts[1] != "start" && parts[1] != "end")) {
      throw FeedbackError(where + ": id \"" + item.id + "\" is not BLOCK:start or BLOCK:end");
    }
    item.kind = parts[1] == "start" ? FeedbackKind::kBlockStart : FeedbackKind::kBlockEnd;
    item.global_time = seconds(e, "globalTime", where);
  } else if (name == "syncPointProgress") {
    if (parts.size() != 3)
      throw FeedbackError(where + ": id \"" + item.id + "\" is not BLOCK:BEHAVIOUR:SYNC");
    item.kind = FeedbackKind::kSyncPoint;
    item.behaviour = parts[1];
    item.sync = parts[2];
    item.time = seconds(e, "time", where);
    item.global_time = seconds(e, "globalTime", where);
  } else if (name == "warningFeedback") {
    item.kind = FeedbackKind::kWarning;
    if (parts.size() >= 2) item.behaviour = parts[1];
    item.type = e.attribute("type").value();
    item.text = e.text().get();
    if (e.attribute("globalTime")) item.global_time = seconds(e, "globalTime", where);
  } else {
    throw FeedbackError(where +
                        " is not BML 1.0 feedback (blockProgress, syncPointProgress, warningFeedback, "
                        "predictionFeedback)");
  }
  return item;
}

void load(pugi::xml_document& doc, std::string_view xml, const std::string& source, unsigned extra) {
  const pugi::xml_parse_result r = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default | extra);
  if (!r) {
    throw FeedbackError(source + ": not well-formed XML at offset " + std::to_string(r.offset) + ": " +
                        r.description());
  }
}

}  // namespace

void Feedback::add(std::vector<FeedbackItem> more) {
  for (FeedbackItem& item : more) {
    item.position = static_cast<int>(items.size());
    items.push_back(std::move(item));
  }
}

std::vector<FeedbackItem> parse_feedback_elements(std::string_view xml, const std::string& source) {
  pugi::xml_document doc;
  load(doc, xml, source, pugi::parse_fragment);
  std::vector<FeedbackItem> items;
  for (pugi::xml_node e : doc.children()) {
    if (e.type() != pugi::node_element) continue;
    items.push_back(parse_element(e, source, static_cast<int>(items.size())));
  }
  return items;
}

Feedback parse_feedback(std::string_view xml, const std::string& source) {
  pugi::xml_document doc;
  load(doc, xml, source, 0);
  const pugi::xml_node root = doc.document_element();
  if (local_name(root.name()) != "feedback") {
    throw FeedbackError(source + ": the root element is <" + std::string(root.name()) + ">, not <feedback>");
  }
  if (std::string_view(root.attribute("xmlns").value()) != kBmlNamespace) {
    throw FeedbackError(source + ": <feedback> is not in the BML 1.0 namespace (xmlns=\"" +
                        std::string(kBmlNamespace) + "\")");
  }
  Feedback fb;
  std::vector<FeedbackItem> items;
  for (pugi::xml_node e : root.children()) {
    if (e.type() != pugi::node_element) continue;
    items.push_back(parse_element(e, source, static_cast<int>(items.size())));
  }
  fb.add(std::move(items));
  return fb;
}

Feedback read_feedback(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FeedbackError(path.string() + ": cannot open the feedback file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_feedback(text, path.string());
}

std::string describe(const FeedbackItem& item) {
  std::ostringstream s;
  switch (item.kind) {
    case FeedbackKind::kBlockStart:
    case FeedbackKind::kBlockEnd:
      s << "blockProgress " << item.id << " (globalTime " << item.global_time << ")";
      break;
    case FeedbackKind::kSyncPoint:
      s << "syncPointProgress " << item.id << " (time " << item.time << ", globalTime " << item.global_time
        << ")";
      break;
    case FeedbackKind::kWarning:
      s << "warningFeedback " << item.id << " type " << item.type << " \"" << item.text << "\"";
      break;
    case FeedbackKind::kPrediction:
      s << "predictionFeedback";
      break;
  }
  s << " [#" << item.position + 1 << "]";
  return s.str();
}

}  // namespace coverbal::bml_judge
