#include "bml/reader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <pugixml.hpp>
#include <string>
#include <utility>

#include "bml/behaviors.h"
#include "murml/text.h"
#include "murml/xml_reader.h"

namespace coverbal::bml {
namespace {

using murml::alternatives;
using murml::suggest;
using murml::trim;
using murml::detail::element;
using murml::detail::in_quotes;
using murml::detail::local_name;
using spec::SourceLocation;

std::string_view prefix_of(std::string_view qualified) {
  const std::size_t colon = qualified.find(':');
  return colon == std::string_view::npos ? std::string_view() : qualified.substr(0, colon);
}

// The namespace a prefix ("" for the default one) names at node n: the nearest declaration of it.
std::string_view namespace_uri(pugi::xml_node n, std::string_view prefix) {
  const std::string declaration = prefix.empty() ? "xmlns" : "xmlns:" + std::string(prefix);
  for (; n && n.type() == pugi::node_element; n = n.parent()) {
    if (const pugi::xml_attribute a = n.attribute(declaration.c_str())) return a.value();
  }
  return {};
}

std::string_view element_namespace(const pugi::xml_node& n) { return namespace_uri(n, prefix_of(n.name())); }

// An unprefixed attribute is in no namespace: it belongs to its element.
std::string_view attribute_namespace(const pugi::xml_node& owner, const pugi::xml_attribute& a) {
  const std::string_view prefix = prefix_of(a.name());
  return prefix.empty() || prefix == "xmlns" ? std::string_view() : namespace_uri(owner, prefix);
}

bool is_declaration(std::string_view name) {
  return name == "xmlns" || name.starts_with("xmlns:") || name.starts_with("xml:") ||
         name.starts_with("xsi:");
}

bool is_id(std::string_view s) {
  return !s.empty() && s.find_first_of(" \t\r\n:+") == std::string_view::npos;
}

// `[block:]behaviour:sync[(+|-)seconds]` or seconds; nullopt when malformed.
std::optional<SyncRef> parse_ref(std::string_view written, const SourceLocation& where) {
  SyncRef r;
  r.where = where;
  const std::string_view v = trim(written);
  if (murml::parse_number(v, r.offset)) return r;
  const std::size_t colon = v.rfind(':');
  if (colon == std::string_view::npos) return std::nullopt;
  const std::string_view head = v.substr(0, colon);
  std::string_view sync = v.substr(colon + 1);
  // The offset: the first + or - followed by nothing but a number (a sync id may hold a '-' itself).
  for (std::size_t i = 0; i < sync.size(); ++i) {
    double seconds = 0.0;
    if ((sync[i] == '+' || sync[i] == '-') && murml::parse_number(trim(sync.substr(i + 1)), seconds)) {
      r.offset = sync[i] == '-' ? -seconds : seconds;
      sync = trim(sync.substr(0, i));
      break;
    }
  }
  const std::size_t block_colon = head.find(':');
  const std::string_view block = block_colon == std::string_view::npos ? "" : head.substr(0, block_colon);
  const std::string_view behavior =
      block_colon == std::string_view::npos ? head : head.substr(block_colon + 1);
  if (!is_id(behavior) || !is_id(sync) || (block_colon != std::string_view::npos && !is_id(block))) {
    return std::nullopt;
  }
  r.block = std::string(block);
  r.behavior = std::string(behavior);
  r.sync = std::string(sync);
  return r;
}

std::string ref_text(const SyncRef& r) {
  return (r.block.empty() ? "" : r.block + ":") + r.behavior + ":" + r.sync;
}

// Every sync point name of any kind: a timing attribute, wherever it is written.
bool is_sync_point_name(std::string_view name) {
  for (const BehaviorSpec& s : behavior_specs()) {
    if (std::find(s.sync_points.begin(), s.sync_points.end(), name) != s.sync_points.end()) return true;
  }
  return false;
}

std::vector<std::string_view> bml_elements() {
  std::vector<std::string_view> out = {"constraint"};
  for (const BehaviorSpec& s : behavior_specs()) {
    if (s.element_namespace == kBmlNamespace) out.push_back(s.element);
  }
  return out;
}

std::optional<BehaviorKind> kind_of(std::string_view element_name, std::string_view name_space) {
  for (const BehaviorSpec& s : behavior_specs()) {
    if (s.element == element_name && s.element_namespace == name_space && !s.element.empty()) return s.kind;
  }
  return std::nullopt;
}

std::string describe(const Behavior& b) {
  return "<" +
         std::string(b.kind == BehaviorKind::kExtension ? std::string_view(b.element) : to_string(b.kind)) +
         (b.id.empty() ? std::string() : " id=\"" + b.id + "\"") + ">";
}

class BlockReader {
 public:
  BlockReader(murml::detail::Reader& xml, murml::Diagnostics& diagnostics) : xml_(xml), diag_(diagnostics) {}

