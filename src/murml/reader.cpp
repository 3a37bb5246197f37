#include "murml/reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <map>
#include <pugixml.hpp>
#include <span>
#include <sstream>
#include <utility>

#include "murml/text.h"
#include "murml/vocabulary.h"
#include "murml/xml_reader.h"

namespace coverbal::murml {
namespace {

using detail::element;
using detail::in_quotes;
using detail::local_name;
using spec::SourceLocation;

// Attributes taking true or false (not a spec enumeration).
constexpr spec::Spelling<bool> kBooleans[] = {{"true", true}, {"false", false}};

template <class T>
std::vector<std::string_view> names_of(std::span<const spec::Spelling<T>> table) {
  std::vector<std::string_view> out;
  for (const auto& e : table) out.push_back(e.name);
  return out;
}

// The constraint elements, as NodeKind names them.
std::vector<std::string_view> constraint_elements() { return names_of(spec::spellings<spec::NodeKind>()); }

std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// A word compared to a focus: case-insensitive, without surrounding punctuation.
std::string normalized_word(std::string_view w) {
  const auto punct = [](char c) { return std::ispunct(static_cast<unsigned char>(c)) != 0; };
  while (!w.empty() && punct(w.front())) w.remove_prefix(1);
  while (!w.empty() && punct(w.back())) w.remove_suffix(1);
  std::string out(w);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool has_element_child(const pugi::xml_node& n) {
  return static_cast<bool>(
      n.find_child([](const pugi::xml_node& c) { return c.type() == pugi::node_element; }));
}

}  // namespace

namespace detail {

std::size_t Reader::attribute_offset(const pugi::xml_node& n, std::string_view name, bool value) const {
  const std::ptrdiff_t start = n.offset_debug();
  if (start < 0 || n.type() != pugi::node_element) return std::string_view::npos;
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  std::size_t i = static_cast<std::size_t>(start);
  while (i < text_.size() && !space(text_[i]) && text_[i] != '>' && text_[i] != '/') ++i;
  while (i < text_.size()) {
    while (i < text_.size() && space(text_[i])) ++i;
    if (i >= text_.size() || text_[i] == '>' || text_[i] == '/') break;
    const std::size_t name_start = i;
    while (i < text_.size() && !space(text_[i]) && text_[i] != '=' && text_[i] != '>' && text_[i] != '/') ++i;
    const std::string_view attr_name = text_.substr(name_start, i - name_start);
    while (i < text_.size() && space(text_[i])) ++i;
    if (i >= text_.size() || text_[i] != '=') break;
    ++i;
    while (i < text_.size() && space(text_[i])) ++i;
    if (i >= text_.size() || (text_[i] != '"' && text_[i] != '\'')) break;
    const std::size_t value_start = i + 1;
    const std::size_t close = text_.find(text_[i], value_start);
    if (close == std::string_view::npos) break;
    const std::size_t colon = attr_name.rfind(':');
    const std::string_view local = colon == std::string_view::npos ? attr_name : attr_name.substr(colon + 1);
    if (local == name) return value ? value_start : name_start;
    i = close + 1;
  }
  return std::string_view::npos;
}

void Reader::check_attributes(const pugi::xml_node& n, std::span<const std::string_view> allowed) {
  // No MURML element has more than a handful of attributes; thousands are an attack on the time it takes.
  constexpr int kMaxAttributes = 64;
  int count = 0;
  for (pugi::xml_attribute a = n.first_attribute(); a && count <= kMaxAttributes; a = a.next_attribute())
    ++count;
  if (count > kMaxAttributes) {
    diag_.error(at(n), element(local_name(n.name())) + " has more than " + std::to_string(kMaxAttributes) +
                           " attributes");
    return;
  }
  for (pugi::xml_attribute a : n.attributes()) {
    const std::string_view full(a.name());
    if (full == "xmlns" || full.substr(0, 6) == "xmlns:" || full.substr(0, 4) == "xml:" ||
        full.substr(0, 4) == "xsi:") {
      continue;
    }
    const std::string_view name = local_name(a.name());
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    if (diag_.remarks_full()) {
      diag_.warning(at(n), std::string());  // dropped: only counted, so the list says that more followed
      continue;
    }
    const std::vector<std::string_view> candidates(allowed.begin(), allowed.end());
    diag_.warning(attr_at(n, name, false), "unknown attribute " + std::string(name) + " on " +
                                               element(local_name(n.name())) + " is ignored" +
                                               (candidates.empty() ? "" : suggest(name, candidates)));
  }
}

std::optional<double> Reader::number(const pugi::xml_node& n, std::string_view name, double lo, double hi,
                                     std::string_view unit, bool is_required) {
  const auto v =
      is_required ? required(n, name, std::string("a number of ") + std::string(unit)) : attr(n, name);
  if (!v) return std::nullopt;
  double d = 0.0;
  if (!parse_number(*v, d)) {
    diag_.error(attr_at(n, name), std::string(name) + " of " + element(local_name(n.name())) +
                                      ": expected a number of " + std::string(unit) + ", found " +
                                      in_quotes(*v));
    return std::nullopt;
  }
  if (d < lo || d > hi) {
    diag_.error(attr_at(n, name), std::string(name) + " of " + element(local_name(n.name())) + " is " + *v +
                                      " " + std::string(unit) + ": expected " + format_number(lo) + " to " +
                                      format_number(hi));
    return std::nullopt;
  }
  return d;
}

template <class T>
bool Reader::enumeration(const pugi::xml_node& n, std::string_view name,
                         std::span<const spec::Spelling<T>> table, std::string_view alias_kind, T& out,
                         bool is_required) {
  // The list of choices is only built for a message.
  const auto expected = [&] { return alternatives(names_of(table)); };
  const auto v = is_required ? required(n, name, std::string_view(), expected) : attr(n, name);
  if (!v) return !is_required;
  const std::string_view value = trim(*v);
  for (const auto& e : table) {
    if (e.name == value) {
      out = e.value;
      return true;
    }
  }
  if (const Alias* a = alias_kind.empty() ? nullptr : vocabulary_.alias(alias_kind, value); a != nullptr) {
    for (const auto& e : table) {
      if (e.name == a->canonical) {
        diag_.warning(attr_at(n, name), std::string(name) + "=\"" + a->alias + "\" is read as " +
                                            std::string(name) + "=\"" + a->canonical + "\" (" + a->reason +
                                            ")");
        out = e.value;
        return true;
      }
    }
  }
  diag_.error(attr_at(n, name), "unknown " + std::string(name) + " " + in_quotes(value) + " on " +
                                    element(local_name(n.name())) + ": expected " + expected() +
                                    suggest(value, names_of(table)));
  return false;
}

void Reader::check_entities(std::size_t begin, std::size_t end) {
  // pugixml expands the predefined and numeric entities only and leaves any other reference in place, so a
  // reference to an entity declared in a DTD would be read as its literal name.
  end = std::min(end, text_.size());
  if (begin >= end) return;
  const std::string_view range = text_.substr(0, end);  // searches stop at the end of the range
  for (std::size_t i = range.find('&', begin); i != std::string_view::npos; i = range.find('&', i + 1)) {
    std::size_t j = i + 1;
    while (j < end && (std::isalnum(static_cast<unsigned char>(text_[j])) || text_[j] == '_' ||
                       text_[j] == '-' || text_[j] == '.' || text_[j] == '#')) {
      ++j;
    }
    if (j == i + 1 || j >= end || text_[j] != ';') continue;
    const std::string_view name = text_.substr(i + 1, j - i - 1);
    if (name[0] == '#' || name == "amp" || name == "lt" || name == "gt" || name == "quot" || name == "apos") {
      continue;
    }
    diag_.error(lines_.at(i), "undefined entity &" + std::string(name) +
                                  ";: coverbal does not expand entities declared in a DTD");
    return;
  }
}

void Reader::unexpected(const pugi::xml_node& child, const pugi::xml_node& parent,
                        std::span<const std::string_view> expected) {
  const std::string_view name = local_name(child.name());
  diag_.error(at(child), "unexpected element " + element(name) + " in " + element(local_name(parent.name())) +
                             (expected.empty() ? std::string(": it holds no elements")
                                               : ": expected " + alternatives(expected)) +
                             suggest(name, expected));
}

void Reader::text_ignored(const pugi::xml_node& child, const pugi::xml_node& parent) {
  const std::string_view t = trim(child.value());
  if (t.empty()) return;
  diag_.warning(at(child), "text " + in_quotes(t.substr(0, 40)) + " inside " +
                               element(local_name(parent.name())) + " is ignored");
}

void Reader::read(const pugi::xml_document& doc, spec::Utterance& out) {
  bool first = true;
  for (pugi::xml_node n : doc.children()) {
    if (diag_.saturated()) return;
    if (n.type() == pugi::node_pcdata || n.type() == pugi::node_cdata) {
      text_ignored(n, doc);
      continue;
    }
    if (n.type() != pugi::node_element) continue;
    const std::string_view name = local_name(n.name());
    const auto set_kind = [&](spec::DocumentKind kind) {
      if (first) out.kind = kind;
      first = false;
    };
    if (name == "definition") {
      set_kind(spec::DocumentKind::kUtterance);
      check_attributes(n, {});
      for (pugi::xml_node c : n.children()) {
        if (c.type() == pugi::node_element) {
          if (local_name(c.name()) == "utterance") {
            read_utterance(c, out);
          } else {
            constexpr std::string_view kExpected[] = {"utterance"};
            unexpected(c, n, kExpected);
          }
        } else if (c.type() == pugi::node_pcdata) {
          text_ignored(c, n);
        }
      }
    } else if (name == "utterance") {
      set_kind(spec::DocumentKind::kUtterance);
      read_utterance(n, out);
    } else if (name == "murml-description") {
      set_kind(spec::DocumentKind::kDescription);
      if (auto g = read_description(n, spec::GestureForm::kDescription))
        out.gestures.push_back(std::move(*g));
    } else if (name == "bml") {
      set_kind(spec::DocumentKind::kBml);
      read_bml(n, out);
    } else if (name == "gestures" || name == "gesture") {
      set_kind(spec::DocumentKind::kLexicon);
      if (name == "gesture") {
        if (auto g = read_gesture(n, spec::GestureForm::kLexicon)) out.gestures.push_back(std::move(*g));
        continue;
      }
      check_attributes(n, {});
      for (pugi::xml_node c : n.children()) {
        if (c.type() == pugi::node_element) {
          if (local_name(c.name()) == "gesture") {
            if (auto g = read_gesture(c, spec::GestureForm::kLexicon)) out.gestures.push_back(std::move(*g));
          } else {
            constexpr std::string_view kExpected[] = {"gesture"};
            unexpected(c, n, kExpected);
          }
        }
      }
    } else {
      constexpr std::string_view kRoots[] = {"definition", "utterance", "murml-description", "bml",
                                             "gestures"};
      diag_.error(at(n), "unknown document element " + element(name) + ": expected " + alternatives(kRoots) +
                             suggest(name, kRoots));
    }
  }
  if (first && !diag_.saturated()) {
    diag_.error(lines_.at(0),
                "no MURML element found: expected <definition>, <murml-description>, <bml> or "
                "<gestures>");
  }
  check_affiliates(out);
}

void Reader::read_utterance(const pugi::xml_node& n, spec::Utterance& out) {
  if (have_utterance_) {
    diag_.error(at(n), "a second <utterance>: coverbal reads one utterance per file (split the file)");
    return;
  }
  have_utterance_ = true;
  check_attributes(n, {"id"});
  bool have_specification = false;
  for (pugi::xml_node c : n.children()) {
    if (diag_.saturated()) return;
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) text_ignored(c, n);
    if (c.type() != pugi::node_element) continue;
    const std::string_view name = local_name(c.name());
    if (name == "specification") {
      if (have_specification) {
        diag_.error(at(c), "a second <specification> in <utterance>: expected one");
        continue;
      }
      have_specification = true;
      read_specification(c, out.tokens);
    } else if (name == "behaviorspec") {
      read_behaviorspec(c, out);
    } else {
      constexpr std::string_view kExpected[] = {"specification", "behaviorspec"};
      unexpected(c, n, kExpected);
    }
  }
}

std::vector<spec::Token> Reader::words(const pugi::xml_node& c) {
  const std::string_view value = c.value();
  const std::ptrdiff_t base = c.offset_debug();
  // Positions come from the raw text when it splits into the same words (entities may shorten words).
  const auto split = split_words(value);
  std::vector<Word> raw;
  if (base >= 0) {
    const std::size_t b = static_cast<std::size_t>(base);
    const std::size_t end = std::min(text_.find('<', b), text_.size());
    raw = split_words(text_.substr(b, end - b));
  }
  check_entities(c);
  std::vector<spec::Token> out;
  for (std::size_t w = 0; w < split.size(); ++w) {
    const SourceLocation where = (base >= 0 && raw.size() == split.size())
                                     ? lines_.at(static_cast<std::size_t>(base) + raw[w].offset)
                                     : at(c);
    out.push_back({spec::Token::Kind::kWord, std::string(split[w].text), false, where});
  }
  return out;
}

void Reader::read_specification(const pugi::xml_node& n, std::vector<spec::Token>& tokens) {
  check_attributes(n, {});
  std::map<std::string, SourceLocation, std::less<>> defined;
  for (pugi::xml_node c : n.children()) {
    if (diag_.saturated()) return;
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
      for (spec::Token& t : words(c)) tokens.push_back(std::move(t));
      continue;
    }
    if (c.type() != pugi::node_element) continue;
    if (local_name(c.name()) != "time") {
      constexpr std::string_view kExpected[] = {"time"};
      unexpected(c, n, kExpected);
      continue;
    }
    check_attributes(c, {"id", "chunkborder"});
    for (pugi::xml_node k : c.children()) {
      if (k.type() == pugi::node_element) unexpected(k, c, {});
    }
    const auto id = required(c, "id", "the time tag's name");
    bool chunkborder = false;
    enumeration<bool>(c, "chunkborder", kBooleans, "", chunkborder, false);
    if (!id) continue;
    if (const auto it = defined.find(*id); it != defined.end()) {
      diag_.error(attr_at(c, "id"), "time tag " + in_quotes(*id) + " is defined twice (first at line " +
                                        std::to_string(it->second.line) + ")");
      continue;
    }
    defined.emplace(*id, at(c));
    tokens.push_back({spec::Token::Kind::kTimeTag, *id, chunkborder, at(c)});
  }
}

void Reader::read_behaviorspec(const pugi::xml_node& n, spec::Utterance& out) {
  check_attributes(n, {"id"});
  const std::string id = attr(n, "id").value_or("");
  bool any = false;
  for (pugi::xml_node c : n.children()) {
    if (diag_.saturated()) return;
    if (c.type() == pugi::node_pcdata) text_ignored(c, n);
    if (c.type() != pugi::node_element) continue;
    if (local_name(c.name()) != "gesture") {
      constexpr std::string_view kExpected[] = {"gesture"};
      unexpected(c, n, kExpected);
      continue;
    }
    any = true;
    if (auto g = read_gesture(c, spec::GestureForm::kUtterance)) {
      g->behavior_id = id;
      out.gestures.push_back(std::move(*g));
    }
  }
  if (!any) diag_.error(at(n), "empty <behaviorspec>: expected a <gesture>");
}

std::optional<spec::Gesture> Reader::read_gesture(const pugi::xml_node& n, spec::GestureForm form) {
  check_attributes(n, {"id", "scope"});
  spec::Gesture g;
  g.form = form;
  g.where = at(n);
  g.id = attr(n, "id").value_or("");
  bool ok = enumeration(n, "scope", "scope", g.scope, false);
  bool have_constraints = false;
  for (pugi::xml_node c : n.children()) {
    if (diag_.saturated()) return std::nullopt;
    if (c.type() == pugi::node_pcdata) text_ignored(c, n);
    if (c.type() != pugi::node_element) continue;
    const std::string_view name = local_name(c.name());
    if (name == "affiliate" || name == "timing") {
      if (g.affiliate || g.timing) {
        diag_.error(at(c), "a gesture has one <affiliate> or one <timing>; this is a second");
        ok = false;
        continue;
      }
      for (pugi::xml_node k : c.children()) {
        if (k.type() == pugi::node_element) unexpected(k, c, {});
      }
      if (name == "affiliate") {
        check_attributes(c, {"onset", "end", "focus"});
        const auto onset = required(c, "onset", "a time tag id");
        const auto end = required(c, "end", "a time tag id");
        if (!onset || !end) {
          ok = false;
          continue;
        }
        g.affiliate = spec::Affiliate{*onset, *end, std::string(trim(attr(c, "focus").value_or(""))), at(c)};
      } else {
        check_attributes(c, {"onset", "end"});
        const double limit = vocabulary_.limits().seconds;
        const auto onset = number(c, "onset", 0.0, limit, "seconds", true);
        const auto end = number(c, "end", 0.0, limit, "seconds", true);
        if (!onset || !end) {
          ok = false;
          continue;
        }
        if (*end < *onset) {
          diag_.error(attr_at(c, "end"), "the timing ends (" + format_number(*end) +
                                             " s) before it starts (" + format_number(*onset) + " s)");
          ok = false;
          continue;
        }
        g.timing = spec::Timing{*onset, *end, at(c)};
      }
    } else if (name == "constraints") {
      if (have_constraints) {
        diag_.error(at(c), "a second <constraints> in <gesture>: expected one");
        ok = false;
        continue;
      }
      have_constraints = true;
      check_attributes(c, {"scope", "stroke"});
      // Gesture lexicons mark pointing strokes on the constraints (a murml-description's pointStroke).
      if (const auto stroke = attr(c, "stroke")) {
        if (trim(*stroke) == "point") {
          g.point_stroke = true;
        } else {
          diag_.warning(attr_at(c, "stroke"), "unknown stroke " + in_quotes(*stroke) +
                                                  " on <constraints> is "
                                                  "ignored (expected point)");
        }
      }
      spec::Scope scope = spec::Scope::kNone;
      ok = enumeration(c, "scope", "scope", scope, false) && ok;
      g.constraints = read_constraint_children(c, 1);
      if (!g.constraints) {
        ok = false;
      } else if (g.constraints->scope == spec::Scope::kNone) {
        g.constraints->scope = scope;
      }
    } else if (name == "function") {
      check_attributes(c, {"name"});
      if (auto f = required(c, "name", "the function's name")) g.functions.push_back(*f);
    } else {
      constexpr std::string_view kExpected[] = {"affiliate", "timing", "constraints", "function"};
      unexpected(c, n, kExpected);
      ok = false;
    }
  }
  if (!have_constraints) {
    diag_.error(at(n), "<gesture" + (g.id.empty() ? std::string() : " id=\"" + g.id + "\"") +
                           "> has no <constraints>");
    return std::nullopt;
  }
  if (!ok) return std::nullopt;
  return g;
}

std::optional<spec::Gesture> Reader::read_description(const pugi::xml_node& n, spec::GestureForm form) {
  check_attributes(n, {"scope", "pointStroke", "id", "priority"});
  spec::Gesture g;
  g.form = form;
  g.where = at(n);
  g.id = attr(n, "id").value_or("");
  bool ok = enumeration(n, "scope", "scope", g.scope, false);
  ok = enumeration<bool>(n, "pointStroke", kBooleans, "", g.point_stroke, false) && ok;
  g.constraints = read_constraint_children(n, 1);
  if (!g.constraints || !ok) return std::nullopt;
  return g;
}

std::optional<spec::Gesture> Reader::read_bml_description(const pugi::xml_node& c) {
  const std::string_view name = local_name(c.name());
  std::optional<spec::Gesture> first;
  int descriptions = 0;
  for (pugi::xml_node d : c.children()) {
    if (d.type() != pugi::node_element) continue;
    if (local_name(d.name()) != "murml-description") {
      constexpr std::string_view kExpected[] = {"murml-description"};
      unexpected(d, c, kExpected);
      continue;
    }
    if (++descriptions > 1) {
      diag_.error(at(d), "a second <murml-description> in " + element(name) + ": expected one");
      continue;
    }
    first = read_description(d, spec::GestureForm::kBml);
  }
  if (descriptions == 0) diag_.error(at(c), element(name) + " holds no <murml-description>");
  return first;
}

void Reader::read_bml(const pugi::xml_node& n, spec::Utterance& out) {
  check_attributes(n, {"id", "characterId", "composition"});
  const std::size_t before = out.gestures.size();
  for (pugi::xml_node c : n.children()) {
    if (diag_.saturated()) return;
    if (c.type() != pugi::node_element) continue;
    const std::string_view name = local_name(c.name());
    if (name != "murmlgesture" && name != "murmlface") {
      diag_.warning(at(c), "BML behaviour " + element(name) +
                               " is not MURML and is ignored (coverbal reads the "
                               "<murmlgesture> and <murmlface> of BML)");
      continue;
    }
    check_attributes(c, {"id", "start", "end"});
    const std::string id = attr(c, "id").value_or("");
    const std::string start = std::string(trim(attr(c, "start").value_or("")));
    if (auto g = read_bml_description(c)) {
      g->behavior_id = id;
      if (g->id.empty()) g->id = id;
      g->bml_start = start;
      out.gestures.push_back(std::move(*g));
    }
  }
  if (out.gestures.size() == before && diag_.error_count() == 0) {
    diag_.warning(at(n),
                  "this <bml> holds no <murmlgesture> or <murmlface>: nothing for coverbal to perform");
  }
}

std::optional<spec::Constraint> Reader::read_constraint_children(const pugi::xml_node& n, int depth) {
  std::vector<spec::Constraint> list;
  read_constraints(n, list, depth);
  if (list.empty()) {
    // Children that failed were reported already; a node with none at all is reported here.
    if (!has_element_child(n)) {
      diag_.error(at(n), element(local_name(n.name())) + " holds no constraint: expected " +
                             alternatives(constraint_elements()));
    }
    return std::nullopt;
  }
  if (list.size() == 1) return std::move(list.front());
  // Several constraints side by side hold at the same time.
  spec::Constraint p;
  p.kind = spec::NodeKind::kParallel;
  p.where = list.front().where;
  p.children = std::move(list);
  return p;
}

void Reader::read_constraints(const pugi::xml_node& n, std::vector<spec::Constraint>& out, int depth) {
  for (pugi::xml_node c : n.children()) {
    if (diag_.saturated()) return;
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) text_ignored(c, n);
    if (c.type() != pugi::node_element) continue;
    if (auto k = read_constraint(c, depth)) out.push_back(std::move(*k));
  }
}

