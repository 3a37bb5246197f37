// The MURML reader's XML machinery, internal to the readers built on it (murml, bml): locations of elements,
// attributes and their values, attribute checks, and the reading of a <murml-description>. Not installed;
// only .cpp files include it (it names pugixml types).
#pragma once

#include <coverbal/spec.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <optional>
#include <pugixml.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "murml/reader.h"
#include "murml/text.h"

namespace coverbal::murml::detail {

using spec::SourceLocation;

// Element and attribute names without a namespace prefix (murml:static is static).
inline std::string_view local_name(const char* name) {
  std::string_view n(name);
  const std::size_t colon = n.rfind(':');
  return colon == std::string_view::npos ? n : n.substr(colon + 1);
}
inline std::string in_quotes(std::string_view s) { return "'" + std::string(s) + "'"; }
inline std::string element(std::string_view s) { return "<" + std::string(s) + ">"; }

// An XML text parsed as the MURML reader parses it: the size limit, the decoding to UTF-8 (murml::decode),
// then pugixml without entity expansion. `document` names what was expected when there is no element.
struct Document {
  std::string utf8;
  pugi::xml_document xml;
};
bool load(std::string_view text, const std::string& file, const ReadOptions& options,
          std::string_view document, Diagnostics& diagnostics, Document& out);

// A file, pipe, FIFO or device read by read_input as parse_file reads it; when it cannot be read, the
// diagnostic is added to `diagnostics` (the size limit at line 1 column 1) and the Input is not ok().
Input read_source(const std::filesystem::path& path, const ReadOptions& options,
                  std::vector<spec::Diagnostic>& diagnostics);

class Reader {
 public:
  Reader(std::string_view text, const LineIndex& lines, Diagnostics& diagnostics,
         const Vocabulary& vocabulary, const ReadOptions& options)
      : text_(text), lines_(lines), diag_(diagnostics), options_(options), vocabulary_(vocabulary) {}

  void read(const pugi::xml_document& doc, spec::Utterance& out);

  // --- locations -------------------------------------------------------------------------------------------
  SourceLocation at(const pugi::xml_node& n) const {
    const std::ptrdiff_t offset = n.offset_debug();
    if (offset < 0) return {lines_.file(), 0, 0};
    // An element's offset is its name; point at its '<'.
    const std::size_t o = static_cast<std::size_t>(offset);
    return lines_.at(n.type() == pugi::node_element && o > 0 ? o - 1 : o);
  }
  // Offset of attribute `name` of element n in the text (its name, or the first character of its value).
  std::size_t attribute_offset(const pugi::xml_node& n, std::string_view name, bool value) const;
  SourceLocation attr_at(const pugi::xml_node& n, std::string_view name, bool value = true) const {
    const std::size_t o = attribute_offset(n, name, value);
    return o == std::string_view::npos ? at(n) : lines_.at(o);
  }
  // The first character of an attribute's value after leading white space: where its symbols start.
  SourceLocation value_at(const pugi::xml_node& n, std::string_view name) const {
    const std::size_t o = attribute_offset(n, name, true);
    if (o == std::string_view::npos) return at(n);
    const std::string raw = source_value(n, name, attribute(n, name).value());
    const std::size_t lead = raw.find_first_not_of(" \t\r\n");
    return lines_.at(o + (lead == std::string_view::npos ? 0 : lead));
  }
  // An attribute's value as written in the file when it has no references (&...;): pugixml turns its line
  // breaks and tabs into spaces (a CR LF into one), which would shift the lines and columns of the symbols in
  // it. White space is white space to every consumer, so the written form reads the same. With references,
  // pugixml's `converted` value.
  std::string source_value(const pugi::xml_node& n, std::string_view name, std::string_view converted) const {
    const std::size_t o = attribute_offset(n, name, true);
    if (o == std::string_view::npos || o == 0) return std::string(converted);
    const std::size_t close = text_.find(text_[o - 1], o);
    if (close == std::string_view::npos) return std::string(converted);
    const std::string_view raw = text_.substr(o, close - o);
    if (raw.find('&') != std::string_view::npos) return std::string(converted);
    return std::string(raw);
  }