  void read(const pugi::xml_document& doc, Block& out) {
    const pugi::xml_node root = doc.document_element();
    if (!root) return;  // load() reported it
    if (local_name(root.name()) != "bml") {
      diag_.error(xml_.at(root), "expected a <bml> block, found " + element(local_name(root.name())));
      return;
    }
    read_block(root, out);
    if (!diag_.saturated()) check_references(out);
  }

 private:
  void read_block(const pugi::xml_node& root, Block& out);
  void read_block_attribute(const pugi::xml_node& root, const pugi::xml_attribute& a, Block& out);
  void read_behavior(const pugi::xml_node& n, BehaviorKind kind, Block& out);
  // The attributes of n (a behaviour, or a child of one when `child` names it) into b.
  void read_attributes(const pugi::xml_node& n, std::string_view child, Behavior& b);
  void read_value(const SourceLocation& where, std::string_view name, const AttributeSpec& spec,
                  std::string_view value, Behavior& b);
  void read_children(const pugi::xml_node& n, Behavior& b);
  void read_speech(const pugi::xml_node& n, Behavior& b);
  void read_text(const pugi::xml_node& text, Behavior& b);
  void read_constraint(const pugi::xml_node& n, Block& out);
  std::optional<SyncRef> ref_attribute(const pugi::xml_node& n, std::string_view name, bool required);
  void check_references(const Block& block);
  void check_reference(const Block& block, const SyncRef& r);