std::optional<spec::Constraint> Reader::read_constraint(const pugi::xml_node& n, int depth) {
  const std::string_view name = local_name(n.name());
  spec::Constraint c;
  c.where = at(n);
  if (depth > options_.max_depth) {
    diag_.error(c.where, "constraints nested deeper than " + std::to_string(options_.max_depth) + " levels");
    return std::nullopt;
  }
  const std::optional<spec::NodeKind> kind = spec::from_string<spec::NodeKind>(name);
  if (kind == spec::NodeKind::kParallel || kind == spec::NodeKind::kSequence) {
    c.kind = *kind;
    check_attributes(n, {"scope", "start", "end"});
    bool ok = enumeration(n, "scope", "scope", c.scope, false);
    const double limit = vocabulary_.limits().seconds;
    c.start = number(n, "start", 0.0, limit, "seconds", false);
    c.end = number(n, "end", 0.0, limit, "seconds", false);
    if (c.start && c.end && *c.end < *c.start) {
      diag_.error(attr_at(n, "end"), element(name) + " ends (" + format_number(*c.end) +
                                         " s) before it starts (" + format_number(*c.start) + " s)");
      ok = false;
    }
    read_constraints(n, c.children, depth + 1);
    if (c.children.empty()) {
      if (!has_element_child(n))
        diag_.error(c.where, "empty " + element(name) + ": expected " + alternatives(constraint_elements()));
      return std::nullopt;
    }
    if (!ok) return std::nullopt;
    return c;
  }
  if (kind == spec::NodeKind::kSymmetrical) {
    c.kind = *kind;
    check_attributes(n, {"dominant", "symmetry", "center", "scope"});
    bool ok = enumeration(n, "scope", "scope", c.scope, false);
    ok = enumeration(n, "dominant", "", c.dominant, true) && ok;
    ok = enumeration(n, "symmetry", "", c.symmetry, true) && ok;
    if (const auto center = attr(n, "center")) {
      const std::string written = source_value(n, "center", *center);
      for (const Word& w : split_words(written)) {
        double v = 0.0;
        const SourceLocation where = lines_.at(attribute_offset(n, "center", true) + w.offset);
        if (!parse_number(w.text, v)) {
          diag_.error(where, "center of <symmetrical>: expected numbers (cm), found " + in_quotes(w.text));
          ok = false;
        } else if (std::abs(v) > vocabulary_.limits().vector_cm) {
          diag_.error(where, "center of <symmetrical>: " + std::string(w.text) +
                                 " cm is out of range (at most " +
                                 format_number(vocabulary_.limits().vector_cm) + " cm)");
          ok = false;
        }
        c.center.push_back(v);
      }
      if (ok && c.center.size() != 3 && c.center.size() != 6) {
        diag_.error(attr_at(n, "center"),
                    "center of <symmetrical>: expected 3 numbers (x y z) or 6 (x y z dx dy "
                    "dz), found " +
                        std::to_string(c.center.size()));
        ok = false;
      }
    }
    read_constraints(n, c.children, depth + 1);
    if (c.children.empty()) {
      if (!has_element_child(n))
        diag_.error(c.where, "empty <symmetrical>: expected the dominant arm's constraints");
      return std::nullopt;
    }
    if (!ok) return std::nullopt;
    return c;
  }
  if (kind == spec::NodeKind::kStatic) {
    c.kind = *kind;
    if (!read_static(n, c)) return std::nullopt;
    return c;
  }
  if (kind == spec::NodeKind::kDynamic) {
    c.kind = *kind;
    if (!read_dynamic(n, c)) return std::nullopt;
    return c;
  }
  diag_.error(c.where, "unknown constraint " + element(name) + ": expected " +
                           alternatives(constraint_elements()) + suggest(name, constraint_elements()));
  return std::nullopt;
}

