// The one reader of coverbal's JSON data files (data/ and callers' own files of the same formats): typed
// views of a parsed document whose errors name the file and the path to the value,
//
//   skeleton.json: joints[12].limits.knd: unknown key (expected type, axis, min, max)
//   skeleton.json: joints[3].dof: must be an integer, not a string
//   skeleton.json:14:7: invalid JSON: syntax error while parsing object - unexpected '}'; expected ...
//
// Unknown keys are errors everywhere. An object view records every key the loader asks for, required or
// optional; JsonObject::finish() fails on any other key. A loader calls finish() once it has read an object
// (before judging the values, so that a misspelt optional key is reported as such and not as what its
// default leads to), and read_json(), the only way to a document, checks every object again once the
// loader returns: a forgotten finish() delays the error, it never loses it. Keys that document a file and
// that no code reads are declared with comment(). Objects whose keys are data (a phoneme table, skin
// weights) are read with entries().
//
// Numbers are finite (JSON has no NaN) and read with the range the loader allows. Set-up code: every
// problem throws coverbal::Error and nothing else; nothing on the per-frame path reads JSON.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace coverbal::data {

// The largest data file read (the largest built-in one is 60 KB): larger ones are refused.
inline constexpr std::size_t kMaxDataFileBytes = std::size_t{4} << 20;

namespace detail {
struct JsonNode;
struct JsonSource;
}  // namespace detail

class JsonObject;
class JsonArray;

// One value of a document and its path ("joints[12].limits.type"; "" for the top level).
class JsonValue {
 public:
  const std::string& path() const { return path_; }
  // Throws coverbal::Error "<source>: <path>: <message>".
  [[noreturn]] void fail(std::string_view message) const;

  bool is_null() const;
  bool is_string() const;
  JsonObject object() const;
  JsonArray array() const;
  std::string string() const;
  bool boolean() const;
  // A number in [lo, hi].
  double number(double lo, double hi) const;
  // A whole number in [lo, hi].
  int integer(int lo, int hi) const;
  // An array of strings.
  std::vector<std::string> strings() const;
  // An array of exactly N numbers, each in [lo, hi].
  template <std::size_t N>
  std::array<double, N> numbers(double lo, double hi) const {
    std::array<double, N> out{};
    read_numbers(out, lo, hi);
    return out;
  }

 private:
  friend class JsonObject;
  friend class JsonArray;
  friend class JsonDocument;
  JsonValue(detail::JsonNode* node, const detail::JsonSource* source, std::string path)
      : node_(node), source_(source), path_(std::move(path)) {}
  void read_numbers(std::span<double> out, double lo, double hi) const;

  detail::JsonNode* node_;
  const detail::JsonSource* source_;
  std::string path_;
};

// An array: its elements' paths are "<path>[i]".
class JsonArray {
 public:
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(std::string_view message) const;

  std::size_t size() const;
  bool empty() const { return size() == 0; }
  JsonValue operator[](std::size_t i) const;

  class Iterator {
   public:
    JsonValue operator*() const { return (*array_)[index_]; }
    Iterator& operator++() {
      ++index_;
      return *this;
    }
    bool operator==(const Iterator& other) const { return index_ == other.index_; }

   private:
    friend class JsonArray;
    Iterator(const JsonArray* array, std::size_t index) : array_(array), index_(index) {}
    const JsonArray* array_;
    std::size_t index_;
  };
  Iterator begin() const { return {this, 0}; }
  Iterator end() const { return {this, size()}; }

 private:
  friend class JsonValue;
  JsonArray(detail::JsonNode* node, const detail::JsonSource* source, std::string path)
      : node_(node), source_(source), path_(std::move(path)) {}

  detail::JsonNode* node_;
  const detail::JsonSource* source_;
  std::string path_;
};

// An object whose keys the loader knows: each key asked for (at, find and the shorthands, comment) is
// recorded, and finish() fails on the first key that was not.
class JsonObject {
 public:
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(std::string_view message) const;

