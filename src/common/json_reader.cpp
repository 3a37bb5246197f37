#include "common/json_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

#include "common/error.h"

namespace coverbal::data {

namespace detail {

enum class JsonKind : unsigned char { kNull, kBoolean, kNumber, kString, kArray, kObject };

struct JsonMember;

struct JsonNode {
  JsonKind kind = JsonKind::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string text;
  std::vector<JsonNode> items;      // of an array
  std::vector<JsonMember> members;  // of an object, sorted by key
  std::vector<std::string> asked;   // of an object: the keys a loader asked for, in that order
  bool is_map = false;              // of an object read with entries()
};

struct JsonMember {
  std::string key;
  JsonNode value;
  bool asked = false;
};

struct JsonSource {
  std::string name;
};

}  // namespace detail

namespace {

using detail::JsonKind;
using detail::JsonMember;
using detail::JsonNode;
using detail::JsonSource;

constexpr int kMaxDepth = 64;
// The largest data file is 60 KB; these bound the memory a caller's file can take (about 130 bytes a value).
constexpr std::size_t kMaxBytes = kMaxDataFileBytes;
constexpr std::size_t kMaxValues = 1u << 18;

[[noreturn]] void fail_at(const JsonSource* source, const std::string& path, std::string_view message) {
  throw Error(source->name + ": " + (path.empty() ? "" : path + ": ") + std::string(message));
}

bool plain_key(std::string_view key) {
  if (key.empty()) return false;
  for (const char c : key) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

// "a.b", or a["x y"] for a key that is not a plain name (phonemes such as "3:", "{s}_hip").
std::string join(const std::string& path, std::string_view key) {
  if (plain_key(key)) return path.empty() ? std::string(key) : path + "." + std::string(key);
  std::string quoted = "[\"";
  for (const char c : key) {
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      static constexpr char kHex[] = "0123456789abcdef";
      quoted += "\\u00";
      quoted += kHex[(c >> 4) & 0xf];
      quoted += kHex[c & 0xf];
    } else {
      quoted += c;
    }
  }
  return path + quoted + "\"]";
}

std::string index_path(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string format_number(double x) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, r.ptr);
}

const char* kind_name(const JsonNode& n) {
  switch (n.kind) {
    case JsonKind::kNull:
      return "null";
    case JsonKind::kBoolean:
      return n.boolean ? "true" : "false";
    case JsonKind::kNumber:
      return "a number";
    case JsonKind::kString:
      return "a string";
    case JsonKind::kArray:
      return "an array";
    case JsonKind::kObject:
      return "an object";
  }
  return "a value";
}

// Levenshtein distance, capped: keys are short.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  if (a.size() > 64 || b.size() > 64) return a == b ? 0 : 64;
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

void record_asked(JsonNode& object, std::string_view key) {
  if (std::find(object.asked.begin(), object.asked.end(), key) == object.asked.end()) {
    object.asked.emplace_back(key);
  }
}

// The first member of `object` that no loader asked for: "<path>.<key>: unknown key (expected ...)".
void check_asked(const JsonNode& object, const JsonSource* source, const std::string& path) {
  if (object.is_map) return;
  for (const JsonMember& m : object.members) {
    if (m.asked) continue;
    std::string expected;
    for (const std::string& k : object.asked) expected += (expected.empty() ? "" : ", ") + k;
    fail_at(source, join(path, m.key),
            expected.empty() ? "unknown key (this object takes no keys)"
                             : "unknown key (expected " + expected + ")");
  }
}

void check_tree(const JsonNode& node, const JsonSource* source, const std::string& path) {
  if (node.kind == JsonKind::kObject) {
    check_asked(node, source, path);
    for (const JsonMember& m : node.members) check_tree(m.value, source, join(path, m.key));
  } else if (node.kind == JsonKind::kArray) {
    for (std::size_t i = 0; i < node.items.size(); ++i)
      check_tree(node.items[i], source, index_path(path, i));
  }
}

// The 1-based line and column (in characters) of byte `offset` of `text`.
std::pair<std::size_t, std::size_t> line_and_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xc0) != 0x80) {
      ++column;
    }
  }
  return {line, column};
}