bool Reader::read_static(const pugi::xml_node& n, spec::Constraint& c) {
  check_attributes(n, {"slot", "value", "scope", "mode"});
  for (pugi::xml_node k : n.children()) {
    if (k.type() == pugi::node_element) unexpected(k, n, {});
  }
  bool ok = enumeration(n, "scope", "scope", c.scope, false);
  ok = enumeration(n, "slot", "slot", c.slot, true) && ok;
  ok = enumeration(n, "mode", "", c.mode, false) && ok;
  const auto value = required(n, "value", "the slot's value");
  if (!value) return false;
  c.value = source_value(n, "value", *value);
  c.value_where = value_at(n, "value");
  return ok;
}

bool Reader::read_dynamic(const pugi::xml_node& n, spec::Constraint& c) {
  check_attributes(n, {"slot", "scope", "value"});
  bool ok = enumeration(n, "scope", "scope", c.scope, false);
  const bool has_slot = static_cast<bool>(attribute(n, "slot"));
  if (has_slot) ok = enumeration(n, "slot", "slot", c.slot, true) && ok;
  for (pugi::xml_node k : n.children()) {
    if (diag_.saturated()) return false;
    if (k.type() == pugi::node_pcdata) text_ignored(k, n);
    if (k.type() != pugi::node_element) continue;
    const std::string_view name = local_name(k.name());
    if (name == "dynamicElement") {
      if (auto e = read_element(k)) {
        c.elements.push_back(std::move(*e));
      } else {
        ok = false;
      }
    } else if (name == "keyframing") {
      if (c.keyframing) {
        diag_.error(at(k), "a second <keyframing> in <dynamic>: expected one");
        ok = false;
        continue;
      }
      c.keyframing = read_keyframing(k);
      ok = c.keyframing.has_value() && ok;
    } else {
      constexpr std::string_view kExpected[] = {"dynamicElement", "keyframing"};
      unexpected(k, n, kExpected);
      ok = false;
    }
  }
  if (!ok) return false;
  if (c.keyframing && !c.elements.empty()) {
    diag_.error(c.where, "<dynamic> holds either dynamicElements or one keyframing, not both");
    return false;
  }
  if (!c.keyframing && c.elements.empty()) {
    if (const auto value = attr(n, "value"); value && !trim(*value).empty() && has_slot) {
      const Alias* a = vocabulary_.alias("form", "<dynamic value=...> without elements");
      diag_.warning(c.where, "<dynamic value=\"" + std::string(trim(*value)) +
                                 "\"> without dynamicElements is read as a <static> (" +
                                 (a != nullptr ? a->reason : std::string("no movement given")) + ")");
      c.kind = spec::NodeKind::kStatic;
      c.value = std::string(trim(source_value(n, "value", *value)));
      c.value_where = value_at(n, "value");
      return true;
    }
    diag_.error(c.where, "empty <dynamic>: expected <dynamicElement> or <keyframing>");
    return false;
  }
  if (!has_slot && !c.keyframing) {
    diag_.error(c.where, "<dynamic> needs the attribute slot (" +
                             alternatives(names_of(spec::spellings<spec::Slot>())) + ")");
    return false;
  }
  return true;
}