  murml::detail::Reader& xml_;
  murml::Diagnostics& diag_;
  std::string_view bml_namespace_;
  std::map<std::string, SourceLocation, std::less<>> ids_;
};

void BlockReader::read_block(const pugi::xml_node& root, Block& out) {
  out.where = xml_.at(root);
  bml_namespace_ = element_namespace(root);
  if (bml_namespace_.empty()) {
    diag_.warning(out.where,
                  "<bml> has no namespace: read as BML 1.0 (xmlns=\"" + std::string(kBmlNamespace) + "\")");
  } else if (bml_namespace_ != kBmlNamespace) {
    diag_.warning(out.where, "<bml> is in the namespace " + in_quotes(bml_namespace_) +
                                 ", not BML 1.0's: read as BML 1.0 (" + std::string(kBmlNamespace) + ")");
  }
  for (const pugi::xml_attribute a : root.attributes()) read_block_attribute(root, a, out);
  if (out.id.empty() && !root.attribute("id")) diag_.error(out.where, "block has no id");

  for (const pugi::xml_node c : root.children()) {
    if (diag_.saturated()) return;
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) xml_.text_ignored(c, root);
    if (c.type() != pugi::node_element) continue;
    const std::string_view name = local_name(c.name());
    const std::string_view ns = element_namespace(c);
    if (ns == bml_namespace_ || ns == kBmlNamespace) {
      if (name == "constraint") {
        read_constraint(c, out);
      } else if (const auto kind = kind_of(name, kBmlNamespace)) {
        read_behavior(c, *kind, out);
      } else if (const auto murml = kind_of(name, kMurmlNamespace)) {
        read_behavior(c, *murml, out);  // MURML inside BML, written without the MURML namespace
      } else {
        diag_.error(xml_.at(c), "unknown BML behaviour " + element(name) + suggest(name, bml_elements()));
      }
    } else if (const auto kind = kind_of(name, ns)) {
      read_behavior(c, *kind, out);
    } else if (ns == kMurmlNamespace) {
      diag_.error(xml_.at(c), "unexpected MURML element " + element(name) +
                                  " in <bml>: expected <murmlgesture> or <murmlface>");
    } else {
      diag_.note(xml_.at(c), element(c.name()) + " (namespace " + in_quotes(ns) +
                                 ") is not core BML: kept as an extension behaviour with start and end");
      read_behavior(c, BehaviorKind::kExtension, out);
    }
  }
}

void BlockReader::read_block_attribute(const pugi::xml_node& root, const pugi::xml_attribute& a, Block& out) {
  const std::string_view qualified = a.name();
  if (is_declaration(qualified)) return;
  const std::string_view name = local_name(a.name());
  const std::string_view ns = attribute_namespace(root, a);
  const std::string value(trim(xml_.attr(root, name).value_or(a.value())));
  const SourceLocation where = xml_.value_at(root, name);
  if (ns.empty()) {
    if (name == "id") {
      out.id = value;
      if (!is_id(value))
        diag_.error(where, "block id " + in_quotes(value) + ": expected a name without spaces");
    } else if (name == "characterId") {
      out.character = value;
    } else if (name == "composition") {
      constexpr std::pair<std::string_view, Composition> kCompositions[] = {
          {"MERGE", Composition::kMerge},
          {"APPEND", Composition::kAppend},
          {"REPLACE", Composition::kReplace}};
      constexpr std::string_view kNames[] = {"MERGE", "APPEND", "REPLACE"};
      const auto it = std::find_if(std::begin(kCompositions), std::end(kCompositions),
                                   [&](const auto& c) { return c.first == value; });
      // The BML drafts wrote APPEND-AFTER(b1,b2); BML 1.0 has bmla:appendAfter="b1 b2" for it.
      constexpr std::string_view kDraftAppend = "APPEND-AFTER(";
      if (value.starts_with(kDraftAppend) && value.ends_with(")")) {
        out.append_after = id_list(
            std::string_view(value).substr(kDraftAppend.size(), value.size() - kDraftAppend.size() - 1));
        std::string ids;
        for (const std::string& id : out.append_after) ids += (ids.empty() ? "" : " ") + id;
        diag_.warning(where, "composition " + in_quotes(value) + " is the BML drafts' form: read as " +
                                 "bmla:appendAfter=\"" + ids + "\"");
      } else if (it == std::end(kCompositions)) {
        diag_.error(where, "unknown composition " + in_quotes(value) + ": expected " + alternatives(kNames) +
                               suggest(value, kNames));
      } else {
        out.composition = it->second;
      }
    } else {
      constexpr std::string_view kKnown[] = {"id", "characterId", "composition"};
      diag_.warning(xml_.attr_at(root, name, false), "unknown attribute " + std::string(name) +
                                                         " on <bml> is ignored" + suggest(name, kKnown));
    }
  } else if (ns == kBmlaNamespace) {
    if (name == "chunkAfter") {
      out.chunk_after = value;
    } else if (name == "appendAfter") {
      out.append_after = id_list(value);
    } else if (name == "onStart") {
      out.on_start = id_list(value);
    } else if (name == "interrupt") {
      out.interrupt = id_list(value);
    } else if (name == "preplan") {
      if (value == "true" || value == "false") {
        out.preplan = value == "true";
      } else {
        diag_.error(where, "bmla:preplan is " + in_quotes(value) + ": expected true or false");
      }
    } else {
      constexpr std::string_view kKnown[] = {"chunkAfter", "appendAfter", "onStart", "interrupt", "preplan"};
      diag_.warning(xml_.attr_at(root, name, false), "unknown BMLA attribute " + std::string(qualified) +
                                                         " on <bml> is ignored" + suggest(name, kKnown));
    }
  } else {
    diag_.note(xml_.attr_at(root, name, false), "attribute " + std::string(qualified) + " (namespace " +
                                                    in_quotes(ns) + ") on <bml> is ignored");
  }
}

void BlockReader::read_behavior(const pugi::xml_node& n, BehaviorKind kind, Block& out) {
  Behavior b;
  b.kind = kind;
  b.where = xml_.at(n);
  if (kind == BehaviorKind::kExtension) b.element = n.name();
  if (const pugi::xml_attribute id = n.attribute("id")) {
    b.id = std::string(trim(id.value()));
    const SourceLocation where = xml_.value_at(n, "id");
    if (!is_id(b.id)) {
      diag_.error(where, "behaviour id " + in_quotes(b.id) + ": expected a name without spaces or ':'");
    } else if (const auto first = ids_.find(b.id); first != ids_.end()) {
      diag_.error(where, "behaviour id " + in_quotes(b.id) + " is used twice in the block (first at line " +
                             std::to_string(first->second.line) + ")");
    } else {
      ids_.emplace(b.id, where);
    }
  } else {
    diag_.error(b.where, "behaviour " + describe(b) + " has no id");
  }
  read_attributes(n, "", b);
  switch (kind) {
    case BehaviorKind::kSpeech:
      read_speech(n, b);
      break;
    case BehaviorKind::kMurmlGesture:
    case BehaviorKind::kMurmlFace:
      b.murml = xml_.read_bml_description(n);
      if (b.murml) {
        b.murml->behavior_id = b.id;
        if (b.murml->id.empty()) b.murml->id = b.id;
        b.murml->bml_start = std::string(trim(n.attribute("start").value()));
      }
      break;
    case BehaviorKind::kExtension:
      break;  // its own children are its namespace's business
    default:
      read_children(n, b);
  }
  out.behaviors.push_back(std::move(b));
}

void BlockReader::read_attributes(const pugi::xml_node& n, std::string_view child, Behavior& b) {
  const BehaviorSpec& spec = behavior_spec(b.kind);
  const std::string prefix = child.empty() ? std::string() : std::string(child) + ".";
  std::vector<std::string_view> known;
  for (const AttributeSpec& a : spec.attributes) known.push_back(a.name);
  for (const pugi::xml_attribute a : n.attributes()) {
    const std::string_view qualified = a.name();
    if (is_declaration(qualified) || (child.empty() && qualified == "id")) continue;
    const std::string_view name = local_name(a.name());
    const std::string value(trim(xml_.attr(n, name).value_or(a.value())));
    const SourceLocation where = xml_.value_at(n, name);
    const std::string_view ns = attribute_namespace(n, a);
    if (!ns.empty() && ns != bml_namespace_) {
      // An extension's attribute (bmlis:generatefiller): kept as written, for whoever knows it.
      diag_.note(xml_.attr_at(n, name, false), "attribute " + std::string(qualified) + " (namespace " +
                                                   in_quotes(ns) + ") is kept but not interpreted");
      b.attributes.push_back({std::string(qualified), value, where});
      continue;
    }
    const auto& syncs = spec.sync_points;
    if (child.empty() && std::find(syncs.begin(), syncs.end(), name) != syncs.end()) {
      if (auto ref = parse_ref(value, where)) {
        b.timing.push_back({std::string(name), std::move(*ref)});
      } else {
        diag_.error(where, "malformed time " + in_quotes(value) + " in " + std::string(name) + " of " +
                               describe(b) +
                               ": expected seconds (\"2\", \"-1.5\") or [block:]behaviour:sync with an "
                               "optional offset (\"g1:end+0.5\")");
      }
      continue;
    }
    if (b.kind == BehaviorKind::kExtension) {
      b.attributes.push_back({std::string(qualified), value, where});
      continue;
    }
    if (child.empty() && is_sync_point_name(name)) {
      diag_.error(xml_.attr_at(n, name, false), describe(b) + " has no sync point " + std::string(name) +
                                                    " (its sync points: " + murml::join(syncs) + ")");
      continue;
    }
    const std::string full = prefix + std::string(name);
    if (const AttributeSpec* s = attribute_spec(b.kind, full)) {
      read_value(where, full, *s, value, b);
      continue;
    }
    diag_.warning(xml_.attr_at(n, name, false), "unknown attribute " + std::string(name) + " on " +
                                                    element(local_name(n.name())) + " is ignored" +
                                                    suggest(full, known));
  }
  for (const AttributeSpec& s : spec.attributes) {
    if (!s.required || !prefix.empty() || s.name.find('.') != std::string_view::npos) continue;
    if (b.attribute(s.name) == nullptr) {
      diag_.error(b.where, describe(b) + " needs the attribute " + std::string(s.name) + " (" +
                               std::string(s.meaning) + ")");
    }
  }
}

void BlockReader::read_value(const SourceLocation& where, std::string_view name, const AttributeSpec& spec,
                             std::string_view value, Behavior& b) {
  const std::string_view local = spec.name.substr(spec.name.rfind('.') + 1);
  const std::string what = std::string(name) + " of " + describe(b);
  double number = 0.0;
  bool ok = true;
  switch (spec.type) {
    case AttributeType::kNumber:
      ok = murml::parse_number(value, number);
      if (!ok) diag_.error(where, what + ": expected a number, found " + in_quotes(value));
      break;
    case AttributeType::kInteger:
      ok = murml::parse_number(value, number) && number == std::floor(number);
      if (!ok) diag_.error(where, what + ": expected a whole number, found " + in_quotes(value));
      break;
    case AttributeType::kEnum:
      ok = std::find(spec.values.begin(), spec.values.end(), value) != spec.values.end();
      if (!ok) {
        diag_.error(where, "unknown " + std::string(local) + " " + in_quotes(value) + " on " + describe(b) +
                               ": expected " + alternatives(spec.values) + suggest(value, spec.values));
      }
      break;
    case AttributeType::kId:
      ok = is_id(value);
      if (!ok) diag_.error(where, what + ": expected an id, found " + in_quotes(value));
      break;
    case AttributeType::kIdList:
      for (const std::string& id : id_list(value)) ok = ok && is_id(id);
      if (!ok) diag_.error(where, what + ": expected ids separated by spaces, found " + in_quotes(value));
      break;
    case AttributeType::kString:
      ok = !value.empty();
      if (!ok) diag_.error(where, what + " is empty: expected " + std::string(spec.meaning));
      break;
  }
  b.attributes.push_back({std::string(name), std::string(value), where});
}

void BlockReader::read_children(const pugi::xml_node& n, Behavior& b) {
  for (const pugi::xml_node c : n.children()) {
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) xml_.text_ignored(c, n);
    if (c.type() != pugi::node_element) continue;
    const std::string_view name = local_name(c.name());
    if (name == "description") {
      diag_.note(xml_.at(c), "the <description> alternative of " + describe(b) +
                                 " is ignored: coverbal performs the core behaviour");
      continue;
    }
    const std::string prefix = std::string(name) + ".";
    const auto attributes = behavior_spec(b.kind).attributes;
    const bool known = std::any_of(attributes.begin(), attributes.end(),
                                   [&](const AttributeSpec& a) { return a.name.starts_with(prefix); });
    if (!known) {
      std::vector<std::string_view> children;
      for (const AttributeSpec& a : attributes) {
        const std::size_t dot = a.name.find('.');
        if (dot != std::string_view::npos) children.push_back(a.name.substr(0, dot));
      }
      diag_.warning(xml_.at(c), "unknown element " + element(name) + " in " + describe(b) + " is ignored" +
                                    suggest(name, children));
      continue;
    }
    read_attributes(c, name, b);
  }
}