// nlohmann's message without its "[json.exception...] parse error at line 1, column 2: " prefix (the line
// and column are given in coverbal's own form), and with the bytes above ASCII of the text it echoes written
// as \xNN: the text may be invalid UTF-8, the message may not.
std::string parse_problem(const std::string& what) {
  std::string s = what;
  if (s.rfind("[json.exception.", 0) == 0) {
    const auto close = s.find("] ");
    if (close != std::string::npos) s.erase(0, close + 2);
  }
  if (s.rfind("parse error", 0) == 0) {
    const auto colon = s.find(": ");
    if (colon != std::string::npos) s.erase(0, colon + 2);
  }
  std::string out;
  for (const char c : s) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x80) {
      out += c;
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    }
  }
  return out;
}

// Builds the tree of JsonNodes from nlohmann's SAX events. Only the innermost open container grows, so the
// pointers to the open ones stay valid.
class TreeBuilder {
 public:
  using json = nlohmann::json;

  TreeBuilder(std::string_view text, const JsonSource* source, JsonNode* root)
      : text_(text), source_(source), root_(root) {}

  bool null() { return scalar(JsonNode{}); }
  bool boolean(bool b) {
    JsonNode n;
    n.kind = JsonKind::kBoolean;
    n.boolean = b;
    return scalar(std::move(n));
  }
  bool number_integer(json::number_integer_t x) { return number(static_cast<double>(x)); }
  bool number_unsigned(json::number_unsigned_t x) { return number(static_cast<double>(x)); }
  bool number_float(json::number_float_t x, const json::string_t& /*literal*/) { return number(x); }
  bool string(json::string_t& s) {
    JsonNode n;
    n.kind = JsonKind::kString;
    n.text = std::move(s);
    return scalar(std::move(n));
  }
  bool binary(json::binary_t& /*bytes*/) { return scalar(JsonNode{}); }  // not produced by the JSON parser
  bool start_object(std::size_t /*size*/) {
    JsonNode n;
    n.kind = JsonKind::kObject;
    return open(std::move(n));
  }
  bool key(json::string_t& k) {
    open_.back().node->members.push_back({std::move(k), JsonNode{}, false});
    return true;
  }
  bool end_object() {
    JsonNode& object = *open_.back().node;
    std::stable_sort(object.members.begin(), object.members.end(),
                     [](const JsonMember& a, const JsonMember& b) { return a.key < b.key; });
    for (std::size_t i = 1; i < object.members.size(); ++i) {
      if (object.members[i].key == object.members[i - 1].key) {
        fail_at(source_, join(path(), object.members[i].key), "duplicate key");
      }
    }
    open_.pop_back();
    return true;
  }
  bool start_array(std::size_t /*size*/) {
    JsonNode n;
    n.kind = JsonKind::kArray;
    return open(std::move(n));
  }
  bool end_array() {
    open_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string& /*last_token*/, const json::exception& e) {
    // `position` counts the bytes read, the offending one included.
    const auto [line, column] = line_and_column(text_, position > 0 ? position - 1 : 0);
    throw Error(source_->name + ":" + std::to_string(line) + ":" + std::to_string(column) +
                ": invalid JSON: " + parse_problem(e.what()));
  }

 private:
  struct Open {
    JsonNode* node;
    std::string segment;  // ".key" or "[i]" within its parent
  };

  bool number(double x) {
    JsonNode n;
    n.kind = JsonKind::kNumber;
    n.number = x;
    return scalar(std::move(n));
  }

  // Where the next value goes, and the path segment it gets.
  std::pair<JsonNode*, std::string> slot() {
    if (open_.empty()) return {root_, ""};
    JsonNode& parent = *open_.back().node;
    if (parent.kind == JsonKind::kArray) {
      parent.items.emplace_back();
      return {&parent.items.back(), "[" + std::to_string(parent.items.size() - 1) + "]"};
    }
    JsonMember& m = parent.members.back();
    return {&m.value, plain_key(m.key) ? "." + m.key : join("", m.key)};
  }