std::optional<spec::DynamicElement> Reader::read_element(const pugi::xml_node& n) {
  check_attributes(n, {"type", "scope"});
  spec::DynamicElement e;
  e.where = at(n);
  bool ok = enumeration(n, "scope", "scope", e.scope, false);
  ok = enumeration(n, "type", "element_type", e.type, false) && ok;
  for (pugi::xml_node k : n.children()) {
    if (diag_.saturated()) return std::nullopt;
    if (k.type() == pugi::node_pcdata) text_ignored(k, n);
    if (k.type() != pugi::node_element) continue;
    if (local_name(k.name()) != "value") {
      constexpr std::string_view kExpected[] = {"value"};
      unexpected(k, n, kExpected);
      ok = false;
      continue;
    }
    check_attributes(k, {"type", "name"});
    for (pugi::xml_node x : k.children()) {
      if (x.type() == pugi::node_element) unexpected(x, k, {});
    }
    spec::Value v;
    v.where = at(k);
    const bool type_ok = enumeration(k, "type", "value_type", v.type, true);
    const auto name = required(k, "name", "the value: symbols or numbers");
    if (!type_ok || !name) {
      ok = false;
      continue;
    }
    // Trimmed, so that offsets into it count from name_where (its first symbol).
    v.name = std::string(trim(source_value(k, "name", *name)));
    v.name_where = value_at(k, "name");
    e.values.push_back(std::move(v));
  }
  if (!ok) return std::nullopt;
  if (e.values.empty()) {
    diag_.error(e.where, "<dynamicElement> without <value>: expected start, end, ... values");
    return std::nullopt;
  }
  return e;
}