void BlockReader::read_speech(const pugi::xml_node& n, Behavior& b) {
  int texts = 0;
  for (const pugi::xml_node c : n.children()) {
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) xml_.text_ignored(c, n);
    if (c.type() != pugi::node_element) continue;
    const std::string_view name = local_name(c.name());
    if (name == "text") {
      if (++texts > 1) {
        diag_.error(xml_.at(c), "a second <text> in " + describe(b) + ": expected one");
        continue;
      }
      read_text(c, b);
    } else if (name == "description") {
      diag_.note(xml_.at(c), "the <description> alternative of " + describe(b) +
                                 " is ignored: coverbal speaks its <text>");
    } else {
      constexpr std::string_view kExpected[] = {"text", "description"};
      xml_.unexpected(c, n, kExpected);
    }
  }
  const bool words = std::any_of(b.text.begin(), b.text.end(),
                                 [](const TextItem& t) { return t.kind == TextItem::Kind::kWord; });
  if (texts == 0) {
    diag_.error(b.where, describe(b) + " has no <text>");
  } else if (!words) {
    diag_.error(b.where, describe(b) + " has no words in its <text>");
  }
}

void BlockReader::read_text(const pugi::xml_node& text, Behavior& b) {
  xml_.check_attributes(text, {});
  std::map<std::string, int, std::less<>> marks;
  for (const pugi::xml_node c : text.children()) {
    if (diag_.saturated()) return;
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
      for (spec::Token& w : xml_.words(c)) {
        b.text.push_back({TextItem::Kind::kWord, std::move(w.text), std::move(w.where)});
      }
      continue;
    }
    if (c.type() != pugi::node_element) continue;
    if (local_name(c.name()) != "sync") {
      diag_.warning(xml_.at(c), "element " + element(local_name(c.name())) +
                                    " inside <text> is ignored, and the words in it are not spoken");
      continue;
    }
    xml_.check_attributes(c, {"id"});
    const auto id = xml_.required(c, "id", "the sync point's name");
    if (!id) continue;
    const SourceLocation where = xml_.value_at(c, "id");
    const auto defaults = default_sync_points(b.kind);
    if (std::find(defaults.begin(), defaults.end(), *id) != defaults.end()) {
      diag_.error(where, "sync id " + in_quotes(*id) + " is the name of a sync point every " +
                             std::string(to_string(b.kind)) + " has: name the mark otherwise");
      continue;
    }
    if (const auto first = marks.find(*id); first != marks.end()) {
      diag_.error(where, "sync id " + in_quotes(*id) + " is used twice in " + describe(b) +
                             " (first at line " + std::to_string(first->second) + ")");
      continue;
    }
    marks.emplace(*id, where.line);
    b.text.push_back({TextItem::Kind::kSync, *id, where});
  }
}