  // A required member: "<path>.<key>: missing" when absent.
  JsonValue at(std::string_view key) const;
  // An optional member.
  std::optional<JsonValue> find(std::string_view key) const;
  bool has(std::string_view key) const { return find(key).has_value(); }
  // Allows a free-text member (a string) that documents the data and that no code reads.
  void comment(std::string_view key) const;
  // Every member of an object whose keys are data (a table from names to values), in the byte order of the
  // keys; all of them count as read.
  std::vector<std::pair<std::string, JsonValue>> entries() const;
  // For a loader that reads a part of a file another loader reads whole (and checks): every member not
  // asked for yet, and everything inside it, counts as read.
  void leave_rest() const;
  // Fails on the first member (in key order) that was not asked for:
  // "<path>.<key>: unknown key (expected <the keys asked for>)".
  void finish() const;

  // Shorthands for at(key) and find(key) with a fallback.
  JsonObject object(std::string_view key) const;
  JsonArray array(std::string_view key) const;
  std::string string(std::string_view key) const { return at(key).string(); }
  std::string string_or(std::string_view key, std::string_view fallback) const;
  bool boolean(std::string_view key) const { return at(key).boolean(); }
  bool boolean_or(std::string_view key, bool fallback) const;
  double number(std::string_view key, double lo, double hi) const { return at(key).number(lo, hi); }
  double number_or(std::string_view key, double lo, double hi, double fallback) const;
  int integer(std::string_view key, int lo, int hi) const { return at(key).integer(lo, hi); }
  int integer_or(std::string_view key, int lo, int hi, int fallback) const;
  template <std::size_t N>
  std::array<double, N> numbers(std::string_view key, double lo, double hi) const {
    return at(key).numbers<N>(lo, hi);
  }
  // Every element of the array `key` as an object, handed to `read(const JsonObject&)` and then finished
  // (a key `read` did not ask for is an error).
  template <class Read>
  void each_object(std::string_view key, Read&& read) const {
    for (const JsonValue e : array(key)) {
      const JsonObject o = e.object();
      read(o);
      o.finish();
    }
  }

 private:
  friend class JsonValue;
  friend class JsonDocument;
  JsonObject(detail::JsonNode* node, const detail::JsonSource* source, std::string path)
      : node_(node), source_(source), path_(std::move(path)) {}
  std::string member_path(std::string_view key) const;

  detail::JsonNode* node_;
  const detail::JsonSource* source_;
  std::string path_;
};

// A parsed document; use read_json().
class JsonDocument {
 public:
  // Parses `text`; `source` names it in errors. Throws coverbal::Error with the line and column of a syntax
  // error, on a duplicate key, on nesting deeper than 64 levels, on more than 4 MiB or 262,144 values, and
  // when the top level is not an object.
  JsonDocument(std::string_view text, std::string_view source);
  ~JsonDocument();
  JsonDocument(const JsonDocument&) = delete;
  JsonDocument& operator=(const JsonDocument&) = delete;

  // Runs load(top-level object), then fails on any key of any object that load did not ask for; returns
  // what load returns.
  template <class Load>
  auto read(Load&& load) {
    if constexpr (std::is_void_v<std::invoke_result_t<Load, JsonObject>>) {
      std::forward<Load>(load)(root());
      check_every_key_asked();
    } else {
      auto result = std::forward<Load>(load)(root());
      check_every_key_asked();
      return result;
    }
  }

 private:
  JsonObject root() const;
  void check_every_key_asked() const;

  std::unique_ptr<detail::JsonSource> source_;
  std::unique_ptr<detail::JsonNode> root_;
};

// Reads one data file: parses `text` (named `source` in errors), runs `load` on its top-level object and
// checks that every key of the file was asked for.
template <class Load>
auto read_json(std::string_view text, std::string_view source, Load&& load) {
  return JsonDocument(text, source).read(std::forward<Load>(load));
}

}  // namespace coverbal::data