std::optional<spec::Keyframing> Reader::read_keyframing(const pugi::xml_node& n) {
  check_attributes(n, {"mode", "applymode", "name", "scope", "priority", "easescale", "easeturningpoint"});
  spec::Keyframing k;
  k.where = at(n);
  bool ok = enumeration(n, "mode", "", k.mode, false);
  ok = enumeration(n, "scope", "scope", k.scope, false) && ok;
  k.applymode = std::string(trim(attr(n, "applymode").value_or("")));
  k.name = std::string(trim(attr(n, "name").value_or("")));
  if (attribute(n, "easescale")) {
    k.easescale = number(n, "easescale", 0.0, 1000.0, "(ease scale)", false);
    ok = k.easescale.has_value() && ok;
  }
  if (attribute(n, "easeturningpoint")) {
    k.easeturningpoint = number(n, "easeturningpoint", 0.0, 1.0, "(fraction of the movement)", false);
    ok = k.easeturningpoint.has_value() && ok;
  }
  if (attribute(n, "priority")) {
    const auto p = number(n, "priority", -1e6, 1e6, "(priority)", false);
    if (p && *p != std::floor(*p)) {
      diag_.error(attr_at(n, "priority"), "priority of <keyframing> must be a whole number");
      ok = false;
    } else if (p) {
      k.priority = static_cast<int>(*p);
    } else {
      ok = false;
    }
  }
  for (pugi::xml_node c : n.children()) {
    if (diag_.saturated()) return std::nullopt;
    if (c.type() == pugi::node_pcdata) text_ignored(c, n);
    if (c.type() != pugi::node_element) continue;
    if (local_name(c.name()) != "phase") {
      constexpr std::string_view kExpected[] = {"phase"};
      unexpected(c, n, kExpected);
      ok = false;
      continue;
    }
    check_attributes(c, {});
    spec::Phase phase;
    phase.where = at(c);
    for (pugi::xml_node f : c.children()) {
      if (diag_.saturated()) return std::nullopt;
      if (f.type() == pugi::node_pcdata) text_ignored(f, c);
      if (f.type() != pugi::node_element) continue;
      if (local_name(f.name()) != "frame") {
        constexpr std::string_view kExpected[] = {"frame"};
        unexpected(f, c, kExpected);
        ok = false;
        continue;
      }
      auto frame = read_frame(f);
      if (!frame) {
        ok = false;
        continue;
      }
      if (!phase.frames.empty() && frame->time <= phase.frames.back().time) {
        diag_.error(attr_at(f, "ftime"), "frame at " + format_number(frame->time) +
                                             " s is not after the previous frame of its phase (" +
                                             format_number(phase.frames.back().time) + " s)");
        ok = false;
        continue;
      }
      phase.frames.push_back(std::move(*frame));
    }
    if (phase.frames.empty() && ok) {
      diag_.error(phase.where, "empty <phase>: expected <frame> elements");
      ok = false;
    }
    k.phases.push_back(std::move(phase));
  }
  if (!ok) return std::nullopt;
  if (k.phases.empty()) {
    diag_.error(k.where, "empty <keyframing>: expected <phase> elements");
    return std::nullopt;
  }
  return k;
}

