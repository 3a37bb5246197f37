// The coverbal command: dispatches to the self-registered subcommands (cli/command.h).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/command.h"
#include "common/error.h"

namespace coverbal::cli {
std::vector<Command>& commands() {
  static std::vector<Command> list;
  return list;
}

CLI::Validator finite_range(double lo, double hi) {
  std::ostringstream range;
  if (std::isinf(hi)) {
    range << "at least " << lo;
  } else {
    range << lo << " to " << hi;
  }
  return CLI::Validator(
      [lo, hi, text = range.str()](std::string& value) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(value, v)) return "Value " + value + " is not a number";
        if (!std::isfinite(v)) return "Value " + value + " is not a finite number";
        if (v < lo || v > hi)
          return "Value " + value + (std::isinf(hi) ? " is not " : " not in range ") + text;
        return "";
      },
      "NUMBER " + range.str());
}

CLI::Validator non_empty() {
  return CLI::Validator(
      [](std::string& value) -> std::string { return value.empty() ? "an empty name names nothing" : ""; },
      "");
}

CLI::Validator input_file() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (value == "-") return "";
        if (value.empty()) return "an empty name names no file";
        return CLI::ExistingFile(value);
      },
      "FILE or -");
}

std::shared_ptr<const Model> model_from(const std::string& folder) {
  if (folder.empty()) return Model::builtin();
  try {
    return Model::load(folder);
  } catch (const coverbal::Error& e) {
    std::cerr << "coverbal: error: " << e.what() << "\n";
    return nullptr;
  }
}

void add_model_option(CLI::App& sub, std::string& folder) {
  sub.add_option("--model", folder,
                 "A folder of model files laid out as data/ (skeleton.json, murml/vocabulary.json, ...): "
                 "they replace the built-in ones")
      ->check(CLI::ExistingDirectory);
}
}  // namespace coverbal::cli

namespace {

int run(int argc, char** argv) {
  using namespace coverbal::cli;
  CLI::App app{"coverbal: synchronized speech and gesture for virtual humans (Kopp & Wachsmuth 2004)",
               "coverbal"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "coverbal 0.1.0");
  auto& list = commands();
  std::stable_sort(list.begin(), list.end(),
                   [](const Command& a, const Command& b) { return a.order < b.order; });
  std::vector<CLI::App*> subs;
  subs.reserve(list.size());
  for (auto& c : list) subs.push_back(c.setup(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kUsage;
  }
  try {
    for (std::size_t i = 0; i < subs.size(); ++i) {
      if (subs[i]->parsed()) return list[i].run();
    }
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "coverbal: error: " << e.what() << "\n";
    return kEnvironment;
  } catch (const coverbal::Error& e) {
    std::cerr << "coverbal: error: " << e.what() << "\n";
    return kEnvironment;
  } catch (const std::exception& e) {
    std::cerr << "coverbal: internal error: " << e.what() << "\n";
    return kEnvironment;
  }
  return kUsage;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {
    // Setting up the options failed (out of memory): nothing ran yet.
    return coverbal::cli::kEnvironment;
  }
}
