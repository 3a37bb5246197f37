// coverbal serve [--host 127.0.0.1] [--port 8080] [--max-agents N] [--max-connections N]: the live realizer
// service (docs/serve.md): /bml takes BML blocks and MURML from each connection's agent and sends its
// feedback as it happens, /stream sends an agent's pose, face and speech, / the viewer, /metrics Prometheus'
// text.
#include <iostream>
#include <limits>

#include "cli/command.h"
#include "common/error.h"
#include "serve/server.h"

namespace coverbal::cli {
namespace {

serve::ServerOptions options;
int port = 8080;
double for_seconds = 0.0;
double timeout = 30.0;
std::size_t max_message = 1 << 20;
std::string model_folder;

int run_serve() {
  if (port < 0 || port > 65535) {
    std::cerr << "coverbal serve: error: --port must be 0..65535\n";
    return kUsage;
  }
  const auto model = model_from(model_folder);
  if (!model) return kInvalidInput;
  options.port = static_cast<std::uint16_t>(port);
  options.max_message = max_message;
  options.timeout = std::chrono::milliseconds(static_cast<long long>(timeout * 1000));
  try {
    serve::Server server(model, options);
    std::cout << "listening on " << server.url() << std::endl;
    server.run(true, for_seconds);
  } catch (const Error& e) {
    std::cerr << "coverbal: error: " << e.what() << "\n";
    return kEnvironment;
  }
  return kOk;
}

const Register reg{{
    .setup =
        [](CLI::App& app) {
          auto* sub = app.add_subcommand(
              "serve",
              "Serve the live realizer: BML and MURML in over WebSocket, feedback and the performance out");
          sub->add_option("--host", options.host, "The address to listen on")->capture_default_str();
          sub->add_option("--port", port, "The port to listen on (0: any free one)")->capture_default_str();
          sub->add_option("--max-agents", options.max_agents, "Agents (/bml connections) at once")
              ->capture_default_str()
              ->check(CLI::Range(1, 100000));
          sub->add_option("--max-connections", options.max_connections,
                          "Open connections at once, of every kind (0: twice --max-agents and 64 more)")
              ->capture_default_str()
              ->check(CLI::Range(0, 1000000));
          sub->add_option("--max-message", max_message, "Bytes of one message at most")
              ->capture_default_str()
              ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 30));
          sub->add_option("--send-buffer", options.send_buffer,
                          "The kernel's send buffer per connection in bytes (0: the system's)")
              ->capture_default_str()
              ->check(CLI::Range(0, 1 << 30));
          sub->add_option("--allow-host", options.allowed_hosts,
                          "A Host name to answer besides the address (repeatable)");
          sub->add_option("--timeout", timeout,
                          "Seconds for a handshake or a request, and for a client to answer a ping")
              ->capture_default_str()
              ->check(finite_range(0.1, 3600.0));
          sub->add_option("--voice", options.engine.voice, "Every agent's voice (en, de)")
              ->capture_default_str();
          sub->add_option("--rate", options.engine.rate, "Every agent's speech rate (words per minute)")
              ->capture_default_str()
              ->check(CLI::Range(80, 450));
          sub->add_option("--for", for_seconds, "Stop after this many seconds (0: run until interrupted)")
              ->check(finite_range(0.0, std::numeric_limits<double>::infinity()));
          add_model_option(*sub, model_folder);
          return sub;
        },
    .run = [] { return run_serve(); },
    .order = 65,
}};

}  // namespace
}  // namespace coverbal::cli