std::optional<spec::Frame> Reader::read_frame(const pugi::xml_node& n) {
  check_attributes(n, {"ftime"});
  spec::Frame f;
  f.where = at(n);
  const auto t = number(n, "ftime", 0.0, vocabulary_.limits().seconds, "seconds", true);
  bool ok = t.has_value();
  if (t) f.time = *t;
  int postures = 0;
  for (pugi::xml_node c : n.children()) {
    if (c.type() == pugi::node_pcdata) text_ignored(c, n);
    if (c.type() != pugi::node_element) continue;
    if (local_name(c.name()) != "posture") {
      constexpr std::string_view kExpected[] = {"posture"};
      unexpected(c, n, kExpected);
      ok = false;
      continue;
    }
    if (++postures > 1) {
      diag_.error(at(c), "a second <posture> in <frame>: expected one");
      ok = false;
      continue;
    }
    ok = read_posture(c, f.posture) && ok;
  }
  if (postures == 0 && ok) {
    diag_.error(f.where, "<frame> without <posture>");
    ok = false;
  }
  if (!ok) return std::nullopt;
  return f;
}

bool Reader::read_posture(const pugi::xml_node& n, std::vector<spec::PostureEntry>& entries) {
  check_attributes(n, {});
  std::string text;
  std::ptrdiff_t base = -1;
  for (pugi::xml_node c : n.children()) {
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
      if (base < 0) base = c.offset_debug();
      text += c.value();
      check_entities(c);
    } else if (c.type() == pugi::node_element) {
      unexpected(c, n, {});
      return false;
    }
  }
  // Offsets into `text` map to the file when the raw text is the same (no entities, one text node).
  const bool exact = base >= 0 && text_.substr(static_cast<std::size_t>(base), text.size()) == text;
  const auto where = [&](std::size_t i) {
    return exact ? lines_.at(static_cast<std::size_t>(base) + i) : at(n);
  };
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  std::size_t i = 0;
  bool label_allowed = true;
  const double limit = std::max(vocabulary_.limits().degrees, vocabulary_.limits().face_value);
  while (true) {
    while (i < text.size() && space(text[i])) ++i;
    if (i >= text.size()) break;
    if (text[i] != '(') {
      // One leading word names the figure (Humanoid); nothing else may stand outside parentheses.
      std::size_t j = i;
      while (j < text.size() && !space(text[j]) && text[j] != '(') ++j;
      if (!label_allowed) {
        diag_.error(where(i),
                    "posture: expected '(' starting an entry such as (r_shoulder 3 0 10 0), found " +
                        in_quotes(std::string_view(text).substr(i, j - i)));
        return false;
      }
      label_allowed = false;
      i = j;
      continue;
    }
    label_allowed = false;
    const std::size_t close = text.find_first_of("()", i + 1);
    if (close == std::string::npos || text[close] == '(') {
      diag_.error(where(i), "posture: unclosed '('");
      return false;
    }
    const std::string_view inner = std::string_view(text).substr(i + 1, close - i - 1);
    const auto words = split_words(inner);
    if (words.empty()) {
      diag_.error(where(i), "posture: empty entry '()'");
      return false;
    }
    spec::PostureEntry e;
    e.name = std::string(words[0].text);
    e.where = where(i);
    std::vector<double> numbers;
    for (std::size_t w = 1; w < words.size(); ++w) {
      double v = 0.0;
      if (!parse_number(words[w].text, v)) {
        diag_.error(where(i + 1 + words[w].offset),
                    "posture entry " + e.name + ": expected a number, found " + in_quotes(words[w].text));
        return false;
      }
      if (std::abs(v) > limit) {
        diag_.error(where(i + 1 + words[w].offset),
                    "posture entry " + e.name + ": " + std::string(words[w].text) +
                        " is out of range (at most " + format_number(limit) + ")");
        return false;
      }
      numbers.push_back(v);
    }
    if (numbers.empty()) {
      diag_.error(e.where, "posture entry " + e.name + " has no values");
      return false;
    }
    if (numbers.size() == 1) {
      e.values = numbers;  // (control value)
    } else {
      // (joint n v1 .. vn): a count of values, then the values.
      const double count = numbers[0];
      if (count != std::floor(count) || count < 1 || count > 3) {
        diag_.error(e.where, "posture entry " + e.name + ": expected a count of 1 to 3 values first, found " +
                                 format_number(count));
        return false;
      }
      if (numbers.size() - 1 != static_cast<std::size_t>(count)) {
        diag_.error(e.where, "posture entry " + e.name + " declares " + format_number(count) +
                                 " values but gives " + std::to_string(numbers.size() - 1));
        return false;
      }
      e.values.assign(numbers.begin() + 1, numbers.end());
    }
    entries.push_back(std::move(e));
    i = close + 1;
  }
  if (entries.empty()) {
    diag_.error(at(n), "empty <posture>: expected entries such as (r_shoulder 3 0 10 0)");
    return false;
  }
  return true;
}

