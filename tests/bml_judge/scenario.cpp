#include "bml_judge/scenario.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace coverbal::bml_judge {
namespace {

std::vector<std::filesystem::path> xml_files_below(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(folder)) {
    if (e.is_regular_file() && e.path().extension() == ".xml") files.push_back(e.path());
  }
  return files;
}

bool case_goes_first(const Case& a, const Case& b) {
  const std::string& ia = a.own_block();
  const std::string& ib = b.own_block();
  if (natural_less(ia, ib)) return true;
  if (natural_less(ib, ia)) return false;
  return natural_less(a.path.filename().string(), b.path.filename().string());
}

Scenario from_files(std::string name, const std::vector<std::filesystem::path>& files) {
  Scenario s;
  s.name = std::move(name);
  std::vector<Case> cases;
  for (const auto& f : files) cases.push_back(read_case(f));
  s.cases = submission_order(std::move(cases));
  for (const Case& c : s.cases) s.files.push_back(c.path);
  return s;
}

}  // namespace

bool natural_less(std::string_view a, std::string_view b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i]));
    const bool db = std::isdigit(static_cast<unsigned char>(b[j]));
    if (da && db) {
      size_t ei = i, ej = j;
      while (ei < a.size() && std::isdigit(static_cast<unsigned char>(a[ei]))) ++ei;
      while (ej < b.size() && std::isdigit(static_cast<unsigned char>(b[ej]))) ++ej;
      std::string_view na = a.substr(i, ei - i), nb = b.substr(j, ej - j);
      while (na.size() > 1 && na.front() == '0') na.remove_prefix(1);
      while (nb.size() > 1 && nb.front() == '0') nb.remove_prefix(1);
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = ei;
      j = ej;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

std::vector<Case> submission_order(std::vector<Case> cases) {
  std::set<std::string> ids;
  for (const Case& c : cases) ids.insert(c.own_block());
  std::vector<Case> ordered;
  std::set<std::string> placed;
  while (!cases.empty()) {
    // The files whose referenced blocks (among this scenario's) are all placed.
    auto ready = [&](const Case& c) {
      for (const Block& b : c.blocks) {
        for (const std::string& r : b.refers_to) {
          if (ids.count(r) && !placed.count(r) && r != c.own_block()) return false;
        }
      }
      return true;
    };
    auto best = cases.end();
    for (auto it = cases.begin(); it != cases.end(); ++it) {
      if (ready(*it) && (best == cases.end() || case_goes_first(*it, *best))) best = it;
    }
    if (best == cases.end()) {
      std::string names;
      for (const Case& c : cases) names += " " + c.path.string();
      throw CaseError(cases.front().path.string() +
                      ":1: the blocks of these files refer to each other in a "
                      "cycle, so no order can be derived:" +
                      names);
    }
    for (const Block& b : best->blocks) placed.insert(b.id);
    ordered.push_back(std::move(*best));
    cases.erase(best);
  }
  return ordered;
}

std::vector<Scenario> scenarios(const std::filesystem::path& root) {
  std::vector<Scenario> out;
  for (const auto& kind : std::filesystem::directory_iterator(root)) {
    if (!kind.is_directory()) continue;
    for (const auto& e : std::filesystem::directory_iterator(kind.path())) {
      const std::string name = std::filesystem::relative(e.path(), root).generic_string();
      if (e.is_directory()) {
        out.push_back(from_files(name, xml_files_below(e.path())));
      } else if (e.is_regular_file() && e.path().extension() == ".xml") {
        out.push_back(from_files(name, {e.path()}));
      }
    }
  }
  std::sort(out.begin(), out.end(),
            [](const Scenario& a, const Scenario& b) { return natural_less(a.name, b.name); });
  return out;
}

Scenario scenario_of(const std::filesystem::path& file_or_folder) {
  if (std::filesystem::is_directory(file_or_folder)) {
    return from_files(file_or_folder.string(), xml_files_below(file_or_folder));
  }
  return from_files(file_or_folder.string(), {file_or_folder});
}

}  // namespace coverbal::bml_judge
