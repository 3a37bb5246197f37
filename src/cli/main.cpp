// The coverbal command: dispatches to the self-registered subcommands (cli/command.h).
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "cli/command.h"
#include "common/error.h"

namespace coverbal::cli {
std::vector<Command>& commands() {
  static std::vector<Command> list;
  return list;
}
}  // namespace coverbal::cli

int main(int argc, char** argv) {
  using namespace coverbal::cli;
  CLI::App app{"coverbal: synchronized speech and gesture for virtual humans (Kopp & Wachsmuth 2004)",
               "coverbal"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "coverbal 0.1.0");
  auto& list = commands();
  std::stable_sort(list.begin(), list.end(),
                   [](const Command& a, const Command& b) { return a.order < b.order; });
  std::vector<CLI::App*> subs;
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
