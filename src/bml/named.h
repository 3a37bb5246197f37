// Tables of named entries (the scene's targets, the stances): look-up by name and the names for messages.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace coverbal::bml {

// The entry whose `name` is `name`, or null.
template <class T>
const T* find_named(const std::vector<T>& entries, std::string_view name) {
  for (const T& e : entries) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

// Every entry's name, comma-separated.
template <class T>
std::string names_of(const std::vector<T>& entries) {
  std::string out;
  for (const T& e : entries) out += (out.empty() ? "" : ", ") + e.name;
  return out;
}

}  // namespace coverbal::bml
