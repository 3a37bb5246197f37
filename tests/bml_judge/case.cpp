#include "bml_judge/case.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <pugixml.hpp>
#include <set>
#include <sstream>

namespace coverbal::bml_judge {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// A small tokenizer for relation chains: identifiers, numbers, ':', '+', '-', '=', '<', '>'.
class ChainParser {
 public:
  ChainParser(std::string_view text, const std::string& own_block, const std::string& source)
      : text_(text), own_block_(own_block), source_(source) {}

  Chain parse(bool required) {
    Chain chain;
    chain.required = required;
    chain.source = source_;
    chain.text = std::string(trim(text_));
    chain.terms.push_back(term());
    while (true) {
      skip_space();
      if (at_end()) break;
      const char c = text_[pos_];
      if (c == '=') {
        chain.relations.push_back(Relation::kEqual);
      } else if (c == '<') {
        chain.relations.push_back(Relation::kLess);
      } else if (c == '>') {
        chain.relations.push_back(Relation::kGreater);
      } else {
        fail("expected '=', '<' or '>' after '" + chain.terms.back().text + "'");
      }
      ++pos_;
      chain.terms.push_back(term());
    }
    if (chain.relations.empty()) fail("a timing relation needs two terms joined by '=', '<' or '>'");
    return chain;
  }

 private:
  bool at_end() const { return pos_ >= text_.size(); }
  void skip_space() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw CaseError(source_ + ": " + what + " in timing line '" + std::string(trim(text_)) + "'");
  }
  static bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
  static bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

  std::string ident() {
    skip_space();
    if (at_end() || !ident_start(text_[pos_])) fail("expected a name");
    const size_t begin = pos_;
    while (!at_end() && ident_char(text_[pos_])) ++pos_;
    return std::string(text_.substr(begin, pos_ - begin));
  }

  double number() {
    skip_space();
    const size_t begin = pos_;
    if (!at_end() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
    while (!at_end() && (std::isdigit(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '.')) ++pos_;
    double value = 0;
    const char* first = text_.data() + begin;
    const char* last = text_.data() + pos_;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || ptr != last || first == last) fail("expected a number");
    return value;
  }

  Term term() {
    skip_space();
    if (at_end()) fail("a term is missing");
    const size_t begin = pos_;
    Term t;
    const char c = text_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+') {
      t.is_number = true;
      t.number = number();
    } else {
      std::vector<std::string> parts{ident()};
      while (true) {
        skip_space();
        if (at_end() || text_[pos_] != ':') break;
        ++pos_;
        parts.push_back(ident());
      }
      if (parts.size() == 2) {
        t.ref = {own_block_, parts[0], parts[1], false};
      } else if (parts.size() == 3) {
        t.ref = {parts[0], parts[1], parts[2], true};
      } else {
        fail("a reference is behaviour:sync or block:behaviour:sync");
      }
      skip_space();
      if (!at_end() && (text_[pos_] == '+' || text_[pos_] == '-')) {
        const double sign = text_[pos_] == '-' ? -1 : 1;
        ++pos_;
        skip_space();
        if (!at_end() && (text_[pos_] == '+' || text_[pos_] == '-')) fail("a doubled sign");
        t.offset = sign * number();
      }
    }
    t.text = std::string(trim(text_.substr(begin, pos_ - begin)));
    return t;
  }

  std::string_view text_;
  const std::string& own_block_;
  const std::string& source_;
  size_t pos_ = 0;
};

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The namespace URI of a prefix as seen from node (xmlns / xmlns:p attributes up the tree).
std::string namespace_of(pugi::xml_node node, const std::string& prefix) {
  const std::string attr = prefix.empty() ? "xmlns" : "xmlns:" + prefix;
  for (pugi::xml_node n = node; n; n = n.parent()) {
    if (pugi::xml_attribute a = n.attribute(attr.c_str())) return a.value();
  }
  return "";
}

std::pair<std::string, std::string> qualified(pugi::xml_node node, std::string_view qname) {
  const size_t colon = qname.find(':');
  if (colon == std::string_view::npos) return {namespace_of(node, ""), std::string(qname)};
  return {namespace_of(node, std::string(qname.substr(0, colon))), std::string(qname.substr(colon + 1))};
}