  bool scalar(JsonNode n) {
    count();
    *slot().first = std::move(n);
    return true;
  }

  bool open(JsonNode n) {
    count();
    auto [node, segment] = slot();
    if (static_cast<int>(open_.size()) >= kMaxDepth) {
      fail_at(source_, path() + segment, "nested deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    *node = std::move(n);
    open_.push_back({node, std::move(segment)});
    return true;
  }

  void count() {
    if (++values_ > kMaxValues) {
      throw Error(source_->name + ": more than " + std::to_string(kMaxValues) +
                  " values (no data file holds so many)");
    }
  }

  std::string path() const {
    std::string p;
    for (const Open& o : open_) p += o.segment;
    if (!p.empty() && p[0] == '.') p.erase(0, 1);
    return p;
  }

  std::string_view text_;
  const JsonSource* source_;
  JsonNode* root_;
  std::vector<Open> open_;
  std::size_t values_ = 0;
};

}  // namespace

// ---------------------------------------------------------------------------------------------- JsonValue

void JsonValue::fail(std::string_view message) const { fail_at(source_, path_, message); }

bool JsonValue::is_null() const { return node_->kind == JsonKind::kNull; }

bool JsonValue::is_string() const { return node_->kind == JsonKind::kString; }

JsonObject JsonValue::object() const {
  if (node_->kind != JsonKind::kObject) fail(std::string("must be an object, not ") + kind_name(*node_));
  return {node_, source_, path_};
}

JsonArray JsonValue::array() const {
  if (node_->kind != JsonKind::kArray) fail(std::string("must be an array, not ") + kind_name(*node_));
  return {node_, source_, path_};
}

std::string JsonValue::string() const {
  if (node_->kind != JsonKind::kString) fail(std::string("must be a string, not ") + kind_name(*node_));
  return node_->text;
}

bool JsonValue::boolean() const {
  if (node_->kind != JsonKind::kBoolean) fail(std::string("must be true or false, not ") + kind_name(*node_));
  return node_->boolean;
}

double JsonValue::number(double lo, double hi) const {
  if (node_->kind != JsonKind::kNumber) fail(std::string("must be a number, not ") + kind_name(*node_));
  const double x = node_->number;
  if (!(std::isfinite(x) && x >= lo && x <= hi)) {
    fail("must lie in [" + format_number(lo) + ", " + format_number(hi) + "], not " + format_number(x));
  }
  return x;
}

int JsonValue::integer(int lo, int hi) const {
  if (node_->kind != JsonKind::kNumber) fail(std::string("must be an integer, not ") + kind_name(*node_));
  const double x = node_->number;
  if (!(std::isfinite(x) && x == std::floor(x))) fail("must be an integer, not " + format_number(x));
  if (!(x >= lo && x <= hi)) {
    fail("must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not " + format_number(x));
  }
  return static_cast<int>(x);
}

std::vector<std::string> JsonValue::strings() const {
  const JsonArray a = array();
  std::vector<std::string> out;
  out.reserve(a.size());
  for (const JsonValue v : a) out.push_back(v.string());
  return out;
}

void JsonValue::read_numbers(std::span<double> out, double lo, double hi) const {
  const std::string shape = "must be an array of " + std::to_string(out.size()) + " numbers";
  if (node_->kind != JsonKind::kArray) fail(shape + ", not " + kind_name(*node_));
  if (node_->items.size() != out.size()) fail(shape + ", not of " + std::to_string(node_->items.size()));
  const JsonArray a = array();
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = a[i].number(lo, hi);
}

// ---------------------------------------------------------------------------------------------- JsonArray

void JsonArray::fail(std::string_view message) const { fail_at(source_, path_, message); }

std::size_t JsonArray::size() const { return node_->items.size(); }

JsonValue JsonArray::operator[](std::size_t i) const {
  if (i >= node_->items.size()) fail("has no element " + std::to_string(i));
  return {&node_->items[i], source_, index_path(path_, i)};
}

// ---------------------------------------------------------------------------------------------- JsonObject

void JsonObject::fail(std::string_view message) const { fail_at(source_, path_, message); }

std::string JsonObject::member_path(std::string_view key) const { return join(path_, key); }

std::optional<JsonValue> JsonObject::find(std::string_view key) const {
  record_asked(*node_, key);
  const auto it = std::lower_bound(node_->members.begin(), node_->members.end(), key,
                                   [](const JsonMember& m, std::string_view k) { return m.key < k; });
  if (it == node_->members.end() || it->key != key) return std::nullopt;
  it->asked = true;
  return JsonValue(&it->value, source_, member_path(key));
}

JsonValue JsonObject::at(std::string_view key) const {
  auto v = find(key);
  if (!v) {
    // A key not asked for yet that differs from this one by a letter or two is likely its misspelling.
    std::string hint;
    for (const JsonMember& m : node_->members) {
      if (!m.asked && key.size() > 2 && edit_distance(m.key, key) <= 2) hint = m.key;
    }
    fail_at(source_, member_path(key),
            hint.empty() ? "missing" : "missing (is '" + hint + "' a misspelling?)");
  }
  return *v;
}

void JsonObject::comment(std::string_view key) const {
  if (const auto v = find(key)) v->string();
}

std::vector<std::pair<std::string, JsonValue>> JsonObject::entries() const {
  node_->is_map = true;
  std::vector<std::pair<std::string, JsonValue>> out;
  out.reserve(node_->members.size());
  for (JsonMember& m : node_->members) {
    m.asked = true;
    out.emplace_back(m.key, JsonValue(&m.value, source_, member_path(m.key)));
  }
  return out;
}

namespace {

void mark_read(JsonNode& node) {
  for (JsonMember& m : node.members) {
    m.asked = true;
    mark_read(m.value);
  }
  for (JsonNode& item : node.items) mark_read(item);
}

}  // namespace

void JsonObject::leave_rest() const {
  for (JsonMember& m : node_->members) {
    if (m.asked) continue;
    m.asked = true;
    mark_read(m.value);
  }
}

void JsonObject::finish() const { check_asked(*node_, source_, path_); }

JsonObject JsonObject::object(std::string_view key) const { return at(key).object(); }

JsonArray JsonObject::array(std::string_view key) const { return at(key).array(); }

std::string JsonObject::string_or(std::string_view key, std::string_view fallback) const {
  const auto v = find(key);
  return v ? v->string() : std::string(fallback);
}

bool JsonObject::boolean_or(std::string_view key, bool fallback) const {
  const auto v = find(key);
  return v ? v->boolean() : fallback;
}

double JsonObject::number_or(std::string_view key, double lo, double hi, double fallback) const {
  const auto v = find(key);
  return v ? v->number(lo, hi) : fallback;
}

int JsonObject::integer_or(std::string_view key, int lo, int hi, int fallback) const {
  const auto v = find(key);
  return v ? v->integer(lo, hi) : fallback;
}

// ---------------------------------------------------------------------------------------------- JsonDocument

JsonDocument::JsonDocument(std::string_view text, std::string_view source)
    : source_(std::make_unique<JsonSource>(JsonSource{std::string(source)})),
      root_(std::make_unique<JsonNode>()) {
  if (text.size() > kMaxBytes) {
    throw Error(source_->name + ": " + std::to_string(text.size()) +
                " bytes, more than a data file may hold (" + std::to_string(kMaxBytes) + ")");
  }
  TreeBuilder builder(text, source_.get(), root_.get());
  try {
    nlohmann::json::sax_parse(text.data(), text.data() + text.size(), &builder);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {  // nlohmann's own, or std::bad_alloc
    throw Error(source_->name + ": cannot read the JSON: " + e.what());
  }
  if (root_->kind != JsonKind::kObject) {
    throw Error(source_->name + ": the top level must be an object, not " + kind_name(*root_));
  }
}

JsonDocument::~JsonDocument() = default;

JsonObject JsonDocument::root() const { return {root_.get(), source_.get(), ""}; }

void JsonDocument::check_every_key_asked() const { check_tree(*root_, source_.get(), ""); }

}  // namespace coverbal::data