void Reader::check_affiliates(spec::Utterance& out) {
  std::map<std::string, std::size_t, std::less<>> tag_index;
  std::vector<std::string_view> tag_names;
  // words_before[i]: the number of words among tokens [0, i); where each (normalized) word occurs.
  std::vector<std::size_t> words_before(out.tokens.size() + 1, 0);
  std::map<std::string, std::vector<std::size_t>, std::less<>> word_positions;
  for (std::size_t i = 0; i < out.tokens.size(); ++i) {
    const bool word = out.tokens[i].kind == spec::Token::Kind::kWord;
    words_before[i + 1] = words_before[i] + (word ? 1 : 0);
    if (word) {
      word_positions[normalized_word(out.tokens[i].text)].push_back(i);
    } else {
      tag_index.emplace(out.tokens[i].text, i);
      tag_names.push_back(out.tokens[i].text);
    }
  }
  std::vector<spec::Gesture> kept;
  for (auto& g : out.gestures) {
    if (!g.affiliate) {
      kept.push_back(std::move(g));
      continue;
    }
    const spec::Affiliate& a = *g.affiliate;
    bool ok = true;
    std::size_t onset = 0;
    std::size_t end = 0;
    for (const auto& [id, index] : {std::pair<const std::string&, std::size_t*>{a.onset, &onset},
                                    std::pair<const std::string&, std::size_t*>{a.end, &end}}) {
      const auto it = tag_index.find(id);
      if (it == tag_index.end()) {
        diag_.error(a.where,
                    "time tag " + in_quotes(id) + " is referenced by the affiliate but not defined" +
                        (tag_names.empty() ? std::string(" (the utterance has no <time> tags)")
                                           : " (defined: " + join(tag_names) + ")" + suggest(id, tag_names)));
        ok = false;
      } else {
        *index = it->second;
      }
    }
    if (ok && end < onset) {
      diag_.error(a.where, "the affiliate ends (" + a.end + ") before it starts (" + a.onset + ")");
      ok = false;
    }
    if (ok && words_before[end] == words_before[onset + 1]) {
      diag_.error(a.where, "the affiliate " + a.onset + ".." + a.end + " spans no words");
      ok = false;
    }
    if (ok && !a.focus.empty()) {
      const auto positions = word_positions.find(normalized_word(a.focus));
      const bool inside =
          positions != word_positions.end() &&
          std::lower_bound(positions->second.begin(), positions->second.end(), onset + 1) !=
              positions->second.end() &&
          *std::lower_bound(positions->second.begin(), positions->second.end(), onset + 1) < end;
      if (!inside) {
        std::vector<std::string_view> words;
        for (std::size_t i = onset + 1; i < end && words.size() <= 12; ++i) {
          if (out.tokens[i].kind == spec::Token::Kind::kWord) words.push_back(out.tokens[i].text);
        }
        diag_.error(a.where, "the focus word " + in_quotes(a.focus) +
                                 " is not among the affiliate's words (" + join(words) + ")");
        ok = false;
      }
    }
    if (ok) kept.push_back(std::move(g));
  }
  out.gestures = std::move(kept);
}

}  // namespace detail