class LineMap {
 public:
  explicit LineMap(const std::string& text) {
    for (size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') newlines_.push_back(i);
    }
  }
  int line(ptrdiff_t offset) const {
    return 1 + static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(),
                                                 static_cast<size_t>(std::max<ptrdiff_t>(offset, 0))) -
                                newlines_.begin());
  }

 private:
  std::vector<size_t> newlines_;
};

const std::set<std::string>& sync_attribute_names() {
  static const std::set<std::string> names{"start",     "ready", "strokeStart", "stroke",
                                           "strokeEnd", "relax", "end",         "attackPeak"};
  return names;
}

void add_unique(std::vector<std::string>& v, const std::string& s) {
  if (!s.empty() && std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
}

std::vector<std::string> split_ids(std::string_view s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',' || c == '(' || c == ')' || std::isspace(static_cast<unsigned char>(c))) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

// "bml2:g1:start+1" names block bml2; "g1:start" names none.
std::string block_of_reference(std::string_view value) {
  value = trim(value);
  std::vector<std::string> parts;
  std::string cur;
  for (char c : value) {
    if (c == ':') {
      parts.push_back(cur);
      cur.clear();
    } else if (c == '+' || c == '-' || std::isspace(static_cast<unsigned char>(c))) {
      break;
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  return parts.size() == 3 ? parts[0] : "";
}

void collect_speech_syncs(pugi::xml_node node, std::vector<std::string>& out) {
  for (pugi::xml_node child : node.children()) {
    if (child.type() != pugi::node_element) continue;
    if (qualified(child, child.name()).second == "sync") add_unique(out, child.attribute("id").value());
    collect_speech_syncs(child, out);
  }
}

// Every attribute value below node that names another block as block:behaviour:sync.
void collect_references(pugi::xml_node node, Block& block) {
  for (pugi::xml_node child : node.children()) {
    if (child.type() != pugi::node_element) continue;
    const auto [ns, name] = qualified(child, child.name());
    for (pugi::xml_attribute a : child.attributes()) {
      add_unique(block.refers_to, block_of_reference(a.value()));
    }
    if (ns == kBmlaNamespace) {
      if (pugi::xml_attribute target = child.attribute("target")) {
        const std::string value = target.value();
        const std::string target_block = value.substr(0, value.find(':'));
        add_unique(block.refers_to, target_block);
        if (name == "interrupt") add_unique(block.interrupts, target_block);
      }
    }
    collect_references(child, block);
  }
}

void collect_behaviours(pugi::xml_node parent, const LineMap& lines, Block& block) {
  for (pugi::xml_node child : parent.children()) {
    if (child.type() != pugi::node_element) continue;
    const auto [ns, name] = qualified(child, child.name());
    if (ns == kBmlNamespace && name == "constraint") continue;
    if (ns == kBmlNamespace && name == "required") {
      collect_behaviours(child, lines, block);
      continue;
    }
    Behaviour b;
    b.ns = ns;
    b.name = name;
    b.id = child.attribute("id").value();
    b.line = lines.line(child.offset_debug());
    for (pugi::xml_attribute a : child.attributes()) {
      if (sync_attribute_names().count(a.name())) b.sync_attributes.emplace_back(a.name(), a.value());
    }
    if (ns == kBmlNamespace && name == "speech") {
      for (pugi::xml_node text : child.children()) {
        if (text.type() == pugi::node_element && qualified(text, text.name()).second == "text") {
          collect_speech_syncs(text, b.speech_syncs);
        }
      }
    }
    block.behaviours.push_back(std::move(b));
  }
}

Block read_block(pugi::xml_node bml, const LineMap& lines) {
  Block block;
  block.line = lines.line(bml.offset_debug());
  if (pugi::xml_attribute id = bml.attribute("id")) {
    block.has_id = true;
    block.id = id.value();
  }
  block.composition = bml.attribute("composition").value();
  for (pugi::xml_attribute a : bml.attributes()) {
    const auto [ns, name] = qualified(bml, a.name());
    if (ns != kBmlaNamespace) continue;
    if (name == "preplan") block.preplan = std::string_view(a.value()) == "true";
    if (name == "chunkAfter") block.chunk_after = a.value();
    if (name == "chunkAfter" || name == "appendAfter" || name == "onStart" || name == "interrupt" ||
        name == "chunkBefore" || name == "prependBefore") {
      for (const std::string& id : split_ids(a.value())) add_unique(block.refers_to, id);
    }
    if (name == "interrupt") {
      for (const std::string& id : split_ids(a.value())) add_unique(block.interrupts, id);
    }
  }
  // composition="APPEND-AFTER(bml1,bml2)" (BML 1.0 draft form) names the blocks it follows.
  const std::string& comp = block.composition;
  if (const size_t open = comp.find('('); open != std::string::npos) {
    for (const std::string& id : split_ids(comp.substr(open))) add_unique(block.refers_to, id);
  }
  collect_behaviours(bml, lines, block);
  collect_references(bml, block);
  std::erase(block.refers_to, block.id);
  return block;
}

std::vector<std::string> words(std::string_view sentence) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : sentence) {
    if (std::isalpha(static_cast<unsigned char>(c))) {
      cur += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!cur.empty()) {
      out.push_back(cur);
      cur.clear();
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

// The comment's say on warnings: a sentence (split at line ends and '.') naming a warning or an exception.
void read_warning_expectation(const std::string& comment, int first_line, const std::string& file, Case& c) {
  std::istringstream in(comment);
  std::string line;
  int n = first_line;
  for (; std::getline(in, line); ++n) {
    std::istringstream sentences(line);
    std::string sentence;
    while (std::getline(sentences, sentence, '.')) {
      const std::vector<std::string> w = words(sentence);
      auto has = [&](std::initializer_list<const char*> any) {
        return std::any_of(w.begin(), w.end(), [&](const std::string& x) {
          return std::any_of(any.begin(), any.end(), [&](const char* a) { return x == a; });
        });
      };
      if (!has({"warning", "warnings", "exception", "exceptions"})) continue;
      if (has({"no", "not", "without", "never"})) continue;
      const bool only_allowed = has({"could", "may", "might"});
      const WarningExpectation e =
          only_allowed ? WarningExpectation::kPermitted : WarningExpectation::kExpected;
      if (static_cast<int>(e) > static_cast<int>(c.warnings)) {
        c.warnings = e;
        c.warning_reason =
            file + ":" + std::to_string(n) + ": the comment says \"" + std::string(trim(sentence)) + "\"";
      }
    }
  }
}

bool is_header(std::string_view line) { return !line.empty() && line.back() == ':'; }

void read_timing_sections(const std::string& comment, int first_line, const std::string& file, Case& c) {
  std::istringstream in(comment);
  std::string raw;
  int n = first_line;
  bool in_section = false;
  bool required = false;
  for (; std::getline(in, raw); ++n) {
    const std::string_view line = trim(raw);
    const std::string low = lower(line);
    const bool opens = low.starts_with("required timing:") || low.starts_with("expected timing:");
    if (opens) {
      in_section = true;
      c.has_timing_section = true;
      required = low.starts_with("required");
      const std::string_view rest = trim(line.substr(line.find(':') + 1));
      if (rest.empty()) continue;
      // "Required timing: g1:start = 0" on the header line itself.
      if (lower(rest) == "none") {
        c.timing_none = true;
        continue;
      }
      for (Chain& ch : parse_timing_line(rest, c.own_block(), required, file + ":" + std::to_string(n))) {
        c.comment_timing.push_back(std::move(ch));
      }
      continue;
    }
    if (!in_section) continue;
    const bool relation_sign = line.find_first_of("=<>") != std::string_view::npos;
    if (line.empty() || (is_header(line) && !relation_sign) ||
        (!relation_sign && line.find(':') == std::string_view::npos && lower(line) != "none")) {
      in_section = false;  // a blank line, the next header, or prose ends the section
      continue;
    }
    if (lower(line) == "none") {
      c.timing_none = true;
      continue;
    }
    for (Chain& ch : parse_timing_line(line, c.own_block(), required, file + ":" + std::to_string(n))) {
      c.comment_timing.push_back(std::move(ch));
    }
  }
}

// The one case BML.md allows a judge to name (see README.md): core/testspeechgestures.xml. Its comment says
// g1 ends at welkom:deicticheart1+1 and transleft starts at g1:start-1, while its block says +2 and -2 (and
// the comment's own relaxleft:end = 6.8 only adds up with +2). BML.md makes the block the authority, with the
// whole block shifted so that nothing starts before 0, so the judged timing is derived from the block's sync
// attributes: transleft:start = 0, g1:start = deicticheart1 = transleft:end = 2, g1:end = 4,
// relaxleft 4.5..6.8.
bool is_named_exception(const std::filesystem::path& path) {
  return path.filename() == "testspeechgestures.xml" && path.parent_path().filename() == "core";
}

}  // namespace

const std::string& Case::own_block() const {
  static const std::string none;
  return blocks.empty() ? none : blocks.front().id;
}

std::vector<Chain> parse_timing_line(std::string_view line, const std::string& own_block, bool required,
                                     const std::string& source) {
  std::vector<Chain> chains;
  size_t begin = 0;
  while (begin <= line.size()) {
    size_t comma = line.find(',', begin);
    if (comma == std::string_view::npos) comma = line.size();
    const std::string_view part = line.substr(begin, comma - begin);
    if (trim(part).empty()) {
      throw CaseError(source + ": an empty relation in timing line '" + std::string(trim(line)) + "'");
    }
    chains.push_back(ChainParser(part, own_block, source).parse(required));
    begin = comma + 1;
  }
  return chains;
}

std::string to_string(const Term& t) {
  if (t.is_number) return fmt(t.number);
  std::string s = t.ref.qualified ? t.ref.block + ":" : "";
  s += t.ref.behaviour + ":" + t.ref.sync;
  if (t.offset > 0) s += "+" + fmt(t.offset);
  if (t.offset < 0) s += fmt(t.offset);
  return s;
}

std::string to_string(const Chain& c) {
  std::string s;
  for (size_t i = 0; i < c.terms.size(); ++i) {
    if (i > 0) {
      s += c.relations[i - 1] == Relation::kEqual  ? " = "
           : c.relations[i - 1] == Relation::kLess ? " < "
                                                   : " > ";
    }
    s += to_string(c.terms[i]);
  }
  return s;
}

BlockTimes block_times(const Block& block, const std::string& source) {
  // Each sync attribute is an equation point = other + offset or point = number; solve the points' times.
  struct Edge {
    std::string to;
    double offset;  // time(to) = time(from) + offset
  };
  std::map<std::string, std::vector<Edge>> edges;
  std::map<std::string, double> anchors;  // points given a number
  BlockTimes out;
  for (const Behaviour& b : block.behaviours) {
    for (const auto& [attr, value] : b.sync_attributes) {
      const std::string point = b.id + ":" + attr;
      const Chain c = ChainParser(point + " = " + value, block.id, source).parse(true);
      const Term& t = c.terms[1];
      if (t.is_number) {
        anchors[point] = t.number;
      } else {
        // (A reference into another block ties nothing in this one.)
        if (t.ref.block != block.id) continue;
        const std::string other = t.ref.behaviour + ":" + t.ref.sync;
        edges[other].push_back({point, t.offset});
        edges[point].push_back({other, -t.offset});
      }
      out.statements.emplace_back(point, value);
    }
  }
  std::set<std::string> seen;
  for (const auto& [start, unused] : edges) {
    if (seen.count(start)) continue;
    // A component: times relative to its first point, then anchored or shifted so that its minimum is 0.
    std::map<std::string, double> rel{{start, 0.0}};
    std::vector<std::string> todo{start};
    seen.insert(start);
    while (!todo.empty()) {
      const std::string p = todo.back();
      todo.pop_back();
      for (const Edge& e : edges[p]) {
        if (seen.insert(e.to).second) {
          rel[e.to] = rel[p] + e.offset;
          todo.push_back(e.to);
        }
      }
    }
    double shift = 0;
    bool anchored = false;
    for (const auto& [p, t] : rel) {
      if (anchors.count(p)) {
        shift = anchors[p] - t;
        anchored = true;
        break;
      }
    }
    if (!anchored) {
      double lowest = 0;
      for (const auto& [p, t] : rel) lowest = std::min(lowest, t);
      shift = -lowest;
    }
    for (const auto& [p, t] : rel) {
      out.time[p] = t + shift;
      if (anchored) out.anchored.insert(p);
    }
  }
  for (const auto& [p, v] : anchors) {
    out.time.emplace(p, v);
    out.anchored.insert(p);
  }
  return out;
}

std::vector<Chain> chains_from_block(const Block& block, const std::string& source) {
  BlockTimes solved = block_times(block, source);
  std::vector<Chain> chains;
  for (const auto& [point, value] : solved.statements) {
    std::string text = point + " = " + value;
    const Chain parsed = ChainParser(text, block.id, source).parse(true);
    if (!parsed.terms[1].is_number) text += " = " + fmt(solved.time[point]);
    chains.push_back(ChainParser(text, block.id, source).parse(true));
  }
  return chains;
}

namespace {

// A comment chain that sets a sync point the block's own numbers fix (start="1", or start="i1:start" with
// i1 start="2") to another number, off by more than the tolerance: the block is the authority (BML.md), and
// the point's time from the block is judged instead. Empty when the chain agrees with the block.
std::optional<Chain> correction(const Chain& chain, const Block& block, const BlockTimes& times,
                                const std::string& source) {
  for (std::size_t i = 0; i < chain.terms.size(); ++i) {
    const Term& a = chain.terms[i];
    if (a.is_number || a.ref.block != block.id) continue;
    const std::string point = a.ref.behaviour + ":" + a.ref.sync;
    if (!times.anchored.count(point)) continue;
    const double fixed = times.time.at(point) + a.offset;
    // The numbers joined to it by '='.
    for (std::size_t j = 0; j < chain.terms.size(); ++j) {
      const Term& b = chain.terms[j];
      bool joined = j != i;
      for (std::size_t k = std::min(i, j); k < std::max(i, j) && joined; ++k)
        joined = chain.relations[k] == Relation::kEqual;
      if (!joined || !b.is_number || std::abs(b.number - fixed) <= kTolerance + 1e-9) continue;
      return ChainParser(a.text + " = " + fmt(fixed), block.id, source).parse(chain.required);
    }
  }
  return std::nullopt;
}

}  // namespace

Case read_case(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError(file + ":1: cannot open the case file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const LineMap lines(text);
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_buffer(
      text.data(), text.size(), pugi::parse_default | pugi::parse_comments | pugi::parse_fragment);
  if (!r) {
    throw CaseError(file + ":" + std::to_string(lines.line(r.offset)) +
                    ": not well-formed XML: " + r.description());
  }
  Case c;
  c.path = path;
  for (pugi::xml_node node : doc.children()) {
    if (node.type() != pugi::node_element) continue;
    const auto [ns, name] = qualified(node, node.name());
    if (name != "bml" || ns != kBmlNamespace) {
      throw CaseError(file + ":" + std::to_string(lines.line(node.offset_debug())) +
                      ": a case holds <bml> blocks in the BML 1.0 namespace, not <" + node.name() + ">");
    }
    c.blocks.push_back(read_block(node, lines));
  }
  if (c.blocks.empty()) throw CaseError(file + ":1: no <bml> block");
  for (const Block& b : c.blocks) {
    if (!b.has_id && c.warnings != WarningExpectation::kExpected) {
      c.warnings = WarningExpectation::kExpected;
      c.warning_reason = file + ":" + std::to_string(b.line) + ": a <bml> block without id attribute";
    }
  }
  for (pugi::xml_node node : doc.children()) {
    if (node.type() != pugi::node_comment) continue;
    // offset_debug points at the comment's text, just after "<!--".
    const int first_line = lines.line(node.offset_debug());
    read_timing_sections(node.value(), first_line, file, c);
    if (c.warnings != WarningExpectation::kExpected)
      read_warning_expectation(node.value(), first_line, file, c);
  }
  c.timing = c.comment_timing;
  if (c.blocks.size() == 1 && !is_named_exception(path)) {
    const BlockTimes times = block_times(c.blocks.front(), file);
    for (Chain& chain : c.timing) {
      std::optional<Chain> fixed = correction(chain, c.blocks.front(), times, file + " (from the block)");
      if (!fixed) continue;
      c.timing_correction += (c.timing_correction.empty() ? "" : "; ") + std::string("the comment says ") +
                             chain.text + " (" + chain.source + "), the block's own timing " + fixed->text +
                             ": the block is the authority (BML.md), so that is judged";
      chain = std::move(*fixed);
    }
  }
  if (is_named_exception(path)) {
    c.timing = chains_from_block(c.blocks.front(), file + " (derived from the block)");
    c.timing_correction =
        "the comment says g1:end = welkom:deicticheart1+1 and transleft:start = g1:start-1, the block +2 and "
        "-2; "
        "BML.md makes the block the authority (shifted so that nothing starts before 0), so the timing "
        "judged "
        "is derived from the block's sync attributes";
  }
  return c;
}

}  // namespace coverbal::bml_judge
