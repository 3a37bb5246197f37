// Variants of a data file, each with one mistake, for the tests of its loader: an unknown key added to an
// object, one of its keys misspelt, a value of the wrong type, a number out of any range. Each comes with
// the paths an error must name (the reader's form: a.b[3].c, a["3:"] for keys that are not plain names).
// Objects whose keys are data (a phoneme table, skin weights) are given as patterns of their paths, with []
// for every index and * for any key ("torso.rings[].weights", "expressions.*"): a key added there is an
// entry, which the loader refuses for its value, and their keys are not misspelt.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/error.h"

namespace coverbal::testing {

struct JsonMutation {
  std::string what;                // "unknown key at <path>", ...
  std::string text;                // the whole file with the mistake
  std::vector<std::string> names;  // the error must contain "<source>: " + one of these + ":"
};

namespace json_mutations_detail {

using json = nlohmann::json;

inline bool plain(std::string_view key) {
  if (key.empty()) return false;
  for (const char c : key) {
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
      return false;
  }
  return true;
}

inline std::string join(const std::string& path, const std::string& key) {
  if (plain(key)) return path.empty() ? key : path + "." + key;
  std::string q;
  for (const char c : key) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return path + "[\"" + q + "\"]";
}

inline bool matches(const std::string& shape, const std::string& pattern) {
  auto split = [](const std::string& s) {
    std::vector<std::string> parts;
    std::string part;
    for (const char c : s) {
      if (c == '.') {
        parts.push_back(part);
        part.clear();
      } else {
        part += c;
      }
    }
    parts.push_back(part);
    return parts;
  };
  const auto a = split(shape), b = split(pattern);
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (b[i] != "*" && a[i] != b[i]) return false;
  }
  return true;
}

struct Walker {
  json doc;
  std::vector<std::string> maps;
  int per_shape;
  std::map<std::string, int> seen;  // how many of each kind of place were mutated
  std::vector<JsonMutation> out;

  // A variant of the document with the value at `pointer` changed by `change`.
  template <class Change>
  std::string with(const json::json_pointer& pointer, Change change) {
    json copy = doc;
    change(copy[pointer]);
    return copy.dump(1);
  }

  // Only the first few places of each kind (the same path up to indices, in an object of the same keys):
  // the loader reads them with the same code.
  bool take(const std::string& kind) { return seen[kind]++ < per_shape; }

  void walk(const json& v, const json::json_pointer& pointer, const std::string& path,
            const std::string& shape, const std::string& context) {
    if (v.is_object()) {
      bool is_map = false;
      for (const auto& m : maps) is_map = is_map || matches(shape, m);
      std::string keys;
      for (const auto& [k, x] : v.items()) keys += k + ",";
      const std::string kind = shape + "{" + (is_map ? "map" : keys) + "}";
      if (take("object " + kind)) {
        const std::string added = join(path, "zz_unknown");
        // In a map the new key is an entry: its value fits no table, so the error names it all the same.
        out.push_back({"unknown key at " + added,
                       with(pointer, [&](json& o) { o["zz_unknown"] = json::array({json::array()}); }),
                       {added}});
        if (!is_map) {
          for (const auto& [k, x] : v.items()) {
            const json value = x;
            const std::string key = k;
            out.push_back({"misspelt key " + join(path, key) + "x",
                           with(pointer,
                                [&](json& o) {
                                  o.erase(key);
                                  o[key + "x"] = value;
                                }),
                           {join(path, key), join(path, key + "x")}});
          }
        }
      }
      for (const auto& [k, x] : v.items()) {
        walk(x, pointer / k, join(path, k), shape.empty() ? k : shape + "." + (is_map ? "*" : k), kind);
      }
    } else if (v.is_array()) {
      for (std::size_t i = 0; i < v.size(); ++i) {
        walk(v[i], pointer / i, path + "[" + std::to_string(i) + "]", shape + "[]", context);
      }
    }
    if (pointer.empty()) return;
    const std::string kind = shape + " in " + context + " " + v.type_name();
    if (!take("value " + kind)) return;
    out.push_back({"wrong type at " + path,
                   with(pointer, [&](json& x) { x = x.is_string() ? json(0) : json("zz"); }),
                   {path}});
    if (v.is_number()) {
      out.push_back({"out of range at " + path, with(pointer, [](json& x) { x = 1e300; }), {path}});
      out.push_back({"out of range at " + path, with(pointer, [](json& x) { x = -1e300; }), {path}});
    }
  }
};

}  // namespace json_mutations_detail

// Every kind of mistake at up to `per_shape` places of each kind in `text`.
inline std::vector<JsonMutation> json_mutations(std::string_view text, std::vector<std::string> maps,
                                                int per_shape = 2) {
  json_mutations_detail::Walker w{nlohmann::json::parse(text), std::move(maps), per_shape, {}, {}};
  w.walk(w.doc, nlohmann::json::json_pointer(), "", "", "");
  return std::move(w.out);
}

// Expects `load` to read `text` and to refuse each of its mutations with a coverbal::Error naming `source`
// and the place of the mistake.
template <class Load>
void expect_every_mistake_refused(std::string_view text, const std::string& source,
                                  std::vector<std::string> maps, Load load, int per_shape = 2) {
  EXPECT_NO_THROW(load(std::string(text))) << source << " itself";
  const auto mutations = json_mutations(text, std::move(maps), per_shape);
  EXPECT_GE(mutations.size(), 3u) << source;
  for (const JsonMutation& m : mutations) {
    try {
      load(m.text);
      ADD_FAILURE() << source << ": " << m.what << " was accepted";
    } catch (const Error& e) {
      const std::string message = e.what();
      bool named = false;
      for (const auto& n : m.names)
        named = named || message.find(source + ": " + n + ":") != std::string::npos;
      EXPECT_TRUE(named) << m.what << ": the error does not name it: " << message;
    } catch (const std::exception& e) {
      ADD_FAILURE() << source << ": " << m.what << ": not a coverbal::Error: " << e.what();
    }
  }
}

}  // namespace coverbal::testing
