#pragma once

#include <Eigen/Core>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "common/error.h"

namespace coverbal {

class JsonReader {
 public:
  using json = nlohmann::json;

  JsonReader(std::string_view text, std::string_view source) : source_(source) {
    try {
      root_ = json::parse(text);
    } catch (const json::parse_error& e) {
      throw Error(source_ + ": " + e.what());
    }
    if (!root_.is_object()) throw Error(source_ + ": the top level must be an object");
  }

  const json& root() const { return root_; }

  [[noreturn]] void fail(std::string_view key, std::string_view message) const {
    throw Error(source_ + ": " + std::string(key) + ": " + std::string(message));
  }

  const json& member(const json& parent, const char* key) const {
    const auto it = parent.find(key);
    if (it == parent.end()) fail(key, "missing");
    return *it;
  }
  const json& object(const json& parent, const char* key) const {
    const json& v = member(parent, key);
    if (!v.is_object()) fail(key, "must be an object");
    return v;
  }
  const json& array(const json& parent, const char* key) const {
    const json& v = member(parent, key);
    if (!v.is_array()) fail(key, "must be an array");
    return v;
  }
  double number(const json& parent, const char* key, double lo, double hi) const {
    const json& v = member(parent, key);
    if (!v.is_number()) fail(key, "must be a number");
    const double x = v.get<double>();
    if (!(x >= lo && x <= hi)) {
      fail(key,
           "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not " + std::to_string(x));
    }
    return x;
  }
  bool has(const json& parent, const char* key) const { return parent.is_object() && parent.contains(key); }
  double number_or(const json& parent, const char* key, double lo, double hi, double fallback) const {
    return has(parent, key) ? number(parent, key, lo, hi) : fallback;
  }
  std::string string(const json& parent, const char* key) const {
    const json& v = member(parent, key);
    if (!v.is_string()) fail(key, "must be a string");
    return v.get<std::string>();
  }
  // Fails on any member of `object` not in `known` (a misspelt key is an error, not silently ignored).
  void only(const json& object, std::initializer_list<const char*> known, std::string_view where) const {
    for (auto it = object.begin(); it != object.end(); ++it) {
      bool ok = false;
      for (const char* k : known) ok |= it.key() == k;
      if (!ok) fail(where.empty() ? it.key() : std::string(where) + "." + it.key(), "unknown key");
    }
  }
  Eigen::Vector3d vec3(const json& parent, const char* key) const {
    const json& v = member(parent, key);
    if (!v.is_array() || v.size() != 3) fail(key, "must be an array of three numbers");
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i) {
      if (!v[i].is_number()) fail(key, "must be an array of three numbers");
      out[i] = v[i].get<double>();
    }
    if (!out.allFinite()) fail(key, "must be finite");
    return out;
  }

 private:
  std::string source_;
  json root_;
};

}  // namespace coverbal