std::optional<SyncRef> BlockReader::ref_attribute(const pugi::xml_node& n, std::string_view name,
                                                  bool required) {
  const auto value =
      required ? xml_.required(n, name, "a sync point such as g1:stroke, or seconds") : xml_.attr(n, name);
  if (!value) return std::nullopt;
  const SourceLocation where = xml_.value_at(n, name);
  auto ref = parse_ref(*value, where);
  if (!ref) {
    diag_.error(where, "malformed reference " + in_quotes(trim(*value)) + " in " + std::string(name) +
                           " of " + element(local_name(n.name())) +
                           ": expected seconds or [block:]behaviour:sync with an optional offset");
  }
  return ref;
}

void BlockReader::read_constraint(const pugi::xml_node& n, Block& out) {
  xml_.check_attributes(n, {"id"});
  for (const pugi::xml_node c : n.children()) {
    if (diag_.saturated()) return;
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) xml_.text_ignored(c, n);
    if (c.type() != pugi::node_element) continue;
    const std::string_view name = local_name(c.name());
    const bool order = name == "before" || name == "after";
    if (name != "synchronize" && !order) {
      constexpr std::string_view kExpected[] = {"synchronize", "before", "after"};
      xml_.unexpected(c, n, kExpected);
      continue;
    }
    xml_.check_attributes(c, {"ref"});
    std::optional<SyncRef> anchor = ref_attribute(c, "ref", order);
    std::vector<SyncRef> refs;
    if (anchor && !order) refs.push_back(*anchor);
    for (const pugi::xml_node s : c.children()) {
      if (s.type() == pugi::node_pcdata || s.type() == pugi::node_cdata) xml_.text_ignored(s, c);
      if (s.type() != pugi::node_element) continue;
      if (local_name(s.name()) != "sync") {
        constexpr std::string_view kExpected[] = {"sync"};
        xml_.unexpected(s, c, kExpected);
        continue;
      }
      xml_.check_attributes(s, {"ref"});
      if (auto r = ref_attribute(s, "ref", true)) refs.push_back(std::move(*r));
    }
    if (order) {
      if (!anchor) continue;
      out.orders.push_back({name == "before" ? Order::Kind::kBefore : Order::Kind::kAfter, std::move(*anchor),
                            std::move(refs), xml_.at(c)});
    } else if (refs.size() < 2) {
      diag_.warning(xml_.at(c), "<synchronize> with fewer than two sync points aligns nothing");
    } else {
      out.constraints.push_back({std::move(refs), xml_.at(c)});
    }
  }
}

