// Reading the vocabulary tables (JSON) with errors that name the table and the entry.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"

namespace coverbal::murml::table {

using json = nlohmann::json;

[[noreturn]] inline void fail(std::string_view table, const std::string& where, const std::string& what) {
  throw Error("murml vocabulary (" + std::string(table) + "): " + where + ": " + what);
}

inline const json& member(const json& j, std::string_view table, const std::string& where, const char* key) {
  if (!j.is_object() || !j.contains(key)) fail(table, where, std::string("missing '") + key + "'");
  return j.at(key);
}

inline std::string string_of(const json& j, std::string_view table, const std::string& where,
                             const char* key) {
  const json& v = member(j, table, where, key);
  if (!v.is_string()) fail(table, where, std::string("'") + key + "' must be a string");
  return v.get<std::string>();
}

inline std::string optional_string(const json& j, const char* key, const std::string& fallback = "") {
  return j.is_object() && j.contains(key) && j.at(key).is_string() ? j.at(key).get<std::string>() : fallback;
}

inline float number_of(const json& j, std::string_view table, const std::string& where, const char* key) {
  const json& v = member(j, table, where, key);
  if (!v.is_number()) fail(table, where, std::string("'") + key + "' must be a number");
  return v.get<float>();
}

inline const json& array_of(const json& j, std::string_view table, const std::string& where,
                            const char* key) {
  const json& v = member(j, table, where, key);
  if (!v.is_array()) fail(table, where, std::string("'") + key + "' must be an array");
  return v;
}

template <std::size_t N>
std::array<float, N> floats_of(const json& v, std::string_view table, const std::string& where) {
  if (!v.is_array() || v.size() != N) fail(table, where, "expected " + std::to_string(N) + " numbers");
  std::array<float, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    if (!v[i].is_number()) fail(table, where, "expected numbers");
    out[i] = v[i].get<float>();
  }
  return out;
}

inline std::vector<std::string> strings_of(const json& v, std::string_view table, const std::string& where) {
  if (!v.is_array()) fail(table, where, "expected an array of strings");
  std::vector<std::string> out;
  for (const auto& s : v) {
    if (!s.is_string()) fail(table, where, "expected an array of strings");
    out.push_back(s.get<std::string>());
  }
  return out;
}

inline json parse(std::string_view text, std::string_view table) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) fail(table, "file", "not a JSON object");
  return j;
}

}  // namespace coverbal::murml::table