namespace {

// The innermost element still open at byte `end` of `text` (its local name), or "" if none: one forward
// pass over the tags, skipping comments, CDATA sections, processing instructions, declarations and quoted
// attribute values.
std::string innermost_open(std::string_view text, std::size_t end) {
  end = std::min(end, text.size());
  const std::string_view t = text.substr(0, end);
  constexpr std::size_t npos = std::string_view::npos;
  std::vector<std::string_view> stack;
  std::size_t i = 0;
  const auto skip_to = [&](std::size_t from, std::string_view terminator) {
    const std::size_t k = t.find(terminator, from);
    return k == npos ? npos : k + terminator.size();
  };
  // The '>' that ends a tag begun before `from` (past quoted values and, in a declaration, its bracketed
  // internal subset), or t.size() when the text ends first.
  const auto tag_end = [&](std::size_t from, bool subset) {
    int depth = 0;
    char quote = 0;
    for (std::size_t k = from; k < t.size(); ++k) {
      const char c = t[k];
      if (quote != 0) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (subset && c == '[') {
        ++depth;
      } else if (subset && c == ']') {
        --depth;
      } else if (c == '>' && depth <= 0) {
        return k;
      }
    }
    return t.size();
  };
  while (i < t.size()) {
    const std::size_t lt = t.find('<', i);
    if (lt == npos) break;
    const std::string_view rest = t.substr(lt);
    if (rest.starts_with("<!--")) {
      i = skip_to(lt + 4, "-->");
    } else if (rest.starts_with("<![CDATA[")) {
      i = skip_to(lt + 9, "]]>");
    } else if (rest.starts_with("<?")) {
      i = skip_to(lt + 2, "?>");
    } else if (rest.starts_with("<!")) {
      // A DOCTYPE or other declaration: up to its '>', past an internal subset in brackets and quotes.
      const std::size_t k = tag_end(lt + 2, true);
      i = k < t.size() ? k + 1 : npos;
    } else if (rest.starts_with("</")) {
      if (!stack.empty()) stack.pop_back();
      i = skip_to(lt + 2, ">");
    } else {
      std::size_t k = lt + 1;
      while (k < t.size() && !std::isspace(static_cast<unsigned char>(t[k])) && t[k] != '>' && t[k] != '/')
        ++k;
      const std::string_view name = t.substr(lt + 1, k - lt - 1);
      k = tag_end(k, false);
      const bool closed = k < t.size();
      if (!name.empty()) {
        // A start tag cut off by the end still names the element being opened.
        if (!closed || t[k - 1] != '/') stack.push_back(name);
      }
      i = closed ? k + 1 : npos;
    }
  }
  if (stack.empty()) return "";
  const std::string_view name = stack.back();
  const std::size_t colon = name.rfind(':');
  return std::string(colon == npos ? name : name.substr(colon + 1));
}

std::string xml_error(const pugi::xml_parse_result& r, std::string_view text, const std::string& open_element,
                      std::string_view document) {
  const std::size_t at = static_cast<std::size_t>(std::max<std::ptrdiff_t>(r.offset, 0));
  const auto tag_name = [&](std::size_t from) {
    std::size_t i = from;
    while (i < text.size() && (text[i] == '<' || text[i] == '/')) ++i;
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != '>' &&
           text[j] != '/' && j - i < 60) {
      ++j;
    }
    return std::string(text.substr(i, j - i));
  };
  switch (r.status) {
    case pugi::status_end_element_mismatch:
      if (at >= 2 && text.substr(at - 2, 2) == "</") {
        return "malformed XML: closing tag </" + tag_name(at) + "> does not match the open element" +
               (open_element.empty() ? std::string() : " <" + open_element + ">");
      }
      return "malformed XML: the file ends before all elements are closed" +
             (open_element.empty() ? std::string() : " (<" + open_element + "> is open)");
    case pugi::status_unrecognized_tag:
      return "malformed XML: '<' does not start a tag, comment or declaration (write &lt; for a literal '<')";
    case pugi::status_bad_start_element:
      return "malformed XML: bad start tag" + (at < text.size() ? " <" + tag_name(at) + ">" : std::string());
    case pugi::status_bad_attribute:
      return "malformed XML: bad attribute (expected name=\"value\")";
    case pugi::status_bad_end_element:
      return "malformed XML: bad closing tag";
    case pugi::status_bad_comment:
      return "malformed XML: unterminated or bad comment (expected -->)";
    case pugi::status_bad_cdata:
      return "malformed XML: unterminated CDATA section (expected ]]>)";
    case pugi::status_bad_doctype:
      return "malformed XML: bad DOCTYPE declaration";
    case pugi::status_bad_pi:
      return "malformed XML: bad processing instruction or XML declaration (expected ?>)";
    case pugi::status_bad_pcdata:
      return "malformed XML: bad text";
    case pugi::status_no_document_element:
      return "no XML element found: expected " + std::string(document);
    case pugi::status_out_of_memory:
      return "out of memory while reading the XML";
    default:
      return std::string("malformed XML: ") + r.description();
  }
}

}  // namespace

namespace detail {

bool load(std::string_view text, const std::string& file, const ReadOptions& options,
          std::string_view document, Diagnostics& diag, Document& out) {
  if (text.size() > options.max_bytes) {
    diag.error({file, 1, 1}, "the input is " + std::to_string(text.size()) +
                                 " bytes, more than the limit of " + std::to_string(options.max_bytes) +
                                 " bytes");
    return false;
  }
  Decoded decoded = decode(text, file, diag);
  if (!decoded.ok) return false;
  out.utf8 = std::move(decoded.utf8);
  // No parse_eol: offsets into the text stay offsets into the file. DOCTYPEs are skipped, entities other than
  // the predefined and numeric ones are never expanded (no entity expansion attacks).
  const unsigned flags = pugi::parse_cdata | pugi::parse_escapes | pugi::parse_wconv_attribute;
  const pugi::xml_parse_result r =
      out.xml.load_buffer(out.utf8.data(), out.utf8.size(), flags, pugi::encoding_utf8);
  if (!r) {
    std::size_t at = static_cast<std::size_t>(std::max<std::ptrdiff_t>(r.offset, 0));
    // A mismatched closing tag is reported at its '<' (pugixml points at its name).
    if (r.status == pugi::status_end_element_mismatch && at >= 2 &&
        std::string_view(out.utf8).substr(at - 2, 2) == "</") {
      at -= 2;
    }
    // The element left open: the innermost one still open before the error.
    const std::string open = innermost_open(out.utf8, at);
    diag.error(LineIndex(out.utf8, file).at(at), xml_error(r, out.utf8, open, document));
    return false;
  }
  return true;
}

Input read_source(const std::filesystem::path& path, const ReadOptions& options,
                  std::vector<spec::Diagnostic>& diagnostics) {
  InputOptions input_options;
  input_options.max_bytes = options.max_bytes;
  input_options.wait = options.input_wait;
  input_options.cancelled = options.cancelled;
  Input input = read_input(path, input_options);
  if (!input.ok()) {
    // The limit is a property of the text, reported where the text begins, as parse() reports it.
    const int at = input.error == InputError::kTooLarge ? 1 : 0;
    diagnostics.push_back({spec::Severity::kError, {input.name, at, at}, input.message});
  }
  return input;
}

}  // namespace detail

ReadResult parse(std::string_view text, std::string_view file_name, const Vocabulary& vocabulary,
                 const ReadOptions& options) {
  ReadResult result;
  const std::string file(file_name);
  result.utterance.file = file;
  Diagnostics diag(result.diagnostics);
  detail::Document doc;
  if (!detail::load(text, file, options, "a MURML document", diag, doc)) return result;
  const LineIndex lines(doc.utf8, file);
  detail::Reader reader(doc.utf8, lines, diag, vocabulary, options);
  reader.read(doc.xml, result.utterance);
  return result;
}

ReadResult parse_file(const std::filesystem::path& path, const Vocabulary& vocabulary,
                      const ReadOptions& options) {
  ReadResult result;
  const Input input = detail::read_source(path, options, result.diagnostics);
  result.utterance.file = input.name;
  if (!input.ok()) return result;
  return parse(input.bytes, input.name, vocabulary, options);
}

}  // namespace coverbal::murml