void BlockReader::check_reference(const Block& block, const SyncRef& r) {
  if (r.is_time() || (!r.block.empty() && r.block != block.id)) return;  // other blocks: the realizer's
  const Behavior* b = block.behavior(r.behavior);
  if (b == nullptr) {
    std::vector<std::string> ids;
    for (const Behavior& x : block.behaviors) ids.push_back(x.id);
    diag_.warning(r.where, "reference " + in_quotes(ref_text(r)) + ": the block has no behaviour " +
                               in_quotes(r.behavior) + suggest(r.behavior, ids));
    return;
  }
  const std::vector<std::string> syncs = b->sync_points();
  if (std::find(syncs.begin(), syncs.end(), r.sync) == syncs.end()) {
    std::vector<std::string_view> names(syncs.begin(), syncs.end());
    diag_.warning(r.where, "reference " + in_quotes(ref_text(r)) + ": " + describe(*b) +
                               " has no sync point " + in_quotes(r.sync) +
                               " (its sync points: " + murml::join(names) + ")" + suggest(r.sync, syncs));
  }
}

void BlockReader::check_references(const Block& block) {
  for (const Behavior& b : block.behaviors) {
    for (const SyncAttribute& t : b.timing) check_reference(block, t.ref);
  }
  for (const Synchronize& s : block.constraints) {
    for (const SyncRef& r : s.refs) check_reference(block, r);
  }
  for (const Order& o : block.orders) {
    check_reference(block, o.ref);
    for (const SyncRef& r : o.refs) check_reference(block, r);
  }
}

}  // namespace