  // --- attributes ------------------------------------------------------------------------------------------
  pugi::xml_attribute attribute(const pugi::xml_node& n, std::string_view name) const {
    for (pugi::xml_attribute a : n.attributes()) {
      if (local_name(a.name()) == name && std::string_view(a.name()).substr(0, 6) != "xmlns:") return a;
    }
    return {};
  }
  std::optional<std::string> attr(const pugi::xml_node& n, std::string_view name) {
    const pugi::xml_attribute a = attribute(n, name);
    if (!a) return std::nullopt;
    const std::size_t o = attribute_offset(n, name, true);
    if (o != std::string_view::npos && o > 0) check_entities(o, text_.find(text_[o - 1], o));
    return std::string(a.value());
  }
  // A required attribute's trimmed value; `expected` describes it for the error (or `describe` builds that).
  std::optional<std::string> required(const pugi::xml_node& n, std::string_view name,
                                      std::string_view expected,
                                      const std::function<std::string()>& describe = {}) {
    auto v = attr(n, name);
    if (!v || trim(*v).empty()) {
      const std::string what = describe ? describe() : std::string(expected);
      if (!v) {
        diag_.error(at(n), element(local_name(n.name())) + " needs the attribute " + std::string(name) +
                               " (" + what + ")");
      } else {
        diag_.error(attr_at(n, name), "empty " + std::string(name) + " on " + element(local_name(n.name())) +
                                          ": expected " + what);
      }
      return std::nullopt;
    }
    return std::string(trim(*v));
  }
  // Warns of every attribute not in `allowed` (xmlns, xml: and xsi: ones aside), with a suggestion.
  void check_attributes(const pugi::xml_node& n, std::span<const std::string_view> allowed);
  void check_attributes(const pugi::xml_node& n, std::initializer_list<std::string_view> allowed) {
    check_attributes(n, std::span<const std::string_view>(allowed.begin(), allowed.size()));
  }
  std::optional<double> number(const pugi::xml_node& n, std::string_view name, double lo, double hi,
                               std::string_view unit, bool is_required);
  // An attribute naming a value of `table`; an alias of `alias_kind` is read with a warning.
  template <class T>
  bool enumeration(const pugi::xml_node& n, std::string_view name, std::span<const spec::Spelling<T>> table,
                   std::string_view alias_kind, T& out, bool is_required);
  // The same for a spec enumeration, by its one table.
  template <class T>
  bool enumeration(const pugi::xml_node& n, std::string_view name, std::string_view alias_kind, T& out,
                   bool is_required) {
    return enumeration(n, name, spec::spellings<T>(), alias_kind, out, is_required);
  }
  // Reports entity references other than the predefined and numeric ones in the raw text [begin, end).
  void check_entities(std::size_t begin, std::size_t end);
  // The same for a text node (CDATA holds no references).
  void check_entities(const pugi::xml_node& text) {
    const std::ptrdiff_t o = text.offset_debug();
    if (text.type() != pugi::node_pcdata || o < 0) return;
    check_entities(static_cast<std::size_t>(o), text_.find('<', static_cast<std::size_t>(o)));
  }

  // --- structure -------------------------------------------------------------------------------------------
  void unexpected(const pugi::xml_node& child, const pugi::xml_node& parent,
                  std::span<const std::string_view> expected);
  void text_ignored(const pugi::xml_node& child, const pugi::xml_node& parent);
  void read_utterance(const pugi::xml_node& n, spec::Utterance& out);
  void read_specification(const pugi::xml_node& n, std::vector<spec::Token>& tokens);
  void read_behaviorspec(const pugi::xml_node& n, spec::Utterance& out);
  std::optional<spec::Gesture> read_gesture(const pugi::xml_node& n, spec::GestureForm form);
  std::optional<spec::Gesture> read_description(const pugi::xml_node& n, spec::GestureForm form);
  // The one <murml-description> of a BML <murmlgesture> or <murmlface>, read as a kBml gesture; nullopt
  // (reported) when there is none, a second one, or a mistake in it.
  std::optional<spec::Gesture> read_bml_description(const pugi::xml_node& behavior);
  // The whitespace-separated words of a text node, each with its place in the file.
  std::vector<spec::Token> words(const pugi::xml_node& text);
  void read_bml(const pugi::xml_node& n, spec::Utterance& out);
  // One constraint from the children of n (several are read as one parallel).
  std::optional<spec::Constraint> read_constraint_children(const pugi::xml_node& n, int depth);
  void read_constraints(const pugi::xml_node& n, std::vector<spec::Constraint>& out, int depth);
  std::optional<spec::Constraint> read_constraint(const pugi::xml_node& n, int depth);
  bool read_static(const pugi::xml_node& n, spec::Constraint& c);
  bool read_dynamic(const pugi::xml_node& n, spec::Constraint& c);
  std::optional<spec::DynamicElement> read_element(const pugi::xml_node& n);
  std::optional<spec::Keyframing> read_keyframing(const pugi::xml_node& n);
  std::optional<spec::Frame> read_frame(const pugi::xml_node& n);
  bool read_posture(const pugi::xml_node& n, std::vector<spec::PostureEntry>& entries);
  void check_affiliates(spec::Utterance& out);

 private:
  std::string_view text_;
  const LineIndex& lines_;
  Diagnostics& diag_;
  const ReadOptions& options_;
  const Vocabulary& vocabulary_;
  bool have_utterance_ = false;
};

}  // namespace coverbal::murml::detail
