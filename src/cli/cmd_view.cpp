// coverbal view OUTDIR [--port N]: serves a render's folder (index.html, animation.glb, speech.wav,
// timeline.json) on 127.0.0.1 so a browser can open the viewer, and prints the address. The server of
// coverbal serve (serve/server.h) in its folder mode: GET and HEAD, byte ranges, the folder's files only.
#include <filesystem>
#include <iostream>
#include <limits>

#include "cli/command.h"
#include "common/error.h"
#include "serve/server.h"

namespace coverbal::cli {
namespace {

namespace fs = std::filesystem;

std::string outdir_arg;
int port_arg = 8000;
double for_seconds = 0.0;

int run_view() {
  std::error_code ec;
  if (!fs::is_directory(outdir_arg, ec)) {
    std::cerr << outdir_arg << ": error: not a folder\n";
    return kInvalidInput;
  }
  const fs::path root = fs::canonical(outdir_arg, ec);
  if (ec || !fs::is_regular_file(root / "index.html")) {
    std::cerr << outdir_arg << ": error: no index.html here (coverbal render writes it)\n";
    return kInvalidInput;
  }
  if (port_arg < 0 || port_arg > 65535) {
    std::cerr << "coverbal view: error: --port must be 0..65535\n";
    return kUsage;
  }
  serve::ServerOptions o;
  o.port = static_cast<std::uint16_t>(port_arg);
  o.folder = root;
  o.timeout = std::chrono::seconds(10);
  try {
    serve::Server server(nullptr, o);
    std::cout << "coverbal view: serving " << root.string() << " at " << server.url() << "/ (Ctrl-C stops)"
              << std::endl;
    server.run(true, for_seconds);
  } catch (const Error& e) {
    std::cerr << "coverbal view: error: " << e.what() << "\n";
    return kEnvironment;
  }
  return kOk;
}

const Register reg{{
    .setup =
        [](CLI::App& app) {
          auto* sub =
              app.add_subcommand("view", "Serve a render's folder on 127.0.0.1 for the browser viewer");
          sub->add_option("OUTDIR", outdir_arg,
                          "The folder coverbal render wrote (index.html, animation.glb, ...)")
              ->required()
              ->check(non_empty());
          sub->add_option("--port", port_arg, "The port to listen on (0: any free one)")
              ->capture_default_str();
          sub->add_option("--for", for_seconds, "Stop after this many seconds (0: run until interrupted)")
              ->check(finite_range(0.0, std::numeric_limits<double>::infinity()));
          return sub;
        },
    .run = [] { return run_view(); },
    .order = 60,
}};

}  // namespace
}  // namespace coverbal::cli