ReadResult read(std::string_view text, std::string_view file_name, const murml::Vocabulary& vocabulary,
                const ReadOptions& options) {
  ReadResult result;
  const std::string file(file_name);
  result.block.file = file;
  murml::Diagnostics diag(result.diagnostics);
  murml::detail::Document doc;
  if (!murml::detail::load(text, file, options, "a <bml> block", diag, doc)) return result;
  const murml::LineIndex lines(doc.utf8, file);
  murml::detail::Reader xml(doc.utf8, lines, diag, vocabulary, options);
  BlockReader reader(xml, diag);
  reader.read(doc.xml, result.block);
  return result;
}

Root root_of(std::string_view text) {
  Root root;
  pugi::xml_document doc;
  // Elements only: no text, no entities to expand.
  if (!doc.load_buffer(text.data(), text.size(), pugi::parse_minimal)) return root;
  const pugi::xml_node e = doc.document_element();
  const std::string_view name = e.name();
  const std::size_t colon = name.find(':');
  root.name = colon == std::string_view::npos ? name : name.substr(colon + 1);
  root.id = e.attribute("id").value();
  return root;
}

bool is_bml(std::string_view text) { return root_of(text).name == "bml"; }

ReadResult read_file(const std::filesystem::path& path, const murml::Vocabulary& vocabulary,
                     const ReadOptions& options) {
  ReadResult result;
  const Input input = murml::detail::read_source(path, options, result.diagnostics);
  result.block.file = input.name;
  if (!input.ok()) return result;
  return read(input.bytes, input.name, vocabulary, options);
}

}  // namespace coverbal::bml
